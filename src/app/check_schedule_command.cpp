// `fleet check-schedule (--map FILE.map | WORLD.yaml) SCHEDULE.json [--margin M]`: verifies a
// team schedule (schedule.json of `fleet run`, or written by hand) against the map and
// itself. Exit 0 when valid, 1 with the earliest violation, 2 for bad input (located).

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "app/arguments.hpp"
#include "app/commands.hpp"
#include "app/world_files.hpp"
#include "fleet/coordination/schedule_check.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/core/output_schema.hpp"
#include "fleet/world/movingai.hpp"

namespace fleet::app {
namespace {

constexpr int kMaxDepth = 64;           // JSON nesting (a schedule needs 4)
constexpr double kMaxCoordinate = 1e9;  // cells
constexpr double kMaxSize = 100.0;      // cells, as a world file's robot size
constexpr double kMaxTime = 1e12;       // seconds
constexpr double kMaxMargin = 100.0;    // cells, as coordination.safety_margin

// ---- JSON with the position of every value ---------------------------------------------------

// A parsed JSON value and the byte offset where its text starts.
struct JsonValue {
  enum class Type { Null, Boolean, Number, String, Array, Object };
  Type type = Type::Null;
  std::size_t offset = 0;
  double number = 0.0;
  std::string text;  // the value of a string
  std::vector<JsonValue> items;
  std::vector<std::pair<std::string, JsonValue>> members;
  std::vector<std::size_t> keyOffsets;  // where each member's key starts
};

// 1-based line and column (in bytes) of a byte offset
SourceLocation locate(const std::string& file, const std::string& text, std::size_t offset) {
  SourceLocation where{file, 1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++where.line;
      where.column = 1;
    } else {
      ++where.column;
    }
  }
  return where;
}

// Follows the tokens nlohmann's lexer accepted, in the same order as its SAX events, to know
// where each one starts (the SAX interface does not say).
class TokenCursor {
 public:
  explicit TokenCursor(const std::string& text) : text_(text) {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;  // a UTF-8 byte order mark
  }
  // the start of the next token; moves past it
  std::size_t next() {
    while (pos_ < text_.size() && std::string_view(" \t\r\n,:").find(text_[pos_]) != npos) ++pos_;
    const std::size_t start = pos_;
    if (pos_ >= text_.size()) return start;
    const char c = text_[pos_];
    if (c == '"') {
      for (++pos_; pos_ < text_.size() && text_[pos_] != '"'; ++pos_)
        if (text_[pos_] == '\\') ++pos_;
      ++pos_;
    } else if (std::string_view("{}[]").find(c) != npos) {
      ++pos_;
    } else {  // a number or a literal
      while (pos_ < text_.size() && std::string_view(" \t\r\n,:{}[]\"").find(text_[pos_]) == npos)
        ++pos_;
    }
    return start;
  }

 private:
  static constexpr std::size_t npos = std::string_view::npos;
  const std::string& text_;
  std::size_t pos_ = 0;
};

// Builds a JsonValue tree from nlohmann's SAX events.
class PositionedSax final : public nlohmann::json_sax<nlohmann::json> {
 public:
  PositionedSax(const std::string& text, const std::string& file)
      : text_(text), file_(file), cursor_(text) {}

  JsonValue& root() { return root_; }
  const std::optional<Diagnostic>& error() const { return error_; }

  bool null() override { return value(JsonValue::Type::Null); }
  bool boolean(bool) override { return value(JsonValue::Type::Boolean); }
  bool number_integer(number_integer_t v) override { return number(static_cast<double>(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(static_cast<double>(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(v); }
  bool string(string_t& s) override {
    if (!value(JsonValue::Type::String)) return false;
    last_->text = s;
    return true;
  }
  bool binary(binary_t&) override { return value(JsonValue::Type::Null); }
  bool start_object(std::size_t) override { return open(JsonValue::Type::Object); }
  bool key(string_t& k) override {
    pendingKey_ = k;
    pendingKeyOffset_ = cursor_.next();
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JsonValue::Type::Array); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    // what() is "[json.exception.parse_error.N] parse error at line L, column C: message" (or
    // "[json.exception.out_of_range.406] message" for a number too large for a double)
    std::string message = e.what();
    const std::size_t column = message.find(", column ");
    const std::size_t colon = column == std::string::npos ? column : message.find(": ", column);
    if (colon != std::string::npos) {
      message = message.substr(colon + 2);
    } else if (message.rfind("[json.exception.", 0) == 0 &&
               message.find("] ") != std::string::npos) {
      message = message.substr(message.find("] ") + 2);  // e.g. a number overflow
    }
    error_ = Diagnostic{locate(file_, text_, position == 0 ? 0 : position - 1), "JSON syntax error",
                        message};
    return false;
  }

 private:
  // adds a value at the current place; `last_` points to it
  bool value(JsonValue::Type type) {
    JsonValue v;
    v.type = type;
    v.offset = cursor_.next();
    if (stack_.empty()) {
      root_ = std::move(v);
      last_ = &root_;
    } else if (stack_.back()->type == JsonValue::Type::Array) {
      stack_.back()->items.push_back(std::move(v));
      last_ = &stack_.back()->items.back();
    } else {
      stack_.back()->members.emplace_back(pendingKey_, std::move(v));
      stack_.back()->keyOffsets.push_back(pendingKeyOffset_);
      last_ = &stack_.back()->members.back().second;
    }
    return true;
  }
  bool number(double v) {
    value(JsonValue::Type::Number);
    last_->number = v;
    return true;
  }
  bool open(JsonValue::Type type) {
    if (stack_.size() >= static_cast<std::size_t>(kMaxDepth)) {
      error_ = Diagnostic{locate(file_, text_, cursor_.next()), "",
                          "nesting deeper than " + std::to_string(kMaxDepth) + " levels"};
      return false;
    }
    value(type);
    stack_.push_back(last_);
    return true;
  }
  bool close() {
    cursor_.next();
    stack_.pop_back();
    return true;
  }

  const std::string& text_;
  const std::string& file_;
  TokenCursor cursor_;
  JsonValue root_;
  JsonValue* last_ = nullptr;
  std::vector<JsonValue*> stack_;
  std::string pendingKey_;
  std::size_t pendingKeyOffset_ = 0;
  std::optional<Diagnostic> error_;
};

// ---- the schedule file -----------------------------------------------------------------------

// Typed reads of JsonValues that fail with `file:line:col: field: message`.
class ScheduleReader {
 public:
  ScheduleReader(std::string file, const std::string& text) : file_(std::move(file)), text_(text) {}

  [[noreturn]] void fail(std::size_t offset, const std::string& field,
                         const std::string& message) const {
    throw InputError(Diagnostic{locate(file_, text_, offset), field, message});
  }

  static std::string describe(const JsonValue& v) {
    switch (v.type) {
      case JsonValue::Type::Null:
        return "null";
      case JsonValue::Type::Boolean:
        return "a boolean";
      case JsonValue::Type::Number:
        return "a number";
      case JsonValue::Type::String:
        return "a string";
      case JsonValue::Type::Array:
        return "a list";
      case JsonValue::Type::Object:
        return "an object";
    }
    return "a value";
  }

  // the members of an object with only `keys` keys, each at most once; every one required
  // but the last `optional` ones (nullptr when absent)
  std::vector<const JsonValue*> members(const JsonValue& v, const std::string& field,
                                        const std::vector<std::string_view>& keys,
                                        std::size_t optional = 0) const {
    if (v.type != JsonValue::Type::Object)
      fail(v.offset, field, "expected an object, found " + describe(v));
    std::vector<const JsonValue*> out(keys.size(), nullptr);
    for (std::size_t m = 0; m < v.members.size(); ++m) {
      const std::string& key = v.members[m].first;
      const std::string path = field.empty() ? key : field + "." + key;
      std::size_t k = 0;
      while (k < keys.size() && keys[k] != key) ++k;
      if (k == keys.size()) {
        std::string message = "unknown key \"" + key + "\"";
        if (const std::optional<std::string> near = nearestWord(key, keys))
          message += " (did you mean \"" + *near + "\"?)";
        fail(v.keyOffsets[m], path, message);
      }
      if (out[k] != nullptr) fail(v.keyOffsets[m], path, "duplicate key \"" + key + "\"");
      out[k] = &v.members[m].second;
    }
    for (std::size_t k = 0; k + optional < keys.size(); ++k)
      if (out[k] == nullptr)
        fail(v.offset, field, "missing required key \"" + std::string(keys[k]) + "\"");
    return out;
  }

  double number(const JsonValue& v, const std::string& field, double min, double max,
                bool minOpen) const {
    if (v.type != JsonValue::Type::Number)
      fail(v.offset, field, "expected a number, found " + describe(v));
    const double x = v.number;
    if (!std::isfinite(x) || x < min || (minOpen && x == min) || x > max) {
      char range[96];
      std::snprintf(range, sizeof range, "%s%g and <= %g", minOpen ? "> " : ">= ", min, max);
      fail(v.offset, field, "expected a number " + std::string(range));
    }
    return x;
  }

 private:
  std::string file_;
  const std::string& text_;
};

struct Schedule {
  std::vector<std::string> names;
  std::vector<TimedPath> robots;
};

Schedule readSchedule(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec))
    throw InputError(Diagnostic{{path, 0, 0}, "", "cannot open file"});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  PositionedSax sax(text, path);
  const bool parsed = nlohmann::json::sax_parse(text, &sax);
  if (sax.error()) throw InputError(*sax.error());
  if (!parsed) throw InputError(Diagnostic{{path, 1, 1}, "", "not a JSON document"});

  const ScheduleReader r(path, text);
  // schema_version (schedule.json of `fleet run` has it; a hand-written schedule may leave it
  // out) must be the one this fleet writes
  const auto top = r.members(sax.root(), "", {"robots", "schema_version"}, 1);
  if (const JsonValue* version = top[1];
      version != nullptr && (version->type != JsonValue::Type::Number ||
                             version->number != static_cast<double>(kOutputSchemaVersion))) {
    char found[64] = "";
    if (version->type == JsonValue::Type::Number)
      std::snprintf(found, sizeof found, "%.17g", version->number);
    r.fail(version->offset, "schema_version",
           "expected " + std::to_string(kOutputSchemaVersion) +
               " (the schema_version of the schedule.json this fleet writes, docs/outputs.md), "
               "found " +
               (version->type == JsonValue::Type::Number ? found : r.describe(*version)));
  }
  const JsonValue& robots = *top[0];
  if (robots.type != JsonValue::Type::Array)
    r.fail(robots.offset, "robots", "expected a list of robots, found " + r.describe(robots));
  Schedule s;
  for (std::size_t i = 0; i < robots.items.size(); ++i) {
    const std::string field = "robots[" + std::to_string(i) + "]";
    const auto m = r.members(robots.items[i], field, {"name", "size", "waypoints"});
    if (m[0]->type != JsonValue::Type::String || m[0]->text.empty())
      r.fail(m[0]->offset, field + ".name",
             "expected a non-empty string, found " +
                 (m[0]->type == JsonValue::Type::String ? std::string("\"\"") : r.describe(*m[0])));
    for (std::size_t j = 0; j < s.names.size(); ++j)
      if (s.names[j] == m[0]->text)
        r.fail(
            m[0]->offset, field + ".name",
            "duplicate robot name \"" + m[0]->text + "\" (also robots[" + std::to_string(j) + "])");
    TimedPath p;
    p.robot = static_cast<int>(i);
    p.size = r.number(*m[1], field + ".size", 0.0, kMaxSize, true);
    const JsonValue& waypoints = *m[2];
    if (waypoints.type != JsonValue::Type::Array || waypoints.items.empty())
      r.fail(waypoints.offset, field + ".waypoints",
             "expected a non-empty list of waypoints {\"x\", \"y\", \"t\"}, found " +
                 (waypoints.type == JsonValue::Type::Array ? std::string("[]")
                                                           : r.describe(waypoints)));
    for (std::size_t k = 0; k < waypoints.items.size(); ++k) {
      const std::string wf = field + ".waypoints[" + std::to_string(k) + "]";
      const auto w = r.members(waypoints.items[k], wf, {"x", "y", "t"});
      TimedPoint q;
      q.position.x() = r.number(*w[0], wf + ".x", -kMaxCoordinate, kMaxCoordinate, false);
      q.position.y() = r.number(*w[1], wf + ".y", -kMaxCoordinate, kMaxCoordinate, false);
      q.time = r.number(*w[2], wf + ".t", 0.0, kMaxTime, false);
      if (!p.points.empty() && !(q.time > p.points.back().time)) {
        char message[160];
        std::snprintf(message, sizeof message,
                      "times must increase: %.17g is not after the previous waypoint's %.17g",
                      q.time, p.points.back().time);
        r.fail(w[2]->offset, wf + ".t", message);
      }
      p.points.push_back(q);
    }
    s.names.push_back(m[0]->text);
    s.robots.push_back(std::move(p));
  }
  return s;
}

// ---- the command -----------------------------------------------------------------------------

struct CheckOptions {
  std::vector<std::string> files;  // [WORLD.yaml] SCHEDULE.json
  std::string map;
  std::string margin;
};

double parseMargin(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(value) ||
      value < 0.0 || value > kMaxMargin)
    argumentError("--margin", "expected a number of cells in [0, 100], got \"" + text + "\"");
  return value;
}

std::string violationText(const ScheduleViolation& v, const Schedule& s, int width, int height) {
  char buffer[512];
  const char* a = s.names[static_cast<std::size_t>(v.robotA)].c_str();
  switch (v.kind) {
    case ScheduleViolation::Kind::Collision:
      std::snprintf(buffer, sizeof buffer, "collision: %s and %s at (%.2f, %.2f), t = %.2f s", a,
                    s.names[static_cast<std::size_t>(v.robotB)].c_str(), v.place.x(), v.place.y(),
                    v.time);
      break;
    case ScheduleViolation::Kind::Blocked:
      std::snprintf(buffer, sizeof buffer,
                    "blocked: %s overlaps blocked cell (%d, %d) at t = %.2f s", a, v.cell.x,
                    v.cell.y, v.time);
      break;
    case ScheduleViolation::Kind::Outside:
      std::snprintf(buffer, sizeof buffer,
                    "outside: %s leaves the %dx%d grid at (%.2f, %.2f), t = %.2f s", a, width,
                    height, v.place.x(), v.place.y(), v.time);
      break;
  }
  return buffer;
}

int checkScheduleFile(const CheckOptions& o) {
  const bool withMap = !o.map.empty();
  if (withMap && o.files.size() != 1)
    argumentError("check-schedule", "with --map give only SCHEDULE.json, got " +
                                        std::to_string(o.files.size()) + " files");
  if (!withMap && o.files.size() != 2)
    argumentError("check-schedule",
                  "give WORLD.yaml SCHEDULE.json, or --map FILE.map "
                  "SCHEDULE.json");
  Grid<std::uint8_t> blocked;
  double margin = 0.1;
  if (withMap) {
    blocked = loadMovingAiMap(o.map).blocked;
  } else {
    const WorldSpec world = loadWorldFile(o.files[0]);
    blocked = world.blocked;
    for (const ObstacleSpec& hidden : world.hiddenObstacles)
      for (Cell c : hidden.cells) blocked[c] = 1;
    margin = world.coordination.safetyMargin;
  }
  if (!o.margin.empty()) margin = parseMargin(o.margin);
  const Schedule schedule = readSchedule(o.files.back());
  const std::optional<ScheduleViolation> v = checkSchedule(blocked, schedule.robots, margin);
  if (v) {
    std::printf("%s\n", violationText(*v, schedule, blocked.width(), blocked.height()).c_str());
    return 1;
  }
  double makespan = 0.0;
  for (const TimedPath& p : schedule.robots) makespan = std::max(makespan, p.endTime());
  std::printf("valid: %zu robot%s, makespan %.2f s\n", schedule.robots.size(),
              schedule.robots.size() == 1 ? "" : "s", makespan);
  return kExitOk;
}

}  // namespace

Command addCheckScheduleCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "check-schedule",
      "Verify a schedule.json against a map or world: no collisions, no blocked cells");
  auto o = std::make_shared<CheckOptions>();
  cmd->add_option("files", o->files, "[WORLD.yaml] SCHEDULE.json")->required()->expected(1, 2);
  cmd->add_option("--map", o->map, "A MovingAI .map instead of a world file");
  cmd->add_option("--margin", o->margin,
                  "Cells added between footprints (default: the world's "
                  "coordination.safety_margin, 0.1 with --map)");
  return {cmd, [o] { return checkScheduleFile(*o); }};
}

}  // namespace fleet::app
