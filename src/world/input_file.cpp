#include "fleet/world/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/limits.hpp"

namespace fleet {
namespace {

// closes the descriptor when it goes out of scope
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string sizeLimitText() {
  return std::to_string(limits::kMaxInputFileBytes >> 20) + " MiB";
}

// the problem of the open descriptor's file, if any
std::optional<std::string> problemOf(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return std::string("cannot inspect: ") + std::strerror(errno);
  if (!S_ISREG(st.st_mode)) return "is " + kindOf(st.st_mode) + ", not a regular file";
  if (static_cast<std::uintmax_t>(st.st_size) > limits::kMaxInputFileBytes)
    return "is " + std::to_string(st.st_size) + " bytes, more than the limit of " + sizeLimitText();
  return std::nullopt;
}

// opens `path` for reading without blocking on FIFOs; fd < 0 and `problem` set on failure
Descriptor openInput(const std::string& path, std::optional<std::string>& problem) {
  Descriptor d;
  d.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (d.fd < 0) {
    problem = "cannot open file";
    return d;
  }
  problem = problemOf(d.fd);
  return d;
}

}  // namespace

std::optional<std::string> inputFileProblem(const std::string& path) {
  std::optional<std::string> problem;
  const Descriptor d = openInput(path, problem);
  return problem;
}

std::string readInputFile(const std::string& path) {
  std::optional<std::string> problem;
  const Descriptor d = openInput(path, problem);
  if (problem) throw InputError(Diagnostic{{path, 0, 0}, "", *problem});
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(d.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError(
          Diagnostic{{path, 0, 0}, "", std::string("cannot read: ") + std::strerror(errno)});
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > limits::kMaxInputFileBytes)
      throw InputError(Diagnostic{
          {path, 0, 0}, "", "grew past the limit of " + sizeLimitText() + " while being read"});
  }
  return text;
}

}  // namespace fleet
