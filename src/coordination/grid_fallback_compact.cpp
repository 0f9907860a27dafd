// Post-processing of the fallback's configuration sequence: moves are pulled earlier through
// the robot's own waits when that keeps both affected steps valid (a local check of every
// relation the robot takes part in), then idle steps are dropped. The whole sequence is
// re-checked transition by transition afterwards.

#include <algorithm>
#include <array>
#include <cstddef>

#include "coordination/grid_fallback_search.hpp"

namespace fleet::fallback {
namespace {

// direction (0..3) of the move a -> b, -1 for a stay or a non-neighbour
int dirOf(const StepModel& model, int a, int b) {
  if (a == b) return -1;
  for (int d = 0; d < kMoves; ++d)
    if (model.neighbour(a, d) == b) return d;
  return -1;
}

// every relation robot i takes part in during the step from (q0, at0) to (q1, at1), where
// at = cell -> robot at that time
bool robotOk(const StepModel& model, const std::vector<int>& q0, const std::vector<int>& q1,
             const std::vector<int>& at0, const std::vector<int>& at1, int i) {
  const int a = q0[i];
  const int b = q1[i];
  if (at1[b] != i) return false;  // vertex
  const int d = dirOf(model, a, b);
  if (a != b && d < 0) return false;  // not a 4-connected move
  if (a != b) {                       // i enters the cell of j: j leaves straight ahead
    const int j = at0[b];
    if (j >= 0 && j != i && (dirOf(model, q0[j], q1[j]) != d || !model.followOk(i, j)))
      return false;
  }
  const int k = at1[a];  // k enters the cell i leaves: i leaves straight ahead of k
  if (k >= 0 && k != i && (dirOf(model, q0[k], q1[k]) != d || d < 0 || !model.followOk(k, i)))
    return false;
  return true;
}

}  // namespace

std::size_t compactSteps(const StepModel& model, std::vector<std::vector<int>>& configs,
                         int passes) {
  if (configs.size() < 3) return 0;
  const std::vector<std::vector<int>> original = configs;
  const std::size_t n = configs.front().size();
  const std::size_t cells = static_cast<std::size_t>(model.cells());
  std::array<std::vector<int>, 3> at;  // occupancy at s, s + 1, s + 2
  for (auto& a : at) a.assign(cells, -1);
  const auto fill = [&](std::vector<int>& occ, const std::vector<int>& q) {
    for (std::size_t i = 0; i < n; ++i) occ[q[i]] = static_cast<int>(i);
  };
  const auto clear = [&](std::vector<int>& occ, const std::vector<int>& q) {
    for (std::size_t i = 0; i < n; ++i) occ[q[i]] = -1;
  };
  std::size_t shifted = 0;
  for (int pass = 0; pass < passes; ++pass) {
    std::size_t changed = 0;
    const std::size_t steps = configs.size() - 1;
    fill(at[0], configs[0]);
    fill(at[1], configs[1]);
    fill(at[2], configs[2]);
    for (std::size_t s = 0; s + 1 < steps; ++s) {
      std::vector<int>& q0 = configs[s];
      std::vector<int>& q1 = configs[s + 1];
      std::vector<int>& q2 = configs[s + 2];
      for (std::size_t i = 0; i < n; ++i) {
        if (q0[i] != q1[i] || q1[i] == q2[i]) continue;  // waits in step s, moves in s + 1
        const int p = q1[i];
        const int r = q2[i];
        if (at[1][r] >= 0) continue;  // someone is still there at s + 1
        q1[i] = r;
        at[1][p] = -1;
        at[1][r] = static_cast<int>(i);
        const int me = static_cast<int>(i);
        if (robotOk(model, q0, q1, at[0], at[1], me) && robotOk(model, q1, q2, at[1], at[2], me)) {
          ++changed;
          continue;
        }
        q1[i] = p;  // undo
        at[1][r] = -1;
        at[1][p] = me;
      }
      // slide the window: s + 1, s + 2, s + 3
      clear(at[0], q0);
      std::rotate(at.begin(), at.begin() + 1, at.end());
      if (s + 3 < configs.size()) fill(at[2], configs[s + 3]);
    }
    for (auto& a : at) std::fill(a.begin(), a.end(), -1);
    // drop steps where nobody moves
    std::vector<std::vector<int>> kept{configs.front()};
    for (std::size_t s = 1; s < configs.size(); ++s)
      if (configs[s] != kept.back()) kept.push_back(std::move(configs[s]));
    configs = std::move(kept);
    shifted += changed;
    if (changed == 0 || configs.size() < 3) break;
  }
  std::vector<int> scratch;
  for (std::size_t s = 0; s + 1 < configs.size(); ++s)
    if (!validTransition(model, configs[s].data(), configs[s + 1].data(), n, scratch)) {
      configs = original;
      return 0;
    }
  return shifted;
}

}  // namespace fleet::fallback
