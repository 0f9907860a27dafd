#pragma once

// Private helpers of the world loader: typed reads of YAML nodes that know the dotted field
// path and the source position, so every rejection becomes `file:line:col: field: message`.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/world/color.hpp"

namespace fleet {

/// Allowed interval of a number read from YAML: [min, max], or (min, max] when minOpen.
struct NumberRange {
  double min = 0.0;      ///< lower bound
  double max = 1e6;      ///< upper bound, inclusive
  bool minOpen = false;  ///< true: the value must be strictly greater than min

  /// A positive number up to max: (0, max].
  static NumberRange positive(double max) { return {0.0, max, true}; }
  /// A non-negative number up to max: [0, max].
  static NumberRange nonNegative(double max) { return {0.0, max, false}; }
  /// The range in words, e.g. `> 0 and <= 1000000`.
  std::string describe() const;
};

/// A YAML node together with the file, the dotted field path and a position to report.
class FieldNode {
 public:
  /// Wraps `node` found at `path`; `fallback` is used when the node has no usable mark
  /// (null values, absent keys).
  FieldNode(YAML::Node node, std::string file, std::string path, YAML::Mark fallback);

  /// The wrapped node.
  const YAML::Node& node() const { return node_; }
  /// Dotted field path, e.g. `robots[1].goal`; empty at the top level.
  const std::string& path() const { return path_; }
  /// The file named in diagnostics.
  const std::string& file() const { return file_; }
  /// The node's position (1-based).
  SourceLocation location() const;
  /// The raw mark used for location().
  YAML::Mark mark() const { return mark_; }

  /// Throws InputError at this node.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws InputError at this node but reported under another field path.
  [[noreturn]] void failAs(const std::string& field, const std::string& message) const;

  /// What the node is, for messages: `a map`, `a list`, `null`, `the string "x"`, `3.5`.
  std::string describe() const;

  /// True for a YAML sequence.
  bool isSequence() const { return node_.IsSequence(); }
  /// Fails unless the node is a sequence; returns its length.
  std::size_t expectSequence(std::string_view what = "a list") const;
  /// The i-th element of a sequence, with path `path[i]`.
  FieldNode item(std::size_t i) const;

  /// A scalar as text (plain or quoted); fails on maps, lists and null.
  std::string asString() const;
  /// A finite number within `range`; fails on strings, NaN, inf and out-of-range values.
  double asNumber(const NumberRange& range) const;
  /// An integer in [min, max] written without a fraction.
  int asInt(int min, int max) const;
  /// `true` or `false` (also `True`, `TRUE`, `False`, `FALSE`), unquoted; fails on anything else.
  bool asBool() const;
  /// A list of exactly names.size() integers, e.g. a rect `[x0, y0, x1, y1]` (`what` names
  /// the expected form in messages; a bad element is reported by its name, at its position).
  std::vector<int> asIntegers(std::initializer_list<std::string_view> names,
                              std::string_view what) const;
  /// A cell `[x, y]` of two integers (not yet checked against the grid).
  Cell asCell() const;
  /// A colour name or `#rrggbb` (see parseColor).
  Rgb asColor() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  YAML::Mark mark_;
};

/// A YAML map whose keys were checked: only `allowed` keys, each at most once.
class MapReader {
 public:
  /// Fails unless `node` is a map with keys from `allowed` (unknown keys get a "did you mean").
  MapReader(const FieldNode& node, std::initializer_list<std::string_view> allowed);
  /// Fails unless `node` is a map with scalar keys, each at most once; any key names allowed
  /// (for maps keyed by user names, such as `expect.robots`).
  explicit MapReader(const FieldNode& node);

  /// The map itself.
  const FieldNode& self() const { return self_; }
  /// True when the key is present.
  bool has(std::string_view key) const { return find(key).has_value(); }
  /// The value of `key`, if present.
  std::optional<FieldNode> find(std::string_view key) const;
  /// The value of `key`; fails with `missing required key` if absent.
  FieldNode required(std::string_view key) const;

  /// A number at `key`, or `fallback` if absent.
  double number(std::string_view key, double fallback, const NumberRange& range) const;
  /// An integer at `key`, or `fallback` if absent.
  int integer(std::string_view key, int fallback, int min, int max) const;
  /// A colour at `key`, or `fallback` if absent.
  Rgb color(std::string_view key, Rgb fallback) const;
  /// A boolean at `key`, or `fallback` if absent.
  bool boolean(std::string_view key, bool fallback) const;

  /// The keys in file order.
  std::vector<std::string> keys() const;
  /// The key itself as a node: path `path.key`, positioned at the key (for errors about the key).
  FieldNode keyField(std::string_view key) const;

 private:
  struct Entry {
    std::string key;
    YAML::Mark keyMark;
    YAML::Node value;
  };
  void readEntries(const std::initializer_list<std::string_view>* allowed);

  FieldNode self_;
  std::vector<Entry> entries_;
};

/// The 1-based position of a yaml-cpp mark (0-based) in `file`; 0:0 for an unknown mark.
SourceLocation toLocation(const std::string& file, const YAML::Mark& mark);

/// Throws InputError `file:line:col: message` with no field.
[[noreturn]] void failAt(const std::string& file, const YAML::Mark& mark,
                         const std::string& message);

/// Parses YAML text holding one document (empty trailing `---` documents are ignored); throws
/// InputError on a syntax error, an empty file or a second document. Guards against yaml-cpp
/// 0.7 looping forever on some invalid input (jbeder/yaml-cpp#1040).
YAML::Node loadSingleDocument(const std::string& text, const std::string& file);

/// The child path `parent.key` (or `key` at the top level).
std::string childPath(const std::string& parent, std::string_view key);

/// Formats a number for messages: integers without a fraction, others with up to 10 digits.
std::string formatNumber(double v);

/// The colour names parseColor accepts, in table order (defined in color.cpp).
std::vector<std::string> colorNames();

}  // namespace fleet
