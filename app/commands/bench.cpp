// `agvroute bench deadlock`: each controller with the deadlock-aware objective and with the
// paper's plain one (and pibt) on the two-way-aisle warehouse, the mixed plant and the default
// one-way plant (experiments/benchmarks.hpp).
#include <filesystem>
#include <memory>
#include <string_view>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/benchmarks.hpp"

namespace agvroute::embedded {
extern const std::string_view warehouse_two_way_plant_json;
extern const std::string_view mixed_plant_json;
}  // namespace agvroute::embedded

namespace agvroute::cli {

namespace {

struct BenchFlags {
  std::string plants_dir;  // empty: the copies of plants/*.json built in (CMakeLists.txt)
  experiments::DeadlockBenchConfig config;
};

void run_deadlock_bench(BenchFlags flags) {
  auto bench_plant = [&](const std::string& file, std::string_view built_in) {
    if (!flags.plants_dir.empty()) return Plant::load(std::filesystem::path(flags.plants_dir) / file);
    return Plant::from_json(nlohmann::json::parse(built_in), "built-in " + file);
  };
  flags.config.plants = {{"warehouse-two-way", bench_plant("warehouse-two-way.json", embedded::warehouse_two_way_plant_json)},
                         {"mixed", bench_plant("mixed.json", embedded::mixed_plant_json)},
                         {"default", Plant::default_plant()}};
  experiments::run_deadlock_bench(flags.config, stdout);
}

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print a table");
  bench->require_subcommand(1);
  auto flags = std::make_shared<BenchFlags>();
  SimulationConfig& sim = flags->config.simulation;
  CLI::App* cmd = bench->add_subcommand(
      "deadlock", "deadlock-aware vs the paper's objective, and pibt, on the two-way warehouse and the default plant");
  cmd->add_option("--plants-dir", flags->plants_dir,
                  "folder holding warehouse-two-way.json and mixed.json (default: the copies built in from plants/)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--agvs", sim.agvs, "number of AGVs")->capture_default_str();
  cmd->add_option("--iterations", sim.iterations, "number of periods")->capture_default_str();
  cmd->add_option("--seed", sim.seed, "seed for start nodes and tasks")->capture_default_str()->check(seed_number());
  cmd->add_option("--solvers", flags->config.controllers, "solvers to run (default: exact, greedy, sa-onehot, pibt)")
      ->delimiter(',');
  // 20 reads reach the exact optimum in every default-plant period (docs/samplers.md); the
  // paper's 1000 would make this benchmark take an hour.
  flags->config.solver_options.reads = 20;
  add_solver_options(*cmd, flags->config.solver_options);
  cmd->callback([flags] { run_deadlock_bench(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(80, add_bench_command);

}  // namespace agvroute::cli
