#pragma once

// A whole file as text, for tests that compare outputs.

#include <fstream>
#include <sstream>
#include <string>

namespace fleet::testing {

/// The bytes of the file at `path` (empty when it cannot be read).
inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fleet::testing
