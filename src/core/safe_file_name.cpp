#include "fleet/core/safe_file_name.hpp"

#include "fleet/core/content_hash.hpp"

namespace fleet {
namespace {

constexpr std::size_t kMaxKept = 64;  // bytes of the name kept before the hash suffix

bool safeByte(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

}  // namespace

std::string safeFileName(const std::string& name) {
  std::string out;
  for (char c : name) {
    if (out.size() == kMaxKept) break;
    out += safeByte(c) ? c : '_';
  }
  if (!out.empty() && out.front() == '.') out.front() = '_';
  if (out.empty()) out = "_";
  if (out == name && !out.empty()) return out;
  return out + "-" + sha256Hex(name).substr(0, 8);
}

}  // namespace fleet
