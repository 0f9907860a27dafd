#pragma once

// Running independent tasks on a few threads (the robots' proposals of a coordination round,
// the configurations of a sweep). Results stay deterministic: each task writes its own slot,
// indexed by its task number, so the order of completion never shows.

#include <cstddef>
#include <functional>

namespace fleet {

/// Calls task(i) once for each i in [0, count) on up to `threads` threads (the calling thread
/// is one of them; with one thread, or one task, in index order on the calling thread).
/// Indices are handed out in increasing order. The first exception a task throws stops the
/// threads taking new indices; the tasks already running finish, and the exception of the
/// lowest index that threw is rethrown here (the same one whatever the timing, when a task's
/// throwing depends only on its index).
void runInParallel(std::size_t count, unsigned threads,
                   const std::function<void(std::size_t)>& task);

}  // namespace fleet
