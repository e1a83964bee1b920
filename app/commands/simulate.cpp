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
  fmt::print("  fallbacks         {}\n", result.fallbacks);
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
  add_choice_option(*cmd, "--objective", flags->config.candidates.objective,
                    {{"deadlock-aware", Objective::deadlock_aware}, {"paper", Objective::paper}},
                    "deadlock-aware (default: traffic blocks on single-lane corridors, evasion routes, sidings; "
                    "the paper's problem on one-way plants; docs/deadlocks.md) or paper (the paper's plain d* problem)",
                    "deadlock-aware");
  cmd->add_option("--onward-past-pickup", flags->config.candidates.onward_past_pickup,
                  "deadlock-aware: a route that reaches its pick-up within the period goes on towards the drop-off")
      ->capture_default_str();
  cmd->add_option("--onward-past-dropoff", flags->config.candidates.onward_past_dropoff,
                  "deadlock-aware: a loaded AGV's next task is reserved for it, and a route that reaches the "
                  "drop-off within the period goes on towards that task's pick-up")
      ->capture_default_str();
  cmd->add_option("--evasion-routes", flags->config.candidates.evasion_routes,
                  "deadlock-aware: give blocked or stalled AGVs routes that step aside or back up")
      ->capture_default_str();
  cmd->add_option("--sidings", flags->config.traffic.sidings,
                  "deadlock-aware: siding routes and the rule for who yields in a head-on meeting")
      ->capture_default_str();
  cmd->add_option("--traffic-blocks", flags->config.traffic.traffic_blocks,
                  "deadlock-aware: one-direction blocks on single-lane corridors, last-in-first-out dead ends")
      ->capture_default_str();
  cmd->add_option("--corridor-flow", flags->config.traffic.corridor_flow,
                  "deadlock-aware: one direction at a time on single-lane corridors (with --traffic-blocks)")
      ->capture_default_str();
  cmd->add_option("--dead-end-stack", flags->config.traffic.dead_end_stack,
                  "deadlock-aware: a dead end takes a further AGV when all inside are deeper in than it must go "
                  "(false: one AGV at a time)")
      ->capture_default_str();
  cmd->add_option("--rescue-after", flags->config.traffic.rescue_after,
                  "deadlock-aware: periods an AGV with a task may stand before PIBT leads it out (0: off)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--rescue-hold", flags->config.traffic.rescue_hold,
                  "deadlock-aware: periods a rescued AGV stays led by PIBT")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--fault-traps", flags->config.traffic.fault_traps,
                  "keep AGVs out of the nodes a broken-down AGV or a blocked resource cuts off from the rest of the "
                  "plant, unless their goal is there (docs/faults.md)")
      ->capture_default_str();
  cmd->add_option("--pibt-candidates", flags->config.traffic.pibt_candidates,
                  "deadlock-aware: PIBT's plan for the period as one more candidate route per AGV")
      ->capture_default_str();
  cmd->add_option("--aging", flags->config.candidates.aging, "deadlock-aware: weight added per stalled period")
      ->capture_default_str()->check(finite_number(0, 1e6));
  cmd->add_option("--priority-weight", flags->config.candidates.priority,
                  "deadlock-aware: weight spread of the priority order")
      ->capture_default_str()->check(finite_number(0, 1e6));
  cmd->add_option("--deadlock-wait", flags->config.deadlock_wait,
                  "periods of waiting on a chain into a cycle or a parked AGV that count as a deadlock")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  add_choice_option(*cmd, "--dispatch", flags->config.dispatch,
                    {{"first-come", TaskDispatch::first_come}, {"assignment", TaskDispatch::assignment}},
                    "first-come (a free AGV takes the next task) or assignment (free AGVs matched to the open tasks "
                    "by least distance, ties to the longest-waiting task; control/task_assignment.hpp)",
                    "first-come");
  cmd->add_option("--dispatch-lookahead", flags->config.dispatch_lookahead,
                  "assignment: open tasks in the window beyond one per AGV asking")
      ->capture_default_str()->check(whole_number(0, 10'000));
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
