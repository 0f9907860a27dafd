#include "fleet/sim/expectations.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fleet/core/shortest_number.hpp"

namespace fleet {
namespace {

// %g with `digits` significant digits: `40`, `41.25`, `1e+07`
std::string formatNumber(double v, int digits = 6) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

// the fewest significant digits (at least 6) that tell `got` apart from `limit`, so a makespan
// of 40.0000001 against `<= 40` does not read "got 40"
int digitsApart(double got, double limit) {
  int digits = 6;
  while (digits < 17 && formatNumber(got, digits) == formatNumber(limit, digits)) ++digits;
  return digits;
}

std::string boolText(bool b) {
  return b ? "true" : "false";
}

class Checker {
 public:
  void equal(const std::string& what, const std::string& expected, const std::string& got) {
    if (expected != got) failures_.push_back({what, expected, got});
  }
  void atMost(const std::string& what, double limit, double got) {
    if (got <= limit) return;  // NaN fails
    const int digits = digitsApart(got, limit);
    failures_.push_back({what, "<= " + formatNumber(limit, digits), formatNumber(got, digits)});
  }
  void atMost(const std::string& what, int limit, int got) {
    if (got > limit)
      failures_.push_back({what, "<= " + std::to_string(limit), std::to_string(got)});
  }
  void atLeast(const std::string& what, int limit, int got) {
    if (got < limit)
      failures_.push_back({what, ">= " + std::to_string(limit), std::to_string(got)});
  }
  void fail(const std::string& what, const std::string& expected, const std::string& got) {
    failures_.push_back({what, expected, got});
  }
  std::vector<ExpectationFailure> take() { return std::move(failures_); }

 private:
  std::vector<ExpectationFailure> failures_;
};

const RobotSummary* findRobot(const RunSummary& summary, const std::string& name) {
  for (const RobotSummary& r : summary.robots)
    if (r.name == name) return &r;
  return nullptr;
}

void checkRobot(const RobotExpectSpec& e, const RobotSummary& r, Checker& check) {
  const std::string prefix = "robots." + e.name + ".";
  if (e.reachesGoal) {
    const std::string got = boolText(r.reachedGoal) + (r.unreachable ? " (goal unreachable)" : "");
    if (*e.reachesGoal != r.reachedGoal)
      check.fail(prefix + "reaches_goal", boolText(*e.reachesGoal), got);
  }
  if (e.maxArrivalTime) {
    if (!r.reachedGoal || !r.arrivalTime)
      check.fail(prefix + "arrival_time", "<= " + formatNumber(*e.maxArrivalTime),
                 r.unreachable ? "none (goal unreachable)"
                 : r.trapped   ? "none (trapped)"
                               : "none (did not arrive)");
    else
      check.atMost(prefix + "arrival_time", *e.maxArrivalTime, *r.arrivalTime);
  }
  if (e.maxIdleTime) check.atMost(prefix + "idle_time", *e.maxIdleTime, r.idleTime);
  if (e.minReplans) check.atLeast(prefix + "replans", *e.minReplans, r.replans);
  if (e.maxReplans) check.atMost(prefix + "replans", *e.maxReplans, r.replans);
}

std::string rangeText(const ExpectRange& r) {
  return "[" + formatNumber(r.lo) + ", " + formatNumber(r.hi) + "]";
}

bool within(const std::optional<ExpectRange>& r, double v) {
  return !r || (v >= r->lo && v <= r->hi);  // NaN fails
}

// `[9.02, 10.8] (1.78 s)` for each halt, or `no halts`
std::string haltsText(const RobotSummary& r) {
  if (r.halts.empty()) return "no halts";
  std::string out;
  for (const HaltInterval& h : r.halts)
    out += (out.empty() ? "" : ", ") + std::string("from ") + formatNumber(h.from) + " s for " +
           formatNumber(h.to - h.from) + " s";
  return out;
}

void checkHalt(const HaltExpectSpec& e, std::size_t index, const RobotSummary& r, Checker& check) {
  for (const HaltInterval& h : r.halts)
    if (within(e.from, h.from) && within(e.duration, h.to - h.from)) return;
  std::string expected = "a halt of " + e.robot;
  if (e.from) expected += " starting in " + rangeText(*e.from) + " s";
  if (e.duration)
    expected += (e.from ? " and" : "") + std::string(" lasting ") + rangeText(*e.duration) + " s";
  check.fail("halts[" + std::to_string(index) + "]", expected, haltsText(r));
}

void checkArrival(const ArrivalExpectSpec& e, const RobotSummary& r, Checker& check) {
  const std::string what = "arrives." + e.robot;
  std::string expected = "arrival";
  if (e.after && e.before)
    expected += " in [" + formatNumber(*e.after) + ", " + formatNumber(*e.before) + "] s";
  else if (e.before)
    expected += " at or before " + formatNumber(*e.before) + " s";
  else if (e.after)
    expected += " at or after " + formatNumber(*e.after) + " s";
  if (!r.reachedGoal || !r.arrivalTime) {
    check.fail(what, expected,
               r.trapped       ? "none (trapped)"
               : r.unreachable ? "none (goal unreachable)"
                               : "none (did not arrive)");
    return;
  }
  const double t = *r.arrivalTime;
  const bool early = e.after && !(t >= *e.after);
  const bool late = e.before && !(t <= *e.before);
  if (!early && !late) return;
  int digits = 6;
  if (late) digits = std::max(digits, digitsApart(t, *e.before));
  if (early) digits = std::max(digits, digitsApart(t, *e.after));
  check.fail(what, expected, formatNumber(t, digits) + " s");
}

// a list of names in the order given: `[Stella, Kim]`
std::string namesText(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return "[" + out + "]";
}

void checkWaitsFor(const WaitsForExpectSpec& e, const RobotSummary& r, Checker& check) {
  std::vector<std::string> want = e.robots;
  std::vector<std::string> got = r.waitsFor;
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  got.erase(std::unique(got.begin(), got.end()), got.end());
  if (want != got) check.fail("waits_for." + e.robot, namesText(want), namesText(got));
}

void checkDetours(const DetourExpectSpec& e, const RobotSummary& r, Checker& check) {
  if (r.detours >= e.min && r.detours <= e.max) return;
  const std::string expected =
      e.min == e.max ? std::to_string(e.min)
                     : "in [" + std::to_string(e.min) + ", " + std::to_string(e.max) + "]";
  check.fail("detours." + e.robot, expected, std::to_string(r.detours));
}

// characters XML 1.0 cannot carry at all (C0 controls other than tab, LF, CR) become '?'
bool isForbiddenInXml(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7f;
}

std::string escapeXml(const std::string& text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      // attribute values lose raw whitespace characters to normalisation; keep them
      case '\n':
        out += attribute ? "&#10;" : "\n";
        break;
      case '\r':
        out += "&#13;";
        break;
      case '\t':
        out += attribute ? "&#9;" : "\t";
        break;
      default:
        out += isForbiddenInXml(c) ? '?' : c;
    }
  }
  return out;
}

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + escapeXml(value, true) + "\"";
}

// JUnit times: fixed decimals, never an exponent (CI readers parse them as plain decimals)
std::string junitTime(double seconds) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f", std::max(seconds, 0.0));
  return buffer;
}

std::string failureLine(const ExpectationFailure& f) {
  return f.what + ": expected " + f.expected + ", got " + f.got;
}

}  // namespace

std::vector<ExpectationFailure> checkExpectations(const ExpectSpec& expect,
                                                  const RunSummary& summary) {
  Checker check;
  if (expect.status) check.equal("status", *expect.status, summary.status);
  if (expect.allArrive) {
    std::string missing;
    for (const RobotSummary& r : summary.robots)
      if (!r.reachedGoal) missing += (missing.empty() ? "" : ", ") + r.name;
    const bool all = missing.empty();
    if (*expect.allArrive != all)
      check.fail("all_arrive", boolText(*expect.allArrive),
                 all ? "true" : "false (not arrived: " + missing + ")");
  }
  if (expect.maxMakespan) check.atMost("makespan", *expect.maxMakespan, summary.makespan);
  if (expect.maxRobotRobotContacts)
    check.atMost("robot_robot_contacts", *expect.maxRobotRobotContacts, summary.robotRobotContacts);
  if (expect.maxRobotObstacleContacts)
    check.atMost("robot_obstacle_contacts", *expect.maxRobotObstacleContacts,
                 summary.robotObstacleContacts);
  for (const RobotExpectSpec& e : expect.robots) {
    if (const RobotSummary* r = findRobot(summary, e.name))
      checkRobot(e, *r, check);
    else
      check.fail("robots." + e.name, "present", "missing");
  }
  // the summary misses a robot the world names only if the run was cut short
  const auto missing = [&check](const std::string& what) {
    check.fail(what, "present", "missing");
  };
  for (std::size_t i = 0; i < expect.halts.size(); ++i) {
    const HaltExpectSpec& e = expect.halts[i];
    if (const RobotSummary* r = findRobot(summary, e.robot))
      checkHalt(e, i, *r, check);
    else
      missing("halts[" + std::to_string(i) + "]." + e.robot);
  }
  for (const ArrivalExpectSpec& e : expect.arrives) {
    if (const RobotSummary* r = findRobot(summary, e.robot))
      checkArrival(e, *r, check);
    else
      missing("arrives." + e.robot);
  }
  for (const WaitsForExpectSpec& e : expect.waitsFor) {
    if (const RobotSummary* r = findRobot(summary, e.robot))
      checkWaitsFor(e, *r, check);
    else
      missing("waits_for." + e.robot);
  }
  for (const DetourExpectSpec& e : expect.detours) {
    if (const RobotSummary* r = findRobot(summary, e.robot))
      checkDetours(e, *r, check);
    else
      missing("detours." + e.robot);
  }
  return check.take();
}

std::string formatFailures(const std::vector<ExpectationFailure>& failures) {
  if (failures.empty()) return "all expectations hold\n";
  std::string out;
  for (const ExpectationFailure& f : failures) out += "  " + failureLine(f) + "\n";
  return out;
}

std::string junitXml(const std::vector<CheckedRun>& runs) {
  int failed = 0;
  int skipped = 0;
  double total = 0.0;
  for (const CheckedRun& run : runs) {
    if (!run.failures.empty())
      ++failed;
    else if (!run.hasExpectations)
      ++skipped;
    total += run.wallSeconds;
  }
  const std::string counts = attr("tests", std::to_string(runs.size())) +
                             attr("failures", std::to_string(failed)) + attr("errors", "0") +
                             attr("skipped", std::to_string(skipped)) +
                             attr("time", junitTime(total));
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites" + attr("name", "fleet") + counts + ">\n";
  xml += "  <testsuite" + attr("name", "fleet") + counts + ">\n";
  for (const CheckedRun& run : runs) {
    xml += "    <testcase" + attr("name", run.world) + attr("classname", "fleet") +
           (run.worldPath.empty() ? "" : attr("file", run.worldPath)) +
           attr("time", junitTime(run.wallSeconds)) + ">\n";
    // simulated seconds as the shortest text that reads back exactly
    xml += "      <properties><property" + attr("name", "simulated_time") +
           attr("value", formatShortest(run.summary.time)) + "/></properties>\n";
    if (!run.failures.empty()) {
      std::string message;
      for (const ExpectationFailure& f : run.failures)
        message += (message.empty() ? "" : "; ") + failureLine(f);
      xml += "      <failure" + attr("message", message) + attr("type", "expectation") + ">" +
             escapeXml(formatFailures(run.failures), false) + "</failure>\n";
    } else if (!run.hasExpectations) {
      xml += "      <skipped" + attr("message", "the world has no expect: block") + "/>\n";
    }
    xml += "    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace fleet
