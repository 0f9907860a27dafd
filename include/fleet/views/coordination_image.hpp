#pragma once

// The coordination of a run as the report's figure 5, one picture per coordination round
// that has a diagram.

#include <string>
#include <vector>

#include "fleet/sim/simulation.hpp"
#include "fleet/views/diagram_plot.hpp"

namespace fleet {

/// One plot per pair of robots of every group of `round` that has a coordination diagram
/// (x: the higher id's time along its own path in seconds, y: the lower id's, as the report
/// puts Stella across and Jay up; the distance in cells as the secondary scale on the top and
/// right edges), with the adopted profile; in groups of more than four robots only the pairs
/// that would collide if nobody waited; at most 16 plots. Empty when no group has a diagram.
std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, const CoordinationRound& round,
                                           int raster = 160);

/// The round coordination.png shows: the one that planned the earliest halt that was carried
/// out (it began before a later round re-planned its robot) in a group with a diagram; without
/// such a halt, the latest round with a diagram; -1 when no round has one.
int explainingRound(const Simulation& sim);

/// coordinationPlots() of explainingRound() (empty when it is -1).
std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, int raster = 160);

/// Writes coordinationPlots() tiled into `path` (600-pixel tiles); returns false (writing
/// nothing) when there is nothing to plot.
bool writeCoordinationPng(const Simulation& sim, const std::string& path);

/// Writes `dir`/coordination.png (explainingRound()) and `dir`/coordination_<k>.png for every
/// other round k (CoordinationRound::index) that has a diagram; returns the file names
/// written (relative to `dir`), coordination.png first, then by round.
std::vector<std::string> writeCoordinationPngs(const Simulation& sim, const std::string& dir);

}  // namespace fleet
