#include "fleet/coordination/coordination_diagram.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "fleet/coordination/move_cost.hpp"

namespace fleet {

namespace {

constexpr int kMaxRobots = 8;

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
    const int end = stepsToArrive(t, dt_);
    ends_.push_back(end);
    radix_.push_back(place);
    const auto size = static_cast<State>(end) + 1;
    if (place > (kLimit - 1) / size) {
      throw std::invalid_argument("coordination diagram: too many states (>= 2^63)");
    }
    place *= size;
  }
  // tables of walked distance and position per index (after the size checks)
  for (const RobotTrack& t : tracks_) {
    TrackSamples samples = sampleTrack(t, dt_);
    walked_.push_back(std::move(samples.walked));
    places_.push_back(std::move(samples.places));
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
          if (iCan && sweptFootprintsOverlap(a, places_[i][ki + 1], si, b, b, sj, m)) bits |= 2;
          if (jCan && sweptFootprintsOverlap(a, a, si, b, places_[j][kj + 1], sj, m)) bits |= 4;
          if (iCan && jCan &&
              sweptFootprintsOverlap(a, places_[i][ki + 1], si, b, places_[j][kj + 1], sj, m)) {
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
  MoveTerms move;
  for (int i = 0; i < n; ++i) {
    const int k = index[i];
    if (moved & (1u << i)) {
      const double ds = walked_[i][k + 1] - walked_[i][k];
      move.squaredWalk += ds * ds;  // ||Δs||² over the advancing robots
    } else if (k < ends_[i]) {
      move.halted += 1.0;  // an unfinished robot that waits this step
      move.givewayWeight += tracks_[i].priority;
    }
  }
  if (weights_.obstacle > 0.0) {
    // proximity penalty: some axis-neighbour of y is a collision state
    for (int i = 0; i < n && !move.nearCollision; ++i) {
      const int k = indexOf(y, i);
      if (k < ends_[i]) move.nearCollision = isCollision(y + radix_[i]);
      if (!move.nearCollision && k > 0) move.nearCollision = isCollision(y - radix_[i]);
    }
  }
  return fleet::moveCost(weights_, dt_, move);
}

}  // namespace fleet
