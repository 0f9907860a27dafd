#include "fleet/planning/grid_planner.hpp"

#include <utility>

namespace fleet {

GridPlanner::GridPlanner(GridGraph graph, Cell goal)
    : graph_(std::move(graph)), goal_(goal), dstar_(graph_, graph_.stateCount()) {
  if (graph_.contains(goal_)) dstar_.reset(graph_.goalStates(goal_));
}

GridPlan GridPlanner::plan(Cell from, int heading, std::uint64_t limit) {
  GridPlan result;
  if (!graph_.contains(from) || graph_.isBlocked(from)) {
    result.status = PlanStatus::InvalidStart;
    return result;
  }
  if (!graph_.contains(goal_) || graph_.isBlocked(goal_)) {
    result.status = PlanStatus::InvalidGoal;
    return result;
  }
  const auto robot = graph_.stateOf(from, heading);
  const std::uint64_t before = dstar_.expansions();
  result.status = dstar_.computePath(robot, limit);
  result.expansions = dstar_.expansions() - before;
  if (result.status != PlanStatus::Found) return result;
  result.cost = dstar_.h(robot);
  for (auto s : dstar_.extractPath(robot, graph_.stateCount()))
    result.path.push_back(graph_.cellOf(s));
  if (result.path.empty()) result.status = PlanStatus::NoPath;  // broken backpointers: a bug
  return result;
}

std::shared_ptr<const CostToGo> GridPlanner::costToGo() {
  if (costToGo_) return costToGo_;
  if (graph_.contains(goal_))
    while (dstar_.minKey() >= 0 && dstar_.minKey() < GridGraph::kInfinity) dstar_.processState();
  // shares the graph's arrays and the D* pages: copied only when a repair changes them
  costToGo_ = std::make_shared<CostToGo>(CostToGo{graph_, goal_, dstar_.store().snapshot()});
  return costToGo_;
}

void GridPlanner::setBlocked(std::span<const Cell> cells, bool blocked) {
  costToGo_.reset();
  for (auto s : graph_.setBlocked(cells, blocked)) dstar_.modifyCost(s);
}

void GridPlanner::setExtraCost(std::span<const Cell> cells, double cost) {
  costToGo_.reset();
  for (auto s : graph_.setExtraCost(cells, cost)) dstar_.modifyCost(s);
}

double pathCost(const GridGraph& graph, std::span<const Cell> path, int heading) {
  if (path.empty()) return GridGraph::kInfinity;
  if (!graph.contains(path[0]) || graph.isBlocked(path[0])) return GridGraph::kInfinity;
  double total = 0.0;
  auto state = graph.stateOf(path[0], heading);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int d = headingOf(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    if (d < 0 || !graph.contains(path[i])) return GridGraph::kInfinity;
    const auto next = graph.stateOf(path[i], d);
    total += graph.cost(state, next);
    state = next;
  }
  return total;
}

}  // namespace fleet
