// Traps a fault makes (control/fault_traps.hpp) and what keeping out of them does for the rest
// of the fleet: with one AGV broken down for 100 periods on the one-way default plant, no AGV
// that has an open way to its goal stalls for more than 10 periods (docs/faults.md).
#include <algorithm>

#include <gtest/gtest.h>

#include "control/fault_traps.hpp"
#include "control/policies/fault_obstacles.hpp"
#include "control/simulator.hpp"
#include "control/tests/policy_test_support.hpp"

namespace agvroute {
namespace {

// A one-way ring 0 -> 1 -> 2 -> 3 -> 0 and a one-way branch 1 -> 4 -> 5 -> 6 -> 2; stations 0, 5.
Plant ring_with_branch() {
  nlohmann::json doc = {{"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int i = 0; i < 7; ++i) doc["nodes"].push_back({{"id", i}, {"x", i}, {"y", i % 2}, {"station", i == 0 || i == 5}});
  for (auto [a, b] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}, {1, 4}, {4, 5}, {5, 6}, {6, 2}})
    doc["edges"].push_back({{"from", a}, {"to", b}});
  return Plant::from_json(doc, "ring with branch");
}

TEST(FaultTraps, ABrokenAgvTrapsTheNodesThatOnlyLeadThroughIt) {
  const Plant plant = ring_with_branch();
  const DistanceTable distances(plant);
  std::vector<AgvStatus> agvs(3);
  agvs[0].node = plant.index_of(6), agvs[0].broken_steps = 50;  // blocks the branch's way out
  agvs[1].node = plant.index_of(3), agvs[1].goal = plant.index_of(0);
  agvs[2].node = plant.index_of(0), agvs[2].goal = plant.index_of(5);
  const FleetSnapshot fleet(plant, distances, 0, 0, agvs);
  const FaultTraps traps = fault_traps(fleet);
  ASSERT_TRUE(traps.any());
  EXPECT_EQ(traps.steps, 50);
  for (int id = 0; id < 7; ++id) EXPECT_EQ(traps.trapped[plant.index_of(id)], id == 4 || id == 5) << "node " << id;
  // Nobody drives into the branch, not even AGV 2 whose goal is in there (it would stay).
  TrafficDecisions d(3);
  FaultObstacles().apply(fleet, d);
  const int entry = plant.arc_between(plant.index_of(1), plant.index_of(4));
  EXPECT_EQ(testing::surcharge_of(d.restrictions[1], entry), 50);
  EXPECT_EQ(testing::surcharge_of(d.restrictions[2], entry), 50);
  TrafficDecisions off(3);
  FaultObstacles(false).apply(fleet, off);
  EXPECT_FALSE(testing::closes(off.restrictions[1], entry));
  // Nothing is trapped on a fault-free floor.
  agvs[0].broken_steps = 0;
  EXPECT_FALSE(fault_traps(FleetSnapshot(plant, distances, 0, 0, agvs)).any());
}

// The figure on the default plant, 20 AGVs, seed 1: one AGV broken down for 300 steps
// (100 periods). With AGVs kept out of the trap no AGV with an open way to its goal stalls for
// more than 10 periods; without it (fault_traps = false) the fleet jams behind the broken AGV.
TEST(FaultTraps, OneBrokenAgvDoesNotStallTheRestOfTheFleet) {
  const Plant plant = Plant::default_plant();
  struct Case {
    const char* solver;
    int t, agv;
  };
  int worst_off = 0;
  for (const Case& c : {Case{"exact", 30, 0}, Case{"exact", 450, 3}, Case{"greedy", 900, 9}}) {
    for (bool keep_out : {true, false}) {
      SimulationConfig config;
      config.agvs = 20;
      config.iterations = 400;
      config.seed = 1;
      config.faults.scheduled_breakdowns.push_back({c.t, c.agv, 300});
      config.traffic.fault_traps = keep_out;
      // Routes past the drop-off also keep most AGVs clear of a trap (they leave the one-way
      // lanes sooner), and the jam rescue (which leads the stuck AGV at a dead end's tip out
      // first) gets the trapped ones out again, so the control run switches all three off to
      // show the bound can fail.
      if (!keep_out) {
        config.candidates.onward_past_dropoff = false;
        config.traffic.rescue_after = 0;
      }
      SolverOptions options;
      auto controller = make_controller(c.solver, options);
      const SimulationResult result = simulate(plant, *controller, config);
      EXPECT_EQ(result.collisions, 0);
      if (keep_out)
        EXPECT_LE(result.faults.max_stall_not_fault_bound, 10) << c.solver << " " << c.t << "," << c.agv;
      else
        worst_off = std::max(worst_off, result.faults.max_stall_not_fault_bound);
    }
  }
  EXPECT_GT(worst_off, 10);  // the test can fail: without the rules the bound does not hold
}

}  // namespace
}  // namespace agvroute
