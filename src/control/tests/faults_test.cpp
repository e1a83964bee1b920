// The fault model end to end (control/faults.hpp, control/world.cpp): under random mixes of
// delays, breakdowns, blocked nodes, plan latency and manual moves, on the repo's plants and
// on random small plants, every solver's run replays with no collision through the independent
// checker and loses no task.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute {
namespace {

// A w x h grid, each road two-way or one-way at random, every fourth node a station; retried
// until it is a valid plant (every node reaches every station).
Plant random_grid(std::uint64_t seed) {
  for (std::uint64_t attempt = 0;; ++attempt) {
    Rng rng(derive_seed(seed, attempt));
    const int w = 3 + static_cast<int>(rng.below(3)), h = 3 + static_cast<int>(rng.below(3));
    nlohmann::json doc = {{"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) doc["nodes"].push_back({{"id", y * w + x}, {"x", x}, {"y", y}, {"station", (x + y) % 3 == 0}});
    auto road = [&](int a, int b) {
      const auto kind = rng.below(3);
      if (kind == 0) doc["edges"].push_back({{"from", a}, {"to", b}, {"bidirectional", true}});
      else if (kind == 1) doc["edges"].push_back({{"from", a}, {"to", b}});
      else doc["edges"].push_back({{"from", b}, {"to", a}});
    };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (x + 1 < w) road(y * w + x, y * w + x + 1);
        if (y + 1 < h) road(y * w + x, (y + 1) * w + x);
      }
    try {
      return Plant::from_json(doc, "random grid");
    } catch (const InputError&) {
    }
  }
}

// Every task handed out is completed, handed back, or still held at the end.
void expect_no_task_lost(const SimulationResult& result, const std::string& label) {
  std::map<int, int> holding;  // AGV -> task it holds
  int assigned = 0, completed = 0, released = 0;
  for (const Event& e : result.events) {
    if (e.type == "assigned") {
      EXPECT_FALSE(holding.count(e.agv)) << label << ": AGV " << e.agv << " got a task while holding one";
      holding[e.agv] = e.task;
      ++assigned;
    } else if (e.type == "completed" || e.type == "released") {
      EXPECT_EQ(holding[e.agv], e.task) << label;
      holding.erase(e.agv);
      (e.type == "completed" ? completed : released)++;
    }
  }
  EXPECT_EQ(assigned, completed + released + static_cast<int>(holding.size())) << label;
  EXPECT_EQ(released, result.faults.released_tasks + 2 * result.task_swaps) << label;  // a swap releases two
}

TEST(Faults, RandomFaultMixesNeverCollideAndLoseNoTask) {
  std::vector<Plant> plants{Plant::default_plant()};
  for (const char* file : {"warehouse-two-way.json", "mixed.json"})
    plants.push_back(Plant::load(std::filesystem::path(AGVROUTE_SOURCE_DIR) / "plants" / file));
  for (std::uint64_t s = 0; s < 6; ++s) plants.push_back(random_grid(s));
  const std::vector<std::string> solvers{"greedy", "exact", "sa-onehot", "sqa-reverse", "pibt"};
  SolverOptions options;
  options.reads = 4;
  int runs = 0, with_faults = 0;
  // AGVROUTE_FAULT_RUNS=N runs more (or fewer) for a deeper look; the suite runs 200.
  const int wanted = std::getenv("AGVROUTE_FAULT_RUNS") ? std::atoi(std::getenv("AGVROUTE_FAULT_RUNS")) : 200;
  for (std::uint64_t seed = 1; runs < wanted; ++seed) {
    Rng rng(seed);
    const Plant& plant = plants[rng.below(plants.size())];
    SimulationConfig config;
    config.agvs = 2 + static_cast<int>(rng.below(std::min<std::uint64_t>(7, plant.num_nodes() / 3)));
    config.iterations = plant.num_nodes() > 40 ? 12 : 20;
    config.seed = seed;
    FaultConfig& f = config.faults;
    f.delay_prob = rng.below(3) == 0 ? 0 : 0.3 * rng.uniform();
    if (rng.below(2) == 0) {
      f.breakdown_rate = 200 * rng.uniform();
      f.breakdown_min_steps = 1 + static_cast<int>(rng.below(5));
      f.breakdown_max_steps = f.breakdown_min_steps + static_cast<int>(rng.below(20));
      f.release_after_steps = static_cast<int>(rng.below(10));
    }
    if (rng.below(2) == 0)
      for (int k = 0; k < 2; ++k) {
        const int from = static_cast<int>(rng.below(30));
        f.blocked.push_back({static_cast<int>(rng.below(plant.num_nodes())), -1, from, from + 1 + static_cast<int>(rng.below(20))});
      }
    if (rng.below(3) == 0) {
      const int arc = static_cast<int>(rng.below(plant.num_arcs()));
      f.blocked.push_back({-1, plant.arc(arc).segment, 0, 15});
    }
    if (rng.below(3) == 0) {
      f.person_rate = 2000 * rng.uniform();
      f.person_min_steps = 1 + static_cast<int>(rng.below(4));
      f.person_max_steps = f.person_min_steps + static_cast<int>(rng.below(15));
    }
    f.latency_steps = rng.below(3) == 0 ? static_cast<int>(rng.below(4)) : 0;
    if (rng.below(3) == 0) f.manual_moves.push_back({1 + static_cast<int>(rng.below(20)), 0, static_cast<int>(rng.below(plant.num_nodes()))});
    with_faults += f.any();
    const std::string solver = solvers[rng.below(solvers.size())];
    const std::string label = "run " + std::to_string(runs) + " (seed " + std::to_string(seed) + ", " + solver + ")";
    auto controller = make_controller(solver, options);
    const SimulationResult result = simulate(plant, *controller, config);
    ++runs;
    EXPECT_EQ(result.collisions, 0) << label;
    const ReplayReport replay = replay_trace(plant, nlohmann::json::parse(trace_json(result).dump()));
    EXPECT_EQ(replay.collisions, 0) << label;
    EXPECT_TRUE(replay.errors.empty()) << label << ": " << (replay.errors.empty() ? "" : replay.errors.front());
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << label;
    expect_no_task_lost(result, label);
  }
  EXPECT_GT(with_faults, wanted * 3 / 4);
}

// People in the aisle: drawn from the seed, listed in the trace, and nobody walks into them.
TEST(Faults, PeopleInTheAisleBlockRandomNodesForAWhile) {
  SimulationConfig config;
  config.iterations = 60;
  config.faults.person_rate = 600;
  auto controller = make_controller("exact", {});
  const Plant plant = Plant::default_plant();
  const SimulationResult result = simulate(plant, *controller, config);
  const nlohmann::json trace = nlohmann::json::parse(trace_json(result).dump());
  const auto& blocked = trace["faults"]["blocked"];
  // 600 per hour at 2 s a step over 180 steps (0.1 h): 60 expected.
  EXPECT_GT(blocked.size(), 30u);
  EXPECT_LT(blocked.size(), 95u);
  for (const auto& w : blocked) {
    const int length = w["to"].get<int>() - w["from"].get<int>();
    EXPECT_GE(length, config.faults.person_min_steps);
    EXPECT_LE(length, config.faults.person_max_steps);
  }
  EXPECT_TRUE(replay_trace(plant, trace).errors.empty());
  EXPECT_EQ(result.collisions, 0);
  auto again = make_controller("exact", {});
  EXPECT_EQ(trace_json(simulate(plant, *again, config))["faults"], trace["faults"]);
}

TEST(Faults, SameSeedSameFaultsAndNoFaultsChangeNothing) {
  SimulationConfig config;
  config.iterations = 40;
  config.faults.delay_prob = 0.1;
  config.faults.breakdown_rate = 30;
  auto a = make_controller("greedy", {}), b = make_controller("greedy", {});
  EXPECT_EQ(trace_json(simulate(Plant::default_plant(), *a, config)), trace_json(simulate(Plant::default_plant(), *b, config)));
  // A fault-free run writes no fault records.
  config.faults = FaultConfig{};
  const SimulationResult clean = simulate(Plant::default_plant(), *a, config);
  EXPECT_FALSE(trace_json(clean).contains("faults"));
  EXPECT_FALSE(summary_json(clean).contains("faults"));
}

// The replay checker sees what a fault forbids: a broken-down AGV that moved, a blocked node
// entered, a jump that is not a listed manual move.
TEST(Faults, TheReplayCatchesMotionThatTheFaultsForbid) {
  const Plant plant = Plant::default_plant();
  SimulationConfig config;
  config.iterations = 30;
  config.faults.scheduled_breakdowns.push_back({4, 0, 30});
  config.faults.manual_moves.push_back({10, 1, plant.stations()[0]});
  auto controller = make_controller("exact", {});
  const SimulationResult result = simulate(plant, *controller, config);
  nlohmann::json trace = nlohmann::json::parse(trace_json(result).dump());
  ASSERT_TRUE(replay_trace(plant, trace).errors.empty());
  nlohmann::json moved = trace;  // AGV 0 steps to a neighbour while broken
  const int at = plant.find(trace["positions"][9][0]);
  moved["positions"][10][0] = plant.id_json(plant.arc(plant.out_arcs(at).front()).to);
  const auto errors = replay_trace(plant, moved).errors;
  EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [](const std::string& e) {
    return e.find("while broken down") != std::string::npos;
  }));
  nlohmann::json unlisted = trace;
  unlisted["faults"]["manual_moves"] = nlohmann::json::array();
  if (result.faults.manual_moves.front().done) {
    EXPECT_GT(replay_trace(plant, unlisted).collisions, 0);
  }
}

}  // namespace
}  // namespace agvroute
