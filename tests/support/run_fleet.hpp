#pragma once

// Runs the built `fleet` binary from a test (FLEET_BINARY) and captures what a user sees.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace fleet::testing {

/// What one `fleet` invocation did.
struct CliRun {
  int status = -1;  ///< exit status (128 + signal when killed)
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `fleet ARGS` (after an optional command prefix such as `env X=1 `).
inline CliRun runFleet(const std::string& args, const std::string& prefix = "") {
  // one file per call and process: ctest runs the tests of a file in parallel
  static int calls = 0;
  const std::string errFile = ::testing::TempDir() + "fleet_cli_stderr_" +
                              std::to_string(getpid()) + "_" + std::to_string(++calls) + ".txt";
  const std::string command = prefix + std::string(FLEET_BINARY) + " " + args + " 2>" + errFile;
  CliRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  if (FILE* f = fopen(errFile.c_str(), "r")) {
    while ((n = fread(buffer, 1, sizeof buffer, f)) > 0) r.err.append(buffer, n);
    fclose(f);
  }
  std::remove(errFile.c_str());
  return r;
}

}  // namespace fleet::testing
