#pragma once
// Distances to a goal with extra arc weights priced only near an AGV: inside the ball of nodes
// within `radius` arcs of it an arc costs 1 + extra(a), and from a node outside the ball the way
// on is the plant's table. The windowed route search (routing/windowed_routes.hpp) prices its
// ends by these: a closed corridor near the AGV is priced in (it goes round or waits, as d*
// rates best), one far off is not yet, as in windowed planners (RHCR, Li et al., AAAI 2021),
// which plan only the window against the other agents. The cost is the ball's size, whatever
// the plant's size and however many arcs the traffic policies close.
//
// One reverse Dijkstra inside the ball (Dial's buckets, Dial 1969), started from every ball node
// at the cost of its way out. The value is exact where the extra weights that matter lie inside
// the ball, never above the exact distance with the weights everywhere, and never below the
// table: where some shortest way by the table takes no weighted arc leaving a ball node, it is
// the table's.
#include <vector>

#include "plant/plant.hpp"
#include "routing/guided_search.hpp"

namespace agvroute {

// The nodes within `radius` arcs of `centre` along out-arcs, nearest first. It keeps the
// plant's arcs flat (the searches walk these instead of the plant's lists).
class Ball {
 public:
  explicit Ball(const Plant& plant);
  void compute(int centre, int radius);
  bool contains(int v) const { return stamp_of_[v] == stamp_; }
  const std::vector<int>& nodes() const { return nodes_; }
  struct Hop {
    int node, arc;  // an out-arc's head, or an in-arc's tail
  };
  const Hop* out_begin(int v) const { return out_.data() + out_begin_[v]; }
  const Hop* out_end(int v) const { return out_.data() + out_begin_[v + 1]; }
  const Hop* in_begin(int v) const { return in_.data() + in_begin_[v]; }
  const Hop* in_end(int v) const { return in_.data() + in_begin_[v + 1]; }

 private:
  std::vector<int> out_begin_, in_begin_;
  std::vector<Hop> out_, in_;
  std::vector<int> nodes_;
  std::vector<unsigned> stamp_of_;
  std::vector<int> depth_;
  unsigned stamp_ = 0;
};

class LocalDistances {
 public:
  explicit LocalDistances(const Plant& plant) : value_(plant.num_nodes(), 0) {}
  // Starts over: the ball, the goal and its row, the weights (the ball and the weights must
  // outlive the use and stay unchanged). Settles nothing yet.
  void compute(const Ball& ball, int goal, DistanceTable::Row row, const ArcSurcharges& extra);
  // The distance from `v` on (DistanceTable::kUnreachable or more: no way).
  long at(int v);
  const DistanceTable::Row& row() const { return row_; }
  int goal() const { return goal_; }
  const Ball* ball() const { return ball_; }
  const ArcSurcharges& weights() const { return *extra_; }

 private:
  void settle();  // the distances in the ball, on the first at()
  const Ball* ball_ = nullptr;
  int goal_ = -1;
  DistanceTable::Row row_{nullptr, nullptr};
  const ArcSurcharges* extra_ = nullptr;
  bool settled_ = false, plain_ = true;  // plain: no weighted arc leaves a ball node, the table is exact
  std::vector<long> value_;
  static constexpr long kBuckets = 64;
  std::vector<std::vector<int>> buckets_ = std::vector<std::vector<int>>(kBuckets);  // [key % kBuckets]
  std::vector<std::pair<long, int>> far_;  // (key, node), a heap: keys kBuckets or more ahead
};

}  // namespace agvroute
