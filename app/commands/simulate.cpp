#include <filesystem>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "control/controller.hpp"
#include "control/simulator.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/progress.hpp"

namespace agvroute::cli {

namespace {

struct SimulateFlags {
  std::string plant_file, tasks_file, out_dir, dump_dir, solver = "greedy";
  std::vector<std::string> starts;  // node ids as text, resolved on the plant
  SimulationConfig config;
  SolverOptions solver_options;
  FaultFlags faults;
};

void run_simulate(const SimulateFlags& flags) {
  const Plant plant = flags.plant_file.empty() ? Plant::default_plant() : Plant::load(flags.plant_file);
  SimulationConfig config = flags.config;
  for (const std::string& id : flags.starts) {
    const int index = plant.find_text(id);
    if (index < 0) fail_input("--starts", fmt::format("unknown node id {}", id));
    config.start_nodes.push_back(plant.node(index).id);
  }
  if (!flags.tasks_file.empty()) config.tasks = load_tasks(flags.tasks_file, plant);
  config.faults = fault_config(flags.faults, plant, config.agvs);
  if (!flags.dump_dir.empty()) config.dump_problems = flags.dump_dir;
  config.candidates.threads = flags.solver_options.threads;  // candidate routes are built on the same threads
  auto controller = make_controller(flags.solver, flags.solver_options);
  choose_start_nodes(plant, config);  // reject bad starts before anything runs

  SimulationResult result;
  {
    ProgressBar bar("simulate", config.iterations);
    result = simulate(plant, *controller, config, [&](int done, int, int completed) {
      bar.update(done, fmt::format("periods, {} tasks", completed));
    });
  }
  const nlohmann::json summary = summary_json(result);
  if (!flags.out_dir.empty()) {
    write_folder_atomically(flags.out_dir, {{"plant.json", plant.to_json().dump(1) + "\n"},
                                            {"trace.json", trace_json(result).dump() + "\n"},
                                            {"summary.json", summary.dump(2) + "\n"}});
  }
  const std::string objective = summary["objective"].get<std::string>();
  fmt::print("solver {}{}: {} AGVs, {} periods of {} steps on {}\n", result.solver,
             objective == result.solver ? "" : " (" + objective + " objective)", config.agvs, config.iterations,
             config.candidates.horizon, plant.name().empty() ? "plant" : plant.name());
  fmt::print("  completed tasks   {}\n", result.completed_tasks);
  fmt::print("  working rate      {:.1f} %\n", 100 * result.working_rate);
  fmt::print("  collisions        {}\n", result.collisions);
  fmt::print("  fallbacks         {} periods{}\n", result.fallbacks,
             config.component_fallback && result.fallbacks > 0
                 ? fmt::format(" ({} conflict components took greedy's routes)", result.fallback_components)
                 : "");
  fmt::print("  max stall         {} periods\n", result.max_stall_periods);
  fmt::print("  deadlocks         {} detected, {} resolved\n", result.deadlocks_detected, result.deadlocks_resolved);
  if (config.faults.any())
    fmt::print("  faults            {} delays, {} breakdowns, {} interlock holds, {} tasks handed back\n",
               result.faults.delays.size(), result.faults.breakdowns.size(), result.faults.holds.size(),
               result.faults.released_tasks);
  fmt::print("  problem size      {:.1f} routes (max {})\n", summary["problem_size"]["mean"].get<double>(),
             summary["problem_size"]["max"].get<int>());
  fmt::print("  solve time        p50 {:.3f} ms, p99 {:.3f} ms\n", summary["solve_ms"]["p50"].get<double>(),
             summary["solve_ms"]["p99"].get<double>());
  if (!flags.out_dir.empty()) fmt::print("  written to        {}/\n", flags.out_dir);
}

}  // namespace

namespace {

void add_simulate_command(CLI::App& app) {
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* cmd = app.add_subcommand("simulate", "run the fleet for a number of periods and report what it achieved");
  cmd->add_option("--plant", flags->plant_file, "plant file (JSON); default: the built-in factory floor")
      ->check(CLI::ExistingFile);
  cmd->add_option("--agvs", flags->config.agvs, fmt::format("number of AGVs, 1 to {}", kMaxAgvs))
      ->capture_default_str()->check(whole_number(1, kMaxAgvs));
  cmd->add_option("--iterations", flags->config.iterations, fmt::format("number of periods, 1 to {}", kMaxIterations))
      ->capture_default_str()->check(whole_number(1, kMaxIterations));
  cmd->add_option("--horizon", flags->config.candidates.horizon, fmt::format("steps per period (H), 1 to {}", kMaxHorizon))
      ->capture_default_str()->check(whole_number(1, kMaxHorizon));
  cmd->add_option("--candidates", flags->config.candidates.candidates,
                  fmt::format("candidate routes per AGV (K), 1 to {}", kMaxCandidates))
      ->capture_default_str()->check(whole_number(1, kMaxCandidates));
  std::string names;
  for (const auto& name : controller_names()) names += (names.empty() ? "" : ", ") + name;
  cmd->add_option("--solver", flags->solver, "solver: " + names)->capture_default_str();
  add_policy_options(*cmd, flags->config);
  cmd->add_option("--seed", flags->config.seed, "seed for start nodes, tasks and stochastic solvers (0 to 2^64 - 1)")
      ->capture_default_str()->check(seed_number());
  cmd->add_option("--speed", flags->config.speed_mps, "AGV speed (m/s, > 0 and at most 100); one 1 m arc per step")
      ->capture_default_str()->check(finite_number(0, 100, true));
  cmd->add_option("--tasks", flags->tasks_file, "task file (JSON); default: drawn from the seed")
      ->check(CLI::ExistingFile);
  cmd->add_option("--starts", flags->starts, "start node ids (integers or strings, comma-separated), one per AGV; default: drawn from the seed")
      ->delimiter(',');
  cmd->add_option("--out", flags->out_dir, "write summary.json, trace.json and plant.json here (all or none)")
      ->check(output_dir({"plant.json", "trace.json", "summary.json"}));
  cmd->add_option("--dump-problems", flags->dump_dir, "write every period's problem as NNNNNN.json and .lp here")
      ->check(output_dir());
  add_solver_options(*cmd, flags->solver_options);
  add_fault_options(*cmd, flags->faults);
  cmd->callback([cmd, flags] {
    check_solver_flags(*cmd, flags->solver);
    run_simulate(*flags);
  });
}

}  // namespace

AGVROUTE_COMMAND(10, add_simulate_command);

}  // namespace agvroute::cli
