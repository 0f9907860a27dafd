#include "fleet/coordination/schedule_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/move_cost.hpp"

namespace fleet {

std::vector<int> scheduleOf(int end, const std::vector<int>& haltedSteps) {
  std::vector<int> index{0};
  std::size_t nextHalt = 0;
  for (int step = 0; index.back() < end; ++step) {
    while (nextHalt < haltedSteps.size() && haltedSteps[nextHalt] < step) ++nextHalt;
    const bool halts = nextHalt < haltedSteps.size() && haltedSteps[nextHalt] == step;
    index.push_back(index.back() + (halts ? 0 : 1));
  }
  return index;
}

namespace {

// the group at one joint index tuple
struct JointState {
  const std::vector<RobotTrack>& tracks;
  const std::vector<TrackSamples>& samples;
  double margin;

  bool collides(const std::vector<int>& at) const {
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j)
        if (footprintsOverlap(samples[i].places[at[i]], tracks[i].size, samples[j].places[at[j]],
                              tracks[j].size, margin))
          return true;
    return false;
  }
  bool meetDuringMove(const std::vector<int>& x, const std::vector<int>& y) const {
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j) {
        if (x[i] == y[i] && x[j] == y[j]) continue;  // both still: y covers it
        if (sweptFootprintsOverlap(samples[i].places[x[i]], samples[i].places[y[i]], tracks[i].size,
                                   samples[j].places[x[j]], samples[j].places[y[j]], tracks[j].size,
                                   margin))
          return true;
      }
    return false;
  }
};

}  // namespace

double scheduleCost(const std::vector<RobotTrack>& tracks, const CoordinationSpec& weights,
                    double dt, const std::vector<std::vector<int>>& haltedSteps) {
  const std::size_t n = tracks.size();
  std::vector<TrackSamples> samples;
  std::vector<std::vector<int>> schedules;
  std::size_t steps = 0;
  for (std::size_t i = 0; i < n; ++i) {
    samples.push_back(sampleTrack(tracks[i], dt));
    schedules.push_back(scheduleOf(samples[i].end(), haltedSteps[i]));
    steps = std::max(steps, schedules[i].size() - 1);
  }
  const JointState joint{tracks, samples, weights.safetyMargin};
  const auto at = [&](std::size_t step) {
    std::vector<int> index(n);
    for (std::size_t i = 0; i < n; ++i)
      index[i] = schedules[i][std::min(step, schedules[i].size() - 1)];
    return index;
  };
  // summed from the goal end, in the order profileCost (and D*) accumulates
  double total = 0.0;
  for (std::size_t m = steps; m-- > 0;) {
    const std::vector<int> x = at(m);
    const std::vector<int> y = at(m + 1);
    if (joint.collides(y) || joint.meetDuringMove(x, y)) return CoordinationDiagram::kInfinity;
    MoveTerms move;
    for (std::size_t i = 0; i < n; ++i) {
      if (y[i] != x[i]) {
        const double ds = samples[i].walked[y[i]] - samples[i].walked[x[i]];
        move.squaredWalk += ds * ds;
      } else if (x[i] < samples[i].end()) {
        move.halted += 1.0;
        move.givewayWeight += tracks[i].priority;
      }
    }
    if (weights.obstacle > 0.0) {
      // proximity penalty: some axis-neighbour of y is a collision state
      std::vector<int> neighbour = y;
      for (std::size_t i = 0; i < n && !move.nearCollision; ++i) {
        for (const int d : {1, -1}) {
          neighbour[i] = y[i] + d;
          if (neighbour[i] >= 0 && neighbour[i] <= samples[i].end() && joint.collides(neighbour))
            move.nearCollision = true;
        }
        neighbour[i] = y[i];
      }
    }
    const double cost = moveCost(weights, dt, move);
    total = total + cost;
  }
  return total;
}

}  // namespace fleet
