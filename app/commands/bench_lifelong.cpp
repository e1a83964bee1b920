// `agvroute bench lifelong`: goals reached in 500 steps on RHCR's kiva.map (or any plant), per
// solver and fleet size, against RHCR-PBS's goals (experiments/benchmarks.hpp).
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/benchmarks.hpp"
#include "io/plant_formats.hpp"
#include "plant/generate.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

// RHCR-PBS (Li et al., AAAI 2021; github.com/Jiaoyang-Li/RHCR, solver PBS) on kiva.map: issue
// 14's figures (406, 1126, 1658 goals at 20, 60, 100 agents) are upstream RHCR's
// `./lifelong -m maps/kiva.map --scenario=KIVA --solver=PBS --simulation_window=5
// --planning_window=10 --simulation_time=500 -k N --seed=1`: 100 windows of 5 steps, 500 steps
// (rerun here 2026-12-24 from RHCR commit d009a3b, built with g++ 12 -O2: the same
// figures; --seed 0 gives the same run, glibc's srand takes 0 as 1). "by_seed": its seeds 1–10,
// the same command. RHCR's kiva.map is `plant generate --family kiva --width 3 --height 8` node
// for node; its random starts and goals are its own (rand()), not agvroute's.
constexpr const char* kRhcrPbsKiva = R"({"name": "RHCR-PBS",
  "source": "upstream RHCR, PBS, simulation window 5, planning window 10, kiva.map, 500 steps, seed 1; by_seed: seeds 1-10",
  "steps": 500, "rows": [
    {"agvs": 20, "goals": 406, "by_seed": [406, 401, 393, 406, 412, 410, 383, 397, 399, 408]},
    {"agvs": 60, "goals": 1126, "by_seed": [1126, 1123, 1099, 1061, 1087, 1141, 1082, 1134, 1086, 1113]},
    {"agvs": 100, "goals": 1658, "by_seed": [1658, 1656, 1660, 1613, 1623, 1662, 1634, 1668, 1614, 1629]}]})";

struct LifelongFlags {
  experiments::LifelongBenchConfig config;
  std::string plant_file, from, reference_file;
};

void run_lifelong(LifelongFlags flags) {
  experiments::LifelongBenchConfig& config = flags.config;
  if (config.fleets.empty()) fail_input("--agvs", "needs at least one fleet size");
  for (int agvs : config.fleets)
    if (agvs < 1 || agvs > kMaxAgvs) fail_input("--agvs", fmt::format("must be between 1 and {}, got {}", kMaxAgvs, agvs));
  if (config.solvers.empty()) fail_input("--solvers", "needs at least one solver");
  for (const std::string& name : config.solvers) make_controller(name, config.solver_options);
  if (flags.plant_file.empty()) {
    GenerateOptions o;
    o.family = "kiva";
    o.width = 3;
    o.height = 8;
    config.plant = Plant::from_json(generate_plant(o), "kiva");
    config.plant_name = "RHCR's kiva.map (plant generate --family kiva --width 3 --height 8)";
    if (flags.reference_file.empty()) config.reference = nlohmann::json::parse(kRhcrPbsKiva);
  } else {
    const std::string text = read_text_file(flags.plant_file);
    const std::string from = flags.from.empty() ? guess_plant_format(flags.plant_file, text) : flags.from;
    if (from.empty()) fail_input(flags.plant_file, "cannot tell the format from the name; give --from");
    config.plant = from == "json" ? Plant::load(flags.plant_file)
                                  : Plant::from_json(import_plant(text, from, flags.plant_file).plant, flags.plant_file);
    config.plant_name = std::filesystem::path(flags.plant_file).filename().string();
  }
  if (!flags.reference_file.empty() && flags.reference_file != "none") {
    const nlohmann::json doc = read_json_file(flags.reference_file);
    if (doc.is_object() && doc.contains("steps") && !(doc["steps"].is_number_integer() && doc["steps"].get<long long>() > 0))
      fail_input(flags.reference_file, "steps: a whole number of steps, at least 1");
    bool good = doc.is_object() && doc.contains("rows") && doc["rows"].is_array();
    if (good)
      for (const auto& row : doc["rows"]) {
        good = good && row.is_object() && row.contains("agvs") && row["agvs"].is_number_integer() &&
               row.contains("goals") && row["goals"].is_number_integer();
        if (good && row.contains("by_seed")) {
          good = row["by_seed"].is_array();
          for (const auto& g : good ? row["by_seed"] : nlohmann::json::array()) good = good && g.is_number_integer();
        }
      }
    if (!good)
      fail_input(flags.reference_file,
                 "rows: a reference is {\"name\", \"rows\": [{\"agvs\": N, \"goals\": G, \"by_seed\": [G1, G2, ...] (optional)}]}");
    config.reference = doc;
  }
  if (flags.reference_file == "none") config.reference = nullptr;
  experiments::run_lifelong_bench(config, stdout);
}

void add_bench_lifelong_command(CLI::App& app) {
  auto flags = std::make_shared<LifelongFlags>();
  experiments::LifelongBenchConfig& c = flags->config;
  c.solver_options.reads = 20;
  SimulationConfig& sim = c.simulation;
  // RHCR's agents keep the goals they are given, in order: first come and no swaps unless asked for.
  sim.task_swaps = false;
  sim.dispatch = TaskDispatch::first_come;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "lifelong", "goals reached in a number of steps per solver and fleet size, against RHCR-PBS on kiva.map");
  cmd->add_option("--plant", flags->plant_file, "plant or map file (default: RHCR's kiva.map, generated)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--from", flags->from, "format of --plant: movingai | rhcr-grid | rhcr-map | opentcs | json (default: from the name)")
      ->check(one_of({"movingai", "rhcr-grid", "rhcr-map", "opentcs", "json"}));
  cmd->add_option("--reference", flags->reference_file,
                  "reference goals, {\"name\", \"source\", \"rows\": [{\"agvs\", \"goals\", \"by_seed\"}]} (default: RHCR-PBS "
                  "on the default plant; none: no reference)");
  cmd->add_option("--solvers", c.solvers, "solvers")->delimiter(',')->capture_default_str();
  cmd->add_option("--agvs", c.fleets, "fleet sizes")->delimiter(',')->capture_default_str();
  cmd->add_option("--steps", c.steps, "steps per run")->capture_default_str()->check(whole_number(1, 1'000'000));
  cmd->add_option("--seed", sim.seed, "seed for start nodes and tasks")->capture_default_str()->check(seed_number());
  cmd->add_option("--seeds", c.seeds, "runs per solver and fleet, seeds --seed, --seed + 1, ...: the table gives their means")
      ->capture_default_str()->check(whole_number(1, 1000));
  cmd->add_option("--horizon", sim.candidates.horizon, "steps per period (H)")->capture_default_str()->check(whole_number(1, 100));
  cmd->add_option("--candidates", sim.candidates.candidates, "candidate routes per AGV")
      ->capture_default_str()->check(whole_number(1, 100));
  cmd->add_option("--stall-bound", c.stall_bound, "periods of stall shown in bold beyond")
      ->capture_default_str()->check(whole_number(1, 1'000'000));
  add_policy_options(*cmd, sim);
  add_solver_options(*cmd, c.solver_options);
  cmd->callback([flags] { run_lifelong(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(87, add_bench_lifelong_command);

}  // namespace agvroute::cli
