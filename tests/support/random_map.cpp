#include <random>

#include "support/reference_dijkstra.hpp"

namespace fleet::testing {

Grid<std::uint8_t> randomMap(int width, int height, double density, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Grid<std::uint8_t> g(width, height, 0);
  for (std::size_t i = 0; i < g.size(); ++i)
    g[i] = static_cast<double>(rng()) / 4294967296.0 < density ? 1 : 0;
  return g;
}

}  // namespace fleet::testing
