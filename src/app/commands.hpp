#pragma once

// The `fleet` subcommands. Each registers its options on the CLI11 app and returns a callable
// that runs it after parsing and returns the process exit status.

#include <CLI/CLI.hpp>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace fleet::app {

/// Exit status of a run that succeeded.
inline constexpr int kExitOk = 0;
/// Exit status when a checked expectation failed (`--check`, `--junit`).
inline constexpr int kExitCheckFailed = 1;
/// Exit status for bad input (a malformed file, a bad argument).
inline constexpr int kExitBadInput = 2;
/// Exit status when outputs could not be written (unwritable --out or --junit, a file in
/// the way, the output directory locked by another run).
inline constexpr int kExitOutputError = 3;
/// Exit status of an internal error (a bug: please report it).
inline constexpr int kExitInternalError = 4;

/// When the process started (wall clock, for the timings `fleet run` reports).
std::chrono::steady_clock::time_point processStart();
/// The command line as given (argv), for manifests.
const std::vector<std::string>& commandLine();
/// Ends the process with `status` after a command returned (its outputs complete): flushes
/// stdio and calls _exit, skipping the freeing of memory; in sanitizer builds returns
/// `status` for main to return normally.
int endProcess(int status);

/// A registered subcommand and the body to run when it was chosen.
struct Command {
  CLI::App* cli = nullptr;   ///< the CLI11 subcommand
  std::function<int()> run;  ///< runs it after parsing; returns the exit status
};

/// Registers `fleet validate WORLD`.
Command addValidateCommand(CLI::App& app);
/// Registers `fleet plan` (MovingAI scenarios, single queries with repair, worlds).
Command addPlanCommand(CLI::App& app);
/// Registers `fleet run WORLD... [--out DIR] [--no-frames] [--check] [--junit FILE]`.
Command addRunCommand(CLI::App& app);
/// Registers `fleet sweep WORLD... --param NAME=SPEC... --out DIR [--jobs N] [--shard K/N]`.
Command addSweepCommand(CLI::App& app);
/// Registers `fleet sweep-merge DIR... --out DIR`.
Command addSweepMergeCommand(CLI::App& app);
/// Registers `fleet check-schedule (--map FILE.map | WORLD.yaml) SCHEDULE.json [--margin M]`.
Command addCheckScheduleCommand(CLI::App& app);
/// Registers `fleet plot-scaling RESULTS.csv OUT.png [--title T]`.
Command addPlotScalingCommand(CLI::App& app);

}  // namespace fleet::app
