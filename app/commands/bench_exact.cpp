// `agvroute bench exact`: our exact solver against the CBC and GLPK command lines on the same
// recorded periods, at several fleet sizes on a large plant (experiments/benchmarks.hpp).
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/benchmarks.hpp"
#include "plant/generate.hpp"

namespace agvroute::cli {

namespace {

struct ExactBenchFlags {
  std::string plant_file;  // empty: generated
  GenerateOptions generate{"grid", 1, 40, 40, 3, 400};
  std::string dump_dir;
  bool no_presolve = false;
  experiments::ExactBenchConfig config;
};

void run(ExactBenchFlags flags) {
  auto& config = flags.config;
  config.presolve = !flags.no_presolve;
  config.dump_dir = flags.dump_dir;
  if (flags.plant_file.empty()) {
    config.plant = Plant::from_json(generate_plant(flags.generate), "generated plant");
    config.plant_name = fmt::format("generated {} {} x {} plant, seed {}", flags.generate.family, flags.generate.width,
                                    flags.generate.height, flags.generate.seed);
  } else {
    config.plant = Plant::load(flags.plant_file);
    config.plant_name = flags.plant_file;
  }
  experiments::run_exact_bench(config, stdout);
}

void add_bench_exact_command(CLI::App& app) {
  auto flags = std::make_shared<ExactBenchFlags>();
  auto& config = flags->config;
  config.simulation.seed = 1;
  CLI::App* cmd = app.get_subcommand("bench")->add_subcommand(
      "exact", "our exact solver against the cbc and glpsol command lines on the same recorded periods");
  cmd->add_option("--plant", flags->plant_file, "plant file (default: plant generate --family grid --width 40 "
                                                "--height 40 --stations 400)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--family", flags->generate.family, "generated plant: family")->capture_default_str();
  cmd->add_option("--width", flags->generate.width, "generated plant: width")->capture_default_str()
      ->check(whole_number(1, 1000));
  cmd->add_option("--height", flags->generate.height, "generated plant: height")->capture_default_str()
      ->check(whole_number(1, 1000));
  cmd->add_option("--stations", flags->generate.stations, "generated plant: stations (grid, random)")
      ->capture_default_str()->check(whole_number(0, 1000000));
  cmd->add_option("--agvs", config.fleets, "fleet sizes")->delimiter(',')->capture_default_str()
      ->check(whole_number(1, 100000));
  cmd->add_option("--warmup", config.warmup, "periods simulated before the measured ones")->capture_default_str()
      ->check(whole_number(0, 100000));
  cmd->add_option("--periods", config.periods, "periods measured per fleet size")->capture_default_str()
      ->check(whole_number(1, 100000));
  cmd->add_option("--seed", config.simulation.seed, "seed of the recorded runs")->capture_default_str()
      ->check(seed_number());
  cmd->add_option("--time-limit", config.time_limit_s, "time limit per period of every solver (s)")
      ->capture_default_str()->check(finite_number(0, 86400, true));
  cmd->add_option("--threads", config.threads, "ours: threads")->capture_default_str()->check(whole_number(1, 256));
  cmd->add_flag("--no-presolve", flags->no_presolve, "ours: keep dominated routes");
  cmd->add_option("--dump", flags->dump_dir, "keep each period's LP and JSON files and the solvers' outputs here")
      ->check(output_dir());
  cmd->callback([flags] { run(*flags); });
}

}  // namespace

AGVROUTE_COMMAND(86, add_bench_exact_command);

}  // namespace agvroute::cli
