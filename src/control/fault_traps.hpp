#pragma once
// Traps a fault makes (control/faults.hpp): with a broken-down AGV's node or a blocked node or
// road segment out of use, some nodes of a one-way plant (or of a dead end behind the obstacle)
// can no longer reach the rest of the plant. An AGV that drives into such a node stays there
// until the obstacle clears, and the queue it starts spills back onto the roads everyone needs
// (the one-way default plant jammed 14 of 20 AGVs for 90 periods behind one broken AGV). The
// controllers therefore keep every AGV out of a trap (even one whose goal is inside), as a fleet
// manager fences off the part of a floor that a stopped vehicle closes.
//
// The rest of the plant is the largest strongly connected part of the roads that stay open;
// a node is trapped when it is open and cannot reach that part.
#include <vector>

#include "control/fleet_snapshot.hpp"

namespace agvroute {

struct FaultTraps {
  std::vector<bool> trapped;  // per node; empty when nothing is out of use
  long steps = 0;             // how long the longest-lasting obstacle stays (a bound on the trap's life)
  bool any() const { return !trapped.empty(); }
};

// The trapped nodes of the snapshot's faults (broken-down AGVs and blocked nodes and segments).
FaultTraps fault_traps(const FleetSnapshot& fleet);

}  // namespace agvroute
