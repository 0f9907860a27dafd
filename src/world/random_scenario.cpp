#include "fleet/world/random_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "fleet/world/color.hpp"

namespace fleet {
namespace {

// draws per robot before a distance request is given up as impossible
constexpr int kAttemptsPerRobot = 20000;

// a uniform index in [0, n) by rejection, the same on every standard library
std::size_t uniformIndex(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t bound = static_cast<std::uint64_t>(n);
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % bound;
  for (;;) {
    const std::uint64_t x = rng();
    if (x < limit) return static_cast<std::size_t>(x % bound);
  }
}

// the cells of the largest 4-connected free region, row-major
std::vector<Cell> largestRegion(const Grid<std::uint8_t>& free) {
  const int w = free.width();
  const int h = free.height();
  Grid<int> label(w, h, -1);
  std::vector<Cell> best;
  std::vector<Cell> stack;
  int next = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!free.at(x, y) || label.at(x, y) >= 0) continue;
      std::vector<Cell> region;
      stack.push_back({x, y});
      label.at(x, y) = next;
      while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        region.push_back(c);
        const Cell around[] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
        for (const Cell& n : around)
          if (free.contains(n) && free[n] && label[n] < 0) {
            label[n] = next;
            stack.push_back(n);
          }
      }
      ++next;
      if (region.size() > best.size()) best = std::move(region);
    }
  std::sort(best.begin(), best.end(),
            [](const Cell& a, const Cell& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return best;
}

}  // namespace

RandomScenarioResult drawRandomScenario(const Grid<std::uint8_t>& blocked,
                                        const std::vector<Cell>& avoid,
                                        const RandomScenarioRequest& request) {
  RandomScenarioResult out;
  Grid<std::uint8_t> free(blocked.width(), blocked.height(), 0);
  for (int y = 0; y < blocked.height(); ++y)
    for (int x = 0; x < blocked.width(); ++x) free.at(x, y) = blocked.at(x, y) == 0 ? 1 : 0;
  for (const Cell& c : avoid)
    if (free.contains(c)) free[c] = 0;
  const std::vector<Cell> region = largestRegion(free);
  const auto agents = static_cast<std::size_t>(std::max(request.agents, 0));
  if (region.size() < 2 * agents) {
    out.tooFewCells = true;
    out.problem = "the largest connected free region has " + std::to_string(region.size()) +
                  " cells; " + std::to_string(agents) + " robots need " +
                  std::to_string(2 * agents) + " distinct start and goal cells";
    return out;
  }
  std::mt19937_64 rng(request.seed);
  Grid<std::uint8_t> used(blocked.width(), blocked.height(), 0);
  for (std::size_t i = 0; i < agents; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerRobot && !placed; ++attempt) {
      const Cell start = region[uniformIndex(rng, region.size())];
      const Cell goal = region[uniformIndex(rng, region.size())];
      if (used[start] || used[goal] || start == goal) continue;
      const double dx = goal.x - start.x;
      const double dy = goal.y - start.y;
      if (std::sqrt(dx * dx + dy * dy) < request.minDistance) continue;
      used[start] = 1;
      used[goal] = 1;
      RobotSpec robot;
      robot.name = "r" + std::to_string(i);
      robot.color = defaultRobotColor(i);
      robot.start = start;
      robot.goal = goal;
      out.robots.push_back(std::move(robot));
      placed = true;
    }
    if (!placed) {
      out.robots.clear();
      std::ostringstream distance;
      distance << request.minDistance;
      out.problem = "no free goal at least " + distance.str() +
                    " cells from a free start was found for robot r" + std::to_string(i) + " in " +
                    std::to_string(kAttemptsPerRobot) + " draws; give a smaller min_distance";
      return out;
    }
  }
  return out;
}

}  // namespace fleet
