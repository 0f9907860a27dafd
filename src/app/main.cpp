// `fleet`: the command line. Bad input of any kind ends with a message and exit status 2;
// outputs that cannot be written with exit status 3.

#include <CLI/CLI.hpp>

#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "app/commands.hpp"
#include "fleet/core/diagnostic.hpp"
#include "fleet/version.hpp"

namespace fleet::app {
namespace {

// when the kernel started this process (/proc/self/stat's starttime, in clock ticks since
// boot), as a steady_clock time: the timings then include exec and loading the shared
// libraries, which happen before any code of ours runs; now() if /proc cannot tell
std::chrono::steady_clock::time_point startOfProcess() {
  const auto now = std::chrono::steady_clock::now();
  std::ifstream stat("/proc/self/stat");
  std::string text;
  std::getline(stat, text);
  const auto close = text.rfind(')');
  if (close == std::string::npos) return now;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i) {  // field 22 is starttime
    if (i < 22) continue;
    timespec boot{};
    const long ticks = sysconf(_SC_CLK_TCK);
    if (ticks <= 0 || clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return now;
    const double since = static_cast<double>(boot.tv_sec) +
                         1e-9 * static_cast<double>(boot.tv_nsec) -
                         std::strtod(field.c_str(), nullptr) / static_cast<double>(ticks);
    if (!(since >= 0.0 && since < 60.0)) return now;
    return now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(since));
  }
  return now;
}

// set during static initialisation, before main
const std::chrono::steady_clock::time_point kProcessStart = startOfProcess();
std::vector<std::string> gCommandLine;

}  // namespace

int endProcess(int status) {
  // A command returns only once its outputs are complete: every file written, closed and
  // renamed into place. What is left is freeing memory (a 1000-robot simulation: seconds, see
  // run_command.cpp) and static destructors, which the kernel does at once; so stdio is
  // flushed and the process ends with _exit. Not in sanitizer builds: their leak check runs
  // at exit and must see everything freed. (The Python module never gets here.)
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return status;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
  return status;
#endif
#endif
  std::fflush(stdout);
  std::fflush(stderr);
  _exit(status);
}

std::chrono::steady_clock::time_point processStart() {
  return kProcessStart;
}
const std::vector<std::string>& commandLine() {
  return gCommandLine;
}

}  // namespace fleet::app

int main(int argc, char** argv) {
  using namespace fleet::app;
  gCommandLine.assign(argv, argv + argc);
  CLI::App app{"Fleet: multi-robot planning with Stentz's D* and coordination diagrams", "fleet"};
  app.set_version_flag("--version", std::string("fleet ") + FLEET_VERSION);
  const std::string exitStatus =
      "Exit status: 0 success; 1 an expectation failed (--check, --junit); 2 bad input (a "
      "malformed file or argument; the message names file:line:col or the option); 3 outputs "
      "could not be written (unwritable --out or --junit, a file in the way, the output "
      "directory locked by another run); 4 internal error (a bug).\n";
  app.footer(exitStatus);
  app.require_subcommand(1);
  const Command commands[] = {addValidateCommand(app),   addPlanCommand(app),
                              addRunCommand(app),        addSweepCommand(app),
                              addSweepMergeCommand(app), addCheckScheduleCommand(app),
                              addPlotScalingCommand(app)};
  for (const Command& c : commands) c.cli->footer(exitStatus);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fleet: %s\n", e.what());
    if (app.get_subcommands().empty()) std::fprintf(stderr, "Run `fleet --help` for usage.\n");
    return kExitBadInput;
  }
  try {
    for (const Command& c : commands)
      if (c.cli->parsed()) return endProcess(c.run());
  } catch (const fleet::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {  // an output could not be written
    std::fprintf(stderr, "fleet: %s\n", e.what());
    return kExitOutputError;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fleet: internal error: %s\n", e.what());
    return kExitInternalError;
  }
  return kExitOk;
}
