// `agvroute bench scale`: CPU per period as the fleet grows, per solver, on a large plant
// (experiments/scale_bench.hpp). Default plant: the kiva family at 12 x 32 (14,865 nodes).
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/scale_bench.hpp"
#include "plant/generate.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

struct ScaleFlags {
  experiments::ScaleBenchConfig config;
  std::string plant_file, baseline_file;
  int threads = 1;
};

void run_scale(ScaleFlags flags) {
  experiments::ScaleBenchConfig& config = flags.config;
  for (int agvs : config.fleets)
    if (agvs < 1 || agvs > kMaxAgvs) fail_input("--agvs", fmt::format("must be between 1 and {}, got {}", kMaxAgvs, agvs));
  if (config.fleets.empty()) fail_input("--agvs", "needs at least one fleet size");
  if (config.solvers.empty()) fail_input("--solvers", "needs at least one solver");
  for (const std::string& name : config.solvers) {
    try {
      make_controller(name, config.solver_options);
    } catch (const InputError&) {
      fail_input("--solvers", fmt::format("unknown solver \"{}\"", name));
    }
  }
  if (!config.json_out.empty() && std::filesystem::is_directory(config.json_out))
    fail_input(config.json_out, "is a folder, not a file");
  if (!flags.baseline_file.empty()) {
    config.baseline = read_json_file(flags.baseline_file);
    if (!config.baseline.is_object() || !config.baseline.contains("nodes") || !config.baseline["nodes"].is_number_integer() ||
        !config.baseline.contains("rows") || !config.baseline["rows"].is_array())
      fail_input(flags.baseline_file, "rows: a baseline is {\"nodes\": N, \"rows\": [{\"solver\", \"agvs\", \"period_ms\"}]}");
    for (const auto& row : config.baseline["rows"])
      if (!row.is_object() || !row.contains("solver") || !row["solver"].is_string() || !row.contains("agvs") ||
          !row["agvs"].is_number_integer() || !row.contains("period_ms") || !row["period_ms"].is_number())
        fail_input(flags.baseline_file, "rows: every row needs \"solver\" (text), \"agvs\" (integer) and \"period_ms\" (number)");
  }
  Plant plant = [&] {
    if (!flags.plant_file.empty()) {
      config.plant_label = flags.plant_file;
      return Plant::load(flags.plant_file);
    }
    GenerateOptions o;
    o.family = "kiva";
    o.width = 12;
    o.height = 32;
    config.plant_label = "kiva 12 x 32, two-way aisles (plant generate --family kiva --width 12 --height 32)";
    return Plant::from_json(generate_plant(o), "kiva");
  }();
  config.simulation.candidates.threads = flags.threads;
  config.solver_options.threads = flags.threads;
  experiments::run_scale_bench(plant, config, stdout);
}

void add_bench_scale_command(CLI::App& app) {
  auto flags = std::make_shared<ScaleFlags>();
  experiments::ScaleBenchConfig& c = flags->config;
  flags->config.solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "scale", "CPU ms per period (candidates / solve / simulate), peak memory and tasks per step as the fleet grows");
  cmd->add_option("--plant", flags->plant_file, "plant file (default: plant generate --family kiva --width 12 --height 32)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--solvers", c.solvers, "solvers (default: greedy, pibt, sa-onehot, exact)")->delimiter(',');
  cmd->add_option("--agvs", c.fleets, "fleet sizes (default: 20,100,500,1000,2000,5000,10000)")->delimiter(',');
  cmd->add_option("--periods", c.periods, "periods per run")->capture_default_str()->check(whole_number(1, 1000));
  cmd->add_option("--budget", c.budget_s, "CPU seconds a run may be estimated to take; larger runs are skipped")
      ->capture_default_str()->check(finite_number(0, 1e6, true));
  cmd->add_option("--seed", c.simulation.seed, "seed for start nodes and tasks")->capture_default_str()->check(seed_number());
  cmd->add_option("--baseline", flags->baseline_file, "stored numbers to compare with (docs/bench/scale-baseline.json)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--json", c.json_out, "also write the rows as JSON to this file");
  cmd->add_option("--time-limit", c.solver_options.time_limit_s, "exact: time limit per period (s)")
      ->capture_default_str()->check(finite_number(0, kMaxTimeLimitS, true));
  cmd->add_option("--reads", c.solver_options.reads, "sa-onehot and other annealers: reads per problem")
      ->capture_default_str()->check(whole_number(1, kMaxReads));
  cmd->add_option("--sweeps", c.solver_options.sweeps, "annealers: sweeps per read (0: each sampler's default)")
      ->capture_default_str()->check(whole_number(0, kMaxSweeps));
  cmd->add_option("--submission", c.solver_options.submission,
                  "annealers: whole (one problem), components (one per conflict component, AGVs alone take their "
                  "cheapest route) or components-relative; default: each solver's own")
      ->check(one_of({"whole", "components", "components-relative"}));
  cmd->add_option("--presolve", c.solver_options.presolve,
                  "exact, annealers by components: drop dominated routes first (true) or not (false); default: "
                  "true for exact, sa-onehot and sqa-reverse")
      ->check(one_of({"true", "false"}));
  cmd->add_option("--closure-rows", c.simulation.candidates.closure_rows,
                  "an AGV with closed arcs gets its goal's distance rows under them as its searches' heuristic; "
                  "false: searches guided by the plant's table (the same routes, slower)")
      ->capture_default_str();
  cmd->add_option("--threads", flags->threads, "threads building candidates (and annealing); results do not depend on it")
      ->capture_default_str()->check(whole_number(1, kMaxThreads));
  add_policy_options(*cmd, c.simulation);
  cmd->callback([flags] { run_scale(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(88, add_bench_scale_command);

}  // namespace agvroute::cli
