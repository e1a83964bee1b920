#pragma once
// The single-lane corridors of a plant, and who is in or heading into each one.
//
// A corridor is a maximal chain of nodes that have at most two neighbours, all over two-way
// roads: an aisle, a spur, a lane between two junctions. Two AGVs that meet head-on in one
// have no way past each other. Fleet managers give such stretches blocks (openTCS's "single
// vehicle" and "same direction" blocks, openTCS user's guide, "Blocks"); here they are derived
// from the plant. The policies that run them are control/policies/dead_end_stack.hpp and
// control/policies/corridor_flow.hpp.
#include <vector>

#include "control/fleet_snapshot.hpp"
#include "plant/plant.hpp"

namespace agvroute {

class CorridorMap {
 public:
  struct End {
    int inside = -1;   // corridor node at this end
    int outside = -1;  // the junction next to it
    int entry_arc = -1, exit_arc = -1;
  };
  struct Corridor {
    std::vector<int> nodes;  // in order along the chain, from ends[0] on
    std::vector<End> ends;   // one (dead end) or two (through); none for a closed ring
  };

  explicit CorridorMap(const Plant& plant);
  int corridor_of(int node) const { return corridor_[node]; }  // -1 outside corridors
  int position(int node) const { return position_[node]; }     // index in its corridor's nodes
  const std::vector<Corridor>& corridors() const { return corridors_; }
  // Whether through corridor c's end `from` reaches its other end by another way: a path from
  // the junction outside `from` to the junction outside the other end that does not enter c.
  // A breadth-first search that stops at the other end, so it is short wherever a way round is.
  bool has_way_round(const Plant& plant, int c, int from) const;

 private:
  std::vector<int> corridor_, position_;
  std::vector<Corridor> corridors_;
};

// AGV `agv` heads into a corridor by its end `end`, `distance` arcs ahead on its preferred path.
struct CorridorRequest {
  int agv, end, distance;
};

// Who is in each corridor and who heads into it next (the first corridor an AGV's preferred
// path enters within 2 periods, after leaving the one it is in).
struct CorridorDemand {
  std::vector<std::vector<int>> occupants;             // [corridor]: AGVs inside, by index
  std::vector<std::vector<CorridorRequest>> requests;  // [corridor]
};
CorridorDemand corridor_demand(const CorridorMap& map, const FleetSnapshot& fleet, int horizon);

// For an AGV inside a through corridor: the end (0 or 1) its preferred path leaves by, or the
// side its goal lies on when the goal is inside; -1 when it is not in a through corridor or idle.
int wanted_end(const CorridorMap& map, const FleetSnapshot& fleet, int agv);

}  // namespace agvroute
