// `agvroute bench robustness`: every solver over generated plants of every family, the repo's
// plants and imported maps, against PIBT (experiments/benchmarks.hpp).
#include <algorithm>
#include <filesystem>
#include <map>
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

struct RobustnessFlags {
  experiments::RobustnessBenchConfig config;
  int seeds = 3;
  bool quick = false;
  std::vector<std::string> maps, formats;
  std::vector<std::string> families;  // empty: every generated family and the repo's plants
};

void run_robustness(RobustnessFlags flags) {
  experiments::RobustnessBenchConfig& config = flags.config;
  if (flags.seeds < 1 || flags.seeds > 50) fail_input("--seeds", fmt::format("must be between 1 and 50, got {}", flags.seeds));
  if (config.simulation.iterations < 1) fail_input("--periods", "must be at least 1");
  if (flags.formats.size() > 1 && flags.formats.size() != flags.maps.size())
    fail_input("--from", fmt::format("{} formats for {} maps: give one for all or one per --map", flags.formats.size(),
                                     flags.maps.size()));
  if (!config.runs_csv.empty() && std::filesystem::is_directory(config.runs_csv))
    fail_input(config.runs_csv, "is a folder, not a file");
  for (const std::string& name : config.solvers) make_controller(name, config.solver_options);
  std::vector<std::string> known = plant_families();
  known.push_back("repo");
  for (const std::string& family : flags.families)
    if (std::find(known.begin(), known.end(), family) == known.end())
      fail_input("--families", fmt::format("unknown family '{}' (known: {})", family, fmt::join(known, ", ")));
  std::vector<experiments::RobustnessPlant> maps;
  for (std::size_t k = 0; k < flags.maps.size(); ++k) {
    const std::string& file = flags.maps[k];
    const std::string text = read_text_file(file);
    std::string from = flags.formats.empty() ? guess_plant_format(file, text)
                                             : flags.formats[flags.formats.size() == 1 ? 0 : k];
    if (from.empty()) fail_input(file, "cannot tell the format from the name; give --from");
    const Plant plant = from == "json" ? Plant::load(file)
                                       : Plant::from_json(import_plant(text, from, file).plant, file);
    maps.push_back(experiments::robustness_map(std::filesystem::path(file).filename().string(), plant, flags.quick));
  }
  config.plants = experiments::robustness_plants(flags.quick ? 1 : flags.seeds, flags.quick, flags.families);
  for (auto& m : maps) config.plants.push_back(std::move(m));
  experiments::run_robustness_bench(config, stdout);
}

void add_bench_robustness_command(CLI::App& app) {
  auto flags = std::make_shared<RobustnessFlags>();
  SimulationConfig& sim = flags->config.simulation;
  sim.iterations = 200;
  sim.seed = 1;
  sim.settle_periods = 10;
  flags->config.solver_options.reads = 20;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "robustness", "every solver over generated plants of every family, the repo's plants and maps, against PIBT");
  cmd->add_option("--periods", sim.iterations, "periods per run")->capture_default_str();
  cmd->add_option("--seeds", flags->seeds, "generated plants per family and size")->capture_default_str();
  cmd->add_option("--task-seed", sim.seed, "seed of start nodes and tasks")->capture_default_str();
  cmd->add_option("--families", flags->families,
                  "only these generated families (comma-separated; 'repo' for the repo's plants); default: all")
      ->delimiter(',');
  cmd->add_flag("--quick", flags->quick, "one plant per family and size, the heavy fleet only");
  cmd->add_option("--solvers", flags->config.solvers,
                  "solvers to run (default: greedy, exact, sa-onehot, sqa-reverse, pibt; pibt always runs as the reference)")
      ->delimiter(',');
  cmd->add_option("--map", flags->maps, "also a map or plant file (repeatable)")->check(CLI::ExistingFile);
  cmd->add_option("--from", flags->formats, "format of the --map files: movingai | rhcr-grid | rhcr-map | opentcs | json "
                                            "(one for all, or one per --map; default: from the name)")
      ->check(CLI::IsMember({"movingai", "rhcr-grid", "rhcr-map", "opentcs", "json"}));
  cmd->add_option("--stall-bound", flags->config.stall_bound, "periods of stall that count a run as stalled")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--settle-periods", sim.settle_periods,
                  "periods a run goes on after its end, until the deadlocks it detected are resolved "
                  "(tasks and stalls count only the measured periods)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  add_policy_options(*cmd, sim);
  cmd->add_option("--runs-csv", flags->config.runs_csv, "write one row per run to this CSV file");
  add_solver_options(*cmd, flags->config.solver_options);
  cmd->callback([flags] { run_robustness(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(86, add_bench_robustness_command);

}  // namespace agvroute::cli
