#include "app/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fleet::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": " + why);
}

// target with symlinks resolved (a symlinked --out keeps its link), absolute and normal
fs::path resolvedTarget(const std::string& target) {
  std::error_code ec;
  fs::path p = fs::absolute(target, ec);
  if (ec) fail(target, "cannot resolve: " + ec.message());
  p = p.lexically_normal();
  if (p.has_filename() == false) p = p.parent_path();  // a trailing '/'
  if (fs::is_symlink(p, ec)) {
    const fs::path real = fs::canonical(p, ec);
    if (!ec) return real;
  }
  return p;
}

// a directory whose contents fleet may replace: empty, or written by a fleet run (this
// version writes manifest.json; earlier ones summary.json; several worlds: one a subdirectory)
bool replaceable(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / "manifest.json", ec) || fs::exists(dir / "summary.json", ec)) return true;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const fs::path& p = e.path();
    if (e.is_directory(ec) &&
        (fs::exists(p / "manifest.json", ec) || fs::exists(p / "summary.json", ec)))
      continue;
    if (e.is_regular_file(ec) && p.extension() == ".xml") continue;  // a --junit report
    return false;
  }
  return !ec;  // every entry is a fleet run's (or there is none)
}

// removes the staging and swapped-out directories a crashed run left beside `path`
void removeLeftovers(const fs::path& path) {
  const std::string prefix = "." + path.filename().string() + ".";
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(path.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() != prefix.size() + 10 || name.rfind(prefix, 0) != 0) continue;
    const std::string kind = name.substr(prefix.size(), 4);
    if ((kind == "tmp-" || kind == "old-") && e.is_directory(ec)) fs::remove_all(e.path(), ec);
  }
}

std::string makeTemporaryDirectory(const fs::path& path, const std::string& kind) {
  std::string name =
      (path.parent_path() / ("." + path.filename().string() + "." + kind + "-XXXXXX")).string();
  if (mkdtemp(name.data()) == nullptr)
    fail(path.string(),
         "cannot create a temporary directory beside it: " + std::string(std::strerror(errno)));
  return name;
}

}  // namespace

std::string lockFilePath(const std::string& target) {
  const fs::path p = resolvedTarget(target);
  return (p.parent_path() / ("." + p.filename().string() + ".lock")).string();
}

OutputDirectory::OutputDirectory(const std::string& target) : target_(target) {
  const fs::path path = resolvedTarget(target);
  path_ = path.string();
  if (path.filename().empty() || path == path.root_path())
    fail(target, "cannot be replaced (give a directory of its own)");
  // the parent: created if missing, must be a directory
  std::error_code ec;
  const fs::path parent = path.parent_path();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    fail(target, "cannot create the output directory: " +
                     (ec ? ec.message() : std::string(std::strerror(ENOTDIR))));
  struct stat st {};
  if (lstat(path_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode))
      fail(target, "is not a directory (a file is in the way); remove it or give another --out");
    if (!replaceable(path))
      fail(target,
           "exists and was not written by fleet run (no manifest.json or summary.json); not "
           "replacing it: remove it or give another --out");
  } else if (errno != ENOENT) {
    fail(target, "cannot use the output directory: " + std::string(std::strerror(errno)));
  }
  // the lock: beside the directory, since the directory itself is swapped
  const std::string lock = lockFilePath(target);
  lockFd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lockFd_ < 0)
    fail(target, "cannot create the lock file " + lock + ": " + std::strerror(errno));
  if (flock(lockFd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(lockFd_);
    lockFd_ = -1;
    if (e == EWOULDBLOCK)
      fail(target, "another fleet run is writing this directory (it holds " + lock +
                       "); wait for it or give another --out");
    fail(target, "cannot lock " + lock + ": " + std::strerror(e));
  }
  removeLeftovers(path);
  staging_ = makeTemporaryDirectory(path, "tmp");
  chmod(
      staging_.c_str(), 0755 & ~[] {
        const mode_t mask = umask(0);
        umask(mask);
        return mask;
      }());
}

OutputDirectory::~OutputDirectory() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
  if (lockFd_ >= 0) ::close(lockFd_);  // releases the flock
}

void OutputDirectory::commit() {
  struct stat st {};
  const bool exists = lstat(path_.c_str(), &st) == 0;
  if (!exists) {
    if (std::rename(staging_.c_str(), path_.c_str()) != 0)
      fail(target_, "cannot move the outputs into place: " + std::string(std::strerror(errno)));
    committed_ = true;
    return;
  }
  if (!S_ISDIR(st.st_mode)) fail(target_, "is not a directory (a file is in the way)");
  // one atomic exchange: readers see the old outputs or the new, never neither
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    std::error_code ec;
    fs::remove_all(staging_, ec);  // now the previous outputs
    return;
  }
  // a file system without RENAME_EXCHANGE:
  // the old directory goes to a fresh name beside it (rename replaces an empty directory),
  // the new one takes its place, the old one is removed
  const std::string old = makeTemporaryDirectory(fs::path(path_), "old");
  if (std::rename(path_.c_str(), old.c_str()) != 0) {
    const int e = errno;
    fs::remove(old);
    fail(target_, "cannot move the previous outputs away: " + std::string(std::strerror(e)));
  }
  if (std::rename(staging_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    std::rename(old.c_str(), path_.c_str());  // put the previous outputs back
    fail(target_, "cannot move the outputs into place: " + std::string(std::strerror(e)));
  }
  committed_ = true;
  std::error_code ec;
  fs::remove_all(old, ec);
}

}  // namespace fleet::app
