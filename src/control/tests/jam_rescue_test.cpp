// The jam rescue (control/jam_rescue.hpp): it leaves the optimiser's plan alone while nothing
// is stuck, gets stuck AGVs out, with valid moves only, and keeps a run on a plant of dead-end
// spurs from jamming, which it does without the rescue.
#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/jam_rescue.hpp"
#include "control/simulator.hpp"
#include "plant/generate.hpp"
#include "policy_test_support.hpp"
#include "testing/small_plants.hpp"

using namespace agvroute;
using namespace agvroute::testing;

namespace {

ControllerSetup setup_for(int agvs, int rescue_after = 2) {
  ControllerSetup setup;
  setup.agvs = agvs;
  setup.traffic.rescue_after = rescue_after;
  return setup;
}

// Everyone waits where they are for `steps` steps: the plan of an optimiser that is jammed.
PlannedMoves waiting(const FleetSnapshot& fleet, int steps) {
  PlannedMoves moves;
  for (int i = 0; i < fleet.size(); ++i) moves.nodes.push_back(std::vector<int>(steps, fleet.agv(i).node));
  return moves;
}

// Greedy's runs with a part of the rescue (`on`) and without it (`off`).
std::pair<SimulationResult, SimulationResult> greedy_with_and_without(const Plant& plant, const SimulationConfig& on,
                                                                      const SimulationConfig& off) {
  auto with = make_controller("greedy", {});
  auto without = make_controller("greedy", {});
  return {simulate(plant, *with, on), simulate(plant, *without, off)};
}

}  // namespace

TEST(JamRescue, LeavesThePlanAloneWhileNothingIsStuck) {
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  JamRescue rescue;
  rescue.start(plant, distances, setup_for(2));
  FleetSnapshot fleet = fleet_of(plant, distances, {{0, 8}, {9, -1}});
  PlannedMoves moves = waiting(fleet, 3);
  const auto before = moves.nodes;
  EXPECT_FALSE(rescue.apply(fleet, moves));
  EXPECT_EQ(moves.nodes, before);
}

TEST(JamRescue, HeadOnInACorridorBothGetThroughWithValidMoves) {
  // A at the west end wants the east end, B next to it wants the west end; the only place to
  // pass is the pocket at node 4. The "optimiser" keeps planning to wait.
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  for (int rescue_after : {2, 0}) {
    JamRescue rescue;
    rescue.start(plant, distances, setup_for(2, rescue_after));
    std::vector<int> at = {plant.index_of(0), plant.index_of(1)};
    std::vector<int> goal = {plant.index_of(8), plant.index_of(0)};
    std::vector<int> stall = {0, 0};
    int arrived = 0;
    for (int period = 0; period < 60 && arrived < 2; ++period) {
      std::vector<AgvStatus> status(2);
      for (int i = 0; i < 2; ++i) {
        status[i].node = at[i];
        status[i].goal = goal[i];
        status[i].stall_periods = stall[i];
      }
      const FleetSnapshot fleet(plant, distances, period, 3 * period, status);
      PlannedMoves moves = waiting(fleet, 3);
      rescue.apply(fleet, moves);
      const std::vector<int> start = at;
      for (int k = 0; k < 3; ++k) {
        const std::vector<int> before = at;
        for (int i = 0; i < 2; ++i) at[i] = moves.nodes[i][k];
        ASSERT_EQ(count_step_violations(plant, before, at), 0);
        for (int i = 0; i < 2; ++i)
          if (goal[i] >= 0 && at[i] == goal[i]) goal[i] = -1, ++arrived;
      }
      for (int i = 0; i < 2; ++i) stall[i] = goal[i] >= 0 && at[i] == start[i] ? stall[i] + 1 : 0;
    }
    if (rescue_after > 0)
      EXPECT_EQ(arrived, 2);
    else
      EXPECT_EQ(arrived, 0);  // switched off, the jam stays
  }
}

TEST(JamRescue, KeepsAFishboneRunFromStalling) {
  GenerateOptions o;
  o.family = "fishbone";
  o.width = 4;
  const Plant plant = Plant::from_json(generate_plant(o), "fishbone");
  SimulationConfig config;
  config.agvs = 10;
  config.iterations = 120;
  config.traffic.pibt_candidates = false;  // the rescue alone
  config.traffic.congestion_price = 0;     // the jam as found (congestion prices shorten it,
  config.task_swaps = false;               // and so do task swaps)
  SimulationConfig off = config;
  off.traffic.rescue_after = 0;
  const auto [with, without] = greedy_with_and_without(plant, config, off);
  EXPECT_EQ(with.collisions, 0);
  // Not a proof of the 10-period bound (docs/deadlocks.md says where the argument ends), but
  // the jam is gone: without the rescue some AGV gets no closer to its goal for most of the run
  // (standing, or since corridors that are the only way have no flow, going back and forth).
  EXPECT_LE(with.max_stall_periods, 20);
  EXPECT_GT(without.max_no_progress_periods, 60);
  EXPECT_LT(with.max_no_progress_periods, 60);
  EXPECT_GT(with.completed_tasks, without.completed_tasks);
}

TEST(JamRescue, AgvsThatAreNotStuckKeepTheOptimisersPlanUnlessPushed) {
  // A is stuck at the west end; C, far off in the east with a task, was planned to wait (the
  // optimiser's choice, say to let someone pass). The rescue moves A and leaves C's plan.
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  JamRescue rescue;
  rescue.start(plant, distances, setup_for(2));
  std::vector<AgvStatus> status(2);
  status[0].node = plant.index_of(0);
  status[0].goal = plant.index_of(8);
  status[0].stall_periods = 3;
  status[1].node = plant.index_of(7);
  status[1].goal = plant.index_of(0);
  const FleetSnapshot fleet(plant, distances, 5, 15, status);
  PlannedMoves moves = waiting(fleet, 3);
  ASSERT_TRUE(rescue.apply(fleet, moves));
  EXPECT_EQ(moves.nodes[0], (std::vector<int>{plant.index_of(1), plant.index_of(2), plant.index_of(3)}));
  EXPECT_EQ(moves.nodes[1], std::vector<int>(3, plant.index_of(7)));  // plain PIBT would head west
}

namespace {

// A one-way ring 0 -> 1 -> ... -> 7 -> 0 with a two-way dead-end spur 2 - 10 - 11 - 12 - 13
// off node 2; stations at 6 (on the ring), 12 and 13 (the tip).
Plant ring_with_spur() {
  nlohmann::json doc = {{"name", "ring-with-spur"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int i = 0; i < 8; ++i) doc["nodes"].push_back({{"id", i}, {"x", i}, {"y", 0}, {"station", i == 6}});
  for (int i = 10; i < 14; ++i) doc["nodes"].push_back({{"id", i}, {"x", 2}, {"y", i - 9}, {"station", i >= 12}});
  for (int i = 0; i < 8; ++i) doc["edges"].push_back({{"from", i}, {"to", (i + 1) % 8}});
  doc["edges"].push_back({{"from", 2}, {"to", 10}, {"bidirectional", true}});
  for (int i = 10; i < 13; ++i) doc["edges"].push_back({{"from", i}, {"to", i + 1}, {"bidirectional", true}});
  return Plant::from_json(doc, "ring-with-spur");
}

}  // namespace

TEST(JamRescue, InADeadEndTheAgvAtTheTipLeadsOut) {
  // A stands at the tip (13) and must get out to 6; B, C and D behind it all want to go deeper
  // (13, 13, 12). Only A can lead: whoever else goes first pushes the others deeper in and
  // fixes A in place. With the leader search A leads in every period and keeps the lead: it
  // comes out all the way (13 -> 12 -> 11 -> 10), instead of being pushed back to the tip in the
  // second step by the next in the order; without the search (the period's random order alone)
  // only when it happens to be drawn first.
  const Plant plant = ring_with_spur();
  const DistanceTable distances(plant);
  for (bool search : {true, false}) {
    int led_out = 0;
    for (int period = 0; period < 24; ++period) {
      JamRescue rescue;
      rescue.start(plant, distances, setup_for(4));
      rescue.set_leader_search(search);
      std::vector<AgvStatus> status(4);
      const int at[] = {13, 12, 11, 10}, goal[] = {6, 13, 13, 12};
      for (int i = 0; i < 4; ++i) {
        status[i].node = plant.index_of(at[i]);
        status[i].goal = plant.index_of(goal[i]);
        status[i].stall_periods = 3;
      }
      const FleetSnapshot fleet(plant, distances, period, 3 * period, status);
      PlannedMoves moves = waiting(fleet, 3);
      ASSERT_TRUE(rescue.apply(fleet, moves));
      std::vector<int> now(4);
      for (int i = 0; i < 4; ++i) now[i] = status[i].node;
      for (int k = 0; k < 3; ++k) {
        std::vector<int> next(4);
        for (int i = 0; i < 4; ++i) next[i] = moves.nodes[i][k];
        ASSERT_EQ(count_step_violations(plant, now, next), 0);
        now = next;
      }
      led_out += moves.nodes[0] == std::vector<int>{plant.index_of(12), plant.index_of(11), plant.index_of(10)};
    }
    if (search)
      EXPECT_EQ(led_out, 24);
    else
      EXPECT_LT(led_out, 24);  // the random order picks A first about one period in four
  }
}

TEST(JamRescue, GoesOnPastTheDropOffToTheReservedPickUpAsTheRoutesDo) {
  // A, loaded and stuck next to its drop-off (0), has its next task's pick-up (8) reserved
  // (AgvStatus::after_dropoff). In the rescued period it drops off in the first step and heads
  // for 8 in the next two, as its goal routes would; it does not stand at 0 as an idle AGV.
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  JamRescue rescue;
  rescue.start(plant, distances, setup_for(1));
  std::vector<AgvStatus> status(1);
  status[0].node = plant.index_of(1);
  status[0].goal = plant.index_of(0);
  status[0].loaded = true;
  status[0].after_dropoff = plant.index_of(8);
  status[0].stall_periods = 3;
  const FleetSnapshot fleet(plant, distances, 4, 12, status);
  PlannedMoves moves = waiting(fleet, 3);
  ASSERT_TRUE(rescue.apply(fleet, moves));
  EXPECT_EQ(moves.nodes[0], (std::vector<int>{plant.index_of(0), plant.index_of(1), plant.index_of(2)}));
}

TEST(JamRescue, LeadsAnAgvThatMovesButGetsNoCloser) {
  // A at the west end has moved every period but come no closer to the east end for 8 periods
  // (back and forth: a livelock). Its stall count is 0, so only the progress count says it is
  // stuck; the rescue leads it east. With the progress count switched off, it does not.
  const Plant plant = testkit::corridor_with_pocket();
  const DistanceTable distances(plant);
  for (int no_progress : {8, 0}) {
    ControllerSetup setup = setup_for(1);
    setup.traffic.rescue_no_progress = no_progress;
    JamRescue rescue;
    rescue.start(plant, distances, setup);
    std::vector<AgvStatus> status(1);
    status[0].node = plant.index_of(0);
    status[0].goal = plant.index_of(8);
    status[0].no_progress_periods = 8;
    const FleetSnapshot fleet(plant, distances, 9, 27, status);
    PlannedMoves moves = waiting(fleet, 3);
    if (no_progress > 0) {
      ASSERT_TRUE(rescue.apply(fleet, moves));
      EXPECT_EQ(moves.nodes[0], (std::vector<int>{plant.index_of(1), plant.index_of(2), plant.index_of(3)}));
    } else {
      EXPECT_FALSE(rescue.apply(fleet, moves));
    }
  }
}

TEST(JamRescue, GetsALivelockedRunGoing) {
  // Found on the repo's two-way warehouse: with greedy, two AGVs go back and forth between three
  // nodes for the whole run while the others circle the ring; every AGV moves, so no stall count
  // grows and no deadlock is seen. The progress count sees it, and the rescue ends it.
  const Plant plant = Plant::load(std::string(AGVROUTE_SOURCE_DIR) + "/plants/warehouse-two-way.json");
  SimulationConfig config;
  config.agvs = 20;
  config.iterations = 200;
  config.seed = 3;
  config.traffic.congestion_price = 0;  // the livelock as found: with congestion prices it does not arise,
  config.task_swaps = false;            // nor with task swaps
  config.dispatch = TaskDispatch::first_come;  // nor with the assignment
  SimulationConfig off = config;
  off.traffic.rescue_no_progress = 0;
  const auto [with, without] = greedy_with_and_without(plant, config, off);
  EXPECT_GT(without.max_no_progress_periods, 100);
  EXPECT_LE(without.max_stall_periods, 10);  // what the stall count alone sees
  EXPECT_LE(with.max_no_progress_periods, 40);
  EXPECT_GT(with.completed_tasks, 2 * without.completed_tasks);
  EXPECT_EQ(with.collisions, 0);
}
