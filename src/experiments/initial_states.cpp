// Reverse annealing from other initial states, the hybrids the Discussion of Haba, Ohzeki &
// Tanaka (2022) proposes: start from forward annealing's best read, from a mean-field solution
// (naive or TAP, samplers/mean_field.hpp) or from a classical sampler (sa-onehot), beside the
// greedy plans. Every start runs the same reverse anneal (sqa, the paper's schedule r = 0.45,
// 10 us pause, the whole problem) on the same problems; residual energy and TTS per start.
#include <algorithm>
#include <chrono>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "experiments/common.hpp"
#include "routing/qubo.hpp"
#include "samplers/sqa.hpp"
#include "solvers/reverse_start.hpp"
#include "util/errors.hpp"

namespace agvroute::experiments {

void run_initial_states(const InitialStatesConfig& config, const RunContext& context) {
  if (config.reads < 1) fail_input("--reads", "must be at least 1");
  if (config.start_reads < 1) fail_input("initial-states", "start_reads: must be at least 1");
  for (const std::string& start : config.starts) check_reverse_start(start, "initial-states");
  const std::vector<SampledProblem> set = sample_problem_set(config.problems, context.seed);
  struct Job {
    const SampledProblem* sampled;
    std::string start;
  };
  std::vector<Job> jobs;
  std::vector<CsvRow> inputs;
  for (int k = 0; k < config.problems.per_size; ++k)
    for (const SampledProblem& sampled : set)
      if (sampled.index == k)
        for (const std::string& start : config.starts) {
          jobs.push_back({&sampled, start});
          inputs.push_back({cell(sampled.agvs), cell(sampled.index), cell(sampled.period),
                            cell(sampled.problem.num_vars()), start, cell(config.reads)});
        }
  const CsvSpec spec{context.out_dir / "initial_states.csv",
                     {"agvs", "problem", "period", "num_vars", "start", "reads", "e_min", "e_min_proven",
                      "start_energy", "start_feasible", "start_residual", "best_energy", "mean_energy", "p_s",
                      "residual_energy", "tts99_qpu_us", "same", "ground", "other", "start_wall_us", "wall_s"},
                     6};
  const JobRunStats stats = run_csv_jobs(spec, inputs, context.threads, "initial-states", 1,
                                         [&](int index, const JobTick& tick) {
    const Job& job = jobs[index];
    const auto begin = std::chrono::steady_clock::now();
    const RoutingProblem& problem = job.sampled->problem;
    const Optimum optimum = solve_optimum(problem, config.exact_time_limit_s);
    const Qubo qubo = build_qubo(problem);
    const std::uint64_t key = static_cast<std::uint64_t>(job.sampled->agvs) * 1000 + job.sampled->index;
    const auto start_begin = std::chrono::steady_clock::now();
    SolverOptions start_options;
    start_options.threads = 1;
    const std::vector<std::uint8_t> x = reverse_start_state(job.start, problem, qubo, start_options, config.start_reads,
                                                            stream_seed(context.seed, "initial-state-" + job.start, key));
    const double start_wall_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_begin).count();
    const Assignment plan = from_variables(problem, x);
    const bool feasible = is_valid_assignment(problem, plan) && is_feasible(problem, plan);
    const double start_energy = qubo.energy(x);

    SqaRequest request;
    request.num_reads = config.reads;
    request.seed = stream_seed(context.seed, "initial-states-reverse", key);  // the same for every start
    request.initial_state = std::vector<int>(x.begin(), x.end());
    request.anneal_schedule = AnnealSchedule::reverse(0.45, 10);
    const SampleSet samples = sample_sqa(qubo, request);
    const SampleMetrics m = compute_metrics(samples, optimum.energy, &x);
    const double scale = std::max(1.0, std::abs(optimum.energy));
    tick(1);
    return CsvRow{cell(optimum.energy), cell(optimum.proven), cell(start_energy), cell(feasible),
                  cell((start_energy - optimum.energy) / scale), cell(m.best_energy), cell(m.mean_energy),
                  cell(m.p_s), optional_cell(m.residual_energy), optional_cell(m.tts99_qpu_us),
                  cell(m.shares->same), cell(m.shares->ground), cell(m.shares->other), cell(start_wall_us),
                  cell(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count())};
  });
  log_run(context, "initial_states", stats,
          fmt::format("fleet_sizes={} per_size={} warmup={} spacing={} reads={} start_reads={} starts={} "
                      "schedule=reverse(0.45;10) submission=whole objective=paper",
                      fmt::join(config.problems.fleet_sizes, "+"), config.problems.per_size, config.problems.warmup,
                      config.problems.spacing, config.reads, config.start_reads, fmt::join(config.starts, "+")));
}

}  // namespace agvroute::experiments
