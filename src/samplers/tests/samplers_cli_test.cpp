// The annealers through the controller and the command line.
#include <gtest/gtest.h>

#include "testing/cli_runner.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "samplers/sample_set.hpp"
#include "samplers/tests/random_problems.hpp"
#include "solvers/annealers.hpp"

using namespace agvroute;

namespace {

using agvroute::testing::CommandResult;
CommandResult run(const std::string& arguments) { return agvroute::testing::run_agvroute(arguments); }

std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("agvroute-samplers-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path write_instance(const RoutingProblem& problem, const std::string& name) {
  const auto path = temp_dir() / name;
  std::ofstream(path) << problem.to_json().dump();
  return path;
}

}  // namespace

TEST(SamplersSimulation, EveryAnnealerRunsCollisionFreeAndReplays) {
  const Plant plant = Plant::default_plant();
  SolverOptions options;
  options.reads = 4;
  options.sweeps = 100;
  options.sweeps_per_us = 1;
  options.trotter_slices = 4;
  for (const std::string& name : annealer_names()) {
    auto solver = make_controller(name, options);
    SimulationConfig config;
    config.agvs = 10;
    config.iterations = 30;
    config.seed = 5;
    const SimulationResult result = simulate(plant, *solver, config);
    EXPECT_EQ(result.collisions, 0) << name;
    const ReplayReport replay = replay_trace(plant, trace_json(result));
    EXPECT_TRUE(replay.errors.empty()) << name << ": " << (replay.errors.empty() ? "" : replay.errors.front());
    EXPECT_EQ(replay.collisions, 0) << name;
    EXPECT_EQ(replay.completed_tasks, result.completed_tasks) << name;
    EXPECT_GT(result.completed_tasks, 0) << name;
  }
}

TEST(SamplersCli, BadScheduleExitsWithCodeTwoAndOneLine) {
  const auto instance = write_instance(sampler_testing::random_problem(1, 3), "bad-schedule.json");
  const CommandResult r =
      run("solve " + instance.string() + " --solver sqa-reverse --reads 2 --anneal-schedule '[[0,1],[2,0.5],[1,1]]'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output,
            "agvroute: error: --anneal-schedule: anneal_schedule point 2 [1.0,1.0]: times must be strictly increasing\n");
}

TEST(SamplersCli, SolveWritesSamplesThatEvaluateReadsBack) {
  const auto instance = write_instance(sampler_testing::random_problem(4, 5), "roundtrip.json");
  const auto samples = temp_dir() / "samples.json";
  const CommandResult solved =
      run("solve " + instance.string() + " --solver sa-onehot-reverse --reads 30 --samples " + samples.string());
  ASSERT_EQ(solved.exit_code, 0) << solved.output;
  const auto solve_json = nlohmann::json::parse(solved.output);
  const CommandResult evaluated = run("evaluate " + instance.string() + " --samples " + samples.string());
  ASSERT_EQ(evaluated.exit_code, 0) << evaluated.output;
  const auto eval_json = nlohmann::json::parse(evaluated.output);
  EXPECT_DOUBLE_EQ(eval_json["p_s"].get<double>(), solve_json["samples"]["p_s"].get<double>());
  EXPECT_DOUBLE_EQ(eval_json["shares"]["same"].get<double>(), solve_json["samples"]["shares"]["same"].get<double>());
  EXPECT_EQ(load_sample_set(samples).num_reads(), 30);
  // A file that is not a SampleSet: one line naming the file and the item.
  const auto bad = temp_dir() / "bad-samples.json";
  std::ofstream(bad) << R"({"type": "SampleSet", "version": {"sampleset_schema": "3.2.0"}, "num_variables": 2,
    "num_rows": 1, "variable_type": "BINARY", "sample_packed": false,
    "sample_data": {"type": "array", "data": [[0, 1]], "data_type": "int8", "shape": [1, 2], "use_bytes": false},
    "vectors": {"energy": {"type": "array", "data": [], "data_type": "float64", "shape": [0], "use_bytes": false}}})";
  const CommandResult rejected = run("evaluate " + instance.string() + " --samples " + bad.string());
  EXPECT_EQ(rejected.exit_code, 2);
  EXPECT_EQ(rejected.output, "agvroute: error: " + bad.string() + ": vectors.energy: expected 1 values, got 0\n");
}
