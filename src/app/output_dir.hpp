#pragma once

// The directory one `fleet run` owns: written in a fresh temporary directory beside it
// (mkdtemp), swapped in when complete, under an advisory lock (flock) on a lock file beside
// it, so a run never mixes files with an earlier or a concurrent one.

#include <string>

namespace fleet::app {

/// One output directory being written. Every failure throws std::runtime_error naming the
/// path and the reason (`fleet` exits 3).
class OutputDirectory {
 public:
  /// Checks `target` can be (re)placed before anything is simulated: its parent is created
  /// if missing; `target` must be absent, empty, or a directory a fleet run wrote (it holds
  /// manifest.json or summary.json); a file in the way is an error. Takes the lock
  /// `.<name>.lock` beside it (held: another run is writing it), removes temporaries a crashed
  /// run left, and creates the staging directory `.<name>.tmp-XXXXXX` beside it.
  explicit OutputDirectory(const std::string& target);
  /// Removes the staging directory if commit() was not reached; releases the lock.
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The directory as given (where the outputs end up).
  const std::string& target() const { return target_; }
  /// The staging directory the run writes into.
  const std::string& staging() const { return staging_; }
  /// Puts the staging directory in place of the target (an atomic exchange where the file
  /// system supports it) and removes the old contents.
  void commit();

 private:
  std::string target_;
  std::string path_;  // target with symlinks resolved: what is swapped
  std::string staging_;
  int lockFd_ = -1;
  bool committed_ = false;
};

/// The path of the lock file `fleet run` holds while it writes `target`.
std::string lockFilePath(const std::string& target);

}  // namespace fleet::app
