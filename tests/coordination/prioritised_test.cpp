// Prioritised coordination, checked against the exact diagram search and against an
// independent fine-grained sampling of the robots' positions.

#include "fleet/coordination/prioritised.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fleet/coordination/coordination_diagram.hpp"
#include "fleet/coordination/schedule_cost.hpp"
#include "support/coordination_weights.hpp"
#include "support/random_tracks.hpp"

namespace fleet {
namespace {

using testing::randomCrossingPath;

using testing::weights;

using testing::straightLine;

// Independent check: positions every 1/20 step (linear between step samples), no two
// footprints overlapping at any sample.
bool sampledCollisionFree(const std::vector<RobotTrack>& tracks, double dt, double margin,
                          const std::vector<std::vector<int>>& halted) {
  std::vector<std::vector<Vec2>> at;  // per robot: position after each step
  std::size_t steps = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const TrackSamples s = sampleTrack(tracks[i], dt);
    std::vector<Vec2> p;
    for (int k : scheduleOf(s.end(), halted[i])) p.push_back(s.places[k]);
    steps = std::max(steps, p.size());
    at.push_back(p);
  }
  const auto position = [&](std::size_t i, double u) {
    const std::vector<Vec2>& p = at[i];
    const auto m = static_cast<std::size_t>(u);
    if (m + 1 >= p.size()) return p.back();
    const double f = u - static_cast<double>(m);
    return Vec2(p[m] + f * (p[m + 1] - p[m]));
  };
  for (std::size_t q = 0; q <= steps * 20; ++q) {
    const double u = static_cast<double>(q) / 20.0;
    for (std::size_t i = 0; i < tracks.size(); ++i)
      for (std::size_t j = i + 1; j < tracks.size(); ++j)
        if (footprintsOverlap(position(i, u), tracks[i].size, position(j, u), tracks[j].size,
                              margin))
          return false;
  }
  return true;
}

TEST(Prioritised, NeverBeatsTheExactSearchAndIsCollisionFree) {
  std::mt19937 rng(11);
  int found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int dims = 2 + trial % 2;
    std::vector<RobotTrack> tracks;
    for (int i = 0; i < dims; ++i)
      tracks.push_back(makeTrack(i, randomCrossingPath(rng, Vec2(4, 4)), 1.0, 0.8, 1.0 + i % 2));
    const CoordinationSpec w = weights(0.0, 1.0, 1.0, 0.25);
    const VelocityProfile exact = planVelocityProfile(CoordinationDiagram(tracks, w, 1.0));
    const VelocityProfile prioritised = planPrioritisedProfile(tracks, w, 1.0);
    if (prioritised.found) {
      ASSERT_TRUE(exact.found) << "trial " << trial;
      EXPECT_GE(prioritised.performanceIndex, exact.performanceIndex - 1e-9) << "trial " << trial;
      EXPECT_TRUE(sampledCollisionFree(tracks, 1.0, w.safetyMargin, prioritised.haltedSteps))
          << "trial " << trial;
      ++found;
    }
  }
  EXPECT_GT(found, 25);
}

TEST(Prioritised, TheMoreImportantRobotGoesFirst) {
  // the report's crossing: Jay (0,0)->(20,20), Stella (20,0)->(0,20), meeting at (10,10)
  for (const double stellaPriority : {0.5, 2.0}) {
    const std::vector<RobotTrack> tracks = {
        makeTrack(0, straightLine(Vec2(0, 0), Vec2(20, 20)), 1.0, 0.8, 1.0),
        makeTrack(1, straightLine(Vec2(20, 0), Vec2(0, 20)), 1.0, 0.8, stellaPriority)};
    const VelocityProfile p = planPrioritisedProfile(tracks, weights(0, 1, 1, 0), 1.0);
    ASSERT_TRUE(p.found);
    const std::size_t waiter = stellaPriority < 1.0 ? 1 : 0;
    EXPECT_TRUE(p.haltedSteps[1 - waiter].empty());
    EXPECT_FALSE(p.haltedSteps[waiter].empty());
    EXPECT_LE(p.haltedSteps[waiter].size(), 2u);
  }
}

TEST(Prioritised, TwelveRobotsThroughALattice) {
  // six robots left-to-right and six bottom-to-top on a lattice of 4-cell spacing: each
  // horizontal path crosses every vertical one, so all twelve form one group
  std::vector<RobotTrack> tracks;
  for (int i = 0; i < 6; ++i)
    tracks.push_back(makeTrack(i, straightLine(Vec2(-2, 4.0 * i), Vec2(22, 4.0 * i)), 1.0, 0.8));
  for (int i = 0; i < 6; ++i)
    tracks.push_back(
        makeTrack(6 + i, straightLine(Vec2(4.0 * i, -2), Vec2(4.0 * i, 22)), 1.0, 0.8));
  const CoordinationSpec w = weights(0, 1, 1, 0);
  const VelocityProfile p = planPrioritisedProfile(tracks, w, 1.0);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(std::isfinite(p.performanceIndex));
  EXPECT_TRUE(sampledCollisionFree(tracks, 1.0, w.safetyMargin, p.haltedSteps));
  // nobody waiting would collide, so someone waits
  std::size_t halts = 0;
  for (const auto& h : p.haltedSteps) halts += h.size();
  EXPECT_GT(halts, 0u);
  EXPECT_TRUE(std::isinf(scheduleCost(tracks, w, 1.0, std::vector<std::vector<int>>(12))));
}

TEST(Prioritised, ARobotParkedOnAnothersPathIsPlannedFirst) {
  // robot 0 (more important) ends on the middle of robot 1's path: with 0 first robot 1
  // could never pass, so 1 is moved to the front and 0 waits for it
  const std::vector<RobotTrack> tracks = {
      makeTrack(0, straightLine(Vec2(5, 6), Vec2(5, 0)), 1.0, 0.8, 2.0),
      makeTrack(1, straightLine(Vec2(0, 0), Vec2(10, 0)), 1.0, 0.8, 1.0)};
  const VelocityProfile p = planPrioritisedProfile(tracks, weights(0, 1, 1, 0), 1.0);
  ASSERT_TRUE(p.found);
  EXPECT_TRUE(p.haltedSteps[1].empty());
  EXPECT_FALSE(p.haltedSteps[0].empty());
  EXPECT_TRUE(sampledCollisionFree(tracks, 1.0, 0.1, p.haltedSteps));
}

}  // namespace
}  // namespace fleet
