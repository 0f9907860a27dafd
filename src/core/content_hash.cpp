#include "fleet/core/content_hash.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "fleet/core/diagnostic.hpp"

namespace fleet {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(std::uint64_t v) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

std::string contentHash(const std::string& path) {
  const auto fail = [&](const std::string& why) {
    throw InputError(Diagnostic{{path, 0, 0}, "", why});
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(ec ? "cannot read: " + ec.message() : "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open file");
  std::uint64_t h = fnv1a64({});
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    h = fnv1a64(std::string_view(buffer, static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad()) fail("cannot read file");
  return hex64(h);
}

}  // namespace fleet
