#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace fleet {

/// Where in an input file something was found; line and column are 1-based, 0 if unknown.
struct SourceLocation {
  std::string file;  ///< path as the user gave it
  int line = 0;      ///< 1-based line, 0 when unknown
  int column = 0;    ///< 1-based column, 0 when unknown
};

/// A rejected input: `file:line:col: field: message`.
struct Diagnostic {
  SourceLocation where;  ///< file, line and column of the offending text
  std::string field;     ///< dotted field path, e.g. `robots[1].goal`; may be empty
  std::string message;   ///< what is wrong, in words

  /// The one-line form printed to users.
  std::string format() const;
};

/// Thrown by loaders for bad input; caught at the command-line boundary (exit status 2).
class InputError : public std::runtime_error {
 public:
  /// Wraps a diagnostic.
  explicit InputError(Diagnostic d);
  /// The structured diagnostic.
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

/// Levenshtein edit distance between two strings (for "did you mean" suggestions).
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` by edit distance, if any is within a useful distance.
template <class Range>
std::optional<std::string> nearestWord(std::string_view word, const Range& candidates) {
  std::optional<std::string> best;
  int bestDistance = 0;
  for (const auto& c : candidates) {
    const int d = editDistance(word, c);
    if (!best || d < bestDistance) {
      best = std::string(c);
      bestDistance = d;
    }
  }
  if (best && bestDistance > static_cast<int>(std::max<std::size_t>(2, word.size() / 2)))
    return std::nullopt;
  return best;
}

}  // namespace fleet
