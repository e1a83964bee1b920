// Traffic blocks on single-lane corridors, and what they do for the fleet (issue 6).
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/pibt.hpp"
#include "control/simulator.hpp"
#include "control/traffic_blocks.hpp"
#include "routing/candidates.hpp"

namespace agvroute {
namespace {

Plant repo_plant(const char* file) {
  return Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants" / file);
}

bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

AgvPlanState agv_at(const Plant& plant, int node_id, int goal_id, double rank = 0) {
  AgvPlanState s;
  s.node = plant.index_of(node_id);
  s.goal = plant.index_of(goal_id);
  s.rank = rank;
  return s;
}

TEST(CorridorMap, FindsTheAislesOfTheWarehouseAndTheSpursOfTheMixedPlant) {
  const Plant warehouse = repo_plant("warehouse-two-way.json");
  const CorridorMap map(warehouse);
  int dead_ends = 0, through = 0;
  for (const auto& corridor : map.corridors()) {
    dead_ends += corridor.ends.size() == 1;
    through += corridor.ends.size() == 2;
    EXPECT_EQ(corridor.nodes.size(), 6u);  // every aisle: y = 1..6
  }
  EXPECT_EQ(dead_ends, 4);
  EXPECT_EQ(through, 4);
  // The dead-end aisle at x = 3 runs from its mouth (51, next to junction 3) to its tip (56).
  const auto& aisle = map.corridors()[map.corridor_of(warehouse.index_of(51))];
  EXPECT_EQ(aisle.nodes.front(), warehouse.index_of(51));
  EXPECT_EQ(aisle.nodes.back(), warehouse.index_of(56));
  EXPECT_EQ(aisle.ends[0].outside, warehouse.index_of(3));
  EXPECT_EQ(map.corridor_of(warehouse.index_of(3)), -1);  // junctions belong to no corridor

  const Plant mixed = repo_plant("mixed.json");
  const CorridorMap spurs(mixed);
  EXPECT_EQ(spurs.corridors().size(), 8u);
  for (const auto& corridor : spurs.corridors()) EXPECT_EQ(corridor.ends.size(), 1u);
  EXPECT_TRUE(CorridorMap(Plant::default_plant()).corridors().empty());  // all one-way
}

TEST(TrafficBlocks, ADeadEndFillsLastInFirstOutAndItsJunctionStaysClear) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances(plant);
  TrafficBlocks blocks(plant);
  // The dead-end aisle at x = 3: mouth 51 (junction 3), station 52, 53, 54, station 55, tip 56.
  const int entry = plant.arc_between(plant.index_of(3), plant.index_of(51));
  // Two AGVs head for stations in the empty aisle; the nearer one goes in first.
  std::vector<AgvPlanState> fleet{agv_at(plant, 2, 52), agv_at(plant, 1, 55, 0.9)};
  blocks.apply(plant, distances, fleet, 3);
  EXPECT_FALSE(contains(fleet[0].closed_arcs, entry));
  EXPECT_TRUE(contains(fleet[1].closed_arcs, entry));
  EXPECT_TRUE(contains(fleet[1].no_stop, plant.index_of(3)));
  EXPECT_EQ(blocks.holder_ahead(1), 0);
  // Once the first is inside, the second (bound deeper than the first stands) may not follow,
  // nor wait on the junction.
  fleet = {agv_at(plant, 51, 52), agv_at(plant, 2, 55, 0.9)};
  blocks.apply(plant, distances, fleet, 3);
  EXPECT_TRUE(fleet[0].closed_arcs.empty() && fleet[0].no_return_arcs.empty());
  EXPECT_TRUE(contains(fleet[1].closed_arcs, entry));
  const RoutingProblem problem = build_problem(plant, distances, fleet, CandidateOptions{});
  for (const auto& route : problem.routes[1]) {  // its routes stop short of the junction
    EXPECT_NE(route.nodes.back(), 3);
    EXPECT_FALSE(contains(route.nodes, 51));
  }
  // But one bound for 52 may follow an AGV that is deeper in (at 54, going on to 55), and that
  // one may not come back up onto 52 while the newcomer is on its way there.
  fleet = {agv_at(plant, 54, 55), agv_at(plant, 2, 52)};
  blocks.apply(plant, distances, fleet, 3);
  EXPECT_FALSE(contains(fleet[1].closed_arcs, entry));
  EXPECT_TRUE(contains(fleet[0].closed_arcs, plant.arc_between(plant.index_of(53), plant.index_of(52))));
  // One at a time when stacking is off.
  TrafficBlocks single(plant, /*stack_entry=*/false);
  single.apply(plant, distances, fleet, 3);
  EXPECT_TRUE(contains(fleet[1].closed_arcs, entry));
}

TEST(TrafficBlocks, ACorridorFlowsOneWayAndWhoeverIsInsideGoesOnAndRound) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  const DistanceTable distances(plant);
  TrafficBlocks blocks(plant);
  // Through aisle x = 6: 57 (bottom, junction 6) .. 62 (top, junction 63 on the back road).
  // AGV 0 (high priority) heads up to 61; AGV 1, above it, has its goal 58 behind it;
  // AGV 2 waits on the top junction to come down.
  std::vector<AgvPlanState> fleet{agv_at(plant, 59, 61, 0.9), agv_at(plant, 60, 58, 0.1), agv_at(plant, 63, 58, 0.5)};
  blocks.apply(plant, distances, fleet, 3);
  const int down = plant.arc_between(plant.index_of(60), plant.index_of(59));
  const int in_from_top = plant.arc_between(plant.index_of(63), plant.index_of(62));
  EXPECT_TRUE(contains(fleet[1].no_return_arcs, down));
  EXPECT_TRUE(contains(fleet[2].closed_arcs, in_from_top));
  EXPECT_TRUE(contains(fleet[2].no_stop, plant.index_of(63)));

  const RoutingProblem problem = build_problem(plant, distances, fleet, CandidateOptions{});
  auto best = [&](int agv) {
    const auto& group = problem.routes[agv];
    return *std::min_element(group.begin(), group.end(),
                             [](const auto& a, const auto& b) { return a.cost < b.cost; });
  };
  // AGV 1 cannot turn back, so its best route carries on up and out.
  const CandidateRoute going_on = best(1);
  EXPECT_GT(going_on.nodes.size(), 1u);
  EXPECT_EQ(going_on.nodes[1], 61);
  for (const auto& route : problem.routes[1]) EXPECT_FALSE(contains(route.nodes, 59));
  // AGV 2 stands on the aisle's exit: waiting there is its worst choice.
  for (std::size_t r = 1; r < problem.routes[2].size(); ++r)
    EXPECT_LT(problem.routes[2][r].cost, problem.routes[2][0].cost);
}

TEST(TrafficBlocks, OnAOneWayPlantTheDeadlockAwareProblemIsThePapers) {
  SimulationConfig config;
  config.iterations = 60;
  auto exact = make_controller("exact", {});
  config.candidates.objective = Objective::paper;
  const SimulationResult paper = simulate(Plant::default_plant(), *exact, config);
  config.candidates.objective = Objective::deadlock_aware;
  const SimulationResult aware = simulate(Plant::default_plant(), *exact, config);
  EXPECT_EQ(paper.positions, aware.positions);
  EXPECT_GT(paper.completed_tasks, 0);
}

// The target, on a shorter run: 20 AGVs on the two-way warehouse never stall more
// than 10 periods, and do better than PIBT; the paper's objective jams there.
TEST(TrafficBlocks, TheTwoWayWarehouseRunsWithoutLongStalls) {
  const Plant plant = repo_plant("warehouse-two-way.json");
  SimulationConfig config;
  config.iterations = 150;
  PibtSolver pibt;
  const SimulationResult baseline = simulate(plant, pibt, config);
  SolverOptions few_reads;
  few_reads.reads = 10;
  for (const char* name : {"exact", "sa-onehot"}) {
    auto solver = make_controller(name, few_reads);
    const SimulationResult result = simulate(plant, *solver, config);
    EXPECT_LE(result.max_stall_periods, 10) << name;
    EXPECT_EQ(result.collisions, 0) << name;
    EXPECT_GE(result.completed_tasks, baseline.completed_tasks) << name;
    EXPECT_GT(result.completed_tasks, 80) << name;
    const ReplayReport replay = replay_trace(plant, trace_json(result));
    EXPECT_TRUE(replay.errors.empty()) << name;
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << name;
  }
  config.candidates.objective = Objective::paper;
  auto exact = make_controller("exact", {});
  EXPECT_GT(simulate(plant, *exact, config).max_stall_periods, 50);
}

}  // namespace
}  // namespace agvroute
