// `agvroute experiment table|tts|residual|calibrate|schedule|calibrate-freeze-out|initial-states|reproduce`: the paper's
// experiments (src/experiments/), their figures and report (tools/plot_results.py).
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "commands.hpp"
#include "commands/flag_checks.hpp"
#include "experiments/experiments.hpp"
#include "experiments/mpi_world.hpp"
#include "util/errors.hpp"

namespace agvroute::cli {

namespace {

namespace ex = agvroute::experiments;

struct ExperimentFlags {
  std::string out_dir;
  bool quick = false, smoke = false;
  std::uint64_t seed = 1;
  int reads = 0;  // 0 = the scale's
  int runs = 0;   // table: 0 = the scale's
  int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::string script;  // tools/plot_results.py; default: found beside the binary or in the working directory

  ex::Scale scale() const { return smoke ? ex::Scale::smoke : quick ? ex::Scale::quick : ex::Scale::full; }
  std::optional<int> read_override() const { return reads > 0 ? std::optional<int>(reads) : std::nullopt; }
  ex::RunContext context(const std::string& name) const {
    std::string command = fmt::format("agvroute experiment {} --out {}", name, out_dir);
    if (smoke) command += " --smoke";
    if (quick) command += " --quick";
    command += fmt::format(" --seed {} --threads {}", seed, threads);
    if (reads > 0) command += fmt::format(" --reads {}", reads);
    if (runs > 0) command += fmt::format(" --runs {}", runs);
    return {out_dir, seed, threads, command, ex::scale_name(scale())};
  }
};

void run_one(const std::string& name, const ExperimentFlags& flags) {
  std::filesystem::create_directories(flags.out_dir);
  const ex::RunContext context = flags.context(name);
  const ex::Scale scale = flags.scale();
  const std::string csv = name == "calibrate-freeze-out" ? "freeze_out" : name == "initial-states" ? "initial_states" : name;
  // Under mpirun every rank runs its share of the jobs; rank 0 writes and speaks.
  const ex::MpiWorld& world = ex::mpi_world();
  if (world.root()) {
    fmt::print("experiment {} ({} scale) -> {}/{}.csv{}\n", name, ex::scale_name(scale), flags.out_dir, csv,
               world.active() ? fmt::format(" on {} MPI ranks", world.size) : "");
    std::fflush(stdout);
  }
  if (name == "table") {
    ex::TableConfig config = ex::table_config(scale, flags.read_override());
    if (flags.runs > 0) config.runs = flags.runs;
    ex::run_table(config, context);
  }
  else if (name == "tts") ex::run_tts(ex::tts_config(scale, flags.read_override()), context);
  else if (name == "residual") ex::run_residual(ex::residual_config(scale, flags.read_override()), context);
  else if (name == "calibrate") ex::run_calibrate(ex::calibrate_config(scale, flags.read_override()), context);
  else if (name == "schedule") ex::run_schedule(ex::ScheduleConfig{}, context);
  else if (name == "calibrate-freeze-out") ex::run_freeze_out(ex::freeze_out_config(scale, flags.read_override()), context);
  else if (name == "initial-states") ex::run_initial_states(ex::initial_states_config(scale, flags.read_override()), context);
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::filesystem::path find_script(const ExperimentFlags& flags) {
  if (!flags.script.empty()) return flags.script;
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  std::vector<std::filesystem::path> candidates;
  if (!error) candidates.push_back(exe.parent_path().parent_path() / "tools" / "plot_results.py");
  candidates.push_back(std::filesystem::path("tools") / "plot_results.py");
  for (const auto& path : candidates)
    if (std::filesystem::exists(path)) return path;
  fail_input("--script", "tools/plot_results.py not found beside the binary or in the working directory; pass --script");
}

// Debian's interpreter has python3-matplotlib; a python3 first on PATH (pyenv, venv) may not.
std::string python_interpreter() {
  if (const char* chosen = std::getenv("AGVROUTE_PYTHON")) return chosen;
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

void run_script(const ExperimentFlags& flags, const std::string& mode) {
  if (!ex::mpi_world().root()) return;
  const std::string command = fmt::format("{} {} {} {}", shell_quote(python_interpreter()),
                                          shell_quote(find_script(flags).string()), mode, shell_quote(flags.out_dir));
  fmt::print("running {}\n", command);
  std::fflush(stdout);
  if (std::system(command.c_str()) != 0) fail_input("tools/plot_results.py", "failed: " + command);
}

void run_reproduce(const ExperimentFlags& flags) {
  // Table 1 first: if a long run is cut short, the paper's headline comparison is there.
  for (const std::string name : {"schedule", "table", "calibrate", "calibrate-freeze-out", "tts", "residual", "initial-states"})
    run_one(name, flags);
  run_script(flags, "--report");
  run_script(flags, "--check");
  if (!ex::mpi_world().root()) return;
  std::vector<std::string> missing;
  for (const std::string& csv : ex::experiment_csv_names())
    if (!std::filesystem::exists(std::filesystem::path(flags.out_dir) / csv)) missing.push_back(csv);
  for (const std::string stem : {"table", "tts", "residual", "calibrate", "schedule", "freeze_out", "initial_states"})
    for (const std::string ext : {".png", ".svg"})
      if (!std::filesystem::exists(std::filesystem::path(flags.out_dir) / "figures" / (stem + ext)))
        missing.push_back("figures/" + stem + ext);
  if (!std::filesystem::exists(std::filesystem::path(flags.out_dir) / "report.md")) missing.push_back("report.md");
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    fail_input(flags.out_dir, "reproduce did not produce " + list);
  }
  fmt::print("reproduce: every CSV, figure and {}/report.md written\n", flags.out_dir);
}

void add_flags(CLI::App& cmd, ExperimentFlags& flags) {
  cmd.add_option("--out", flags.out_dir, "output folder (CSV files; a rerun resumes what is there)")->required()
      ->check(output_dir());
  cmd.add_flag("--quick", flags.quick, "small sizes: a first look in a few minutes");
  cmd.add_flag("--smoke", flags.smoke, "tiny sizes: seconds, for the test suite");
  cmd.add_option("--seed", flags.seed, "master seed of every scenario and sampler (0 to 2^64 - 1)")->capture_default_str()
      ->check(seed_number());
  cmd.add_option("--reads", flags.reads, "annealer reads per problem/period instead of the scale's (e.g. the paper's 1000)")
      ->check(whole_number(1, kMaxReads));
  cmd.add_option("--runs", flags.runs, "table: runs instead of the scale's (the paper: 10)")
      ->check(whole_number(1, 1000));
  cmd.add_option("--threads", flags.threads, "jobs run in parallel; results do not depend on it")
      ->capture_default_str()->check(whole_number(1, kMaxThreads));
}

void add_experiment_command(CLI::App& app) {
  CLI::App* group = app.add_subcommand("experiment", "reproduce the paper's table and figures (CSV, figures, report)");
  group->require_subcommand(1);
  const std::vector<std::pair<std::string, std::string>> experiments = {
      {"table", "Table 1: completed tasks and working rate per solver (20 AGVs, 500 periods, 10 runs)"},
      {"tts", "TTS(0.99) vs problem size: exact wall-clock, sqa-reverse, sa-onehot, sa"},
      {"residual", "residual energy vs problem size: sqa-forward, sqa-reverse, greedy"},
      {"calibrate", "reversal-distance calibration: same / ground / other shares vs r"},
      {"schedule", "the forward and reverse anneal schedules s(t)"},
      {"calibrate-freeze-out", "fit the freeze-out model's kappa and sweeps/us to the paper's calibration; prints the fit"},
      {"initial-states", "reverse annealing from greedy, greedy-paper, forward's best, mean field, TAP, sa-onehot vs size"},
  };
  for (const auto& [name, help] : experiments) {
    auto flags = std::make_shared<ExperimentFlags>();
    CLI::App* cmd = group->add_subcommand(name, help);
    add_flags(*cmd, *flags);
    cmd->callback([flags, name = name] { run_one(name, *flags); });
  }
  auto flags = std::make_shared<ExperimentFlags>();
  CLI::App* reproduce = group->add_subcommand("reproduce", "run every experiment, then the figures and DIR/report.md");
  add_flags(*reproduce, *flags);
  reproduce->add_option("--script", flags->script, "path of tools/plot_results.py");
  reproduce->callback([flags] { run_reproduce(*flags); });

  auto report_flags = std::make_shared<ExperimentFlags>();
  CLI::App* report = group->add_subcommand("report", "figures and DIR/report.md from the CSVs already in DIR");
  report->add_option("--out", report_flags->out_dir, "folder holding the CSV files")->required();
  report->add_option("--script", report_flags->script, "path of tools/plot_results.py");
  report->callback([report_flags] {
    run_script(*report_flags, "--report");
    run_script(*report_flags, "--check");
  });
}

}  // namespace

AGVROUTE_COMMAND(90, add_experiment_command);

}  // namespace agvroute::cli
