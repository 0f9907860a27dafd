#include "fleet/views/coordination_image.hpp"

#include <algorithm>
#include <cstdio>

#include "fleet/core/tolerances.hpp"

namespace fleet {
namespace {

constexpr std::size_t kEveryPairUpTo = 4;  // robots in a group whose every pair is drawn
constexpr std::size_t kMaxPlots = 16;      // diagrams in one image
constexpr int kTile = 600;                 // pixels per diagram

// distance walked by each group member after every move of the adopted profile
std::vector<std::vector<double>> progressPerMove(const RoundGroup& g) {
  const auto& tracks = g.tracks;
  std::vector<std::vector<double>> progress(tracks.size(), std::vector<double>{0.0});
  for (int move = 0;; ++move) {
    bool anyLeft = false;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      const double s = progress[i].back();
      static const std::vector<int> kNone;
      const auto& halts = i < g.haltedSteps.size() ? g.haltedSteps[i] : kNone;
      const bool halted = std::find(halts.begin(), halts.end(), move) != halts.end();
      const double next =
          halted ? s : std::min(tracks[i].length(), s + tracks[i].speed * g.stepSeconds);
      progress[i].push_back(next);
      anyLeft = anyLeft || next < tracks[i].length();
    }
    if (!anyLeft || move > 100000) break;
  }
  return progress;
}

// seconds per cell along a track's own path (its axis unit); 1 for a robot that cannot move
// (its axis is then in cells)
double secondsPerCell(const RobotTrack& t) {
  return t.speed > 0.0 ? 1.0 / t.speed : 1.0;
}

std::string axisLabel(const std::string& name, const RobotTrack& t) {
  return name + (t.speed > 0.0 ? ": time along own path (s)" : ": distance along path (cells)");
}

bool inGroupWithDiagram(const CoordinationRound& r, int robot) {
  return std::any_of(r.groups.begin(), r.groups.end(), [&](const RoundGroup& g) {
    return g.hasDiagram() && std::find(g.robots.begin(), g.robots.end(), robot) != g.robots.end();
  });
}

bool hasDiagram(const CoordinationRound& r) {
  return std::any_of(r.groups.begin(), r.groups.end(),
                     [](const RoundGroup& g) { return g.hasDiagram(); });
}

}  // namespace

std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, const CoordinationRound& round,
                                           int raster) {
  std::vector<DiagramPlot> plots;
  const auto& names = sim.world().robots;
  const double margin = sim.world().coordination.safetyMargin;
  for (const RoundGroup& g : round.groups) {
    if (!g.hasDiagram()) continue;
    const auto& tracks = g.tracks;
    const auto progress = progressPerMove(g);
    // a small group shows every pair; a large one the pairs that would collide if nobody
    // waited (the ones its schedule resolves), at most kMaxPlots
    const auto wouldCollide = [&](int a, int b) {
      return std::any_of(round.collisions.begin(), round.collisions.end(),
                         [&](const CollisionFinding& f) {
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
        const double xUnit = secondsPerCell(across);  // seconds per cell
        const double yUnit = secondsPerCell(up);
        DiagramPlot plot;
        plot.title = names[up.robot].name + " vs " + names[across.robot].name;
        if (round.index > 0) {
          char when[64];
          std::snprintf(when, sizeof when, " (round %d, t = %.1f s)", round.index, round.time);
          plot.title += when;
        }
        plot.xLabel = axisLabel(names[across.robot].name, across);
        plot.yLabel = axisLabel(names[up.robot].name, up);
        plot.xMax = std::max(across.length() * xUnit, 1e-6);
        plot.yMax = std::max(up.length() * yUnit, 1e-6);
        if (across.speed > 0.0) {
          plot.xSecondaryScale = across.speed;
          plot.xSecondaryLabel = names[across.robot].name + ": distance along path (cells)";
        }
        if (up.speed > 0.0) {
          plot.ySecondaryScale = up.speed;
          plot.ySecondaryLabel = names[up.robot].name + ": distance along path (cells)";
        }
        plot.collision = Grid<std::uint8_t>(raster, raster, 0);
        for (int b = 0; b < raster; ++b)
          for (int a = 0; a < raster; ++a) {
            const Vec2 pa = across.at((a + 0.5) * plot.xMax / raster / xUnit);
            const Vec2 pb = up.at((b + 0.5) * plot.yMax / raster / yUnit);
            plot.collision.at(a, b) = footprintsOverlap(pb, up.size, pa, across.size, margin);
          }
        for (std::size_t m = 0; m < progress[i].size(); ++m)
          plot.schedule.push_back({progress[j][m] * xUnit, progress[i][m] * yUnit});
        plots.push_back(std::move(plot));
      }
  }
  return plots;
}

int explainingRound(const Simulation& sim) {
  const auto& rounds = sim.rounds();
  int best = -1;
  double earliest = 0.0;
  for (std::size_t k = 0; k < rounds.size(); ++k)
    for (const RoundRobot& robot : rounds[k].robots) {
      if (!robot.replanned || !inGroupWithDiagram(rounds[k], robot.robot)) continue;
      const double until = supersededAt(rounds, k, robot.robot);
      for (const RoundHalt& h : robot.halts)
        if (h.from < until - kTimeEpsilon && (best < 0 || h.from < earliest - kTimeEpsilon)) {
          best = static_cast<int>(k);
          earliest = h.from;
        }
    }
  if (best >= 0) return best;
  for (std::size_t k = rounds.size(); k-- > 0;)
    if (hasDiagram(rounds[k])) return static_cast<int>(k);
  return -1;
}

std::vector<DiagramPlot> coordinationPlots(const Simulation& sim, int raster) {
  const int k = explainingRound(sim);
  if (k < 0) return {};
  return coordinationPlots(sim, sim.rounds()[static_cast<std::size_t>(k)], raster);
}

bool writeCoordinationPng(const Simulation& sim, const std::string& path) {
  const std::vector<DiagramPlot> plots = coordinationPlots(sim);
  if (plots.empty()) return false;
  const TextPainter text;
  writePng(plotDiagrams(plots, kTile, text), path);
  return true;
}

std::vector<std::string> writeCoordinationPngs(const Simulation& sim, const std::string& dir) {
  std::vector<std::string> written;
  const int shown = explainingRound(sim);
  if (shown < 0) return written;
  const TextPainter text;
  const auto& rounds = sim.rounds();
  const auto write = [&](const CoordinationRound& r, const std::string& name) {
    const std::vector<DiagramPlot> plots = coordinationPlots(sim, r);
    if (plots.empty()) return;
    writePng(plotDiagrams(plots, kTile, text), dir + "/" + name);
    written.push_back(name);
  };
  write(rounds[static_cast<std::size_t>(shown)], "coordination.png");
  for (const CoordinationRound& r : rounds)
    if (r.index != shown && hasDiagram(r))
      write(r, "coordination_" + std::to_string(r.index) + ".png");
  return written;
}

}  // namespace fleet
