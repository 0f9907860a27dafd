#pragma once

// Small robot paths for coordination tests: random crossings and straight lines.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fleet/core/vec2.hpp"

namespace fleet::testing {

// a random 8-connected walk of `steps` moves from `start`, staying on an 8x8 grid
inline std::vector<Vec2> randomWalk(std::mt19937& rng, Vec2 start, int steps) {
  std::vector<Vec2> pts{start};
  std::uniform_int_distribution<int> dir(-1, 1);
  while (static_cast<int>(pts.size()) <= steps) {
    const Vec2 p = pts.back() + Vec2(dir(rng), dir(rng));
    if (p == pts.back() || p.x() < 0 || p.y() < 0 || p.x() > 7 || p.y() > 7) continue;
    pts.push_back(p);
  }
  return pts;
}

// a random path through `centre`: two walks glued at the centre
inline std::vector<Vec2> randomCrossingPath(std::mt19937& rng, Vec2 centre) {
  std::uniform_int_distribution<int> len(2, 4);
  std::vector<Vec2> head = randomWalk(rng, centre, len(rng));
  std::vector<Vec2> tail = randomWalk(rng, centre, len(rng));
  std::reverse(head.begin(), head.end());
  head.insert(head.end(), tail.begin() + 1, tail.end());
  return head;
}

/// Points every cell-length step (Chebyshev) along the straight segment a -> b, both ends
/// included.
inline std::vector<Vec2> straightLine(Vec2 a, Vec2 b) {
  std::vector<Vec2> pts;
  const int n = static_cast<int>(std::lround((b - a).cwiseAbs().maxCoeff()));
  for (int k = 0; k <= n; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / n));
  return pts;
}

}  // namespace fleet::testing
