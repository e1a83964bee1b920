#pragma once
// Traffic blocks on single-lane two-way corridors (issue 6, docs/deadlocks.md).
//
// A corridor is a maximal chain of nodes that have at most two neighbours, all over two-way
// roads: an aisle, a spur, a lane between two junctions. Two AGVs that meet head-on in one
// have no way past each other, and the paper's d* objective never sends one back (backing
// up is zero-sum), so the fleet jams. Fleet managers solve this with blocks (openTCS's
// "single vehicle" and "same direction" blocks); here they are derived from the plant and
// handed to the optimisation as per-AGV closed arcs, so every solver obeys them:
//
//   - a corridor with two ends is a same-direction block: while AGVs are in it, all travel
//     the same way, and the arcs against that flow (its far end's entry included) are closed
//     to everyone. An AGV inside whose goal lies behind it goes on and around: the remaining
//     distance d* is measured with the closed arcs (routing/candidates.hpp), so going on is
//     progress for it. The flow turns only once the corridor is empty; when AGVs have waited
//     `drain_after` periods at the closed end, the open end closes too, so it empties.
//   - a dead end is a stack, filled and emptied last in, first out: the requester nearest its
//     entry (nobody stands between it and the entry) may go in when the dead end is empty, or
//     when every AGV inside is deeper in than the deepest point it must reach (its goal, and
//     its drop-off if that is in here too); while it is still heading in, the arc onto that
//     point is closed to the AGVs deeper in, so they cannot come up and meet it. So nobody
//     inside ever needs to get past anybody. (With stack_entry off: one AGV at a time.) When
//     a new task does send an AGV past one deeper in, nobody else enters until the yield rule
//     has sorted them out (control/yielding.hpp).
//   - nobody outside a block may end a route on the junction its AGVs come out onto, so a
//     queue for a block never plugs the block's own exit.
#include <vector>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"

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
    std::vector<End> ends;   // one (dead end) or two (through)
  };

  explicit CorridorMap(const Plant& plant);
  int corridor_of(int node) const { return corridor_[node]; }  // -1 outside corridors
  int position(int node) const { return position_[node]; }     // index in its corridor's nodes
  const std::vector<Corridor>& corridors() const { return corridors_; }

 private:
  std::vector<int> corridor_, position_;
  std::vector<Corridor> corridors_;
};

// The path an AGV at `node` heading for `goal` takes by preferred_next, `node` included.
std::vector<int> preferred_path(const Plant& plant, const DistanceTable& distances, int node, int goal);

class TrafficBlocks {
 public:
  // stack_entry: a dead end takes a further AGV while the ones inside are all deeper in than
  // where it has to go (last in, first out); otherwise one AGV at a time.
  explicit TrafficBlocks(const Plant& plant, bool stack_entry = true, int drain_after = 2);
  const CorridorMap& corridors() const { return map_; }
  // `fleet` comes with node, goal and rank set; this sets closed_arcs and no_stop, and keeps
  // the blocks' state (flow directions, owners, waiting times) for the next period.
  void apply(const Plant& plant, const DistanceTable& distances, std::vector<AgvPlanState>& fleet, int horizon);
  // After apply: the AGV that holds the block AGV `agv` is heading into (so `agv` waits for
  // it), or -1. Two AGVs that each hold the block the other needs are a head-on meeting
  // for the yield rule (control/yielding.hpp), like two AGVs nose to nose.
  int holder_ahead(int agv) const { return agv < static_cast<int>(holder_ahead_.size()) ? holder_ahead_[agv] : -1; }

 private:
  CorridorMap map_;
  std::vector<int> flow_to_;             // through corridors: end index the traffic flows to, -1 free
  std::vector<std::vector<int>> held_;   // [corridor][end]: periods a requester has waited there
  std::vector<int> holder_ahead_;
  int drain_after_;
  bool stack_entry_;
};

}  // namespace agvroute
