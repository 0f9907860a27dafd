#pragma once

// Reading the files a world names (the world itself, MovingAI maps and scenarios, heightmaps):
// only regular files of at most limits::kMaxInputFileBytes, so a device, a FIFO or a directory
// is refused at once instead of being read forever.

#include <optional>
#include <string>

namespace fleet {

/// Why `path` cannot be read as an input file ("cannot open file" when it cannot be opened,
/// else e.g. "is a FIFO, not a regular file" or "is N bytes, more than the limit of 96 MiB"),
/// or nothing when it can. Never blocks (a FIFO is opened non-blocking to be inspected).
std::optional<std::string> inputFileProblem(const std::string& path);

/// The whole content of the regular file `path`; throws InputError `path: message` (no line)
/// when inputFileProblem finds a problem or the file grows past the limit while being read.
std::string readInputFile(const std::string& path);

}  // namespace fleet
