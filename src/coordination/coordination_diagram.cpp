#include "fleet/coordination/coordination_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fleet {

namespace {

constexpr int kMaxRobots = 8;

// Whether two robots moving along straight chords a0 -> a1 and b0 -> b1 (same start and end
// times) overlap at some instant: the Chebyshev distance of their relative position is convex
// and piecewise linear in t, so its minimum lies at an end or where a component or |x| - |y|
// changes sign; footprintsOverlap is asked at that instant (square footprints overlap by
// Chebyshev distance, whatever its margin convention).
bool sweptOverlap(const Vec2& a0, const Vec2& a1, double sizeA, const Vec2& b0, const Vec2& b1,
                  double sizeB, double margin) {
  const Vec2 r0 = a0 - b0;
  const Vec2 dr = (a1 - b1) - r0;
  const auto chebyshev = [&](double t) { return (r0 + t * dr).cwiseAbs().maxCoeff(); };
  double bestT = 0.0;
  double best = chebyshev(0.0);
  const auto tryT = [&](double num, double den) {
    if (den == 0.0) return;
    const double t = std::clamp(num / den, 0.0, 1.0);
    const double c = chebyshev(t);
    if (c < best) {
      best = c;
      bestT = t;
    }
  };
  tryT(1.0, 1.0);
  tryT(-r0.x(), dr.x());
  tryT(-r0.y(), dr.y());
  tryT(r0.y() - r0.x(), dr.x() - dr.y());
  tryT(-(r0.x() + r0.y()), dr.x() + dr.y());
  return footprintsOverlap(a0 + bestT * (a1 - a0), sizeA, b0 + bestT * (b1 - b0), sizeB, margin);
}

}  // namespace

CoordinationDiagram::CoordinationDiagram(std::vector<RobotTrack> tracks,
                                         const CoordinationSpec& weights, double dt)
    : tracks_(std::move(tracks)), weights_(weights), dt_(dt) {
  if (tracks_.size() > static_cast<std::size_t>(kMaxRobots)) {
    throw std::invalid_argument("coordination diagram: at most 8 robots, got " +
                                std::to_string(tracks_.size()));
  }
  if (!(dt_ > 0.0)) throw std::invalid_argument("coordination diagram: dt must be > 0");
  constexpr State kLimit = State{1} << 63;
  State place = 1;
  for (const RobotTrack& t : tracks_) {
    if (!(t.speed > 0.0)) throw std::invalid_argument("coordination diagram: speed must be > 0");
    const double length = t.length();
    const double step = t.speed * dt_;
    if (!(length / step < 1e9)) throw std::invalid_argument("coordination diagram: axis too long");
    // the small slack keeps L = n * step from getting an extra index through rounding
    const int end = length > 0.0 ? static_cast<int>(std::ceil(length / step - 1e-9)) : 0;
    ends_.push_back(end);
    radix_.push_back(place);
    const auto size = static_cast<State>(end) + 1;
    if (place > (kLimit - 1) / size) {
      throw std::invalid_argument("coordination diagram: too many states (>= 2^63)");
    }
    place *= size;
  }
  // tables of walked distance and position per index (after the size checks)
  for (int i = 0; i < dimensions(); ++i) {
    const RobotTrack& t = tracks_[i];
    const double length = t.length();
    const double step = t.speed * dt_;
    const int end = ends_[i];
    const auto size = static_cast<std::size_t>(end) + 1;
    std::vector<double> walked;
    std::vector<Vec2> places;
    walked.reserve(size);
    places.reserve(size);
    for (int k = 0; k <= end; ++k) {
      const double s = std::min(static_cast<double>(k) * step, length);
      walked.push_back(s);
      places.push_back(t.at(s));
    }
    walked_.push_back(std::move(walked));
    places_.push_back(std::move(places));
  }
  // pairwise collision tables: static overlap and overlap during each kind of move
  const int n = dimensions();
  pairTable_.resize(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      auto& table = pairTable_[static_cast<std::size_t>(i * n + j)];
      table.assign(places_[i].size() * places_[j].size(), 0);
      const double si = tracks_[i].size;
      const double sj = tracks_[j].size;
      const double m = weights_.safetyMargin;
      for (int ki = 0; ki <= ends_[i]; ++ki) {
        for (int kj = 0; kj <= ends_[j]; ++kj) {
          const Vec2& a = places_[i][ki];
          const Vec2& b = places_[j][kj];
          std::uint8_t bits = footprintsOverlap(a, si, b, sj, m) ? 1 : 0;
          const bool iCan = ki < ends_[i];
          const bool jCan = kj < ends_[j];
          if (iCan && sweptOverlap(a, places_[i][ki + 1], si, b, b, sj, m)) bits |= 2;
          if (jCan && sweptOverlap(a, a, si, b, places_[j][kj + 1], sj, m)) bits |= 4;
          if (iCan && jCan &&
              sweptOverlap(a, places_[i][ki + 1], si, b, places_[j][kj + 1], sj, m)) {
            bits |= 8;
          }
          table[static_cast<std::size_t>(ki) * places_[j].size() + kj] = bits;
        }
      }
    }
  }
}

CoordinationDiagram::State CoordinationDiagram::encode(const std::vector<int>& index) const {
  if (index.size() != tracks_.size()) {
    throw std::invalid_argument("coordination diagram: index tuple of the wrong size");
  }
  State s = 0;
  for (int i = 0; i < dimensions(); ++i) {
    if (index[i] < 0 || index[i] > ends_[i]) {
      throw std::invalid_argument("coordination diagram: index out of range");
    }
    s += static_cast<State>(index[i]) * radix_[i];
  }
  return s;
}

std::vector<int> CoordinationDiagram::decode(State s) const {
  std::vector<int> index(tracks_.size());
  for (int i = 0; i < dimensions(); ++i) index[i] = indexOf(s, i);
  return index;
}

CoordinationDiagram::State CoordinationDiagram::goal() const {
  State s = 0;
  for (int i = 0; i < dimensions(); ++i) s += static_cast<State>(ends_[i]) * radix_[i];
  return s;
}

Vec2 CoordinationDiagram::positionOf(State s, int i) const {
  return places_[i][indexOf(s, i)];
}

bool CoordinationDiagram::isCollision(State s) const {
  const int n = dimensions();
  int index[kMaxRobots];
  for (int i = 0; i < n; ++i) index[i] = indexOf(s, i);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const std::size_t cols = places_[j].size();
      if (pairTable(i, j)[static_cast<std::size_t>(index[i]) * cols + index[j]] & 1) return true;
    }
  }
  return false;
}

unsigned CoordinationDiagram::movableMask(State s, bool forward) const {
  unsigned mask = 0;
  for (int i = 0; i < dimensions(); ++i) {
    const int k = indexOf(s, i);
    if (forward ? k < ends_[i] : k > 0) mask |= 1u << i;
  }
  return mask;
}

CoordinationDiagram::State CoordinationDiagram::shifted(State x, unsigned mask,
                                                        bool forward) const {
  State delta = 0;
  for (int i = 0; i < dimensions(); ++i) {
    if (mask & (1u << i)) delta += radix_[i];
  }
  return forward ? x + delta : x - delta;
}

double CoordinationDiagram::focus(State robot, State x) const {
  const int n = dimensions();
  int from[kMaxRobots];
  int to[kMaxRobots];
  int most = 0;  // moves needed at least: the largest index difference
  double squared = 0.0;
  for (int i = 0; i < n; ++i) {
    from[i] = indexOf(robot, i);
    to[i] = indexOf(x, i);
    if (to[i] < from[i]) return kInfinity;  // progress never goes back
    most = std::max(most, to[i] - from[i]);
    const double ds = walked_[i][to[i]] - walked_[i][from[i]];
    squared += ds * ds;
  }
  double halted = 0.0;
  double givewayWeight = 0.0;
  for (int i = 0; i < n; ++i) {
    if (to[i] == ends_[i]) continue;  // may have arrived early and stopped counting
    const double forced = static_cast<double>(most - (to[i] - from[i]));
    halted += forced;
    givewayWeight += tracks_[i].priority * forced;
  }
  return weights_.distance * std::sqrt(squared) + weights_.idle * halted * dt_ +
         weights_.giveway * givewayWeight * dt_;
}

double CoordinationDiagram::moveCost(State x, State y, unsigned moved) const {
  if (isCollision(y)) return kInfinity;
  const int n = dimensions();
  // a move is blocked too when two robots meet during it (e.g. swapping cells): each robot
  // is taken along the chord between its two positions
  int index[kMaxRobots];
  for (int i = 0; i < n; ++i) index[i] = indexOf(x, i);
  for (int i = 0; i < n; ++i) {
    const bool mi = (moved >> i) & 1u;
    for (int j = i + 1; j < n; ++j) {
      const bool mj = (moved >> j) & 1u;
      if (!mi && !mj) continue;  // both still: y covers it
      const unsigned bit = mi && mj ? 8u : (mi ? 2u : 4u);
      const std::size_t cols = places_[j].size();
      if (pairTable(i, j)[static_cast<std::size_t>(index[i]) * cols + index[j]] & bit) {
        return kInfinity;
      }
    }
  }
  double squared = 0.0;  // ||Δs||² over the advancing robots
  double halted = 0.0;   // unfinished robots that wait this step
  double givewayWeight = 0.0;
  for (int i = 0; i < n; ++i) {
    const int k = index[i];
    if (moved & (1u << i)) {
      const double ds = walked_[i][k + 1] - walked_[i][k];
      squared += ds * ds;
    } else if (k < ends_[i]) {
      halted += 1.0;
      givewayWeight += tracks_[i].priority;
    }
  }
  double cost = 0.0;
  if (weights_.obstacle > 0.0) {
    // proximity penalty: some axis-neighbour of y is a collision state
    bool near = false;
    for (int i = 0; i < n && !near; ++i) {
      const int k = indexOf(y, i);
      if (k < ends_[i]) near = isCollision(y + radix_[i]);
      if (!near && k > 0) near = isCollision(y - radix_[i]);
    }
    if (near) cost += weights_.obstacle;
  }
  cost += weights_.distance * std::sqrt(squared);
  cost += weights_.idle * halted * dt_;
  cost += weights_.giveway * givewayWeight * dt_;
  return cost;
}

}  // namespace fleet
