// coordination.json: every coordination round (rounds[]) and, at the top level, the latest
// round's collisions, groups and deadlocked robots (the fields readers had before rounds[]).

#include <cmath>
#include <nlohmann/json.hpp>

#include "fleet/core/output_schema.hpp"
#include "fleet/sim/run_outputs.hpp"

namespace fleet {
namespace {

using Json = nlohmann::ordered_json;

Json namesOf(const std::vector<int>& ids, const std::vector<std::string>& names) {
  Json out = Json::array();
  for (int id : ids) out.push_back(names[static_cast<std::size_t>(id)]);
  return out;
}

Json collisionJson(const CollisionFinding& c, const std::vector<std::string>& names) {
  return {{"robots", {names[c.robotA], names[c.robotB]}},
          {"kind", toString(c.kind)},
          {"start", c.start},
          {"end", std::isfinite(c.end) ? Json(c.end) : Json(nullptr)},
          {"deepest", c.deepest},
          {"place", {c.place.x(), c.place.y()}}};
}

Json groupJson(const RoundGroup& g, const std::vector<std::string>& names) {
  Json group = {{"robots", namesOf(g.robots, names)}, {"method", toString(g.method)}};
  if (g.method == PlanMethod::Diagram && g.search != CoordinationMethod::None)
    group["search"] = toString(g.search);
  if (!g.reason.empty()) group["reason"] = withRobotNames(g.reason, g.reasonRobots, names);
  group["found"] = g.found;
  group["start_time"] = g.startTime;
  if (g.method == PlanMethod::SpaceTime) group["orders_tried"] = g.ordersTried;
  group["performance_index"] = g.performanceIndex;
  if (g.stepSeconds > 0.0) {
    Json axisSteps = Json::array();
    for (const RobotTrack& t : g.tracks) axisSteps.push_back(stepsToArrive(t, g.stepSeconds));
    // prioritised: one two-dimensional diagram (own progress x time) per robot
    const std::size_t dimensions =
        g.search == CoordinationMethod::Prioritised ? 2 : g.robots.size();
    Json halts = Json::object();
    for (std::size_t i = 0; i < g.robots.size(); ++i)
      halts[names[g.robots[i]]] = i < g.haltedSteps.size() ? Json(g.haltedSteps[i]) : Json::array();
    group["step_seconds"] = g.stepSeconds;
    group["diagram"] = {{"dimensions", dimensions}, {"axis_steps", axisSteps}};
    group["halted_steps"] = halts;
  }
  if (!g.proposals.empty()) {
    Json proposals = Json::array();
    for (const HeardProposal& p : g.proposals) {
      Json one = {
          {"proposer", names[p.proposer]}, {"found", p.found}, {"method", toString(p.method)}};
      if (p.found) one["performance_index"] = p.performanceIndex;
      if (p.method == PlanMethod::SpaceTime) one["orders_tried"] = p.ordersTried;
      proposals.push_back(one);
    }
    group["proposals"] = proposals;
  }
  return group;
}

Json roundJson(const CoordinationRound& r, const std::vector<std::string>& names) {
  Json collisions = Json::array();
  for (const CollisionFinding& c : r.collisions) collisions.push_back(collisionJson(c, names));
  Json groups = Json::array();
  for (const RoundGroup& g : r.groups) groups.push_back(groupJson(g, names));
  Json robots = Json::array();
  Json deadlocked = Json::array();
  for (const RoundRobot& robot : r.robots) {
    if (robot.deadlocked) deadlocked.push_back(names[robot.robot]);
    if (!robot.replanned) continue;
    Json halts = Json::array();
    for (const RoundHalt& h : robot.halts)
      halts.push_back({{"from", h.from},
                       {"to", h.to},
                       {"place", {h.place.x(), h.place.y()}},
                       {"yields_to", namesOf(h.yieldsTo, names)}});
    robots.push_back({{"name", names[robot.robot]}, {"detour", robot.detour}, {"halts", halts}});
  }
  Json out = {{"index", r.index}, {"time", r.time}, {"trigger", toString(r.trigger)}};
  if (r.trigger == RoundTrigger::Repair) {
    out["repaired"] = namesOf(r.repaired, names);
    out["unreachable"] = namesOf(r.unreachable, names);
  }
  if (!r.trapped.empty()) out["trapped"] = namesOf(r.trapped, names);
  out.update(Json{{"scope", r.scope},
                  {"performance_index", r.performanceIndex},
                  {"collisions_if_nobody_waits", collisions},
                  {"groups", groups},
                  {"deadlocked", deadlocked},
                  {"robots", robots}});
  return out;
}

}  // namespace

std::string coordinationJson(const Simulation& sim) {
  std::vector<std::string> names;
  for (const RobotSpec& r : sim.world().robots) names.push_back(r.name);
  Json collisions = Json::array();
  Json groups = Json::array();
  if (!sim.rounds().empty()) {
    const CoordinationRound& latest = sim.rounds().back();
    for (const CollisionFinding& c : latest.collisions)
      collisions.push_back(collisionJson(c, names));
    for (const RoundGroup& g : latest.groups) groups.push_back(groupJson(g, names));
  }
  Json rounds = Json::array();
  for (const CoordinationRound& r : sim.rounds()) rounds.push_back(roundJson(r, names));
  const Json out = {{"schema_version", kOutputSchemaVersion},
                    {"world", sim.world().name},
                    {"coordination_rounds", sim.coordinationRounds()},
                    {"collisions_if_nobody_waits", collisions},
                    {"groups", groups},
                    {"deadlocked", sim.summary().deadlocked},
                    {"rounds", rounds}};
  return out.dump(2) + "\n";
}

}  // namespace fleet
