#include "fleet/render/coordination_image.hpp"

#include <algorithm>

namespace fleet {
namespace {

constexpr std::size_t kEveryPairUpTo = 4;  // robots in a group whose every pair is drawn
constexpr std::size_t kMaxPlots = 16;      // diagrams in one image

// distance walked by each group member after every move of the adopted profile
std::vector<std::vector<double>> progressPerMove(const std::vector<RobotTrack>& tracks,
                                                 const ProposalMessage& p) {
  std::vector<std::vector<double>> progress(tracks.size(), std::vector<double>{0.0});
  for (int move = 0;; ++move) {
    bool anyLeft = false;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const double s = progress[i].back();
      const auto& halts = p.haltedSteps[i];
      const bool halted = std::find(halts.begin(), halts.end(), move) != halts.end();
      const double next =
          halted ? s : std::min(tracks[i].length(), s + tracks[i].speed * p.stepSeconds);
      progress[i].push_back(next);
      anyLeft = anyLeft || next < tracks[i].length();
    }
    if (!anyLeft || move > 100000) break;
  }
  return progress;
}

}  // namespace

std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, int raster) {
  std::vector<DiagramPlot> plots;
  const auto& names = sim.world().robots;
  const double margin = sim.world().coordination.safetyMargin;
  for (const auto& agent : sim.agents()) {
    const ProposalMessage& p = agent->adopted();
    // one agent per group draws it: the lowest id, whose tracks are the group's
    if (p.group.size() < 2 || p.group.front() != agent->id() || !p.found) continue;
    if (!(p.stepSeconds > 0.0)) continue;  // planned in space-time: no diagram to draw
    const auto& tracks = agent->groupTracks();
    if (tracks.size() != p.group.size()) continue;
    const auto progress = progressPerMove(tracks, p);
    // a small group shows every pair; a large one the pairs that would collide if nobody
    // waited (the ones its schedule resolves), at most kMaxPlots
    const auto& predicted = agent->predictedCollisions();
    const auto wouldCollide = [&](int a, int b) {
      return std::any_of(predicted.begin(), predicted.end(), [&](const CollisionFinding& f) {
        return f.robotA == std::min(a, b) && f.robotB == std::max(a, b);
      });
    };
    const bool everyPair = tracks.size() <= kEveryPairUpTo;
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j) {
        const RobotTrack& up = tracks[i];
        const RobotTrack& across = tracks[j];
        if (!everyPair && !wouldCollide(up.robot, across.robot)) continue;
        if (plots.size() >= kMaxPlots) return plots;
        DiagramPlot plot;
        plot.title = names[up.robot].name + " vs " + names[across.robot].name;
        plot.xLabel = names[across.robot].name + ": distance along path (cells)";
        plot.yLabel = names[up.robot].name + ": distance along path (cells)";
        plot.xMax = std::max(across.length(), 1e-6);
        plot.yMax = std::max(up.length(), 1e-6);
        plot.collision = Grid<std::uint8_t>(raster, raster, 0);
        for (int b = 0; b < raster; ++b)
          for (int a = 0; a < raster; ++a) {
            const Vec2 pa = across.at((a + 0.5) * plot.xMax / raster);
            const Vec2 pb = up.at((b + 0.5) * plot.yMax / raster);
            plot.collision.at(a, b) = footprintsOverlap(pb, up.size, pa, across.size, margin);
          }
        for (std::size_t m = 0; m < progress[i].size(); ++m)
          plot.schedule.push_back({progress[j][m], progress[i][m]});
        plots.push_back(std::move(plot));
      }
  }
  return plots;
}

bool writeCoordinationPng(const Simulation& sim, const std::string& path) {
  const std::vector<DiagramPlot> plots = coordinationPlots(sim);
  if (plots.empty()) return false;
  const TextPainter text;
  writePng(plotDiagrams(plots, 600, text), path);
  return true;
}

}  // namespace fleet
