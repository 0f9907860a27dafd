#pragma once

// A small content hash of files (FNV-1a, 64 bit), to tell whether an input file changed.

#include <cstdint>
#include <string>
#include <string_view>

namespace fleet {

/// FNV-1a 64 of `bytes`, continuing from `seed` (the FNV offset basis by default).
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

/// `v` as 16 lower-case hex digits.
std::string hex64(std::uint64_t v);

/// The FNV-1a 64 hash of the bytes of the regular file at `path`, as 16 hex digits. Throws
/// InputError naming the file if it is not a regular file or cannot be read (a FIFO or a
/// device such as /dev/zero is refused, never read forever).
std::string contentHash(const std::string& path);

}  // namespace fleet
