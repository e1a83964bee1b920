#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "plant/generate.hpp"
#include "plant/plant.hpp"
#include "solvers/solver.hpp"

using namespace agvroute;

namespace {

SimulationResult run(const std::string& solver_name, int agvs, int iterations, std::uint64_t seed = 1) {
  const Plant plant = Plant::default_plant();
  auto solver = make_controller(solver_name, {});
  SimulationConfig config;
  config.agvs = agvs;
  config.iterations = iterations;
  config.seed = seed;
  return simulate(plant, *solver, config);
}

void expect_replay_matches(const SimulationResult& result) {
  const Plant plant = Plant::default_plant();
  // Replay through the written forms, as a user's tool would read them.
  const auto trace = nlohmann::json::parse(trace_json(result).dump());
  const auto summary = nlohmann::json::parse(summary_json(result).dump());
  const ReplayReport replay = replay_trace(Plant::from_json(plant.to_json(), "plant.json"), trace);
  EXPECT_TRUE(replay.errors.empty()) << replay.errors.front();
  EXPECT_EQ(replay.collisions, 0);
  EXPECT_EQ(replay.completed_tasks, summary["completed_tasks"].get<int>());
  EXPECT_DOUBLE_EQ(replay.working_rate, summary["working_rate"].get<double>());
  EXPECT_EQ(replay.steps, summary["iterations"].get<int>() * summary["horizon"].get<int>());
}

}  // namespace

TEST(Simulator, GreedyDefaultRunIsCollisionFreeAndReplays) {
  const SimulationResult result = run("greedy", 20, 500);
  EXPECT_EQ(result.collisions, 0);
  EXPECT_EQ(result.fallbacks, 0);
  EXPECT_GT(result.completed_tasks, 300);
  expect_replay_matches(result);
}

TEST(Simulator, ExactDefaultRunIsCollisionFreeWithoutFallbacksAndReplays) {
  const SimulationResult result = run("exact", 20, 500);
  EXPECT_EQ(result.collisions, 0);
  EXPECT_EQ(result.fallbacks, 0);
  EXPECT_EQ(result.limit_hits, 0);
  EXPECT_GT(result.completed_tasks, 300);
  expect_replay_matches(result);
}

TEST(Simulator, SameSeedSameRunDifferentSeedDifferentRun) {
  const auto a = run("exact", 12, 60, 5), b = run("exact", 12, 60, 5), c = run("exact", 12, 60, 6);
  EXPECT_EQ(trace_json(a), trace_json(b));
  EXPECT_NE(trace_json(a)["positions"], trace_json(c)["positions"]);
}

TEST(Replay, DetectsTamperedTraces) {
  const SimulationResult result = run("greedy", 6, 40);
  const Plant plant = Plant::default_plant();
  auto trace = trace_json(result);
  ASSERT_TRUE(replay_trace(plant, trace).errors.empty());

  auto teleport = trace;  // an AGV jumps to a node it has no arc to
  const int from = plant.index_of(teleport["positions"][10][0].get<int>());
  int far = 0;
  while (far == from || plant.arc_between(from, far) >= 0) ++far;
  teleport["positions"][11][0] = plant.node(far).id;
  EXPECT_GT(replay_trace(plant, teleport).collisions, 0);

  auto stacked = trace;  // two AGVs on one node
  stacked["positions"][20][1] = stacked["positions"][20][0];
  EXPECT_GT(replay_trace(plant, stacked).collisions, 0);

  auto invented = trace;  // a completion that never happened
  invented["events"].push_back({{"t", 3}, {"agv", 2}, {"type", "completed"}, {"task", 999}});
  EXPECT_FALSE(replay_trace(plant, invented).errors.empty());
}

TEST(Simulator, TasksFromAListAreDoneInOrderAndThenAgvsIdle) {
  const Plant plant = Plant::default_plant();
  const auto& s = plant.stations();
  SimulationConfig config;
  config.agvs = 2;
  config.iterations = 200;
  config.tasks = std::vector<Task>{{0, plant.node(s[0]).id, plant.node(s[5]).id},
                                   {1, plant.node(s[3]).id, plant.node(s[9]).id},
                                   {2, plant.node(s[7]).id, plant.node(s[1]).id}};
  auto solver = make_controller("exact", {});
  const SimulationResult result = simulate(plant, *solver, config);
  EXPECT_EQ(result.completed_tasks, 3);
  EXPECT_EQ(result.tasks_used.size(), 3u);
  expect_replay_matches(result);
}

TEST(Checker, CountsSwapsOnTwoWayRoads) {
  const Plant plant = Plant::from_json(nlohmann::json::parse(R"({"nodes": [
      {"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0, "station": true}],
    "edges": [{"from": 0, "to": 1, "bidirectional": true}]})"),
                                       "pair");
  EXPECT_EQ(count_step_violations(plant, {0, 1}, {1, 0}), 1);  // head-on swap
  EXPECT_EQ(count_step_violations(plant, {0, 1}, {0, 1}), 0);
  EXPECT_EQ(count_step_violations(plant, {0, 1}, {1, 1}), 1);  // same node
}

TEST(Simulator, GreedyTieBreakKeepsTheFleetMovingWhereTheLiteralReadingJams) {
  // Measured on the default plant: breaking impact ties by index lets a queue form behind an
  // AGV that is sent to wait, period after period; letting the AGV with more routes left
  // yield does not (docs/formulation.md, "Greedy").
  // Measured with the paper's plain objective, where only the tie-break differs.
  const Plant plant = Plant::default_plant();
  auto worst_stall = [&](const std::string& solver_name) {
    int worst = 0;
    for (std::uint64_t seed : {1, 2, 3}) {
      SimulationConfig config;
      config.seed = seed;
      config.candidates.objective = Objective::paper;
      auto solver = make_controller(solver_name, {});
      worst = std::max(worst, simulate(plant, *solver, config).max_stall_periods);
    }
    return worst;
  };
  const int worst_ours = worst_stall("greedy"), worst_literal = worst_stall("greedy-literal");
  EXPECT_LE(worst_ours, 10);
  EXPECT_GT(worst_literal, 3 * worst_ours);
}

TEST(Simulator, SummarySaysWhichPoliciesAndDispatchTheRunUsed) {
  const Plant plant = Plant::default_plant();
  auto controller = make_controller("greedy", {});
  SimulationConfig config;
  config.agvs = 4;
  config.iterations = 3;
  config.traffic.corridor_flow = false;
  config.traffic.corridor_flow_memory = 9;
  config.traffic.corridor_flow_contests = 5;
  config.traffic.corridor_flow_only_ways = true;
  config.traffic.pibt_candidates = false;
  config.traffic.rescue_after = 7;
  config.traffic.congestion_price = 2;
  config.traffic.congestion_lookahead = 5;
  config.traffic.congestion_cap = 7;
  config.candidates.onward_past_dropoff = false;
  config.candidates.priced_closures = true;
  config.candidates.route_search = RouteSearch::windowed;
  config.candidates.window_radius = 5;
  config.candidates.max_waits = 2;
  config.candidates.suggestion_tie_cost = 0.25;
  config.dispatch = TaskDispatch::assignment;
  const auto summary = nlohmann::json::parse(summary_json(simulate(plant, *controller, config)).dump());
  const auto& settings = summary.at("settings");
  EXPECT_EQ(settings.at("corridor_flow"), false);
  EXPECT_EQ(settings.at("corridor_flow_contested"), true);
  EXPECT_EQ(settings.at("corridor_flow_memory"), 9);
  EXPECT_EQ(settings.at("corridor_flow_contests"), 5);
  EXPECT_EQ(settings.at("corridor_flow_only_ways"), true);
  EXPECT_EQ(settings.at("pibt_candidates"), false);
  EXPECT_EQ(settings.at("pibt_tie_cost"), 0.25);
  EXPECT_EQ(settings.at("traffic_blocks"), true);
  EXPECT_EQ(settings.at("rescue_after"), 7);
  EXPECT_EQ(settings.at("congestion_price"), 0);  // windowed route search: no prices
  EXPECT_EQ(settings.at("congestion_lookahead"), 5);
  EXPECT_EQ(settings.at("congestion_cap"), 7);
  EXPECT_EQ(settings.at("onward_past_dropoff"), false);
  EXPECT_EQ(settings.at("onward_past_pickup"), true);
  EXPECT_EQ(settings.at("priced_closures"), true);
  EXPECT_EQ(settings.at("route_search"), "windowed");
  EXPECT_EQ(settings.at("window_radius"), 5);
  EXPECT_EQ(settings.at("max_waits"), 2);
  EXPECT_EQ(settings.at("dispatch"), "assignment");
  EXPECT_EQ(settings.at("objective"), "deadlock-aware");
}

// Windowed route searches (routing/windowed_routes.hpp) on a two-way grid, where the corridor
// flows close arcs: no collisions, the trace replays, and the fleet keeps working.
TEST(Simulator, WindowedRouteSearchRunsCollisionFreeOnATwoWayGrid) {
  GenerateOptions o;
  o.family = "grid";
  o.seed = 3;
  const Plant plant = Plant::from_json(generate_plant(o), "grid");
  auto tasks = [&](RouteSearch search) {
    auto controller = make_controller("greedy", {});
    SimulationConfig config;
    config.agvs = 10;
    config.iterations = 150;
    config.candidates.route_search = search;
    SimulationResult result = simulate(plant, *controller, config);
    EXPECT_EQ(result.collisions, 0);
    EXPECT_LE(result.max_stall_periods, 10);
    const ReplayReport replay =
        replay_trace(Plant::from_json(plant.to_json(), "plant.json"), nlohmann::json::parse(trace_json(result).dump()));
    EXPECT_TRUE(replay.errors.empty());
    EXPECT_EQ(replay.collisions, 0);
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks);
    return result.completed_tasks;
  };
  const int full = tasks(RouteSearch::full), windowed = tasks(RouteSearch::windowed);
  EXPECT_GT(full, 0);
  EXPECT_GE(windowed, 0.8 * full) << "full " << full << ", windowed " << windowed;
}

// The route search by default (RouteSearch::automatic): full while AGVs x plant nodes stays
// within the budget, windowed above, an explicit choice as given; summary.json says which ran.
TEST(Simulator, RouteSearchIsFullUpToTheBudgetAndWindowedAbove) {
  const int nodes = 14'865;  // the kiva grid of docs/bench/scale.md
  EXPECT_EQ(effective_route_search(RouteSearch::automatic, 2'000, nodes), RouteSearch::full);
  EXPECT_EQ(effective_route_search(RouteSearch::automatic, 4'000, nodes), RouteSearch::windowed);
  EXPECT_EQ(effective_route_search(RouteSearch::automatic, 10'000, 48'885), RouteSearch::windowed);
  EXPECT_EQ(effective_route_search(RouteSearch::automatic, 1, static_cast<int>(kFullRouteSearchBudget)),
            RouteSearch::full);
  EXPECT_EQ(effective_route_search(RouteSearch::automatic, 2, static_cast<int>(kFullRouteSearchBudget)),
            RouteSearch::windowed);
  EXPECT_EQ(effective_route_search(RouteSearch::full, 10'000, 48'885), RouteSearch::full);
  EXPECT_EQ(effective_route_search(RouteSearch::windowed, 2, 10), RouteSearch::windowed);
  const Plant plant = Plant::default_plant();
  auto controller = make_controller("greedy", {});
  SimulationConfig config;
  config.agvs = 4;
  config.iterations = 2;
  ASSERT_EQ(config.candidates.route_search, RouteSearch::automatic);
  const auto summary = nlohmann::json::parse(summary_json(simulate(plant, *controller, config)).dump());
  EXPECT_EQ(summary.at("settings").at("route_search"), "full");
  EXPECT_EQ(summary.at("settings").at("congestion_price"), 1);  // congestion prices need the full search
  config.candidates.objective = Objective::paper;  // and the deadlock-aware objective
  const auto paper = nlohmann::json::parse(summary_json(simulate(plant, *controller, config)).dump());
  EXPECT_EQ(paper.at("settings").at("congestion_price"), 0);
}

// Timed routes (routing/wait_variants.hpp) by default where measured to help: the solver's
// default waits, --max-waits over it, none under the paper's objective; summary.json says which.
TEST(Simulator, TimedRoutesAreTheSolversDefaultAndTheSummarySaysSo) {
  const Plant plant = Plant::default_plant();
  auto waits = [&](const std::string& solver, int max_waits, Objective objective) {
    auto controller = make_controller(solver, {});
    SimulationConfig config;
    config.agvs = 3;
    config.iterations = 2;
    config.candidates.max_waits = max_waits;
    config.candidates.objective = objective;
    const auto summary = nlohmann::json::parse(summary_json(simulate(plant, *controller, config)).dump());
    return summary.at("settings").at("max_waits").get<int>();
  };
  EXPECT_EQ(waits("exact", -1, Objective::deadlock_aware), 1);
  EXPECT_EQ(waits("sa-onehot", -1, Objective::deadlock_aware), 1);
  EXPECT_EQ(waits("greedy", -1, Objective::deadlock_aware), 0);
  EXPECT_EQ(waits("sqa-reverse", -1, Objective::deadlock_aware), 0);
  EXPECT_EQ(waits("pibt", -1, Objective::deadlock_aware), 0);
  EXPECT_EQ(waits("greedy", 2, Objective::deadlock_aware), 2);
  EXPECT_EQ(waits("exact", 0, Objective::deadlock_aware), 0);
  EXPECT_EQ(waits("exact", -1, Objective::paper), 0);
}
