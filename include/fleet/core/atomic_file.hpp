#pragma once

// Writing an output file whole or not at all: a reader (or a crash) never sees half a file,
// and a failed write leaves neither a partial target nor a temporary behind.

#include <string>
#include <string_view>

namespace fleet {

/// Whether writeFileAtomically waits for the file to reach the disk before renaming it.
enum class FileSync {
  Durable,    ///< fsync first: the file survives a crash of the machine (run outputs)
  CacheOnly,  ///< no fsync: whole or absent to every reader, not crash-proof (frames)
};

/// Writes `bytes` to `path` atomically: to a uniquely named temporary file beside it
/// (`path.tmp.XXXXXX`, mode 0666 less the umask), flushed to disk (fsync) unless `sync` is
/// CacheOnly, then renamed over `path`. On any failure the temporary is removed, `path` is
/// left as it was, and std::runtime_error names the path and the OS error.
void writeFileAtomically(const std::string& path, std::string_view bytes,
                         FileSync sync = FileSync::Durable);

}  // namespace fleet
