#pragma once

// Content hashes of inputs (world files, maps, heightmaps) for run manifests and sweep run
// keys: SHA-256
// (FIPS 180-4), written here because no library Fleet links provides one.

#include <string>
#include <string_view>

namespace fleet {

/// SHA-256 of `data` as 64 lowercase hex digits.
std::string sha256Hex(std::string_view data);

/// SHA-256 of a file's bytes as 64 lowercase hex digits; throws std::runtime_error naming the
/// file and the OS error if it cannot be read (a non-regular file is refused, not read).
std::string sha256OfFile(const std::string& path);

/// sha256OfFile for an input file a world reads (the sweep's run key): throws InputError
/// naming the file instead (a FIFO or a device such as /dev/zero is refused, never read).
std::string contentHash(const std::string& path);

}  // namespace fleet
