// Regression expectations against run summaries: each expectation holding and failing, the
// order of failures, the text report and the JUnit XML document.

#include "fleet/sim/expectations.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace fleet {
namespace {

RobotSummary robot(const std::string& name, bool reached, double arrival, double idle,
                   int replans) {
  RobotSummary r;
  r.name = name;
  r.reachedGoal = reached;
  r.arrivalTime = arrival;
  r.idleTime = idle;
  r.replans = replans;
  return r;
}

// Jay and Stella both arrive, no contacts
RunSummary goodRun() {
  RunSummary s;
  s.world = "crossing";
  s.status = "ok";
  s.time = 30.5;
  s.makespan = 30.5;
  s.robots = {robot("Jay", true, 28.25, 0.0, 1), robot("Stella", true, 30.5, 1.5, 0)};
  return s;
}

ExpectSpec fullExpect() {
  ExpectSpec e;
  e.present = true;
  e.status = "ok";
  e.allArrive = true;
  e.maxMakespan = 40.0;
  e.maxRobotRobotContacts = 0;
  e.maxRobotObstacleContacts = 0;
  RobotExpectSpec stella;
  stella.name = "Stella";
  stella.reachesGoal = true;
  stella.maxIdleTime = 2.0;
  RobotExpectSpec jay;
  jay.name = "Jay";
  jay.reachesGoal = true;
  jay.maxArrivalTime = 35.0;
  jay.maxIdleTime = 2.0;
  jay.minReplans = 1;
  jay.maxReplans = 3;
  e.robots = {stella, jay};
  return e;
}

std::string text(const std::vector<ExpectationFailure>& failures) {
  return formatFailures(failures);
}

// the failures of one expectation spec, as "what|expected|got" lines
std::vector<std::string> lines(const ExpectSpec& e, const RunSummary& s) {
  std::vector<std::string> out;
  for (const ExpectationFailure& f : checkExpectations(e, s))
    out.push_back(f.what + "|" + f.expected + "|" + f.got);
  return out;
}

using Lines = std::vector<std::string>;

TEST(Expectations, NothingExpectedNothingFails) {
  RunSummary bad = goodRun();
  bad.status = "timeout";
  bad.robotRobotContacts = 7;
  EXPECT_TRUE(checkExpectations(ExpectSpec{}, bad).empty());
}

TEST(Expectations, AllHoldOnAGoodRun) {
  EXPECT_TRUE(checkExpectations(fullExpect(), goodRun()).empty());
}

TEST(Expectations, Status) {
  ExpectSpec e;
  e.status = "ok";
  RunSummary s = goodRun();
  EXPECT_EQ(lines(e, s), Lines{});
  s.status = "deadlock";
  EXPECT_EQ(lines(e, s), Lines{"status|ok|deadlock"});
  e.status = "deadlock";
  EXPECT_EQ(lines(e, s), Lines{});
}

TEST(Expectations, AllArrive) {
  ExpectSpec e;
  e.allArrive = true;
  RunSummary s = goodRun();
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[1].reachedGoal = false;
  EXPECT_EQ(lines(e, s), Lines{"all_arrive|true|false (not arrived: Stella)"});
  s.robots[0].reachedGoal = false;
  EXPECT_EQ(lines(e, s), Lines{"all_arrive|true|false (not arrived: Jay, Stella)"});
  e.allArrive = false;  // expected to fail to arrive (e.g. an unreachable goal)
  EXPECT_EQ(lines(e, s), Lines{});
  EXPECT_EQ(lines(e, goodRun()), Lines{"all_arrive|false|true"});
}

TEST(Expectations, Makespan) {
  ExpectSpec e;
  e.maxMakespan = 40.0;
  RunSummary s = goodRun();
  s.makespan = 40.0;  // at the limit holds
  EXPECT_EQ(lines(e, s), Lines{});
  s.makespan = 41.25;
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 40|41.25"});
  e.maxMakespan = 12.5;
  s.makespan = 28.283333333333;
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 12.5|28.2833"});
}

TEST(Expectations, NumbersJustOverTheLimitShowTheDifference) {
  ExpectSpec e;
  e.maxMakespan = 40.0;
  RunSummary s = goodRun();
  s.makespan = 40.0001;
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 40|40.0001"});
  s.makespan = 40.00000001;
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 40|40.00000001"});
  e.maxMakespan = 40.0000001;
  s.makespan = 40.0000002;
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 40.0000001|40.0000002"});
  e.maxMakespan = 40.0;
  s.makespan = std::nan("");
  EXPECT_EQ(lines(e, s), Lines{"makespan|<= 40|nan"});
}

TEST(Expectations, Contacts) {
  ExpectSpec e;
  e.maxRobotRobotContacts = 0;
  e.maxRobotObstacleContacts = 1;
  RunSummary s = goodRun();
  s.robotObstacleContacts = 1;
  EXPECT_EQ(lines(e, s), Lines{});
  s.robotRobotContacts = 2;
  s.robotObstacleContacts = 3;
  EXPECT_EQ(lines(e, s), (Lines{"robot_robot_contacts|<= 0|2", "robot_obstacle_contacts|<= 1|3"}));
}

TEST(Expectations, RobotReachesGoal) {
  ExpectSpec e;
  e.robots = {RobotExpectSpec{"Jay", true, {}, {}, {}, {}}};
  RunSummary s = goodRun();
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].reachedGoal = false;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.reaches_goal|true|false"});
  s.robots[0].unreachable = true;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.reaches_goal|true|false (goal unreachable)"});
  e.robots[0].reachesGoal = false;
  EXPECT_EQ(lines(e, s), Lines{});
  EXPECT_EQ(lines(e, goodRun()), Lines{"robots.Jay.reaches_goal|false|true"});
}

TEST(Expectations, RobotArrivalTime) {
  ExpectSpec e;
  e.robots = {RobotExpectSpec{"Jay", {}, 28.25, {}, {}, {}}};
  RunSummary s = goodRun();
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].arrivalTime = 29.0;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.arrival_time|<= 28.25|29"});
  // a robot that never arrived fails even if the run ended before the limit
  s.robots[0].reachedGoal = false;
  s.robots[0].arrivalTime = 3.0;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.arrival_time|<= 28.25|none (did not arrive)"});
  s.robots[0].unreachable = true;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.arrival_time|<= 28.25|none (goal unreachable)"});
}

TEST(Expectations, RobotIdleTime) {
  ExpectSpec e;
  e.robots = {RobotExpectSpec{"Stella", {}, {}, 1.5, {}, {}}};
  RunSummary s = goodRun();
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[1].idleTime = 2.75;
  EXPECT_EQ(lines(e, s), Lines{"robots.Stella.idle_time|<= 1.5|2.75"});
}

TEST(Expectations, RobotReplans) {
  ExpectSpec e;
  e.robots = {RobotExpectSpec{"Jay", {}, {}, {}, 1, 3}};
  RunSummary s = goodRun();
  for (int replans : {1, 2, 3}) {
    s.robots[0].replans = replans;
    EXPECT_EQ(lines(e, s), Lines{}) << replans;
  }
  s.robots[0].replans = 0;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.replans|>= 1|0"});
  s.robots[0].replans = 4;
  EXPECT_EQ(lines(e, s), Lines{"robots.Jay.replans|<= 3|4"});
}

TEST(Expectations, RobotMissingFromTheRun) {
  ExpectSpec e;
  e.robots = {RobotExpectSpec{"Kim", true, 10.0, 1.0, 1, 2}};
  EXPECT_EQ(lines(e, goodRun()), Lines{"robots.Kim|present|missing"});
}

TEST(Expectations, FixedOrderOfFailures) {
  RunSummary s = goodRun();
  s.status = "timeout";
  s.makespan = 300;
  s.robotRobotContacts = 1;
  s.robotObstacleContacts = 2;
  s.robots[0] = robot("Jay", false, 300, 12, 0);
  s.robots[1] = robot("Stella", true, 30.5, 3, 5);
  ExpectSpec e = fullExpect();
  e.robots[0].maxReplans = 4;  // Stella: idle_time and replans fail
  e.robots.push_back(RobotExpectSpec{"Ghost", true, {}, {}, {}, {}});
  EXPECT_EQ(lines(e, s), (Lines{
                             "status|ok|timeout",
                             "all_arrive|true|false (not arrived: Jay)",
                             "makespan|<= 40|300",
                             "robot_robot_contacts|<= 0|1",
                             "robot_obstacle_contacts|<= 0|2",
                             "robots.Stella.idle_time|<= 2|3",
                             "robots.Stella.replans|<= 4|5",
                             "robots.Jay.reaches_goal|true|false",
                             "robots.Jay.arrival_time|<= 35|none (did not arrive)",
                             "robots.Jay.idle_time|<= 2|12",
                             "robots.Jay.replans|>= 1|0",
                             "robots.Ghost|present|missing",
                         }));
}

TEST(Expectations, FormatFailures) {
  EXPECT_EQ(text({}), "all expectations hold\n");
  EXPECT_EQ(text({{"makespan", "<= 40", "41.25"}}), "  makespan: expected <= 40, got 41.25\n");
  ExpectSpec e;
  e.status = "ok";
  e.robots = {RobotExpectSpec{"Jay", {}, {}, {}, 1, {}}};
  RunSummary s = goodRun();
  s.status = "unreachable";
  s.robots[0].replans = 0;
  EXPECT_EQ(text(checkExpectations(e, s)),
            "  status: expected ok, got unreachable\n"
            "  robots.Jay.replans: expected >= 1, got 0\n");
}

// ---- halts, arrives, waits_for, detours -----------------------------------------------------

// Stella halts twice: [3, 3.5] and [9.1, 10.3]
RunSummary haltingRun() {
  RunSummary s = goodRun();
  s.robots[1].halts = {{3.0, 3.5}, {9.1, 10.3}};
  return s;
}

TEST(Expectations, HaltWithinStartAndDuration) {
  ExpectSpec e;
  e.halts = {HaltExpectSpec{"Stella", ExpectRange{8.5, 9.5}, ExpectRange{0.5, 1.5}}};
  EXPECT_EQ(lines(e, haltingRun()), Lines{});
  // bounds are inclusive
  RunSummary exact = haltingRun();
  exact.robots[1].halts = {{9.0, 10.5}};
  e.halts[0].from = ExpectRange{9.0, 9.0};
  e.halts[0].duration = ExpectRange{1.5, 1.5};
  EXPECT_EQ(lines(e, exact), Lines{});
  exact.robots[1].halts = {{9.0, 10.75}};
  EXPECT_EQ(lines(e, exact),
            Lines{"halts[0]|a halt of Stella starting in [9, 9] s and lasting [1.5, 1.5] s|from 9 "
                  "s for 1.75 s"});
}

TEST(Expectations, HaltFailsWhenNoSingleHaltMatchesBoth) {
  ExpectSpec e;
  // the first halt starts early enough but is short; the second lasts long enough but late:
  // no one halt meets both ranges
  e.halts = {HaltExpectSpec{"Stella", ExpectRange{2.5, 3.5}, ExpectRange{1.0, 2.0}}};
  EXPECT_EQ(lines(e, haltingRun()),
            Lines{"halts[0]|a halt of Stella starting in [2.5, 3.5] s and lasting [1, 2] s|from 3 "
                  "s for 0.5 s, from 9.1 s for 1.2 s"});
  e.halts = {HaltExpectSpec{"Jay", ExpectRange{0, 100}, std::nullopt}};
  EXPECT_EQ(lines(e, haltingRun()),
            Lines{"halts[0]|a halt of Jay starting in [0, 100] s|no halts"});
}

TEST(Expectations, HaltWithOnlyOneRange) {
  ExpectSpec e;
  e.halts = {HaltExpectSpec{"Stella", std::nullopt, ExpectRange{1.0, 2.0}},
             HaltExpectSpec{"Stella", ExpectRange{2.0, 4.0}, std::nullopt},
             HaltExpectSpec{"Stella", std::nullopt, std::nullopt}};
  EXPECT_EQ(lines(e, haltingRun()), Lines{});
  e.halts[0].duration = ExpectRange{2.0, 3.0};
  e.halts[1].from = ExpectRange{11.0, 12.0};
  EXPECT_EQ(lines(e, haltingRun()),
            (Lines{"halts[0]|a halt of Stella lasting [2, 3] s|from 3 s for 0.5 s, from 9.1 s for "
                   "1.2 s",
                   "halts[1]|a halt of Stella starting in [11, 12] s|from 3 s for 0.5 s, from 9.1 "
                   "s for 1.2 s"}));
  // "some halt" fails on a robot that never halted
  ExpectSpec never;
  never.halts = {HaltExpectSpec{"Jay", {}, {}}};
  EXPECT_EQ(lines(never, haltingRun()), Lines{"halts[0]|a halt of Jay|no halts"});
}

TEST(Expectations, Arrives) {
  ExpectSpec e;
  e.arrives = {ArrivalExpectSpec{"Jay", 28.25, std::nullopt}};
  RunSummary s = goodRun();  // Jay arrives at 28.25
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].arrivalTime = 28.2500001;
  EXPECT_EQ(lines(e, s), Lines{"arrives.Jay|arrival at or before 28.25 s|28.2500001 s"});
  e.arrives[0] = ArrivalExpectSpec{"Jay", 35.0, 29.0};
  s.robots[0].arrivalTime = 28.25;
  EXPECT_EQ(lines(e, s), Lines{"arrives.Jay|arrival in [29, 35] s|28.25 s"});
  e.arrives[0] = ArrivalExpectSpec{"Jay", std::nullopt, 20.0};
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].reachedGoal = false;
  EXPECT_EQ(lines(e, s), Lines{"arrives.Jay|arrival at or after 20 s|none (did not arrive)"});
  s.robots[0].unreachable = true;
  EXPECT_EQ(lines(e, s), Lines{"arrives.Jay|arrival at or after 20 s|none (goal unreachable)"});
  // no bound: it must just arrive
  e.arrives[0] = ArrivalExpectSpec{"Jay", std::nullopt, std::nullopt};
  EXPECT_EQ(lines(e, s), Lines{"arrives.Jay|arrival|none (goal unreachable)"});
  EXPECT_EQ(lines(e, goodRun()), Lines{});
}

TEST(Expectations, WaitsForIsASetEquality) {
  ExpectSpec e;
  e.waitsFor = {WaitsForExpectSpec{"Jay", {"Stella", "Kim"}}};
  RunSummary s = goodRun();
  s.robots[0].waitsFor = {"Kim", "Stella"};  // any order
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].waitsFor = {"Stella"};  // one missing
  EXPECT_EQ(lines(e, s), Lines{"waits_for.Jay|[Kim, Stella]|[Stella]"});
  s.robots[0].waitsFor = {"Stella", "Kim", "Lee"};  // one too many (the over-report)
  EXPECT_EQ(lines(e, s), Lines{"waits_for.Jay|[Kim, Stella]|[Kim, Lee, Stella]"});
  // waits for nobody
  e.waitsFor = {WaitsForExpectSpec{"Stella", {}}};
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[1].waitsFor = {"Jay"};
  EXPECT_EQ(lines(e, s), Lines{"waits_for.Stella|[]|[Jay]"});
}

TEST(Expectations, DetoursCountOrRange) {
  ExpectSpec e;
  e.detours = {DetourExpectSpec{"Jay", 1, 1}};
  RunSummary s = goodRun();
  s.robots[0].detours = 1;
  EXPECT_EQ(lines(e, s), Lines{});
  s.robots[0].detours = 0;
  EXPECT_EQ(lines(e, s), Lines{"detours.Jay|1|0"});
  e.detours = {DetourExpectSpec{"Jay", 1, 3}};
  for (int d : {1, 2, 3}) {
    s.robots[0].detours = d;
    EXPECT_EQ(lines(e, s), Lines{}) << d;
  }
  s.robots[0].detours = 4;
  EXPECT_EQ(lines(e, s), Lines{"detours.Jay|in [1, 3]|4"});
  e.detours = {DetourExpectSpec{"Stella", 0, 0}};
  EXPECT_EQ(lines(e, s), Lines{});
}

TEST(Expectations, NewKindsInFixedOrderAndMissingRobots) {
  ExpectSpec e;
  e.status = "ok";
  e.detours = {DetourExpectSpec{"Jay", 2, 2}, DetourExpectSpec{"Ghost", 0, 0}};
  e.waitsFor = {WaitsForExpectSpec{"Jay", {"Stella"}}};
  e.arrives = {ArrivalExpectSpec{"Stella", 30.0, std::nullopt}};
  e.halts = {HaltExpectSpec{"Jay", std::nullopt, std::nullopt}};
  RunSummary s = goodRun();
  s.status = "timeout";
  EXPECT_EQ(lines(e, s), (Lines{
                             "status|ok|timeout",
                             "halts[0]|a halt of Jay|no halts",
                             "arrives.Stella|arrival at or before 30 s|30.5 s",
                             "waits_for.Jay|[Stella]|[]",
                             "detours.Jay|2|0",
                             "detours.Ghost|present|missing",
                         }));
  EXPECT_EQ(text(checkExpectations(e, s)),
            "  status: expected ok, got timeout\n"
            "  halts[0]: expected a halt of Jay, got no halts\n"
            "  arrives.Stella: expected arrival at or before 30 s, got 30.5 s\n"
            "  waits_for.Jay: expected [Stella], got []\n"
            "  detours.Jay: expected 2, got 0\n"
            "  detours.Ghost: expected present, got missing\n");
}

// ---- JUnit ----------------------------------------------------------------------------------

// A small well-formedness check: tags nest and close, attribute values are quoted and hold no
// raw '<' or quote, '&' only starts an entity, text holds no raw '<'. Returns "" when fine.
std::string xmlProblem(const std::string& xml) {
  const auto entityAt = [&](std::size_t i) {
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;", "&#10;", "&#13;", "&#9;"})
      if (xml.compare(i, std::string(e).size(), e) == 0) return true;
    return false;
  };
  std::vector<std::string> open;
  std::size_t i = 0;
  if (xml.rfind("<?xml ", 0) != 0) return "no XML declaration";
  i = xml.find("?>") + 2;
  while (i < xml.size()) {
    if (xml[i] == '&' && !entityAt(i)) return "raw & in text at " + std::to_string(i);
    if (xml[i] == '>') return "raw > in text at " + std::to_string(i);
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    const bool closing = xml[i + 1] == '/';
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t nameStart = j;
    while (j < xml.size() && (std::isalnum(static_cast<unsigned char>(xml[j])) || xml[j] == '_'))
      ++j;
    const std::string name = xml.substr(nameStart, j - nameStart);
    if (name.empty()) return "empty tag name at " + std::to_string(i);
    // attributes: name="value"
    while (j < xml.size() && xml[j] == ' ') {
      ++j;
      while (j < xml.size() && std::isalpha(static_cast<unsigned char>(xml[j]))) ++j;
      if (xml.compare(j, 2, "=\"") != 0) return "unquoted attribute at " + std::to_string(j);
      j += 2;
      while (j < xml.size() && xml[j] != '"') {
        if (xml[j] == '<' || xml[j] == '>' || xml[j] == '\'' || xml[j] == '\n')
          return "raw character in attribute at " + std::to_string(j);
        if (xml[j] == '&' && !entityAt(j)) return "raw & in attribute at " + std::to_string(j);
        ++j;
      }
      ++j;
    }
    const bool selfClosing = xml.compare(j, 2, "/>") == 0;
    if (!selfClosing && (j >= xml.size() || xml[j] != '>'))
      return "bad tag end at " + std::to_string(j);
    if (closing) {
      if (open.empty() || open.back() != name) return "mismatched </" + name + ">";
      open.pop_back();
    } else if (!selfClosing) {
      if (open.empty() && i > 0 && xml.find('<', xml.find("?>")) != i)
        return "second root element <" + name + ">";
      open.push_back(name);
    }
    i = j + (selfClosing ? 2 : 1);
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + 1))
    ++n;
  return n;
}

CheckedRun checked(const std::string& world, RunSummary summary, const ExpectSpec& expect) {
  summary.world = world;
  std::vector<ExpectationFailure> failures = checkExpectations(expect, summary);
  return {world, "worlds/" + world + ".yaml", std::move(summary), std::move(failures),
          expect.present};
}

TEST(Expectations, XmlCheckerCatchesBrokenDocuments) {
  const std::string head = "<?xml version=\"1.0\"?>\n";
  EXPECT_EQ(xmlProblem(head + "<a><b/></a>\n"), "");
  EXPECT_NE(xmlProblem(head + "<a><b></a>\n"), "");
  EXPECT_NE(xmlProblem(head + "<a x=\"<\"/>\n"), "");
  EXPECT_NE(xmlProblem(head + "<a>&</a>\n"), "");
  EXPECT_NE(xmlProblem(head + "<a>1 < 2</a>\n"), "");
  EXPECT_NE(xmlProblem(head + "<a>\n"), "");
}

TEST(Expectations, JunitPassingRunHasNoFailure) {
  CheckedRun run = checked("crossing", goodRun(), fullExpect());
  run.wallSeconds = 0.0712;
  const std::string xml = junitXml({run});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(count(xml, "<failure"), 0u);
  EXPECT_EQ(count(xml, "<skipped"), 0u);
  EXPECT_EQ(count(xml, "<testsuites "), 1u);
  EXPECT_EQ(count(xml, "<testsuite name=\"fleet\" tests=\"1\" failures=\"0\""), 1u) << xml;
  // time: the wall seconds of the run; the simulated seconds (30.5) are a property
  EXPECT_NE(xml.find("<testcase name=\"crossing\" classname=\"fleet\" "
                     "file=\"worlds/crossing.yaml\" time=\"0.071\">\n"
                     "      <properties><property name=\"simulated_time\" value=\"30.5\"/>"
                     "</properties>\n    </testcase>"),
            std::string::npos)
      << xml;
}

TEST(Expectations, JunitFailingRunListsItsFailures) {
  RunSummary late = goodRun();
  late.makespan = 41.25;
  late.time = 41.25;
  late.robots[0].replans = 0;
  CheckedRun first = checked("crossing", goodRun(), fullExpect());
  CheckedRun second = checked("late", late, fullExpect());
  first.wallSeconds = 0.5;
  second.wallSeconds = 0.25;
  const std::string xml = junitXml({first, second});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(count(xml, "<testcase "), 2u);
  EXPECT_EQ(count(xml, "<failure "), 1u);
  EXPECT_EQ(count(xml, "</failure>"), 1u);
  EXPECT_NE(xml.find("tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\" time=\"0.750\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<failure message=\"makespan: expected &lt;= 40, got 41.25; "
                     "robots.Jay.replans: expected &gt;= 1, got 0\" type=\"expectation\">"
                     "  makespan: expected &lt;= 40, got 41.25\n"
                     "  robots.Jay.replans: expected &gt;= 1, got 0\n"
                     "</failure>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<testcase name=\"late\" classname=\"fleet\" file=\"worlds/late.yaml\" "
                     "time=\"0.250\">\n      <properties><property name=\"simulated_time\" "
                     "value=\"41.25\"/></properties>"),
            std::string::npos)
      << xml;
}

TEST(Expectations, JunitEscapesNames) {
  const std::string nasty = "a<&\">'b";
  ExpectSpec e;
  e.present = true;
  e.robots = {RobotExpectSpec{nasty, true, {}, {}, {}, {}}};
  RunSummary s = goodRun();
  s.robots.push_back(robot(nasty, false, 30.5, 0, 0));
  CheckedRun run = checked(nasty, s, e);
  run.worldPath = "worlds/<&\">.yaml";
  const std::string xml = junitXml({run});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(xml.find(nasty), std::string::npos);
  const std::string escaped = "a&lt;&amp;&quot;&gt;&apos;b";
  EXPECT_NE(xml.find("<testcase name=\"" + escaped + "\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("file=\"worlds/&lt;&amp;&quot;&gt;.yaml\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("message=\"robots." + escaped + ".reaches_goal: expected true, got false\""),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find(">  robots." + escaped + ".reaches_goal: expected true, got false\n"),
            std::string::npos)
      << xml;
}

TEST(Expectations, JunitControlCharactersCannotBreakTheDocument) {
  CheckedRun run = checked("tab\there\x01", goodRun(), fullExpect());
  run.failures = {{"status", "ok", "line1\nline2"}};
  const std::string xml = junitXml({run});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  EXPECT_NE(xml.find("name=\"tab&#9;here?\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("got line1&#10;line2\""), std::string::npos) << xml;
}

TEST(Expectations, JunitWorldWithoutExpectationsIsSkipped) {
  const std::string xml = junitXml({checked("free", goodRun(), ExpectSpec{})});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(count(xml, "<failure"), 0u);
  EXPECT_EQ(count(xml, "<skipped "), 1u);
  EXPECT_NE(xml.find("failures=\"0\" errors=\"0\" skipped=\"1\""), std::string::npos) << xml;
}

TEST(Expectations, JunitEmptyBatch) {
  const std::string xml = junitXml({});
  EXPECT_EQ(xmlProblem(xml), "") << xml;
  EXPECT_EQ(count(xml, "<testcase"), 0u);
  EXPECT_NE(xml.find("tests=\"0\""), std::string::npos);
}

}  // namespace
}  // namespace fleet
