// The freeze-out model's free constants fitted to the paper's reversal-distance calibration
// (Haba, Ohzeki & Tanaka 2022, "Calibration of reversal distance"): sqa reverse from the
// greedy plan with worldline moves attempted at min(1, kappa (beta A(s)/2)^2) and
// sweeps_per_us sweeps per microsecond (samplers/sqa.hpp), on a grid of both, against the
// "same" share the paper's text states (paper_same_share). A grid, not a gradient fit: the
// shares are Monte-Carlo estimates, step functions of the constants at few reads.
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/common.hpp"
#include "solvers/annealers.hpp"
#include "util/errors.hpp"

namespace agvroute::experiments {

double paper_same_share(double r) {
  double share = 0;
  if (r <= 0.05) share = 0.9;
  else if (r <= 0.45) share = 0.9 - 0.8 * (r - 0.05) / 0.40;
  else if (r < 0.55) share = 0.1 * (0.55 - r) / 0.10;
  return std::round(share * 1e9) / 1e9;  // 0.5, not 0.49999999999999994, in the CSV
}

namespace {

std::vector<double> default_r_values() {
  std::vector<double> r;
  for (int k = 0; k < 10; ++k) r.push_back(0.05 + 0.1 * k);
  return r;
}

}  // namespace

void run_freeze_out(const FreezeOutConfig& config, const RunContext& context) {
  const CalibrateConfig& cal = config.calibration;
  if (cal.reads < 1) fail_input("--reads", "must be at least 1");
  if (config.kappas.empty() || config.sweeps_per_us.empty()) fail_input("freeze-out", "empty grid");
  std::vector<double> r_values = cal.r_values.empty() ? default_r_values() : cal.r_values;
  for (double r : r_values)
    if (!(r > 0 && r < 1)) fail_input("freeze-out", fmt::format("reversal distance {} is not in (0, 1)", r));
  const auto problems = calibration_problems(cal, context.seed);

  struct Job {
    double kappa, per_us, r;
    int problem;
  };
  std::vector<Job> jobs;
  std::vector<CsvRow> inputs;
  for (double per_us : config.sweeps_per_us)
    for (double kappa : config.kappas)
      for (int p = 0; p < static_cast<int>(problems.size()); ++p)
        for (double r : r_values) {
          jobs.push_back({kappa, per_us, r, p});
          inputs.push_back({cell(kappa), cell(per_us), cell(p), cell(problems[p].first.period),
                            cell(problems[p].first.problem.num_vars()), cell(r), cell(cal.reads)});
        }
  const CsvSpec spec{context.out_dir / "freeze_out.csv",
                     {"kappa", "sweeps_per_us", "problem", "period", "num_vars", "r", "reads", "same", "ground",
                      "other", "paper_same", "wall_s"},
                     7};
  const JobRunStats stats = run_csv_jobs(spec, inputs, context.threads, "freeze-out", 1,
                                         [&](int index, const JobTick& tick) {
    const Job& job = jobs[index];
    const auto start = std::chrono::steady_clock::now();
    SolverOptions options;
    options.reads = cal.reads;
    options.threads = 1;
    options.reversal_distance = job.r;
    options.worldline_kappa = job.kappa;
    options.sweeps_per_us = job.per_us;
    options.submission = "whole";
    const auto& [sampled, optimum] = problems[job.problem];
    // The same sampler seed for every grid point: the constants alone differ.
    const AnnealerRun run =
        run_annealer("sqa-reverse", sampled.problem, options, stream_seed(context.seed, "freeze-out-run", job.problem));
    const SampleMetrics m = compute_metrics(run.samples, optimum.energy, &*run.initial_state);
    tick(1);
    return CsvRow{cell(m.shares->same), cell(m.shares->ground), cell(m.shares->other), cell(paper_same_share(job.r)),
                  cell(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count())};
  });
  log_run(context, "freeze_out", stats,
          fmt::format("agvs={} problems={} reads={} r={} kappa={} sweeps_per_us={} objective=paper", cal.agvs,
                      problems.size(), cal.reads, fmt::join(r_values, "+"), fmt::join(config.kappas, "+"),
                      fmt::join(config.sweeps_per_us, "+")));

  // The fit, from the rows now in the file (some may come from an earlier invocation).
  std::map<std::pair<double, double>, std::map<double, std::vector<std::array<double, 3>>>> shares;
  for (const CsvRow& row : read_csv_rows(spec))
    shares[{std::stod(row[0]), std::stod(row[1])}][std::stod(row[5])].push_back(
        {std::stod(row[7]), std::stod(row[8]), std::stod(row[9])});
  double best_sse = std::numeric_limits<double>::infinity();
  std::pair<double, double> best{0, 0};
  fmt::print("freeze-out fit: squared residual of the mean 'same' share against the paper's text, per grid point\n");
  fmt::print("{:>10} {:>14} {:>10}\n", "kappa", "sweeps_per_us", "sse");
  for (const auto& [point, by_r] : shares) {
    double sse = 0;
    for (const auto& [r, list] : by_r) {
      double same = 0;
      for (const auto& s : list) same += s[0];
      same /= static_cast<double>(list.size());
      sse += (same - paper_same_share(r)) * (same - paper_same_share(r));
    }
    fmt::print("{:>10g} {:>14g} {:>10.4f}\n", point.first, point.second, sse);
    if (sse < best_sse) best_sse = sse, best = point;
  }
  fmt::print("best: kappa = {:g}, sweeps_per_us = {:g}, sse = {:.4f} over {} reversal distances\n", best.first,
             best.second, best_sse, shares[best].size());
  fmt::print("{:>6} {:>8} {:>11} {:>9} {:>8} {:>8}\n", "r", "same", "paper_same", "residual", "ground", "other");
  double peak_ground = -1, peak_r = 0;
  for (const auto& [r, list] : shares[best]) {
    std::array<double, 3> mean{0, 0, 0};
    for (const auto& s : list)
      for (int k = 0; k < 3; ++k) mean[k] += s[k] / static_cast<double>(list.size());
    fmt::print("{:>6.2f} {:>8.3f} {:>11.3f} {:>+9.3f} {:>8.4f} {:>8.3f}\n", r, mean[0], paper_same_share(r),
               mean[0] - paper_same_share(r), mean[1], mean[2]);
    if (mean[1] > peak_ground) peak_ground = mean[1], peak_r = r;
  }
  fmt::print("ground share at the fit peaks at r = {:.2f} ({:.4f}); paper: about 0.45\n", peak_r, peak_ground);
}

}  // namespace agvroute::experiments
