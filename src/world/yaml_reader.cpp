#include "world/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "fleet/world/text_rules.hpp"

namespace fleet {
namespace {

// integers in cells and rects beyond this are out of range before any grid check
constexpr long long kMaxCoordinate = 1000000000LL;

enum class NumberKind { Invalid, Finite, NonFinite };

struct ParsedNumber {
  NumberKind kind = NumberKind::Invalid;
  double value = 0.0;
};

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// a YAML 1.2 core-schema float or int: [-+]?(.digits|digits[.digits])([eE][-+]?digits)?,
// or one of the .inf/.nan spellings
ParsedNumber parseNumberText(std::string_view text) {
  const std::string lower = lowerCase(text);
  for (const char* special : {".inf", "+.inf", "-.inf", ".nan", "inf", "+inf", "-inf", "nan",
                              "infinity", "+infinity", "-infinity"})
    if (lower == special) return {NumberKind::NonFinite, std::numeric_limits<double>::quiet_NaN()};
  if (text.empty()) return {};
  for (char c : text)
    if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'))
      return {};
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  if (digits.empty() || digits.front() == '+') return {};
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (end != digits.data() + digits.size()) return {};
  if (ec == std::errc::result_out_of_range) return {NumberKind::NonFinite, value};
  if (ec != std::errc{}) return {};
  return {std::isfinite(value) ? NumberKind::Finite : NumberKind::NonFinite, value};
}

// an integer written without fraction or exponent; nullopt if the text is not one
std::optional<long long> parseIntegerText(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (end != text.data() + text.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range)
    return text.front() == '-' ? std::numeric_limits<long long>::min()
                               : std::numeric_limits<long long>::max();
  if (ec != std::errc{}) return std::nullopt;
  return value;
}

// the YAML 1.2 core-schema booleans
std::optional<bool> parseBoolText(std::string_view text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

bool isBoolText(std::string_view text) {
  return parseBoolText(text).has_value();
}

bool isQuoted(const YAML::Node& node) {
  return node.Tag() == "!";
}

std::string joinKeys(std::initializer_list<std::string_view> keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

// records the root of each document: its position and whether it is null
class DocumentRoots : public YAML::EventHandler {
 public:
  struct Root {
    YAML::Mark mark;    ///< where the root node starts
    bool empty = true;  ///< the document holds only null
  };
  const std::vector<Root>& roots() const { return roots_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    roots_.push_back({mark, true});
    seen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { root(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { root(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    root(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    root(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    root(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void root(const YAML::Mark& mark, bool empty) {
    if (seen_) return;
    seen_ = true;
    roots_.back() = {mark, empty};
  }
  std::vector<Root> roots_;
  bool seen_ = false;
};

}  // namespace

YAML::Node loadSingleDocument(const std::string& text, const std::string& file) {
  // a first pass over the event stream finds the documents; yaml-cpp 0.7 repeats an empty
  // document forever at some invalid tokens (e.g. a leading `,`), so stop when one repeats
  DocumentRoots scan;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(scan)) {
      const std::vector<DocumentRoots::Root>& roots = scan.roots();
      const std::size_t n = roots.size();
      if (n >= 2 && roots[n - 1].empty && roots[n - 2].empty &&
          roots[n - 1].mark.pos == roots[n - 2].mark.pos) {
        const YAML::Mark& at = roots[n - 1].mark;
        const std::size_t pos = static_cast<std::size_t>(std::max(at.pos, 0));
        failAt(file, at,
               "YAML syntax error: unexpected " +
                   (pos < text.size() ? "`" + text.substr(pos, 1) + "`" : "end of file"));
      }
    }
  } catch (const YAML::ParserException& e) {
    failAt(file, e.mark, "YAML syntax error: " + e.msg);
  }
  std::vector<std::size_t> documents;  // indices of the non-empty documents
  for (std::size_t i = 0; i < scan.roots().size(); ++i)
    if (!scan.roots()[i].empty) documents.push_back(i);
  if (documents.empty()) failAt(file, YAML::Mark(), "world file is empty");
  if (documents.size() > 1 || documents[0] != 0) {
    const YAML::Mark& at = scan.roots()[documents.size() > 1 ? documents[1] : documents[0]].mark;
    failAt(file, at, "expected a single YAML document, found another one here (remove the `---`)");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    failAt(file, e.mark, "YAML syntax error: " + e.msg);
  }
}

SourceLocation toLocation(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

void failAt(const std::string& file, const YAML::Mark& mark, const std::string& message) {
  throw InputError(Diagnostic{toLocation(file, mark), "", message});
}

std::string formatNumber(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    std::ostringstream out;
    out << static_cast<long long>(v);
    return out.str();
  }
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string NumberRange::describe() const {
  return (minOpen ? "> " : ">= ") + formatNumber(min) + " and <= " + formatNumber(max);
}

std::string childPath(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

FieldNode::FieldNode(YAML::Node node, std::string file, std::string path, YAML::Mark fallback)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), mark_(fallback) {
  // a null value's mark points past it (often to the next line): keep the key's position
  if (node_.IsDefined() && !node_.IsNull() && node_.Mark().line >= 0) mark_ = node_.Mark();
}

SourceLocation FieldNode::location() const {
  return toLocation(file_, mark_);
}

void FieldNode::fail(const std::string& message) const {
  failAs(path_, message);
}

void FieldNode::failAs(const std::string& field, const std::string& message) const {
  throw InputError(Diagnostic{location(), field, message});
}

std::string FieldNode::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing (null)";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) {
    const std::size_t n = node_.size();
    return "a list of " + std::to_string(n) + (n == 1 ? " value" : " values");
  }
  const std::string& text = node_.Scalar();
  if (isQuoted(node_)) return "the string \"" + text + "\"";
  if (parseNumberText(text).kind != NumberKind::Invalid || isBoolText(text)) return text;
  return "\"" + text + "\"";
}

std::size_t FieldNode::expectSequence(std::string_view what) const {
  if (!node_.IsSequence()) fail("expected " + std::string(what) + ", found " + describe());
  return node_.size();
}

FieldNode FieldNode::item(std::size_t i) const {
  return FieldNode(node_[i], file_, path_ + "[" + std::to_string(i) + "]", mark_);
}

std::string FieldNode::asString() const {
  if (!node_.IsScalar()) fail("expected a string, found " + describe());
  if (const std::optional<std::size_t> at = invalidUtf8At(node_.Scalar()))
    fail("is not valid UTF-8 (byte " + std::to_string(*at + 1) + " of the string)");
  return node_.Scalar();
}

double FieldNode::asNumber(const NumberRange& range) const {
  if (!node_.IsScalar() || isQuoted(node_)) fail("expected a number, found " + describe());
  const ParsedNumber parsed = parseNumberText(node_.Scalar());
  if (parsed.kind == NumberKind::Invalid) fail("expected a number, found " + describe());
  const double v = parsed.value;
  const bool inRange = parsed.kind == NumberKind::Finite &&
                       (range.minOpen ? v > range.min : v >= range.min) && v <= range.max;
  if (!inRange) fail("must be a finite number " + range.describe() + ", found " + node_.Scalar());
  return v;
}

int FieldNode::asInt(int min, int max) const {
  if (!node_.IsScalar() || isQuoted(node_)) fail("expected an integer, found " + describe());
  const std::optional<long long> v = parseIntegerText(node_.Scalar());
  if (!v) {
    if (parseNumberText(node_.Scalar()).kind != NumberKind::Invalid)
      fail("expected an integer, found " + node_.Scalar());
    fail("expected an integer, found " + describe());
  }
  if (*v < min || *v > max)
    fail("must be an integer in " + std::to_string(min) + ".." + std::to_string(max) + ", found " +
         node_.Scalar());
  return static_cast<int>(*v);
}

bool FieldNode::asBool() const {
  if (node_.IsScalar() && !isQuoted(node_))
    if (const std::optional<bool> b = parseBoolText(node_.Scalar())) return *b;
  fail("expected true or false, found " + describe());
}

std::vector<int> FieldNode::asIntegers(std::initializer_list<std::string_view> names,
                                       std::string_view what) const {
  const std::string expected = "expected " + std::string(what);
  if (expectSequence(what) != names.size()) fail(expected + ", found " + describe());
  std::vector<int> values;
  std::size_t i = 0;
  for (std::string_view name : names) {
    const FieldNode c = item(i++);
    const YAML::Node& n = c.node();
    const std::optional<long long> v =
        n.IsScalar() && !isQuoted(n) ? parseIntegerText(n.Scalar()) : std::nullopt;
    if (!v) c.failAs(path_, std::string(name) + " must be an integer, found " + c.describe());
    if (*v < -kMaxCoordinate || *v > kMaxCoordinate)
      c.failAs(path_, std::string(name) + " = " + n.Scalar() + " is out of range");
    values.push_back(static_cast<int>(*v));
  }
  return values;
}

Cell FieldNode::asCell() const {
  const std::vector<int> xy = asIntegers({"x", "y"}, "a cell [x, y] of two integers");
  return {xy[0], xy[1]};
}

Rgb FieldNode::asColor() const {
  if (!node_.IsScalar())
    fail(
        "expected a colour name or \"#rrggbb\", found " + describe() +
        (node_.IsNull() ? " (quote hex colours: \"#ff0000\", since # starts a YAML comment)" : ""));
  const std::string& text = node_.Scalar();
  if (const std::optional<Rgb> c = parseColor(text)) return *c;
  if (!text.empty() && text.front() == '#')
    fail("expected \"#rrggbb\" with 6 hex digits, found \"" + text + "\"");
  std::string message = "unknown colour \"" + text + "\"";
  const std::vector<std::string> names = colorNames();
  if (const std::optional<std::string> near = nearestWord(lowerCase(text), names))
    message += " (did you mean \"" + *near + "\"?)";
  std::string list;
  for (const std::string& n : names) list += n + ", ";
  fail(message + "; expected one of " + list + "or \"#rrggbb\"");
}

MapReader::MapReader(const FieldNode& node, std::initializer_list<std::string_view> allowed)
    : self_(node) {
  readEntries(&allowed);
}

MapReader::MapReader(const FieldNode& node) : self_(node) {
  readEntries(nullptr);
}

void MapReader::readEntries(const std::initializer_list<std::string_view>* allowed) {
  const FieldNode& node = self_;
  const YAML::Node& map = node.node();
  if (!map.IsMap()) node.fail("expected a map, found " + node.describe());
  for (auto it = map.begin(); it != map.end(); ++it) {
    const FieldNode key(it->first, node.file(), node.path(), node.mark());
    if (!it->first.IsScalar()) key.fail("expected a key name, found " + key.describe());
    const std::string& name = it->first.Scalar();
    bool known = allowed == nullptr;
    if (allowed)
      for (std::string_view a : *allowed) known = known || a == name;
    if (!known) {
      std::string message = "unknown key \"" + name + "\"";
      if (const std::optional<std::string> near = nearestWord(name, *allowed))
        message += " (did you mean \"" + *near + "\"?)";
      else
        message += "; valid keys: " + joinKeys(*allowed);
      key.fail(message);
    }
    for (const Entry& e : entries_)
      if (e.key == name)
        key.fail("duplicate key \"" + name + "\" (first given at line " +
                 std::to_string(e.keyMark.line + 1) + ")");
    entries_.push_back({name, key.mark(), it->second});
  }
}

std::optional<FieldNode> MapReader::find(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key)
      return FieldNode(e.value, self_.file(), childPath(self_.path(), key), e.keyMark);
  return std::nullopt;
}

FieldNode MapReader::required(std::string_view key) const {
  std::optional<FieldNode> value = find(key);
  if (!value) self_.fail("missing required key \"" + std::string(key) + "\"");
  return *value;
}

double MapReader::number(std::string_view key, double fallback, const NumberRange& range) const {
  const std::optional<FieldNode> value = find(key);
  return value ? value->asNumber(range) : fallback;
}

int MapReader::integer(std::string_view key, int fallback, int min, int max) const {
  const std::optional<FieldNode> value = find(key);
  return value ? value->asInt(min, max) : fallback;
}

Rgb MapReader::color(std::string_view key, Rgb fallback) const {
  const std::optional<FieldNode> value = find(key);
  return value ? value->asColor() : fallback;
}

bool MapReader::boolean(std::string_view key, bool fallback) const {
  const std::optional<FieldNode> value = find(key);
  return value ? value->asBool() : fallback;
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) out.push_back(e.key);
  return out;
}

FieldNode MapReader::keyField(std::string_view key) const {
  for (const Entry& e : entries_)
    if (e.key == key)
      return FieldNode(YAML::Node(), self_.file(), childPath(self_.path(), key), e.keyMark);
  return FieldNode(YAML::Node(), self_.file(), childPath(self_.path(), key), self_.mark());
}

}  // namespace fleet
