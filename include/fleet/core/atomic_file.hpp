#pragma once

// Writing an output file whole or not at all: a reader (or a crash) never sees half a file,
// and a failed write leaves neither a partial target nor a temporary behind.

#include <string>

namespace fleet {

/// Writes `text` to `path` atomically: to a uniquely named temporary file beside it
/// (`path.tmp.XXXXXX`, mode 0666 less the umask), flushed to disk (fsync), then renamed over
/// `path`. On any failure the temporary is removed, `path` is left as it was, and
/// std::runtime_error names the path and the OS error.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace fleet
