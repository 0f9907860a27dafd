#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "fleet/core/cell.hpp"
#include "fleet/planning/dstar.hpp"
#include "fleet/planning/grid_graph.hpp"

namespace fleet {

/// The result of one planning call on the grid.
struct GridPlan {
  PlanStatus status = PlanStatus::NoPath;                 ///< found / no_path / invalid_start / ...
  double cost = std::numeric_limits<double>::infinity();  ///< sum of arc costs; inf if none
  std::vector<Cell> path;                                 ///< start .. goal, empty unless Found
  std::uint64_t expansions = 0;                           ///< PROCESS-STATE calls made by this call
};

/// Where a grid D* keeps its per-state records: pages allocated as the search reaches them.
using GridStore = PagedStore<GridGraph::State>;

/// A robot's map and its exact cost to go from every state (what a space-time planner needs
/// to plan that robot: its graph and a consistent heuristic). Immutable once made; it shares
/// the planner's graph arrays and D* pages until the planner changes them.
struct CostToGo {
  GridGraph graph;           ///< the robot's belief graph when it was made
  Cell goal;                 ///< the goal cell
  GridStore::Snapshot cost;  ///< cost from each state to the goal (+infinity when unreachable)
  /// Cost to go from state s (+infinity outside the table).
  double at(GridGraph::State s) const { return cost.h(s); }
};

/// One robot's D* on a grid graph towards a fixed goal: plan, learn of changed cells, repair.
class GridPlanner {
 public:
  /// A planner owning `graph`, searching from `goal` (nothing is expanded yet).
  GridPlanner(GridGraph graph, Cell goal);
  GridPlanner(const GridPlanner&) = delete;
  GridPlanner& operator=(const GridPlanner&) = delete;

  /// Plans (or repairs, after setBlocked) from `from`, entered with `heading` (kNoHeading when
  /// unknown). Expands until D*'s stop condition holds or `limit` expansions were made.
  GridPlan plan(Cell from, int heading = GridGraph::kNoHeading,
                std::uint64_t limit = std::numeric_limits<std::uint64_t>::max());

  /// Marks cells blocked or free in the graph and calls MODIFY-COST on every affected state;
  /// the next plan() repairs the search instead of starting over.
  void setBlocked(std::span<const Cell> cells, bool blocked);

  /// Sets the extra cost of entering `cells` (GridGraph::setExtraCost) and calls MODIFY-COST
  /// on every affected state; the next plan() repairs.
  void setExtraCost(std::span<const Cell> cells, double cost);

  /// Runs D* until OPEN is empty (every state's h is then its exact cost to the goal) and
  /// returns a snapshot of the graph and those costs; the same snapshot while nothing changed.
  std::shared_ptr<const CostToGo> costToGo();

  /// The graph searched.
  const GridGraph& graph() const { return graph_; }
  /// The goal cell.
  Cell goal() const { return goal_; }
  /// The D* engine (for inspection in tests and tools).
  const DStar<GridGraph, GridStore>& engine() const { return dstar_; }

 private:
  GridGraph graph_;
  Cell goal_;
  DStar<GridGraph, GridStore> dstar_;
  std::shared_ptr<const CostToGo> costToGo_;  // cleared by every change
};

/// Sum of arc costs along a cell path, entering the first cell with `heading`; infinity if a
/// step is not a legal move in `graph`.
double pathCost(const GridGraph& graph, std::span<const Cell> path,
                int heading = GridGraph::kNoHeading);

}  // namespace fleet
