#pragma once

// Polylines parametrised by the distance walked along them (shared by the velocity layer and
// coordination's tracks).

#include <cstddef>
#include <vector>

#include "fleet/core/vec2.hpp"

namespace fleet {

/// Copies `input` into `points` without consecutive exact duplicates and fills `cumulative`
/// with the distance from the first point to each point.
void buildArcLength(const std::vector<Vec2>& input, std::vector<Vec2>& points,
                    std::vector<double>& cumulative);

/// The point at distance s along (points, cumulative), clamped to the ends; (0, 0) when empty.
Vec2 pointAlong(const std::vector<Vec2>& points, const std::vector<double>& cumulative, double s);

/// Index of the first point whose distance is beyond s (points.size() when none is).
std::size_t firstPointBeyond(const std::vector<double>& cumulative, double s);

}  // namespace fleet
