#pragma once
// A master control and a fleet of virtual AGVs run together over the in-memory hub
// (vda5050/memory_link.hpp), in simulated time: every step all messages are delivered until
// none are left (the master releasing what became free on the way), then the AGVs drive one
// step; every `horizon` steps the master plans a period. For tests and measurements without a
// broker.
#include <vector>

#include "control/faults.hpp"
#include "vda5050/fleet_sim.hpp"
#include "vda5050/master_control.hpp"
#include "vda5050/memory_link.hpp"

namespace agvroute::vda5050 {

struct MemoryRunResult {
  std::vector<std::vector<int>> positions;  // [step][agv] node index, step 0 .. periods * horizon
  int collisions = 0;                       // by the independent step checker (control/checker.hpp)
  int invalid_messages = 0;                 // by the validators, over every message published
  long messages = 0;
  MasterStats master;
  FaultLog faults;
};

// Runs `periods` periods; AGV `drop_agv` (>= 0) loses its connection at step `drop_step` for good.
MemoryRunResult run_in_memory(const Plant& plant, const MasterConfig& master, const FleetSimConfig& fleet, int periods,
                              int drop_agv = -1, int drop_step = -1);

}  // namespace agvroute::vda5050
