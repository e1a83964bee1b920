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
// Each thread keeps its own scratch arrays, reset by generation stamps, so a search costs what
// it visits, not the size of the plant.
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

// Extra weight per arc, kept sparse: only the arcs that carry some are listed.
class ArcSurcharges {
 public:
  explicit ArcSurcharges(int num_arcs) : extra_(num_arcs, 0) {}
  void add(int arc, long weight);
  void raise_to(int arc, long weight);  // extra(arc) = max(extra(arc), weight)
  long extra(int arc) const { return extra_[arc]; }
  const std::vector<int>& arcs() const { return touched_; }  // arcs with extra > 0, in order of first weight
  void clear();

 private:
  std::vector<long> extra_;
  std::vector<int> touched_;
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

}  // namespace agvroute
