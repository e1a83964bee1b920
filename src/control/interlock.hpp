#pragma once
// The per-step interlock: safety that does not depend on punctuality. It is the reservation
// discipline of fleet managers such as openTCS (an AGV enters a node or segment only once it
// holds it, and holds nothing it has not reached), in our step model: in each step an AGV
// moves to the node its plan names only if
//   - it can move (not delayed, not broken down), the node is next to it by an arc, and the
//     node and the road segment are not blocked;
//   - no other AGV will be on that node after the step (one standing there that does not
//     leave, or another one moving in);
//   - no other AGV uses the same road segment in the step (a head-on swap).
// Otherwise it holds where it is. Holding can take a node away from an AGV that meant to
// follow, so the rule is applied until nothing changes; since every round only stops AGVs, it
// ends within as many rounds as there are AGVs, and the result has no two AGVs on one node and
// no two on one segment whatever the plan and the faults were (docs/faults.md).
#include <vector>

#include "plant/plant.hpp"

namespace agvroute {

struct InterlockInput {
  const std::vector<int>* before = nullptr;   // node index of each AGV
  const std::vector<int>* wanted = nullptr;   // where its plan sends it this step
  const std::vector<bool>* may_move = nullptr;        // false: delayed or broken down
  const std::vector<bool>* node_blocked = nullptr;    // per node; may be null
  const std::vector<bool>* segment_blocked = nullptr; // per segment; may be null
};

struct InterlockResult {
  std::vector<int> after;    // where each AGV is after the step
  std::vector<bool> held;    // it could move and wanted to, but the interlock kept it
};

InterlockResult interlock(const Plant& plant, const InterlockInput& input);

}  // namespace agvroute
