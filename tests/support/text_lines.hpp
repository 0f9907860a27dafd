#pragma once

// Text split into lines, for tests that read CSV or line-oriented output.

#include <sstream>
#include <string>
#include <vector>

namespace fleet::testing {

/// The lines of `text` without their '\n' (a final newline ends the last line, adds none).
inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace fleet::testing
