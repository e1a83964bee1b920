#pragma once
// Shortest paths to a goal guided by the plant's distance-to-goal table (DistanceTable, one
// reverse search per goal, kept for the run): the table is an exact heuristic for A* (Hart,
// Nilsson & Raphael 1968) while arcs only get dearer, and a few arcs carry extra weight (the
// penalty method's penalised arcs, closed arcs' surcharges).
//   - A path is the one a Dijkstra search from the start would return (every node reached from
//     the predecessor on a shortest path with the least distance from the start, then the
//     lowest number): with no extra weight it is read off the table's shortest-path DAG from
//     the start; otherwise A* settles the nodes with f <= L (those of every shortest path) and
//     the path is walked back from the goal.
//   - A distance alone stops at the first node from which a shortest path by the table takes
//     no dearer arc (a depth-first search of the table's DAG): from there the table is exact.
// An AGV with closed arcs (traffic blocks shut for it) gets its goal's row recomputed under them
// (WeightedRow: one reverse search over the plant, Dial's buckets, Dial 1969); guided by that
// exact row instead of the table, its searches give the same results without exploring the
// detour region round the closures: route 1 is a walk down the row and d* a look-up.
// Each thread keeps its own scratch arrays, reset by generation stamps, so a search costs what
// it visits, not the size of the plant.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

// Extra weight per arc, kept sparse: only the arcs that carry some are listed. A bit per arc
// says which do, so that the searches' look-ups of the many arcs without any stay in cache.
class ArcSurcharges {
 public:
  explicit ArcSurcharges(int num_arcs) : extra_(num_arcs, 0), weighted_((num_arcs + 63) / 64, 0) {}
  void add(int arc, long weight);
  void raise_to(int arc, long weight);  // extra(arc) = max(extra(arc), weight)
  long extra(int arc) const { return (weighted_[arc >> 6] >> (arc & 63) & 1) != 0 ? extra_[arc] : 0; }
  const std::vector<int>& arcs() const { return touched_; }  // arcs with extra > 0, in order of first weight
  void clear();

 private:
  std::vector<long> extra_;
  std::vector<std::uint64_t> weighted_;  // bit a: extra_[a] > 0
  std::vector<int> touched_;
};

// The distance from every node to `goal` when arc a costs 1 + base.extra(a): a reverse search,
// run lazily (only as far as the nodes asked for) and, given a node to head for, ordered as an A*
// search towards it (the plant's coordinates bound the distance from there), so that the region
// between the two is settled first. Every value returned is exact either way. With an AGV's
// closed arcs as `base`, an exact heuristic for its searches: those that add no weight beyond
// `base` become walks down the row. `base` must outlive the row's use and stay unchanged.
class WeightedRow {
 public:
  static constexpr long kUnreachable = std::numeric_limits<long>::max() / 4;
  explicit WeightedRow(const Plant& plant);
  void compute(int goal, const ArcSurcharges& base, int toward = -1);  // starts the row over
  long at(int node);  // the distance to the goal, kUnreachable if there is no way
  // at(node) if that is at most `limit`, else a number above `limit`; settles only as far as
  // it takes to tell.
  long at_most(int node, long limit);
  // A lower bound of at(node) from what is settled so far (exact where known(node)).
  long lower_bound(int node) const;
  bool known(int node) const { return seen_[node] == now_ + 1; }
  int goal() const { return goal_; }
  // The plant's arcs, flat (the searches walk these instead of the plant's lists): an in-arc's
  // node is its tail, an out-arc's its head.
  struct Hop {
    int node, arc;
  };
  int in_begin(int v) const { return in_begin_[v]; }
  int in_end(int v) const { return in_begin_[v + 1]; }
  const Hop& in_hop(int k) const { return in_[k]; }
  int out_begin(int v) const { return out_begin_[v]; }
  int out_end(int v) const { return out_begin_[v + 1]; }
  const Hop& out_hop(int k) const { return out_[k]; }
  const ArcSurcharges& base() const { return *base_; }

 private:
  bool settle_next();  // settles the next node; false when none is left
  long bound(int node) const;  // a lower bound of the distance from `toward_` to `node`
  const Plant& plant_;
  double reach_ = 1;  // the longest arc, in coordinate units (|dx| + |dy|)
  double scale_ = 1, tx_ = 0, ty_ = 0;  // bound = (|x - tx| + |y - ty|) * scale
  std::vector<int> in_begin_, out_begin_;  // in_[in_begin_[v] .. in_begin_[v + 1]), likewise out_
  std::vector<Hop> in_, out_;
  std::vector<double> xy_;  // node coordinates, x then y
  int goal_ = -1, toward_ = -1;
  const ArcSurcharges* base_ = nullptr;
  std::vector<long> row_;  // exact where seen_ is now_ + 1, an upper bound where it is now_
  std::vector<unsigned> seen_;
  unsigned now_ = 0;
  std::vector<std::vector<int>> buckets_;  // [key % size], key = distance + bound
  std::vector<std::pair<long, int>> far_;  // (key, node), a heap
  long key_ = 0;  // every node not yet settled has distance + bound >= key_
  bool exhausted_ = false;  // every node that can reach the goal is settled
  std::size_t cursor_ = 0;
};

struct GuidedPath {
  long length = -1;        // -1: the goal cannot be reached
  std::vector<int> nodes;  // the path's first `max_nodes` nodes (node indices), `from` first
};

// Shortest path from `from` to `goal` when arc a costs 1 + extra.extra(a); ties are broken
// deterministically (the same inputs give the same path on every thread).
GuidedPath guided_shortest_path(const Plant& plant, const DistanceTable& distances, int from, int goal,
                                const ArcSurcharges& extra, int max_nodes);

// The lengths of guided_shortest_path from each of `from` (-1: unreachable); the searches share
// what they learn about the goal, so nearby starts cost little more than one.
std::vector<long> guided_distances(const Plant& plant, const DistanceTable& distances, const std::vector<int>& from,
                                   int goal, const ArcSurcharges& extra);

// The same searches guided by a WeightedRow instead of the plant's table (goal: the row's),
// with the same results; `extra` must weigh every arc at least as much as the row's base.
GuidedPath guided_shortest_path(const Plant& plant, WeightedRow& row, int from, const ArcSurcharges& extra,
                                int max_nodes);
std::vector<long> guided_distances(const Plant& plant, WeightedRow& row, const std::vector<int>& from,
                                   const ArcSurcharges& extra);

}  // namespace agvroute
