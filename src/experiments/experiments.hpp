#pragma once
// The experiments of Haba, Ohzeki & Tanaka, Sci. Rep. 2022 (Results section), regenerated
// from seeds on the default plant with the paper's plain problem (Objective::paper):
//   table      Table 1: completed tasks and working rate, 10 runs x 500 periods, 20 AGVs
//   tts        TTS(0.99) vs problem size (exact wall-clock; sqa-reverse, sa-onehot, sa)
//   residual   residual energy (<E> - E_min) / E_min vs problem size (sqa-forward/-reverse, greedy)
//   calibrate  reversal-distance calibration: same / ground / other shares vs r
//   schedule   the forward and reverse anneal schedules s(t) as used
//   freeze_out the freeze-out model's constants (kappa, sweeps/us) fitted to the paper's
//              calibration curve as its text states it (experiments/freeze_out_fit.cpp)
//   initial_states  reverse annealing from other starts (greedy, the paper's greedy, forward
//              annealing's best read, naive mean field, TAP, sa-onehot) vs problem size
// Each writes DIR/<name>.csv through run_csv_jobs (resumable, deterministic for a seed
// whatever the thread count) and appends one line per invocation to DIR/runs.csv.
//
// How to call:
//   RunContext context{"out", 1, 2};
//   run_table(table_config(Scale::quick), context);
//   run_tts(tts_config(Scale::full, /*reads=*/std::nullopt), context);
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/problem.hpp"

namespace agvroute::experiments {

// smoke: seconds, for the test suite; quick: a first look in under 5 minutes on 2 cores;
// full: the paper's sizes, read counts scaled to about two hours here (see docs/experiments.md).
enum class Scale { smoke, quick, full };
Scale parse_scale(const std::string& text);  // "smoke" | "quick" | "full"
std::string scale_name(Scale scale);

struct RunContext {
  std::filesystem::path out_dir;
  std::uint64_t seed = 1;
  int threads = 2;            // jobs in parallel; results do not depend on it
  std::string command;        // recorded in runs.csv
  std::string scale = "full"; // recorded in runs.csv
};

// The paper's problem: cost = d*, H = 3, K = 3.
CandidateOptions paper_candidates();

struct TableConfig {
  int agvs = 20;
  int periods = 500;
  int runs = 10;
  std::vector<std::string> solvers = {"greedy",      "greedy-paper", "exact",
                                      "sqa-forward", "sqa-reverse",  "sqa-reverse-greedy-paper",
                                      "sa",          "sa-onehot"};
  int reads = 1000;                // annealers, per period (the paper: 1000)
  double exact_time_limit_s = 10;  // per period
  // More sqa-reverse rows, one per start (solvers/reverse_start.hpp): the reverse anneals from
  // the other initial states. sqa-reverse (greedy) and sqa-reverse-greedy-paper are in `solvers`.
  std::vector<std::string> reverse_starts = {"forward-best", "mean-field", "tap", "sa-onehot"};
};

// Fleets simulated with the greedy controller; from each, `per_size` problems taken every
// `spacing` periods after `warmup` periods.
struct ProblemSetConfig {
  std::vector<int> fleet_sizes = {2, 4, 6, 8, 12, 16, 20, 25, 30, 40, 50};
  int per_size = 10;
  int warmup = 20;
  int spacing = 5;
};

struct TtsConfig {
  ProblemSetConfig problems;
  int sqa_reads = 10000;  // sqa-reverse (the paper: 10,000)
  int sa_reads = 10000;   // sa, sa-onehot
  double exact_time_limit_s = 120;
  std::vector<std::string> solvers = {"exact", "sqa-reverse", "sqa-reverse-greedy-paper", "sa-onehot", "sa"};
};

struct ResidualConfig {
  ProblemSetConfig problems;
  int reads = 10000;  // sqa-forward and sqa-reverse (the paper: 10,000)
  double exact_time_limit_s = 120;
  std::vector<std::string> solvers = {"greedy", "greedy-paper", "sqa-forward", "sqa-reverse", "sqa-reverse-greedy-paper"};
};

struct CalibrateConfig {
  int agvs = 20;
  int problems = 10;        // nontrivial: the greedy plan is not optimal
  int reads = 1000;         // per problem and r (the paper: 1000)
  int max_periods = 400;    // simulated to find them
  int warmup = 10;
  int spacing = 5;          // at least this many periods between two chosen problems
  std::vector<double> r_values;  // empty: 0.05, 0.10, ..., 0.95
};

// The freeze-out fit: every (kappa, sweeps_per_us) of the grid runs the calibration (sqa
// reverse from the greedy plan at each r) on the first `problems` calibration problems.
struct FreezeOutConfig {
  CalibrateConfig calibration;  // problems, reads, r values (empty: 0.05, 0.15, ..., 0.95)
  std::vector<double> kappas = {1e-4, 1e-3, 1e-2, 0.1, 1, 10, 100, 1e3, 1e4};
  std::vector<double> sweeps_per_us = {1, 5, 20};
};

// The paper's "same" share at reversal distance r as its text states it (the figure itself is
// not in the copy of the paper we have): "high" at small r (0.9 at r = 0.05), "gradually"
// decreasing (linear), "small" at r = 0.45 (0.1), 0 from r = 0.55 on. A reading, not data.
double paper_same_share(double r);

// Reverse annealing (sqa, the paper's schedule, the whole problem) from each start on the
// same problems; the starts are computed on the problem itself (forward and sa-onehot with
// `start_reads` reads, their lowest read).
struct InitialStatesConfig {
  ProblemSetConfig problems;
  int reads = 100;        // reverse anneal reads per problem and start
  int start_reads = 100;  // sqa-forward / sa-onehot reads for the start
  double exact_time_limit_s = 60;
  std::vector<std::string> starts = {"greedy", "greedy-paper", "forward-best", "mean-field", "tap", "sa-onehot"};
};

struct ScheduleConfig {
  double reversal_distance = 0.45;
  double pause_us = 10;
};

// `reads` (from --reads) replaces the scale's read counts when given.
TableConfig table_config(Scale scale, std::optional<int> reads = std::nullopt);
TtsConfig tts_config(Scale scale, std::optional<int> reads = std::nullopt);
ResidualConfig residual_config(Scale scale, std::optional<int> reads = std::nullopt);
CalibrateConfig calibrate_config(Scale scale, std::optional<int> reads = std::nullopt);
FreezeOutConfig freeze_out_config(Scale scale, std::optional<int> reads = std::nullopt);
InitialStatesConfig initial_states_config(Scale scale, std::optional<int> reads = std::nullopt);

void run_table(const TableConfig& config, const RunContext& context);
void run_tts(const TtsConfig& config, const RunContext& context);
void run_residual(const ResidualConfig& config, const RunContext& context);
void run_calibrate(const CalibrateConfig& config, const RunContext& context);
void run_schedule(const ScheduleConfig& config, const RunContext& context);
// Writes freeze_out.csv, then prints the fit (the grid point with the least squared residual
// of the "same" share against paper_same_share) and its residuals on stdout.
void run_freeze_out(const FreezeOutConfig& config, const RunContext& context);
void run_initial_states(const InitialStatesConfig& config, const RunContext& context);

// Problems met while the greedy controller drives `agvs` AGVs (seeded by `seed`): every
// period's problem in order, up to `periods` periods.
std::vector<RoutingProblem> problems_from_simulation(const Plant& plant, int agvs, int periods, std::uint64_t seed);

// The CSV files the experiments write, and what `reproduce` checks for.
std::vector<std::string> experiment_csv_names();  // table.csv, tts.csv, ...

}  // namespace agvroute::experiments
