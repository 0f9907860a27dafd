#include "fleet/sim/agent.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace fleet {

const char* toString(RobotMode mode) {
  switch (mode) {
    case RobotMode::Moving:
      return "moving";
    case RobotMode::Halted:
      return "halted";
    case RobotMode::Arrived:
      return "arrived";
    case RobotMode::Unreachable:
      return "unreachable";
  }
  return "unknown";
}

RobotAgent::RobotAgent(int id, const WorldSpec& world)
    : id_(id),
      spec_(world.robots.at(id)),
      sensor_{spec_.sensorRange, spec_.lineOfSight},
      belief_(world.blocked),
      planner_(std::make_unique<GridPlanner>(
          GridGraph(world.blocked, world.elevation, world.cellSize, world.weights), spec_.goal)),
      follower_(spec_.speed) {}

void RobotAgent::planInitial(double time, MessageBus& bus) {
  const GridPlan plan = planner_->plan(spec_.start);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    return;
  }
  adopt(plan, centreOf(spec_.start), time, "initial", bus);
}

bool RobotAgent::senseAndRepair(const WorldProbe& world, const Vec2& position, double time,
                                MessageBus& bus) {
  if (mode_ == RobotMode::Arrived || mode_ == RobotMode::Unreachable) return false;
  const Discrepancies found = senseAndUpdate(sensor_, position, world, belief_);
  if (found.empty()) return false;
  planner_->setBlocked(found.nowBlocked, true);
  planner_->setBlocked(found.nowFree, false);
  ++replans_;
  // plan from the cell it is heading for, or back from the one it left when that cell (or a
  // corner the diagonal squeezes past) is now blocked
  Cell anchor = cellContaining(position);
  int heading = GridGraph::kNoHeading;
  const auto& wps = follower_.waypoints();
  const std::size_t next = follower_.nextWaypoint();
  if (next > 0 && next < wps.size()) {
    const Cell ahead = cellContaining(wps[next]);
    const Cell behind = cellContaining(wps[next - 1]);
    const int dx = ahead.x - behind.x;
    const int dy = ahead.y - behind.y;
    const bool clear =
        !belief_[ahead] &&
        (dx == 0 || dy == 0 ||
         (!belief_[Cell{behind.x + dx, behind.y}] && !belief_[Cell{behind.x, behind.y + dy}]));
    if (clear) {
      anchor = ahead;
      if (const int d = headingOf(dx, dy); d >= 0) heading = d;
    } else {
      anchor = behind;
    }
  }
  if (belief_[anchor]) {
    mode_ = RobotMode::Unreachable;  // standing in what it now believes is an obstacle
    return true;
  }
  const GridPlan plan = planner_->plan(anchor, heading);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    follower_.setPath({});
    return true;
  }
  adopt(plan, position, time, "sensed", bus);
  return true;
}

void RobotAgent::adopt(const GridPlan& plan, const Vec2& position, double time, const char* reason,
                       MessageBus& bus) {
  std::vector<Vec2> waypoints{position};
  for (Cell c : plan.path) waypoints.push_back(centreOf(c));
  follower_.setPath(waypoints);
  paths_.push_back({time, reason, plan.path, plan.cost, plan.expansions});
  if (mode_ != RobotMode::Arrived)
    mode_ = follower_.done() ? RobotMode::Arrived : RobotMode::Moving;
  // the timed path: cumulative distance / speed from now (seed step 2)
  PathMessage message;
  message.speed = spec_.speed;
  message.size = spec_.size;
  message.replanned = paths_.size() > 1;
  double distance = 0.0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (i > 0) distance += (waypoints[i] - waypoints[i - 1]).norm();
    message.path.push_back({waypoints[i], time + distance / spec_.speed});
  }
  bus.broadcast(id_, time, std::move(message));
}

void RobotAgent::receive(MessageBus& bus) {
  for (Envelope& e : bus.receive(id_))
    if (auto* path = std::get_if<PathMessage>(&e.body)) othersPaths_[e.sender] = std::move(*path);
}

Vec2 RobotAgent::command(const Vec2& position, double dt) {
  if (mode_ != RobotMode::Moving) return Vec2::Zero();
  const Vec2 v = follower_.command(position, dt, false);
  if (follower_.done()) mode_ = RobotMode::Arrived;  // lands on the goal during this step
  return v;
}

}  // namespace fleet
