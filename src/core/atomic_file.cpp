#include "fleet/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace fleet {
namespace {

// the mode fopen would give a new file (0666 less the umask), read once
mode_t newFileMode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

// writes all of `text` to `fd` (retrying short writes and EINTR); false with errno set on error
bool writeAll(int fd, std::string_view text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void writeFileAtomically(const std::string& path, std::string_view bytes, FileSync sync) {
  // a name no other writer uses: two processes writing one path never share a temporary
  std::string temporary = path + ".tmp.XXXXXX";
  const int fd = ::mkostemp(temporary.data(), O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const auto fail = [&](const char* what, int error) {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
  };
  ::fchmod(fd, newFileMode());  // mkostemp makes it 0600; best effort, like fopen's mode
  if (!writeAll(fd, bytes) || (sync == FileSync::Durable && ::fsync(fd) != 0)) {
    const int error = errno;
    ::close(fd);
    fail("cannot write", error);
  }
  if (::close(fd) != 0) fail("cannot write", errno);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) fail("cannot rename into place", errno);
}

}  // namespace fleet
