#pragma once

// Regression expectations (`expect:` in a world file) checked against a run's summary, for
// `fleet run --check` and `--junit FILE`.

#include <string>
#include <vector>

#include "fleet/sim/run_summary.hpp"
#include "fleet/world/world_spec.hpp"

namespace fleet {

/// Every expectation of `expect` that `summary` does not meet, in a fixed order (status,
/// all_arrive, makespan, contacts, then robots in file order, fields in declaration order,
/// then halts, arrives, waits_for and detours, each in file order).
std::vector<ExpectationFailure> checkExpectations(const ExpectSpec& expect,
                                                  const RunSummary& summary);

/// A readable multi-line report: one line per failure `  makespan: expected <= 40, got 41.25`,
/// or `all expectations hold`; every line ends with a newline.
std::string formatFailures(const std::vector<ExpectationFailure>& failures);

/// One world's run with the outcome of its expectations, for junitXml.
struct CheckedRun {
  std::string world;                         ///< world name (the test case name)
  std::string worldPath;                     ///< world file, as given on the command line
  RunSummary summary;                        ///< what the run produced
  std::vector<ExpectationFailure> failures;  ///< checkExpectations(world.expect, summary)
  bool hasExpectations = false;              ///< false: the world has no `expect:` block
  double wallSeconds = 0.0;                  ///< wall-clock seconds the world's run took
};

/// One JUnit XML document (testsuites > testsuite name="fleet" > one testcase per world, with a
/// <failure> listing the failures, <skipped> for a world without expectations; `time`
/// attributes are wall-clock seconds, the simulated seconds a `simulated_time` property of
/// each testcase) for a batch of checked runs.
std::string junitXml(const std::vector<CheckedRun>& runs);

}  // namespace fleet
