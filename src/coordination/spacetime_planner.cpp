#include "fleet/coordination/spacetime_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>
#include <vector>

#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

constexpr double kSameCost = 1e-9;  // path costs treated as equal

// A search node: a graph state inside one safe interval of its cell, reached at time t.
struct Node {
  GridGraph::State state = 0;
  int interval = 0;     // index into the cell's safe intervals
  double t = 0.0;       // arrival
  double g = 0.0;       // cost so far
  double depart = 0.0;  // when it left the parent (or the start point)
  int parent = -1;      // -1: reached straight from the start point
};

struct OpenEntry {
  double f;
  double g;
  int node;
};

struct Later {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;  // deeper first
    return a.node > b.node;
  }
};

// Safe intervals [lo, hi) after `from` for a robot standing at a point.
std::vector<TimeInterval> safeIntervals(const std::vector<TimeInterval>& unsafe, double from) {
  std::vector<TimeInterval> safe;
  double cur = from;
  for (const TimeInterval& u : unsafe) {
    if (u.hi <= cur) continue;
    if (u.lo > cur + kTimeEpsilon) safe.push_back({cur, u.lo});
    cur = std::max(cur, u.hi);
    if (cur == kNever) break;
  }
  if (cur < kNever) safe.push_back({cur, kNever});
  return safe;
}

// The earliest tau in [lo, hi) outside every (open) interval of `unsafe`; +inf if none.
double earliestOutside(const std::vector<TimeInterval>& unsafe, double lo, double hi) {
  double tau = lo;
  for (const TimeInterval& u : unsafe) {
    if (u.hi <= tau) continue;
    if (u.lo >= tau) break;
    tau = u.hi;
  }
  return tau < hi ? tau : kNever;
}

class Search {
 public:
  Search(const SpaceTimeQuery& q, const ReservationTable& table)
      : q_(q), graph_(q.model->graph), table_(table) {}

  SpaceTimePlan run() {
    SpaceTimePlan plan;
    plan.path.robot = q_.robot;
    plan.path.size = q_.size;
    const Cell goal = q_.model->goal;
    if (!graph_.contains(q_.anchor) || graph_.isBlocked(q_.anchor)) return plan;
    seed();
    while (!open_.empty()) {
      const OpenEntry e = open_.top();
      open_.pop();
      const Node n = nodes_[static_cast<std::size_t>(e.node)];
      const std::uint64_t key = keyOf(n.state, n.interval);
      if (closed_.count(key) != 0) continue;
      closed_.emplace(key, e.node);
      if (plan.expansions++ >= q_.maxExpansions) {
        plan.limitReached = true;
        return plan;
      }
      const Cell cell = graph_.cellOf(n.state);
      if (cell == goal && intervals(cell)[static_cast<std::size_t>(n.interval)].hi == kNever) {
        plan.found = true;
        plan.cost = n.g;
        plan.path.points = reconstruct(e.node);
        return plan;
      }
      expand(e.node);
    }
    return plan;
  }

 private:
  static std::uint64_t keyOf(GridGraph::State s, int interval) {
    return (static_cast<std::uint64_t>(s) << 24) | static_cast<std::uint64_t>(interval);
  }

  const std::vector<TimeInterval>& intervals(Cell c) {
    const int index = c.y * graph_.width() + c.x;
    auto it = safe_.find(index);
    if (it == safe_.end())
      it = safe_
               .emplace(index,
                        safeIntervals(table_.unsafeStanding(centreOf(c), q_.size), q_.startTime))
               .first;
    return it->second;
  }

  void push(const Node& n) {
    const std::uint64_t key = keyOf(n.state, n.interval);
    if (closed_.count(key) != 0) return;
    const auto best = bestG_.find(key);
    if (best != bestG_.end() && best->second <= n.g + kSameCost) return;
    bestG_[key] = n.g;
    const double h = q_.model->at(n.state);
    if (h == kNever) return;
    nodes_.push_back(n);
    open_.push({n.g + h, n.g, static_cast<int>(nodes_.size()) - 1});
  }

  // from the start point: straight to the anchor (after halting where it is, if it must)
  void seed() {
    const Vec2 anchor = centreOf(q_.anchor);
    const GridGraph::State s = graph_.stateOf(q_.anchor, q_.heading);
    const auto& safe = intervals(q_.anchor);
    const double distance = (anchor - q_.position).norm();
    if (distance < kLengthEpsilon) {
      for (std::size_t j = 0; j < safe.size(); ++j)
        if (safe[j].lo <= q_.startTime + kTimeEpsilon && q_.startTime < safe[j].hi)
          push({s, static_cast<int>(j), q_.startTime, 0.0, q_.startTime, -1});
      return;
    }
    // standing at the start point is safe until `until`
    double until = kNever;
    for (const TimeInterval& u : table_.unsafeStanding(q_.position, q_.size)) {
      if (u.hi <= q_.startTime) continue;
      if (u.lo <= q_.startTime) return;  // not even safe now
      until = u.lo;
      break;
    }
    const double duration = distance / q_.speed;
    const auto unsafe = table_.unsafeDepartures(q_.position, anchor, duration, q_.size);
    for (std::size_t j = 0; j < safe.size(); ++j) {
      const double lo = std::max(q_.startTime, safe[j].lo - duration);
      const double hi = std::min(until, safe[j].hi - duration);
      if (!(lo < hi)) continue;
      const double tau = earliestOutside(unsafe, lo, hi);
      if (tau == kNever) continue;
      const double g = distance * graph_.weights().distance + q_.waitCost * (tau - q_.startTime);
      push({s, static_cast<int>(j), tau + duration, g, tau, -1});
    }
  }

  void expand(int index) {
    const Node n = nodes_[static_cast<std::size_t>(index)];
    const Cell a = graph_.cellOf(n.state);
    const double leaveBy = intervals(a)[static_cast<std::size_t>(n.interval)].hi;
    graph_.forEachSuccessor(n.state, [&](GridGraph::State y, double cost) {
      if (cost == kNever) return;
      const Cell b = graph_.cellOf(y);
      const double length = (a.x != b.x && a.y != b.y) ? std::sqrt(2.0) : 1.0;
      const double duration = length / q_.speed;
      const auto& safe = intervals(b);
      for (std::size_t j = 0; j < safe.size(); ++j) {
        const double lo = std::max(n.t, safe[j].lo - duration);
        const double hi = std::min(leaveBy, safe[j].hi - duration);
        if (!(lo < hi)) continue;
        const double tau =
            table_.earliestDeparture(centreOf(a), centreOf(b), duration, q_.size, lo, hi);
        if (tau == kNever) continue;
        push({y, static_cast<int>(j), tau + duration, n.g + cost + q_.waitCost * (tau - n.t), tau,
              index});
      }
    });
  }

  std::vector<TimedPoint> reconstruct(int index) const {
    std::vector<int> chain;
    for (int i = index; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    std::vector<TimedPoint> points{{q_.position, q_.startTime}};
    const auto add = [&points](const Vec2& p, double t) {
      const TimedPoint& last = points.back();
      if ((last.position - p).norm() < kLengthEpsilon && std::abs(last.time - t) < kTimeEpsilon)
        return;
      points.push_back({p, t});
    };
    for (const int i : chain) {
      const Node& n = nodes_[static_cast<std::size_t>(i)];
      add(points.back().position, n.depart);  // a halt where it stands, if it must wait
      add(centreOf(graph_.cellOf(n.state)), n.t);
    }
    return points;
  }

  const SpaceTimeQuery& q_;
  const GridGraph& graph_;
  const ReservationTable& table_;
  std::vector<Node> nodes_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, Later> open_;
  std::unordered_map<std::uint64_t, int> closed_;
  std::unordered_map<std::uint64_t, double> bestG_;
  std::unordered_map<int, std::vector<TimeInterval>> safe_;
};

}  // namespace

SpaceTimePlan planSpaceTime(const SpaceTimeQuery& query, const ReservationTable& table) {
  return Search(query, table).run();
}

}  // namespace fleet
