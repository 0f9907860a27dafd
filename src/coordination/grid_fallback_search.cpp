// LaCAM (Okumura, AAAI 2023) over joint configurations of the synchronised step model, with a
// PIBT-style configuration generator (Okumura et al., AIJ 2022) adapted to the rule that a
// robot may only enter a cell another is leaving when both move in the same direction.
//
// High level: a depth-first search over configurations; each configuration keeps a queue of
// low-level constraints ("agent c[0] goes to v0, agent c[1] goes to v1, ...") that is grown
// breadth-first, one constraint per visit, over every agent and every move (4 neighbours and
// stay). The constraint order c takes the agents by priority, each followed by the robots on
// its neighbouring cells, so that shallow constraints reach the robots in a busy agent's way.
// The generator completes a constraint set into a full successor, or fails; a constraint set
// that fixes every agent yields exactly that successor when it is a valid transition, and a
// set no valid step satisfies is not extended (no extension is satisfiable either). So every
// valid successor of an expanded configuration is generated eventually, and an empty stack
// means no goal configuration is reachable.
//
// Generator: constrained agents first (and the straight chains they push), then the others in
// priority order. An agent picks the best of its 4 neighbours and its own cell by distance to
// goal (free cells before occupied ones, then a seeded random tie-break). Entering an occupied
// cell pushes its occupant straight ahead, and the occupant's occupant, and so on: the chain
// succeeds only if every member can move one cell in that direction (a robot leaving at an
// angle would touch the one entering). When the best cell is held by an undecided robot that
// cannot be pushed straight, or that would rather step into a free cell to the side than be
// driven ahead like a train (closer to its goal that way, or as close and drawn by lot), the
// agent stays this step and asks that robot to step aside, which frees the cell for the next
// step; a robot that cannot step aside passes the request on to the robots in its way. Every
// result is re-checked with validTransition.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "coordination/grid_fallback_search.hpp"

namespace fleet::fallback {

bool validTransition(const StepModel& model, const int* from, const int* to, std::size_t n,
                     std::vector<int>& scratch) {
  const std::size_t cells = static_cast<std::size_t>(model.cells());
  for (std::size_t i = 0; i < n; ++i)
    if (from[i] < 0 || from[i] >= model.cells() || to[i] < 0 || to[i] >= model.cells())
      return false;
  // scratch: robot now at each cell, robot next at each cell (both -1 between calls), then
  // each robot's move direction
  if (scratch.size() < 2 * cells) scratch.assign(2 * cells, -1);
  scratch.resize(2 * cells + n);
  int* now = scratch.data();
  int* next = now + cells;
  int* dir = next + cells;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    now[from[i]] = static_cast<int>(i);
    dir[i] = -1;
  }
  for (std::size_t i = 0; i < n && ok; ++i) {
    if (to[i] != from[i]) {
      for (int d = 0; d < kMoves; ++d)
        if (model.neighbour(from[i], d) == to[i]) dir[i] = d;
      if (dir[i] < 0) ok = false;  // not a 4-connected move to a free cell
    }
    if (next[to[i]] != -1) ok = false;  // two robots on one cell
    next[to[i]] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < n && ok; ++i) {
    if (dir[i] < 0) continue;
    const int j = now[to[i]];  // the robot leaving the cell i enters
    if (j < 0 || j == static_cast<int>(i)) continue;
    if (dir[j] != dir[i] || !model.followOk(static_cast<int>(i), j)) ok = false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    now[from[i]] = -1;
    next[to[i]] = -1;
  }
  return ok;
}

namespace {

constexpr std::uint64_t kSeed = 0x5eed'f1ee'7ba5'e000ull;

// splitmix64: a small deterministic generator for tie-breaks
struct Rng {
  std::uint64_t state = kSeed;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
};

std::uint64_t hashConfig(const int* q, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<std::uint32_t>(q[i]);
    h *= 0x100000001b3ull;
  }
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  return h ^ (h >> 33);
}

class Lacam {
 public:
  Lacam(const StepModel& model, const std::vector<int>& starts, const std::vector<int>& goals,
        const std::vector<int>& dist, const FallbackLimits& limits)
      : model_(model),
        goals_(goals),
        dist_(dist),
        limits_(limits),
        n_(starts.size()),
        cells_(model.cells()) {
    occNow_.assign(cells_, -1);
    occNext_.assign(cells_, -1);
    next_.assign(n_, -1);
    out_.resize(n_);
    // the root: priorities from the distance to go (farther first), as in LaCAM
    std::vector<float> prio(n_);
    for (std::size_t i = 0; i < n_; ++i)
      prio[i] = static_cast<float>(distance(i, starts[i])) / static_cast<float>(n_);
    addNode(starts, prio, -1);
    goalHash_ = hashConfig(goals_.data(), n_);
  }

  SearchResult run() {
    SearchResult result;
    open_.push_back(0);
    while (!open_.empty()) {
      const int h = open_.back();
      if (isGoal(h)) {
        result.status = SearchStatus::Found;
        for (int k = h; k >= 0; k = highs_[k].parent)
          result.configs.emplace_back(config(k), config(k) + n_);
        std::reverse(result.configs.begin(), result.configs.end());
        break;
      }
      High& node = highs_[h];
      if (node.head == node.queue.size()) {  // every successor generated: done with it
        bytes_ -= node.queue.size() * sizeof(int);
        std::vector<int>().swap(node.queue);
        node.head = 0;
        open_.pop_back();
        continue;
      }
      const int low = node.queue[node.head++];
      order_ = order(h);
      const Outcome outcome = generate(h, low);
      // constraints no valid step satisfies cannot be completed by more constraints either
      if (outcome != Outcome::Inconsistent && lows_[low].depth < static_cast<int>(n_))
        expand(h, low);
      if (bytes_ > limits_.maxMemoryBytes) {
        result.status = SearchStatus::MemoryLimit;
        break;
      }
      if (outcome != Outcome::Ok) continue;
      const std::uint64_t hash = hashConfig(out_.data(), n_);
      const int known = find(out_.data(), hash);
      if (known >= 0) {  // LaCAM: revisit the known configuration
        open_.push_back(known);
        bytes_ += sizeof(int);
        continue;
      }
      if (highs_.size() >= limits_.maxNodes) {
        result.status = SearchStatus::NodeLimit;
        break;
      }
      std::vector<float> prio(n_);
      const float* parentPrio = priority(h);
      for (std::size_t i = 0; i < n_; ++i)
        prio[i] =
            out_[i] == goals_[i] ? parentPrio[i] - std::floor(parentPrio[i]) : parentPrio[i] + 1.0f;
      open_.push_back(addNode(out_, prio, h));
      bytes_ += sizeof(int);
    }
    result.nodes = highs_.size();
    return result;
  }

 private:
  struct Low {
    int parent = -1;  // parent constraint, -1 for the root
    int who = -1;     // constrained agent
    int where = -1;   // its next cell
    int depth = 0;    // number of constraints up to the root
  };
  struct High {
    int parent = -1;         // configuration it was first generated from
    std::uint64_t hash = 0;  // of its configuration
    std::vector<int> queue;  // low-level constraint nodes, breadth-first
    std::size_t head = 0;    // next constraint to use
  };
  enum class Outcome {
    Ok,            // out_ holds a valid successor
    Failed,        // the generator found none, though one may exist
    Inconsistent,  // no valid step satisfies the constraints
  };
  struct Candidate {
    int cell = -1;
    int dir = -1;  // -1: stay
    int dist = 0;
    int occupied = 0;
    std::uint64_t tie = 0;
  };

  const int* config(int h) const { return &configs_[static_cast<std::size_t>(h) * n_]; }
  const float* priority(int h) const { return &prios_[static_cast<std::size_t>(h) * n_]; }
  const int* order(int h) const { return &orders_[static_cast<std::size_t>(h) * n_]; }
  const int* constrainOrder(int h) const {
    return &constrainOrders_[static_cast<std::size_t>(h) * n_];
  }
  int distance(std::size_t agent, int cell) const {
    return dist_[agent * static_cast<std::size_t>(cells_) + cell];
  }

  bool isGoal(int h) const {
    return highs_[h].hash == goalHash_ && std::equal(goals_.begin(), goals_.end(), config(h));
  }

  int addNode(const std::vector<int>& q, const std::vector<float>& prio, int parent) {
    const int id = static_cast<int>(highs_.size());
    configs_.insert(configs_.end(), q.begin(), q.end());
    prios_.insert(prios_.end(), prio.begin(), prio.end());
    // the order agents are planned in: highest priority first
    const std::size_t first = orders_.size();
    for (std::size_t i = 0; i < n_; ++i) orders_.push_back(static_cast<int>(i));
    std::sort(orders_.begin() + static_cast<std::ptrdiff_t>(first), orders_.end(),
              [&prio](int a, int b) { return prio[a] != prio[b] ? prio[a] > prio[b] : a < b; });
    // the order agents are constrained in: each agent in priority order followed by its
    // neighbours, so that shallow constraints reach the robots in a busy agent's way
    for (std::size_t i = 0; i < n_; ++i) occNow_[q[i]] = static_cast<int>(i);
    placed_.assign(n_, 0);
    for (std::size_t k = first; k < first + n_; ++k) {
      const int a = orders_[k];
      if (!placed_[a]) constrainOrders_.push_back(a);
      placed_[a] = 1;
      for (int d = 0; d < kMoves; ++d) {
        const int c = model_.neighbour(q[a], d);
        const int b = c >= 0 ? occNow_[c] : -1;
        if (b >= 0 && !placed_[b]) {
          constrainOrders_.push_back(b);
          placed_[b] = 1;
        }
      }
    }
    for (std::size_t i = 0; i < n_; ++i) occNow_[q[i]] = -1;
    High node;
    node.parent = parent;
    node.hash = hashConfig(q.data(), n_);
    node.queue.push_back(static_cast<int>(lows_.size()));
    lows_.push_back(Low{});
    highs_.push_back(std::move(node));
    insert(id);
    // configuration, priorities, two orders, node, root constraint, table
    bytes_ += n_ * (3 * sizeof(int) + sizeof(float)) + sizeof(High) + sizeof(Low) + 3 * sizeof(int);
    return id;
  }

  // open-addressing table of configurations
  int find(const int* q, std::uint64_t hash) const {
    if (table_.empty()) return -1;
    const std::size_t mask = table_.size() - 1;
    for (std::size_t s = hash & mask;; s = (s + 1) & mask) {
      const int id = table_[s];
      if (id < 0) return -1;
      if (highs_[id].hash == hash && std::equal(q, q + n_, config(id))) return id;
    }
  }
  void insert(int id) {
    if (2 * (highs_.size() + 1) > table_.size()) {
      std::vector<int> old = std::move(table_);
      table_.assign(std::max<std::size_t>(64, 2 * old.size()), -1);
      for (const int k : old)
        if (k >= 0) place(k);
    }
    place(id);
  }
  void place(int id) {
    const std::size_t mask = table_.size() - 1;
    std::size_t s = highs_[id].hash & mask;
    while (table_[s] >= 0) s = (s + 1) & mask;
    table_[s] = id;
  }

  // children of a constraint node: the next agent in the order, every move (shuffled)
  void expand(int h, int low) {
    const int depth = lows_[low].depth;
    const int who = constrainOrder(h)[depth];
    const int at = config(h)[who];
    int cellsToTry[kMoves + 1];
    int count = 0;
    cellsToTry[count++] = at;
    for (int d = 0; d < kMoves; ++d)
      if (model_.neighbour(at, d) >= 0) cellsToTry[count++] = model_.neighbour(at, d);
    for (int k = count - 1; k > 0; --k)
      std::swap(cellsToTry[k], cellsToTry[rng_.next() % static_cast<std::uint64_t>(k + 1)]);
    for (int k = 0; k < count; ++k) {
      highs_[h].queue.push_back(static_cast<int>(lows_.size()));
      lows_.push_back(Low{low, who, cellsToTry[k], depth + 1});
    }
    bytes_ += static_cast<std::size_t>(count) * (sizeof(Low) + sizeof(int));
  }

  void assign(int agent, int cell) {
    next_[agent] = cell;
    occNext_[cell] = agent;
    touched_.push_back(cell);
  }

  // pushes `first` (undecided) and the robots ahead of it one cell in direction d, behind
  // `follower`; assigns them only if the whole chain can move
  bool pushChain(const int* q, int first, int dir, int follower) {
    chain_.clear();
    int cur = first;
    int prev = follower;
    while (true) {
      const int w = model_.neighbour(q[cur], dir);
      if (w < 0 || occNext_[w] != -1 || !model_.followOk(prev, cur)) return false;
      chain_.push_back(cur);
      const int k = occNow_[w];
      if (k < 0) break;
      if (next_[k] != -1) {
        if (next_[k] != model_.neighbour(q[k], dir) || !model_.followOk(cur, k)) return false;
        break;
      }
      prev = cur;
      cur = k;
    }
    for (const int m : chain_) assign(m, model_.neighbour(q[m], dir));
    return true;
  }

  // candidates for an agent, best first
  int candidates(const int* q, int agent, Candidate* out) {
    int count = 0;
    const int at = q[agent];
    out[count++] = Candidate{at, -1, distance(agent, at), 0, rng_.next()};
    for (int d = 0; d < kMoves; ++d) {
      const int c = model_.neighbour(at, d);
      if (c < 0) continue;
      out[count++] = Candidate{c, d, distance(agent, c), occNow_[c] >= 0 ? 1 : 0, rng_.next()};
    }
    const auto better = [](const Candidate& a, const Candidate& b) {
      if (a.dist != b.dist) return a.dist < b.dist;
      if (a.occupied != b.occupied) return a.occupied < b.occupied;
      return a.tie < b.tie;
    };
    for (int k = 1; k < count; ++k)  // insertion sort: at most five
      for (int m = k; m > 0 && better(out[m], out[m - 1]); --m) std::swap(out[m], out[m - 1]);
    return count;
  }

  // tries to move `agent` into candidate c (not a stay); -2 on success, else the undecided
  // occupant that could not be pushed (or -1)
  int tryMove(const int* q, int agent, const Candidate& c) {
    if (occNext_[c.cell] != -1) return -1;
    const int k = occNow_[c.cell];
    if (k < 0) {
      assign(agent, c.cell);
      return -2;
    }
    if (next_[k] != -1) {
      if (next_[k] != model_.neighbour(q[k], c.dir) || !model_.followOk(agent, k)) return -1;
      assign(agent, c.cell);
      return -2;
    }
    if (prefersSide(q, k, c.dir) || !pushChain(q, k, c.dir, agent)) return k;
    assign(agent, c.cell);
    return -2;
  }

  // True when undecided `agent`, pushed in direction dir, would rather step into a free cell
  // to the side (closer to its goal, or as close and drawn by lot): the pusher then waits a
  // step instead of driving it ahead like a train.
  bool prefersSide(const int* q, int agent, int dir) {
    const int ahead = model_.neighbour(q[agent], dir);
    const int straight = ahead >= 0 ? distance(agent, ahead) : kUnreachable;
    int ties = ahead >= 0 ? 1 : 0;
    bool side = false;
    for (const int d : {(dir + 1) % kMoves, (dir + 3) % kMoves}) {
      const int c = model_.neighbour(q[agent], d);
      if (c < 0 || occNow_[c] >= 0 || occNext_[c] >= 0) continue;
      const int dc = distance(agent, c);
      if (dc < straight) return true;
      if (dc == straight) {
        ++ties;
        side = true;
      }
    }
    return side && rng_.next() % static_cast<std::uint64_t>(ties) != 0;
  }

  // an agent's own turn
  bool pibt(const int* q, int agent) {
    Candidate cs[kMoves + 1];
    const int count = candidates(q, agent, cs);
    int blockers[kMoves];
    int blocked = 0;
    for (int k = 0; k < count; ++k) {
      if (cs[k].dir < 0) {  // stay, and ask the robots in better cells to make room
        if (occNext_[cs[k].cell] != -1) return false;
        assign(agent, cs[k].cell);
        for (int b = 0; b < blocked; ++b)
          if (next_[blockers[b]] == -1 && stepAside(q, blockers[b])) break;
        return true;
      }
      const int r = tryMove(q, agent, cs[k]);
      if (r == -2) return true;
      if (r >= 0) blockers[blocked++] = r;
    }
    return false;
  }

  // a robot asked to leave its cell: its best move other than staying; if it cannot move it
  // stays and passes the request on to the robots in its way. True when some robot moved.
  bool stepAside(const int* q, int agent) {
    Candidate cs[kMoves + 1];
    const int count = candidates(q, agent, cs);
    int blockers[kMoves];
    int blocked = 0;
    for (int k = 0; k < count; ++k) {
      if (cs[k].dir < 0) continue;
      const int r = tryMove(q, agent, cs[k]);
      if (r == -2) return true;
      if (r >= 0) blockers[blocked++] = r;
    }
    assign(agent, q[agent]);
    for (int b = 0; b < blocked; ++b)
      if (next_[blockers[b]] == -1 && stepAside(q, blockers[b])) return true;
    return false;
  }

  // a successor of configuration h that satisfies the constraints of `low`, into out_
  Outcome generate(int h, int low) {
    const int* q = config(h);
    for (std::size_t i = 0; i < n_; ++i) {
      occNow_[q[i]] = static_cast<int>(i);
      next_[i] = -1;
    }
    constraints_.clear();
    for (int l = low; lows_[l].depth > 0; l = lows_[l].parent)
      constraints_.emplace_back(lows_[l].who, lows_[l].where);
    bool ok = true;
    for (const auto& [who, where] : constraints_) {
      if (occNext_[where] != -1 || next_[who] != -1) {
        ok = false;
        break;
      }
      assign(who, where);
    }
    // a constrained move into an occupied cell pushes the occupant straight ahead (the only
    // way any valid step can have it)
    for (std::size_t c = 0; ok && c < constraints_.size(); ++c) {
      const auto [who, where] = constraints_[c];
      const int j = occNow_[where];
      if (where == q[who] || j < 0) continue;
      int dir = -1;
      for (int d = 0; d < kMoves; ++d)
        if (model_.neighbour(q[who], d) == where) dir = d;
      if (next_[j] != -1)
        ok = next_[j] == model_.neighbour(q[j], dir) && model_.followOk(who, j);
      else
        ok = pushChain(q, j, dir, who);
    }
    const bool consistent = ok;
    for (std::size_t k = 0; ok && k < n_; ++k)
      if (next_[order_[k]] == -1) ok = pibt(q, order_[k]);
    for (std::size_t i = 0; i < n_; ++i) {
      out_[i] = next_[i];
      occNow_[q[i]] = -1;
    }
    for (const int c : touched_) occNext_[c] = -1;
    touched_.clear();
    if (!consistent) return Outcome::Inconsistent;
    // the configuration must be a valid step whatever the generator did
    if (!ok || !validTransition(model_, q, out_.data(), n_, scratch_)) return Outcome::Failed;
    return Outcome::Ok;
  }

  const StepModel& model_;
  const std::vector<int>& goals_;
  const std::vector<int>& dist_;
  const FallbackLimits& limits_;
  std::size_t n_;
  int cells_;
  std::uint64_t goalHash_ = 0;

  std::vector<int> configs_;          // n_ per high-level node
  std::vector<float> prios_;          // n_ per high-level node
  std::vector<int> orders_;           // n_ per high-level node: planning order
  std::vector<int> constrainOrders_;  // n_ per high-level node: constraint order
  std::vector<char> placed_;
  std::vector<High> highs_;
  std::vector<Low> lows_;
  std::vector<int> table_;
  std::vector<int> open_;
  std::size_t bytes_ = 0;
  Rng rng_;

  // generator scratch
  std::vector<int> occNow_, occNext_, next_, out_, chain_, touched_, scratch_;
  std::vector<std::pair<int, int>> constraints_;
  const int* order_ = nullptr;  // of the node being expanded
};

}  // namespace

SearchResult searchLacam(const StepModel& model, const std::vector<int>& starts,
                         const std::vector<int>& goals, const std::vector<int>& dist,
                         const FallbackLimits& limits) {
  Lacam search(model, starts, goals, dist, limits);
  return search.run();
}

}  // namespace fleet::fallback
