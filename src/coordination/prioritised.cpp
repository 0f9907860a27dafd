#include "fleet/coordination/prioritised.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

#include "fleet/coordination/move_cost.hpp"
#include "fleet/coordination/optimal_walk.hpp"
#include "fleet/coordination/schedule_cost.hpp"
#include "fleet/coordination/timed_path.hpp"
#include "fleet/planning/dstar.hpp"

namespace fleet {
namespace {

// A robot planned earlier: where it is at every step of its fixed schedule.
struct FixedRobot {
  std::size_t track = 0;   // index into the group's tracks
  std::vector<int> index;  // its index at steps 0..arrival (then it stays parked)
};

// The box around everything a track's footprint (grown by half the margin) can cover.
PathBox reachOf(const RobotTrack& t, double margin) {
  const double grow = 0.5 * t.size + 0.5 * margin;
  PathBox b{t.points.front(), t.points.front()};
  for (const Vec2& p : t.points) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  b.lo -= Vec2(grow, grow);
  b.hi += Vec2(grow, grow);
  return b;
}

// The two-dimensional diagram of one robot against fixed schedules: state (t, a) = robot at
// index a after t steps. A move takes one step: halt (t + 1, a) or advance (t + 1, a + 1).
// At the horizon H (every fixed robot parked) time stops counting and only advances remain;
// the goal is (H, end). A graph for DStar with a dense store and a focussing heuristic.
class TimeDiagram {
 public:
  using State = std::uint32_t;

  TimeDiagram(const RobotTrack& track, const TrackSamples& samples,
              std::vector<std::pair<const RobotTrack*, const TrackSamples*>> others,
              std::vector<const std::vector<int>*> schedules, const CoordinationSpec& weights,
              double dt)
      : track_(track),
        samples_(samples),
        others_(std::move(others)),
        schedules_(std::move(schedules)),
        weights_(weights),
        dt_(dt),
        end_(samples.end()) {
    int parked = 0;
    for (const auto* s : schedules_) parked = std::max(parked, static_cast<int>(s->size()) - 1);
    horizon_ = parked + end_;
    MoveTerms halt;  // what one halt costs away from collisions
    halt.halted = 1.0;
    halt.givewayWeight = track_.priority;
    haltCost_ = fleet::moveCost(weights_, dt_, halt);
    indexNearOthers();
  }

  std::size_t stateCount() const {
    return static_cast<std::size_t>(horizon_ + 1) * static_cast<std::size_t>(end_ + 1);
  }
  State encode(int t, int a) const {
    return static_cast<State>(t) * static_cast<State>(end_ + 1) + static_cast<State>(a);
  }
  int timeOf(State s) const { return static_cast<int>(s / static_cast<State>(end_ + 1)); }
  int indexOf(State s) const { return static_cast<int>(s % static_cast<State>(end_ + 1)); }
  State goal() const { return encode(horizon_, end_); }
  int end() const { return end_; }

  template <class F>
  void forEachSuccessor(State x, F&& f) const {
    const int t = timeOf(x);
    const int a = indexOf(x);
    if (t < horizon_) f(encode(t + 1, a), moveCost(t, a, t + 1, a));
    if (a < end_) {
      const int t2 = std::min(t + 1, horizon_);
      f(encode(t2, a + 1), moveCost(t, a, t2, a + 1));
    }
  }
  template <class F>
  void forEachPredecessor(State x, F&& f) const {
    const int t = timeOf(x);
    const int a = indexOf(x);
    if (t > 0) f(encode(t - 1, a), moveCost(t - 1, a, t, a));
    if (t > 0 && a > 0) f(encode(t - 1, a - 1), moveCost(t - 1, a - 1, t, a));
    if (t == horizon_ && a > 0) f(encode(t, a - 1), moveCost(t, a - 1, t, a));
  }

  // Focussed D*'s heuristic: the walked distance plus the halts the step counts force
  double focus(State robot, State x) const {
    const int t0 = timeOf(robot);
    const int a0 = indexOf(robot);
    const int t = timeOf(x);
    const int a = indexOf(x);
    if (t < t0 || a < a0 || (t < horizon_ && a - a0 > t - t0)) {
      return CoordinationDiagram::kInfinity;
    }
    const int halts = a < end_ ? std::max(0, (t - t0) - (a - a0)) : 0;
    return weights_.distance * (samples_.walked[a] - samples_.walked[a0]) + haltCost_ * halts;
  }

 private:
  // where fixed robot k is after step t
  const Vec2& otherAt(std::size_t k, int t) const {
    const std::vector<int>& s = *schedules_[k];
    return others_[k]
        .second->places[s[std::min<std::size_t>(static_cast<std::size_t>(t), s.size() - 1)]];
  }
  // the fixed robots that can come near index a in the step from t (nearOthers_), as a range
  // of encoded (a, k) entries
  std::pair<const std::uint64_t*, const std::uint64_t*> near(int t, int a) const {
    const std::vector<std::uint64_t>& list = nearOthers_[static_cast<std::size_t>(t)];
    const auto key = static_cast<std::uint64_t>(a) << 32;
    const auto lo = std::lower_bound(list.begin(), list.end(), key);
    const auto hi = std::lower_bound(lo, list.end(), key + (std::uint64_t{1} << 32));
    return {list.data() + (lo - list.begin()), list.data() + (hi - list.begin())};
  }
  static std::size_t otherOf(std::uint64_t entry) {
    return static_cast<std::size_t>(entry & 0xffffffffu);
  }
  bool collides(int t, int a, const std::uint64_t* lo, const std::uint64_t* hi) const {
    const Vec2& p = samples_.places[a];
    for (const std::uint64_t* e = lo; e != hi; ++e) {
      const std::size_t k = otherOf(*e);
      if (footprintsOverlap(p, track_.size, otherAt(k, t), others_[k].first->size,
                            weights_.safetyMargin))
        return true;
    }
    return false;
  }
  double moveCost(int t, int a, int t2, int a2) const {
    // only the fixed robots near index a in this step can be met (indexNearOthers)
    const auto [lo, hi] = near(t, a);
    if (collides(t2, a2, lo, hi)) return CoordinationDiagram::kInfinity;
    for (const std::uint64_t* e = lo; e != hi; ++e) {
      const std::size_t k = otherOf(*e);
      if (sweptFootprintsOverlap(samples_.places[a], samples_.places[a2], track_.size,
                                 otherAt(k, t), otherAt(k, t2), others_[k].first->size,
                                 weights_.safetyMargin))
        return CoordinationDiagram::kInfinity;
    }
    MoveTerms move;
    move.nearCollision = weights_.obstacle > 0.0 && ((a2 < end_ && collides(t2, a2 + 1, lo, hi)) ||
                                                     (a2 > 0 && collides(t2, a2 - 1, lo, hi)));
    if (a2 != a) {
      const double ds = samples_.walked[a2] - samples_.walked[a];
      move.squaredWalk = ds * ds;
    } else if (a < end_) {
      move.halted = 1.0;
      move.givewayWeight = track_.priority;
    }
    return fleet::moveCost(weights_, dt_, move);
  }

  const RobotTrack& track_;
  const TrackSamples& samples_;
  std::vector<std::pair<const RobotTrack*, const TrackSamples*>> others_;
  std::vector<const std::vector<int>*> schedules_;
  CoordinationSpec weights_;
  double dt_;
  int end_;
  int horizon_ = 0;
  double haltCost_ = 0.0;
  // per step t: (a << 32 | k), ascending, for every index a and fixed robot k such that k's
  // position in the step from t to t + 1 comes within reach of index a (see indexNearOthers)
  std::vector<std::vector<std::uint64_t>> nearOthers_;

  // A move from (t, a) only asks about the fixed robots' positions at t and t + 1 against the
  // robot's places a - 1 .. a + 2 (the move's sweep, and the neighbours the obstacle term looks
  // at); a fixed robot whose box over that step is farther than the footprints' reach plus two
  // index steps from place a can answer none of them with an overlap. Indexing them once
  // makes a move cost what is near it, not what is fixed (the answers are the same).
  void indexNearOthers() {
    nearOthers_.assign(static_cast<std::size_t>(horizon_) + 1, {});
    const std::vector<Vec2>& places = samples_.places;
    double maxStep = 0.0;
    for (std::size_t a = 1; a < places.size(); ++a)
      maxStep = std::max(maxStep, (places[a] - places[a - 1]).cwiseAbs().maxCoeff());
    // a bucket grid over the robot's places
    constexpr double kBucket = 2.0;
    Vec2 lo = places.front();
    Vec2 hi = places.front();
    for (const Vec2& p : places) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const int nx = static_cast<int>(std::floor((hi.x() - lo.x()) / kBucket)) + 1;
    const int ny = static_cast<int>(std::floor((hi.y() - lo.y()) / kBucket)) + 1;
    std::vector<std::vector<int>> buckets(static_cast<std::size_t>(nx) *
                                          static_cast<std::size_t>(ny));
    const auto bucketOf = [&](double v, double origin, int n) {
      return std::clamp(static_cast<int>(std::floor((v - origin) / kBucket)), 0, n - 1);
    };
    for (std::size_t a = 0; a < places.size(); ++a)
      buckets[static_cast<std::size_t>(bucketOf(places[a].y(), lo.y(), ny)) *
                  static_cast<std::size_t>(nx) +
              static_cast<std::size_t>(bucketOf(places[a].x(), lo.x(), nx))]
          .push_back(static_cast<int>(a));
    std::vector<int> found;
    for (std::size_t k = 0; k < others_.size(); ++k) {
      const double reach = 0.5 * (track_.size + others_[k].first->size) + weights_.safetyMargin +
                           3.0 * maxStep + 1e-6;
      Vec2 lastLo(1.0, 1.0);
      Vec2 lastHi(-1.0, -1.0);  // an empty box: nothing cached yet
      for (int t = 0; t <= horizon_; ++t) {
        const Vec2& q0 = otherAt(k, t);
        const Vec2& q1 = otherAt(k, t + 1);
        const Vec2 boxLo = q0.cwiseMin(q1) - Vec2(reach, reach);
        const Vec2 boxHi = q0.cwiseMax(q1) + Vec2(reach, reach);
        if (boxLo != lastLo || boxHi != lastHi) {
          lastLo = boxLo;
          lastHi = boxHi;
          found.clear();
          if (boxHi.x() >= lo.x() && boxLo.x() <= hi.x() && boxHi.y() >= lo.y() &&
              boxLo.y() <= hi.y()) {
            const int x0 = bucketOf(boxLo.x(), lo.x(), nx);
            const int x1 = bucketOf(boxHi.x(), lo.x(), nx);
            const int y0 = bucketOf(boxLo.y(), lo.y(), ny);
            const int y1 = bucketOf(boxHi.y(), lo.y(), ny);
            for (int y = y0; y <= y1; ++y)
              for (int x = x0; x <= x1; ++x)
                for (int a : buckets[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx) +
                                     static_cast<std::size_t>(x)]) {
                  const Vec2& p = places[static_cast<std::size_t>(a)];
                  if (p.x() >= boxLo.x() && p.x() <= boxHi.x() && p.y() >= boxLo.y() &&
                      p.y() <= boxHi.y())
                    found.push_back(a);
                }
          }
        }
        std::vector<std::uint64_t>& list = nearOthers_[static_cast<std::size_t>(t)];
        for (int a : found) list.push_back(static_cast<std::uint64_t>(a) << 32 | k);
      }
    }
    for (std::vector<std::uint64_t>& list : nearOthers_) std::sort(list.begin(), list.end());
  }
};

// states in one robot's diagram beyond which the fallback gives up (a dense store)
constexpr std::size_t kMaxTimeDiagramStates = std::size_t{1} << 26;

// The robot's halted steps against the fixed ones, or nothing when no schedule exists.
std::optional<std::vector<int>> planOne(const TimeDiagram& diagram) {
  if (diagram.stateCount() > kMaxTimeDiagramStates) return std::nullopt;
  DStar<TimeDiagram, DenseStore<TimeDiagram::State>> dstar(diagram, diagram.stateCount());
  const TimeDiagram::State goals[] = {diagram.goal()};
  dstar.reset(goals);
  const TimeDiagram::State start = 0;
  if (dstar.computePath(start) != PlanStatus::Found) return std::nullopt;
  // close every state on an optimal path, then walk them advancing whenever that is as cheap
  // as halting: the robot halts as late as possible, as in the exact search
  closeOptimalPlateau(dstar, start);
  std::vector<int> halted;
  TimeDiagram::State x = start;
  for (int step = 0; x != diagram.goal(); ++step) {
    const TimeDiagram::State next = optimalSuccessor(diagram, dstar, x, [&](TimeDiagram::State y) {
      return diagram.indexOf(y) != diagram.indexOf(x);  // an advance ranks above a halt
    });
    if (next == decltype(dstar)::kNone) return std::nullopt;
    if (diagram.indexOf(next) == diagram.indexOf(x) && diagram.indexOf(x) < diagram.end()) {
      halted.push_back(step);
    }
    x = next;
  }
  return halted;
}

}  // namespace

VelocityProfile planPrioritisedProfile(const std::vector<RobotTrack>& tracks,
                                       const CoordinationSpec& weights, double dt) {
  const std::size_t n = tracks.size();
  std::vector<TrackSamples> samples;
  std::vector<PathBox> reach;
  for (const RobotTrack& t : tracks) {
    samples.push_back(sampleTrack(t, dt));
    reach.push_back(reachOf(t, weights.safetyMargin));
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (tracks[a].priority != tracks[b].priority) return tracks[a].priority > tracks[b].priority;
    return tracks[a].robot < tracks[b].robot;
  });
  VelocityProfile profile;
  std::set<std::size_t> promoted;  // robots already moved to the front once
  for (;;) {
    std::vector<FixedRobot> fixed;
    std::vector<std::vector<int>> halted(n);
    std::optional<std::size_t> failed;
    for (std::size_t r : order) {
      // only robots whose reach overlaps this one's can ever meet it
      std::vector<std::pair<const RobotTrack*, const TrackSamples*>> others;
      std::vector<const std::vector<int>*> schedules;
      for (const FixedRobot& f : fixed) {
        if (!reach[r].meets(reach[f.track])) continue;
        others.emplace_back(&tracks[f.track], &samples[f.track]);
        schedules.push_back(&f.index);
      }
      const TimeDiagram diagram(tracks[r], samples[r], others, schedules, weights, dt);
      std::optional<std::vector<int>> own = planOne(diagram);
      if (!own) {
        failed = r;
        break;
      }
      halted[r] = *own;
      fixed.push_back({r, scheduleOf(samples[r].end(), *own)});
    }
    if (!failed) {
      profile.haltedSteps = std::move(halted);
      profile.performanceIndex = scheduleCost(tracks, weights, dt, profile.haltedSteps);
      profile.found = !std::isinf(profile.performanceIndex);
      return profile;
    }
    if (!promoted.insert(*failed).second) break;  // it failed at the front too
    order.erase(std::find(order.begin(), order.end(), *failed));
    order.insert(order.begin(), *failed);
  }
  profile.haltedSteps.assign(n, {});
  return profile;
}

}  // namespace fleet
