#include "fleet/sim/own_robot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "fleet/core/tolerances.hpp"
#include "fleet/world/footprint.hpp"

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
    case RobotMode::Deadlocked:
      return "deadlocked";
    case RobotMode::Trapped:
      return "trapped";
  }
  return "unknown";
}

std::vector<TimedWaypoint> timedWaypoints(const std::vector<Vec2>& points, double startTime,
                                          double speed) {
  std::vector<TimedWaypoint> out;
  double distance = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) distance += (points[i] - points[i - 1]).norm();
    out.push_back({points[i], startTime + distance / speed});
  }
  return out;
}

OwnRobot::OwnRobot(int id, const WorldSpec& world, std::shared_ptr<const PriorMaps> priors)
    : id_(id),
      spec_(world.robots.at(id)),
      sensor_{spec_.sensorRange, spec_.lineOfSight},
      strategy_(world.coordination.strategy),
      safetyMargin_(world.coordination.safetyMargin),
      reach_(footprintReach(spec_.size)),
      follower_(spec_.speed) {
  atGoal_ = spec_.start == spec_.goal;
  // the prior map and graph are shared with the other agents; only changes are its own
  if (priors == nullptr) priors = std::make_shared<const PriorMaps>(world);
  belief_ = priors->belief();
  planner_ = std::make_unique<GridPlanner>(priors->graph(reach_), spec_.goal);
}

void OwnRobot::updateFootprintCells(const std::vector<Cell>& changed) {
  // a cell is blocked for this robot when a believed obstacle, or the grid's outside, lies
  // within reach_ cells (Chebyshev) of it: only cells near a changed one can change
  const GridGraph& graph = planner_->graph();
  std::vector<Cell> nowBlocked, nowFree;
  std::set<std::pair<int, int>> seen;
  for (const Cell& c : changed)
    for (int y = c.y - reach_; y <= c.y + reach_; ++y)
      for (int x = c.x - reach_; x <= c.x + reach_; ++x) {
        const Cell q{x, y};
        if (!graph.contains(q) || !seen.insert({x, y}).second) continue;
        bool blocked = false;
        for (int v = y - reach_; v <= y + reach_ && !blocked; ++v)
          for (int u = x - reach_; u <= x + reach_ && !blocked; ++u)
            blocked = !belief_.contains(Cell{u, v}) || belief_[Cell{u, v}] != 0;
        if (blocked != graph.isBlocked(q)) (blocked ? nowBlocked : nowFree).push_back(q);
      }
  planner_->setBlocked(nowBlocked, true);
  planner_->setBlocked(nowFree, false);
}

std::vector<Vec2> OwnRobot::planInitial(double time) {
  const GridPlan plan = planner_->plan(spec_.start);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    return {};
  }
  return followPath(plan, centreOf(spec_.start), time, "initial");
}

OwnRobot::Repair OwnRobot::senseAndRepair(const WorldProbe& world, const Vec2& position,
                                          double time) {
  Repair out;
  if (mode_ == RobotMode::Arrived || stuckForGood()) return out;
  const Discrepancies found = senseAndUpdate(sensor_, position, world, belief_);
  if (found.empty()) return out;
  if (reach_ == 0) {
    planner_->setBlocked(found.nowBlocked, true);
    planner_->setBlocked(found.nowFree, false);
  } else {
    std::vector<Cell> changed = found.nowBlocked;
    changed.insert(changed.end(), found.nowFree.begin(), found.nowFree.end());
    updateFootprintCells(changed);
  }
  ++replans_;
  repairedSinceRound_ = true;
  out.repaired = true;
  const auto [anchor, heading] = this->anchor(position);
  if (belief_[anchor]) {
    mode_ = RobotMode::Unreachable;  // standing in what it now believes is an obstacle
    return out;
  }
  const GridPlan plan = planner_->plan(anchor, heading);
  if (plan.status != PlanStatus::Found) {
    mode_ = RobotMode::Unreachable;
    follower_.setPath({});
    return out;
  }
  out.path = followPath(plan, position, time, "sensed");
  return out;
}

std::pair<Cell, int> OwnRobot::anchor(const Vec2& position) const {
  // plan from the cell it is heading for, or back from the one it left when that cell (or a
  // corner the diagonal squeezes past) is now blocked
  Cell anchor = cellContaining(position);
  int heading = GridGraph::kNoHeading;
  const auto& wps = follower_.waypoints();
  const std::size_t next = follower_.nextWaypoint();
  if (next > 0 && next < wps.size()) {
    Cell ahead = cellContaining(wps[next]);
    Cell behind = cellContaining(wps[next - 1]);
    int dx = ahead.x - behind.x;
    int dy = ahead.y - behind.y;
    const int run = std::max(std::abs(dx), std::abs(dy));
    if (run > 1 && (dx == 0 || dy == 0 || std::abs(dx) == std::abs(dy))) {
      // a straight run of several cells (a fallback schedule keeps only its turns): the cells
      // along it, the one it left and the one it is heading for
      const int sx = (dx > 0) - (dx < 0);
      const int sy = (dy > 0) - (dy < 0);
      const Vec2 along = position - centreOf(behind);
      const double steps = (along.x() * sx + along.y() * sy) / (sx * sx + sy * sy);
      const int k = std::clamp(static_cast<int>(std::floor(steps)), 0, run - 1);
      behind = Cell{behind.x + k * sx, behind.y + k * sy};
      ahead = Cell{behind.x + sx, behind.y + sy};
      dx = sx;
      dy = sy;
    }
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
  return {anchor, heading};
}

std::vector<Vec2> OwnRobot::followPath(const GridPlan& plan, const Vec2& position, double time,
                                       const char* reason) {
  std::vector<Vec2> waypoints{position};
  for (Cell c : plan.path) waypoints.push_back(centreOf(c));
  follower_.setPath(waypoints);
  paths_.push_back({time, reason, plan.path, plan.cost, plan.expansions});
  if (mode_ != RobotMode::Arrived) mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
  return waypoints;
}

std::vector<Vec2> OwnRobot::remaining(const Vec2& position) const {
  // a deadlocked robot still wants its goal, and a later round may find it a way (space-time
  // planning, or waits once what blocked it has moved): that round weighs its path, not the
  // spot where it is parked, or it would see no conflict, release it and let it drive into
  // the robot it was parked for (strategy velocity did, rand31: 3 robot-robot contacts)
  const bool underway =
      mode_ == RobotMode::Moving || mode_ == RobotMode::Halted || mode_ == RobotMode::Deadlocked;
  return underway ? follower_.remainingFrom(position) : std::vector<Vec2>{position};
}

PathMessage OwnRobot::beginRound(const Vec2& position, double time) {
  PathMessage message;
  message.speed = spec_.speed;
  message.size = spec_.size;
  message.priority = spec_.priority;
  message.replanned = paths_.size() > 1;
  message.path = timedWaypoints(remaining(position), time, spec_.speed);
  if (strategy_ != CoordinationSpec::Strategy::VelocityOnly) {
    const auto [cell, heading] = spaceTimeAnchor(position);
    message.anchor = cell;
    message.heading = heading;
    message.movable = !stuckForGood() && !belief_[cell];
    if (message.movable) message.model = planner_->costToGo();
    message.repaired = repairedSinceRound_;
    message.onSchedule = onSchedule_;
  }
  // what a round that re-coordinates only what changed needs: what it will do, and whether
  // that changed
  message.schedule = scheduleFrom(position, time);
  // off its plan (held back by a contact, late round a corner): its group's timing is void
  const bool offPlan =
      !lastPlan_.points.empty() && (lastPlan_.at(time) - position).norm() > safetyMargin_;
  message.touched =
      repairedSinceRound_ || trappedSinceRound_ || offPlan || mode_ == RobotMode::Deadlocked;
  repairedNow_ = repairedSinceRound_;
  repairedSinceRound_ = false;
  trappedSinceRound_ = false;
  return message;
}

TimedPath OwnRobot::scheduleFrom(const Vec2& position, double time) const {
  TimedPath out;
  out.robot = id_;
  out.size = spec_.size;
  out.points.push_back({position, time});
  const std::vector<Vec2> points = remaining(position);
  // halts ahead: where (distance from `position`) and until when, or when and how long
  struct Halt {
    double s;      // for schedule holds: distance along the remaining path
    double from;   // for halt intervals: start time
    double until;  // end time
  };
  std::vector<Halt> halts;
  const double at = follower_.progress();
  if (onSchedule_) {
    for (std::size_t k = nextHold_; k < holds_.size(); ++k)
      if (holds_[k].until > time) halts.push_back({holds_[k].s - at, -1.0, holds_[k].until});
  } else {
    for (const auto& [from, to] : plannedHalts_)
      if (to > time) halts.push_back({-1.0, std::max(from, time), to});
  }
  double t = time;
  double s = 0.0;
  std::size_t h = 0;
  const auto halt = [&](double until) {
    if (until <= t) return;
    out.points.push_back({out.points.back().position, until});
    t = until;
  };
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1];
    const double length = (points[i] - a).norm();
    double done = 0.0;  // along this segment
    while (h < halts.size()) {
      // the next halt on this segment, by place (holds) or by time (intervals)
      double offset = halts[h].s >= 0.0 ? halts[h].s - s : (halts[h].from - t) * spec_.speed + done;
      if (offset > length + kLengthEpsilon) break;
      offset = std::max(offset, done);
      t += (offset - done) / spec_.speed;
      done = offset;
      out.points.push_back({a + (points[i] - a) * (length > 0 ? done / length : 0.0), t});
      halt(halts[h].until);
      ++h;
    }
    t += (length - done) / spec_.speed;
    s += length;
    out.points.push_back({points[i], t});
  }
  compress(out);
  return out;
}

std::pair<Cell, int> OwnRobot::spaceTimeAnchor(const Vec2& position) const {
  const Cell here = cellContaining(position);
  if ((centreOf(here) - position).norm() < 1e-6 || follower_.done() || mode_ == RobotMode::Arrived)
    return {here, GridGraph::kNoHeading};
  return anchor(position);
}

void OwnRobot::followSchedule(const TimedPath& schedule, const char* reason) {
  if (mode_ == RobotMode::Trapped) return;  // it stands inside an obstacle for good
  plannedHalts_.clear();
  holds_.clear();
  nextHold_ = 0;
  onSchedule_ = true;
  std::vector<Vec2> waypoints;
  double s = 0.0;
  for (std::size_t i = 0; i < schedule.points.size(); ++i) {
    const TimedPoint& p = schedule.points[i];
    if (waypoints.empty()) {
      waypoints.push_back(p.position);
    } else if ((p.position - waypoints.back()).norm() > 1e-12) {
      s += (p.position - waypoints.back()).norm();
      waypoints.push_back(p.position);
    } else if (i > 0) {
      // a halt here until p.time
      holds_.push_back({s, p.time});
      const double from = schedule.points[i - 1].time;
      if (!plannedHalts_.empty() && std::abs(plannedHalts_.back().second - from) < kTimeEpsilon)
        plannedHalts_.back().second = p.time;
      else
        plannedHalts_.push_back({from, p.time});
    }
  }
  const std::vector<Vec2> before = follower_.remainingFrom(waypoints.front());
  const bool changed = before != waypoints;
  follower_.setPath(waypoints);
  if (changed && waypoints.size() > 1) {
    PathRecord record;
    record.time = schedule.points.front().time;
    record.reason = reason;
    for (std::size_t i = 1; i < waypoints.size(); ++i)
      record.cells.push_back(cellContaining(waypoints[i]));
    record.cost = s;
    paths_.push_back(std::move(record));
  }
  if (mode_ == RobotMode::Arrived && !follower_.done()) mode_ = RobotMode::Moving;
}

void OwnRobot::followHalts(std::vector<std::pair<double, double>> halts) {
  plannedHalts_ = std::move(halts);
  onSchedule_ = false;
  holds_.clear();
}

void OwnRobot::park() {
  if (mode_ == RobotMode::Moving || mode_ == RobotMode::Halted) mode_ = RobotMode::Deadlocked;
}

void OwnRobot::unpark() {
  if (mode_ == RobotMode::Deadlocked) mode_ = follower_.done() ? doneMode() : RobotMode::Moving;
}

Vec2 OwnRobot::command(const Vec2& position, double time, double dt) {
  if (mode_ != RobotMode::Moving && mode_ != RobotMode::Halted) return Vec2::Zero();
  if (onSchedule_) {
    // halts of a schedule are tied to where they happen: it walks to the halt point, waits
    // there until the halt ends (a late robot does not wait)
    while (nextHold_ < holds_.size() && time + kTimeEpsilon >= holds_[nextHold_].until) ++nextHold_;
    const double stopAt =
        nextHold_ < holds_.size() ? holds_[nextHold_].s : std::numeric_limits<double>::infinity();
    if (follower_.progress() >= stopAt - kLengthEpsilon) {
      mode_ = RobotMode::Halted;
      return Vec2::Zero();
    }
    mode_ = RobotMode::Moving;
    return follower_.command(position, dt, false, stopAt);
  }
  for (const auto& [from, to] : plannedHalts_)
    if (time + kTimeEpsilon >= from && time + kTimeEpsilon < to) {
      mode_ = RobotMode::Halted;
      return Vec2::Zero();
    }
  mode_ = RobotMode::Moving;
  return follower_.command(position, dt, false);  // arrival: settle() after the physics step
}

void OwnRobot::settle(const Vec2& position) {
  atGoal_ = (position - centreOf(spec_.goal)).norm() <= kArrivalTolerance;
  if (mode_ == RobotMode::Moving && follower_.done() && atGoal_) mode_ = RobotMode::Arrived;
}

void OwnRobot::trap() {
  mode_ = RobotMode::Trapped;
  trappedSinceRound_ = true;
  follower_.setPath({});
  plannedHalts_.clear();
  holds_.clear();
  nextHold_ = 0;
  onSchedule_ = false;
}

}  // namespace fleet
