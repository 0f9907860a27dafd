#pragma once

// Stentz's D*: A. Stentz, "Optimal and Efficient Path Planning for Partially-Known
// Environments", ICRA 1994, doi:10.1109/ROBOT.1994.351061, with the focussing heuristic of
// A. Stentz, "The Focussed D* Algorithm for Real-Time Replanning", IJCAI 1995.
//
// The engine is generic over a Graph, which must provide
//   using State = <unsigned integer type>;                 // dense or sparse state id
//   template <class F> void forEachSuccessor(State x, F&& f) const;   // f(y, cost of x -> y)
//   template <class F> void forEachPredecessor(State x, F&& f) const; // f(y, cost of y -> x)
// Costs are in the direction the robot moves; +infinity marks an arc that cannot be taken.
// The set of arcs is fixed; only their costs change (then call modifyCost()).
// and over a Store of per-state records (DenseStore: one flat array; PagedStore: pages allocated
// on first touch; HashStore: records created lazily).
// A Graph may also provide
//   double focus(State robot, State x) const;  // a consistent lower bound on the cost robot -> x
// Then OPEN is ordered by f = k + focus(robot, x) as in Focussed D* (ties: larger k, i.e. the
// state nearer the robot, first) and the search stops once f_min >= h(robot); without it f = k
// and the engine is the original D*. Focussed D*'s bias term for a moving robot is replaced by
// re-keying OPEN when computePath() is called for a different robot state.
//
// The search grows from the goal: h(X) is the cost from X to the goal, b(X) the next state on
// the way there. In the paper's notation c(X, Y) is the cost of the arc from Y to X.

#include <algorithm>
#include <array>
#include <cassert>
#include <concepts>
#include <cstdint>
#include <limits>
#include <memory>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace fleet {

/// D* state tags (the paper's t(X)).
enum class DStarTag : std::uint8_t { New, Open, Closed };

/// Outcome of a planning query.
enum class PlanStatus : std::uint8_t {
  Found,         ///< an optimal path exists and was read off the backpointers
  NoPath,        ///< OPEN emptied (or only infinite keys left) before the start was reached
  InvalidStart,  ///< the start is outside the graph or blocked
  InvalidGoal,   ///< the goal is outside the graph or blocked
  LimitReached,  ///< an expansion limit stopped the search first
};

/// Human-readable name of a status (`found`, `no_path`, ...).
constexpr const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Found:
      return "found";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
    case PlanStatus::LimitReached:
      return "limit_reached";
  }
  return "unknown";
}

/// A graph that offers Focussed D*'s heuristic: a consistent lower bound on the cost of the
/// cheapest path from the robot's state to x (0 for x = robot, +infinity when unreachable).
template <class G>
concept FocussedGraph = requires(const G& g, typename G::State s) {
  { g.focus(s, s) } -> std::convertible_to<double>;
};

/// Per-state D* record: h (cost to goal), backpointer and tag. The key k only matters while
/// a state is OPEN, so it is kept by the engine for OPEN states only (`open` names its slot):
/// 16 bytes per state for 32-bit ids.
template <class State>
struct DStarRecord {
  /// `open` of a NEW state.
  static constexpr std::uint32_t kNew = 0;
  /// `open` of a CLOSED state.
  static constexpr std::uint32_t kClosed = 1;
  double h = std::numeric_limits<double>::infinity();  ///< path cost estimate to the goal
  State back = std::numeric_limits<State>::max();      ///< next state towards the goal
  std::uint32_t open = kNew;  ///< kNew, kClosed, or OPEN with its key in slot open - 2
  /// NEW / OPEN / CLOSED.
  DStarTag tag() const {
    return open == kNew ? DStarTag::New : open == kClosed ? DStarTag::Closed : DStarTag::Open;
  }
};

/// Per-state storage as one flat array indexed by state id (for graphs with dense ids).
template <class State>
class DenseStore {
 public:
  /// Room for states 0..count-1, all NEW.
  explicit DenseStore(std::size_t count) : records_(count) {}
  /// The record of x (created NEW on first use).
  DStarRecord<State>& at(State x) { return records_[x]; }
  /// The record of x, or nullptr if x was never touched (dense: never null).
  const DStarRecord<State>* find(State x) const { return &records_[x]; }
  /// Forgets every record (all NEW).
  void clear() { std::fill(records_.begin(), records_.end(), DStarRecord<State>{}); }
  /// Bytes of memory it holds.
  std::size_t bytes() const { return records_.capacity() * sizeof(DStarRecord<State>); }

 private:
  std::vector<DStarRecord<State>> records_;
};

/// Per-state storage in pages of 2^PageBits records, each allocated when a state of it is
/// first touched: memory follows what the search reached, not the graph (for dense ids).
/// snapshot() shares the pages with a read-only view; a page is copied when the store next
/// writes to it (copy on write), so a snapshot costs only what changes after it.
template <class State, unsigned PageBits = 6>
class PagedStore {
 public:
  /// Records per page.
  static constexpr std::size_t kPageSize = std::size_t{1} << PageBits;
  /// One page of records.
  using Page = std::array<DStarRecord<State>, kPageSize>;

  /// Room for states 0..count-1 (no page allocated yet).
  explicit PagedStore(std::size_t count)
      : pages_((count + kPageSize - 1) >> PageBits),
        read_(pages_.size(), nullptr),
        writable_(pages_.size(), 0) {}
  /// The record of x (its page created, or copied if a snapshot shares it, on first write).
  DStarRecord<State>& at(State x) {
    const std::size_t p = static_cast<std::size_t>(x) >> PageBits;
    if (!writable_[p]) makeWritable(p);
    return pages_[p]->data()[static_cast<std::size_t>(x) & (kPageSize - 1)];
  }
  /// The record of x, or nullptr if no state of its page was touched.
  const DStarRecord<State>* find(State x) const {
    const DStarRecord<State>* page = read_[static_cast<std::size_t>(x) >> PageBits];
    return page != nullptr ? page + (static_cast<std::size_t>(x) & (kPageSize - 1)) : nullptr;
  }
  /// Forgets every record (releases every page).
  void clear() {
    for (auto& page : pages_) page.reset();
    std::fill(read_.begin(), read_.end(), nullptr);
    std::fill(writable_.begin(), writable_.end(), 0);
  }
  /// Pages allocated.
  std::size_t pagesInUse() const {
    return static_cast<std::size_t>(
        std::count_if(pages_.begin(), pages_.end(), [](const auto& p) { return p != nullptr; }));
  }
  /// Bytes of memory it holds (pages shared with a snapshot included).
  std::size_t bytes() const {
    return pages_.capacity() * (sizeof(pages_[0]) + sizeof(read_[0]) + sizeof(writable_[0])) +
           pagesInUse() * sizeof(Page);
  }

  /// A read-only view of the h values (cost to goal) at the time it was taken.
  class Snapshot {
   public:
    /// An empty view (every h infinite).
    Snapshot() = default;
    /// h(x): infinite for a state never touched (NEW) or out of range.
    double h(State x) const {
      const std::size_t p = static_cast<std::size_t>(x) >> PageBits;
      if (p >= pages_.size() || !pages_[p]) return std::numeric_limits<double>::infinity();
      const DStarRecord<State>& r = (*pages_[p])[static_cast<std::size_t>(x) & (kPageSize - 1)];
      return r.open == DStarRecord<State>::kNew ? std::numeric_limits<double>::infinity() : r.h;
    }

   private:
    friend class PagedStore;
    std::vector<std::shared_ptr<const Page>> pages_;
  };
  /// The current h values as a snapshot sharing the pages (the store's next write to a page
  /// copies it first, if the snapshot still holds it).
  Snapshot snapshot() const {
    Snapshot s;
    s.pages_.assign(pages_.begin(), pages_.end());
    std::fill(writable_.begin(), writable_.end(), 0);
    return s;
  }

 private:
  // gives page p to this store alone: allocated if new, copied if a snapshot still holds it
  void makeWritable(std::size_t p) {
    std::shared_ptr<Page>& page = pages_[p];
    if (!page)
      page = std::make_shared<Page>();
    else if (page.use_count() > 1)
      page = std::make_shared<Page>(*page);
    read_[p] = page->data();
    writable_[p] = 1;
  }

  std::vector<std::shared_ptr<Page>> pages_;
  std::vector<const DStarRecord<State>*> read_;  // pages_[p]->data(), or null
  mutable std::vector<std::uint8_t> writable_;   // 1: pages_[p] is this store's alone
};

/// Per-state storage created on demand (for huge implicit graphs such as a coordination
/// diagram, whose full product space must never be allocated).
template <class State>
class HashStore {
 public:
  /// `count` is ignored; records are created when first touched.
  explicit HashStore(std::size_t /*count*/ = 0) {}
  /// The record of x (created NEW on first use).
  DStarRecord<State>& at(State x) { return records_[x]; }
  /// The record of x, or nullptr if never touched.
  const DStarRecord<State>* find(State x) const {
    const auto it = records_.find(x);
    return it == records_.end() ? nullptr : &it->second;
  }
  /// Forgets every record.
  void clear() { records_.clear(); }
  /// Number of states touched so far.
  std::size_t touched() const { return records_.size(); }
  /// Bytes of memory it holds (estimated: a node and a bucket per record).
  std::size_t bytes() const {
    return records_.size() * (sizeof(State) + sizeof(DStarRecord<State>) + 2 * sizeof(void*)) +
           records_.bucket_count() * sizeof(void*);
  }

 private:
  std::unordered_map<State, DStarRecord<State>> records_;
};

/// Stentz's D* over `Graph`, with PROCESS-STATE and MODIFY-COST exactly as in the paper.
template <class Graph, class Store = DenseStore<typename Graph::State>>
class DStar {
 public:
  using State = typename Graph::State;
  static_assert(std::is_unsigned_v<State>, "Graph::State must be an unsigned integer id");
  /// Marks "no state" (the backpointer of a goal).
  static constexpr State kNone = std::numeric_limits<State>::max();
  /// +infinity, the cost of an impossible arc and the h of an unreachable state.
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// A planner over `graph` (which must outlive it); `stateCount` sizes a DenseStore.
  DStar(const Graph& graph, std::size_t stateCount) : graph_(&graph), store_(stateCount) {}

  /// Forgets everything and seeds OPEN with the goal states (h = 0).
  template <class Range>
  void reset(const Range& goals) {
    store_.clear();
    open_.clear();
    keys_.clear();
    freeSlots_.clear();
    expansions_ = 0;
    focused_ = false;
    for (State g : goals) insert(g, 0.0);
  }

  /// Processes states until f_min >= h(robot) or OPEN is empty (the paper's replanning
  /// loop; f = k without a focussing heuristic); at most `limit` expansions. Returns Found,
  /// NoPath or LimitReached.
  PlanStatus computePath(State robot,
                         std::uint64_t limit = std::numeric_limits<std::uint64_t>::max()) {
    focusOn(robot);
    std::uint64_t budget = limit;
    for (;;) {
      const double fMin = minKey();
      if (fMin < 0) break;  // OPEN is empty
      if (fMin >= h(robot)) break;
      if (budget-- == 0) return PlanStatus::LimitReached;
      processState();
    }
    return h(robot) < kInfinity ? PlanStatus::Found : PlanStatus::NoPath;
  }

  /// MODIFY-COST for a state some of whose arc costs changed: re-opens it if CLOSED. Call it
  /// for the head y of every arc x -> y whose cost changed (the state whose value flows on).
  void modifyCost(State y) {
    const auto& r = store_.at(y);
    if (r.open == Record::kClosed) insert(y, r.h);
  }

  /// Makes `robot` the state the focussing heuristic measures from (re-keys OPEN when it
  /// changes; nothing to do for a graph without focus()). computePath() calls it.
  void focusOn(State robot) {
    if constexpr (FocussedGraph<Graph>) {
      if (focused_ && robot == robot_) return;
      focused_ = true;
      robot_ = robot;
      for (Entry& e : open_) e.f = e.k + graph_->focus(robot_, e.x);
      std::make_heap(open_.begin(), open_.end(), later);
    }
  }

  /// PROCESS-STATE (Stentz 1994, figure "PROCESS-STATE") on the state first in OPEN; returns
  /// the smallest OPEN key (f) afterwards, -1 when OPEN is empty.
  double processState() {
    if (minKey() < 0) return -1;
    const double kOld = open_.front().k;
    const State x = popMin();
    ++expansions_;
    double hx = store_.at(x).h;
    // L4-L7: RAISE state: try to lower h(X) through neighbours already optimal
    if (kOld < hx) {
      graph_->forEachSuccessor(x, [&](State y, double cXY) {
        const auto* ry = store_.find(y);
        if (ry == nullptr || ry->open == Record::kNew) return;
        if (ry->h <= kOld && hx > ry->h + cXY) {
          auto& rx = store_.at(x);
          rx.back = y;
          rx.h = hx = ry->h + cXY;
        }
      });
    }
    if (kOld == hx) {
      // L8-L13: LOWER state: propagate h(X) to the neighbours that lead into X
      graph_->forEachPredecessor(x, [&](State y, double cYX) {
        auto& ry = store_.at(y);
        const double viaX = hx + cYX;
        if (ry.open == Record::kNew || (ry.back == x && ry.h != viaX) ||
            (ry.back != x && ry.h > viaX)) {
          ry.back = x;
          insert(y, viaX);
        }
      });
    } else {
      // L14-L23: RAISE state that could not be lowered: propagate the raise, or re-open
      graph_->forEachPredecessor(x, [&](State y, double cYX) {
        auto& ry = store_.at(y);
        const double viaX = hx + cYX;
        if (ry.open == Record::kNew || (ry.back == x && ry.h != viaX)) {
          ry.back = x;
          insert(y, viaX);
        } else if (ry.back != x && ry.h > viaX) {
          insert(x, hx);  // L20
        }
      });
      graph_->forEachSuccessor(x, [&](State y, double cXY) {
        const auto* ry = store_.find(y);
        if (ry == nullptr || ry->open != Record::kClosed) return;
        // L22-L23 (the paper: b(Y) != X, h(X) > h(Y) + c(Y,X), t(Y) = CLOSED, h(Y) > k_old)
        if (ry->back != x && hx > ry->h + cXY && ry->h > kOld) insert(y, ry->h);
      });
    }
    return minKey();
  }

  /// h(x): cost from x to the goal (infinity if unknown or unreachable).
  double h(State x) const {
    const auto* r = store_.find(x);
    return r == nullptr || r->open == Record::kNew ? kInfinity : r->h;
  }
  /// The tag of x.
  DStarTag tag(State x) const {
    const auto* r = store_.find(x);
    return r == nullptr ? DStarTag::New : r->tag();
  }
  /// The backpointer of x (kNone for a goal or an untouched state).
  State back(State x) const {
    const auto* r = store_.find(x);
    return r == nullptr ? kNone : r->back;
  }

  /// The states from `robot` to a goal along backpointers; empty if h(robot) is infinite or
  /// the pointers do not lead to a goal within `maxSteps`.
  std::vector<State> extractPath(State robot, std::size_t maxSteps) const {
    std::vector<State> path;
    if (!(h(robot) < kInfinity)) return path;
    State x = robot;
    path.push_back(x);
    while (back(x) != kNone) {
      if (path.size() > maxSteps) return {};
      x = back(x);
      path.push_back(x);
    }
    if (h(x) != 0.0) return {};
    return path;
  }

  /// The smallest OPEN key, or -1 when OPEN is empty: k_min (the paper's GET-KMIN) without a
  /// focussing heuristic, f_min = min(k + focus) with one.
  double minKey() {
    dropStale();
    return open_.empty() ? -1.0 : open_.front().f;
  }
  /// PROCESS-STATE calls so far since reset().
  std::uint64_t expansions() const { return expansions_; }
  /// Entries currently in the OPEN heap (including superseded ones not yet dropped).
  std::size_t openSize() const { return open_.size(); }
  /// The per-state storage.
  const Store& store() const { return store_; }
  /// Bytes of memory it holds: the store, the OPEN heap and the keys of OPEN states.
  std::size_t bytes() const {
    return store_.bytes() + open_.capacity() * sizeof(Entry) + keys_.capacity() * sizeof(double) +
           freeSlots_.capacity() * sizeof(std::uint32_t);
  }

 private:
  using Record = DStarRecord<State>;
  struct Entry {
    double f;  // k + focus(robot, x); equal to k without focus
    double k;
    State x;
  };
  // min-heap on (f, larger k first, state id): deterministic ties
  static bool later(const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.k != b.k) return a.k < b.k;
    return a.x > b.x;
  }

  // INSERT(X, h_new) from the paper
  void insert(State x, double hNew) {
    auto& r = store_.at(x);
    double k;
    const bool wasOpen = r.open >= 2;
    if (r.open == Record::kNew)
      k = hNew;
    else if (wasOpen)
      k = std::min(keys_[r.open - 2], hNew);
    else
      k = std::min(r.h, hNew);
    r.h = hNew;
    const bool wasOpenWithKey = wasOpen && keys_[r.open - 2] == k;
    if (wasOpen) {
      keys_[r.open - 2] = k;
    } else if (!freeSlots_.empty()) {
      r.open = freeSlots_.back() + 2;
      freeSlots_.pop_back();
      keys_[r.open - 2] = k;
    } else {
      r.open = static_cast<std::uint32_t>(keys_.size()) + 2;
      keys_.push_back(k);
    }
    // a state whose key is infinite stays OPEN but out of the heap: it could only be taken
    // after every finite key, when the stop condition already holds, and expanding it would
    // change nothing (its h is infinite); once its key drops it is pushed
    if (!wasOpenWithKey && k < kInfinity) {
      double f = k;
      if constexpr (FocussedGraph<Graph>) {
        if (focused_) f = k + graph_->focus(robot_, x);
      }
      open_.push_back({f, k, x});
      std::push_heap(open_.begin(), open_.end(), later);
    }
  }

  // pops heap entries that no longer describe an OPEN state with that key
  void dropStale() {
    while (!open_.empty()) {
      const Entry& top = open_.front();
      const auto* r = store_.find(top.x);
      if (r->open >= 2 && keys_[r->open - 2] == top.k) return;
      std::pop_heap(open_.begin(), open_.end(), later);
      open_.pop_back();
    }
  }

  // MIN-STATE + DELETE: removes the state with the smallest key (call after minKey())
  State popMin() {
    const State x = open_.front().x;
    std::pop_heap(open_.begin(), open_.end(), later);
    open_.pop_back();
    auto& r = store_.at(x);
    if (r.open >= 2) freeSlots_.push_back(r.open - 2);
    r.open = Record::kClosed;
    return x;
  }

  const Graph* graph_;
  Store store_;
  std::vector<Entry> open_;
  std::vector<double> keys_;              // k of each OPEN state, by its record's slot
  std::vector<std::uint32_t> freeSlots_;  // slots of keys_ no OPEN state uses
  std::uint64_t expansions_ = 0;
  bool focused_ = false;  // robot_ is set (focussed graphs only)
  State robot_ = 0;       // the state focus() measures from
};

}  // namespace fleet
