#pragma once

// The adopted coordination of a run as the report's figure 5.

#include <string>
#include <vector>

#include "fleet/render/diagram_plot.hpp"
#include "fleet/sim/simulation.hpp"

namespace fleet {

/// One plot per pair of robots of every coordinated group (x: the higher id's distance along
/// its path, y: the lower id's, as the report puts Stella across and Jay up), from the
/// adopted profile of the latest coordination round; in groups of more than four robots only
/// the pairs that would collide if nobody waited; at most 16 plots. Empty when no group has
/// two robots.
std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, int raster = 160);

/// Writes coordinationPlots() tiled into `path` (600-pixel tiles); returns false (writing
/// nothing) when there is nothing to plot.
bool writeCoordinationPng(const Simulation& sim, const std::string& path);

}  // namespace fleet
