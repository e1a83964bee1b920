// The experiments of Haba, Ohzeki & Tanaka, Sci. Rep. 2022 (Results): Table 1, the TTS and
// residual-energy figures, the reversal-distance calibration and the schedules. Every
// problem is the paper's plain one (Objective::paper: cost = d*).
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "control/simulator.hpp"
#include "experiments/common.hpp"
#include "samplers/schedule.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "solvers/reverse_start.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute::experiments {

namespace {

// The same start nodes and task list for every run of Table 1 (the paper's "identical
// experiments"); only the solvers' seeds differ between runs.
struct FixedScenario {
  std::vector<int> start_ids;
  std::vector<Task> tasks;
};

FixedScenario fixed_scenario(const Plant& plant, int agvs, int periods, std::uint64_t seed) {
  FixedScenario scenario;
  SimulationConfig config;
  config.agvs = agvs;
  config.seed = seed;
  for (int index : choose_start_nodes(plant, config)) scenario.start_ids.push_back(plant.node(index).id);
  // More tasks than the fleet can finish: every period of every AGV could end one.
  Rng rng(derive_seed(seed, 0x7a5c));
  const auto& stations = plant.stations();
  const int count = std::max(1, agvs * periods);
  for (int k = 0; k < count; ++k) {
    const int p = static_cast<int>(rng.below(stations.size()));
    int d = static_cast<int>(rng.below(stations.size() - 1));
    if (d >= p) ++d;
    scenario.tasks.push_back({k, plant.node(stations[p]).id, plant.node(stations[d]).id});
  }
  return scenario;
}

void check_positive(int value, const std::string& what) {
  if (value < 1) fail_input(what, fmt::format("must be at least 1, got {}", value));
}

}  // namespace

void run_table(const TableConfig& config, const RunContext& context) {
  check_positive(config.reads, "--reads");
  const Plant plant = Plant::default_plant();
  const FixedScenario scenario =
      fixed_scenario(plant, config.agvs, config.periods, stream_seed(context.seed, "table-scenario"));
  for (const std::string& start : config.reverse_starts) check_reverse_start(start, "--reverse-starts");
  struct Job {
    int run;
    std::string solver;
    std::string start;  // reverse annealers: where the anneal starts; "" for the others
    std::uint64_t seed;
  };
  // The solvers' rows, then sqa-reverse once more from each extra start.
  std::vector<std::pair<std::string, std::string>> arms;
  for (const std::string& solver : config.solvers) {
    const SolverInfo& info = solver_info(solver);
    arms.emplace_back(solver, info.reverse ? info.start : "");
  }
  for (const std::string& start : config.reverse_starts) arms.emplace_back("sqa-reverse", start);
  std::vector<Job> jobs;
  std::vector<CsvRow> inputs;
  // Run-major order: an interrupted run still has every solver for its first runs.
  for (int run = 0; run < config.runs; ++run)
    for (const auto& [solver, start] : arms) {
      const std::uint64_t seed = stream_seed(context.seed, "table-run", run);
      jobs.push_back({run, solver, start, seed});
      const bool annealer = solver_info(solver).kind == SolverKind::annealer;
      inputs.push_back({cell(run), solver, start, cell(config.agvs), cell(config.periods),
                        cell(annealer ? config.reads : 0), cell(seed)});
    }
  const CsvSpec spec{context.out_dir / "table.csv",
                     {"run", "solver", "start", "agvs", "periods", "reads", "seed", "completed_tasks", "working_rate",
                      "fallbacks", "collisions", "limit_hits", "deadlocks_detected", "max_stall_periods",
                      "mean_problem_size", "max_problem_size", "solve_wall_ms_mean", "wall_s"},
                     7};
  const JobRunStats stats = run_csv_jobs(spec, inputs, context.threads, "table", config.periods,
                                         [&](int index, const JobTick& tick) {
    const Job& job = jobs[index];
    SolverOptions options;
    options.reads = config.reads;
    options.threads = 1;
    options.time_limit_s = config.exact_time_limit_s;
    options.submission = "whole";  // the paper's arms: the whole period's QUBO per anneal
    if (!job.start.empty()) options.reverse_start = job.start;
    auto controller = make_controller(job.solver, options);
    SimulationConfig sim;
    sim.agvs = config.agvs;
    sim.iterations = config.periods;
    sim.candidates = paper_candidates();
    sim.component_fallback = false;  // the paper's rule: an infeasible plan gives way to greedy's for the period
    sim.seed = job.seed;
    sim.start_nodes = scenario.start_ids;
    sim.tasks = scenario.tasks;
    const auto start = std::chrono::steady_clock::now();
    const SimulationResult result = simulate(plant, *controller, sim, [&](int, int, int) { tick(1); });
    double size_sum = 0, solve_sum = 0;
    int size_max = 0;
    for (int size : result.problem_sizes) size_sum += size, size_max = std::max(size_max, size);
    for (double ms : result.solve_ms) solve_sum += ms;
    const double periods = std::max<double>(1, static_cast<double>(result.problem_sizes.size()));
    return CsvRow{cell(result.completed_tasks), cell(result.working_rate), cell(result.fallbacks),
                  cell(result.collisions), cell(result.limit_hits), cell(result.deadlocks_detected),
                  cell(result.max_stall_periods), cell(size_sum / periods), cell(size_max),
                  cell(solve_sum / std::max<double>(1, static_cast<double>(result.solve_ms.size()))),
                  cell(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count())};
  });
  log_run(context, "table", stats,
          fmt::format("agvs={} periods={} runs={} reads={} exact_time_limit_s={} solvers={} reverse_starts={} "
                      "objective=paper",
                      config.agvs, config.periods, config.runs, config.reads, config.exact_time_limit_s,
                      fmt::join(config.solvers, "+"), fmt::join(config.reverse_starts, "+")));
}

namespace {

// tts and residual: every solver on every problem of the set, problem-index-major so that an
// interrupted run still covers every size.
void run_problem_experiment(const std::string& name, const ProblemSetConfig& problems,
                            const std::vector<std::string>& solvers, const std::function<int(const std::string&)>& reads_of,
                            double exact_time_limit_s, const RunContext& context, const std::string& settings) {
  const std::vector<SampledProblem> set = sample_problem_set(problems, context.seed);
  struct Job {
    const SampledProblem* sampled;
    std::string solver;
  };
  std::vector<Job> jobs;
  std::vector<CsvRow> inputs;
  for (int k = 0; k < problems.per_size; ++k)
    for (const SampledProblem& sampled : set)
      if (sampled.index == k)
        for (const std::string& solver : solvers) {
          jobs.push_back({&sampled, solver});
          inputs.push_back(problem_run_inputs(sampled, solver, reads_of(solver)));
        }
  const CsvSpec spec{context.out_dir / (name + ".csv"), problem_run_columns(), problem_run_input_columns};
  const JobRunStats stats = run_csv_jobs(spec, inputs, context.threads, name, 1, [&](int index, const JobTick& tick) {
    const Job& job = jobs[index];
    const std::uint64_t seed =
        stream_seed(context.seed, "problem-run-" + job.solver, job.sampled->agvs * 1000 + job.sampled->index);
    CsvRow row = run_on_problem(*job.sampled, job.solver, reads_of(job.solver), exact_time_limit_s, seed);
    tick(1);
    return row;
  });
  log_run(context, name, stats, settings);
}

std::string problem_set_settings(const ProblemSetConfig& p) {
  return fmt::format("fleet_sizes={} per_size={} warmup={} spacing={} objective=paper", fmt::join(p.fleet_sizes, "+"),
                     p.per_size, p.warmup, p.spacing);
}

}  // namespace

void run_tts(const TtsConfig& config, const RunContext& context) {
  check_positive(config.sqa_reads, "--reads");
  check_positive(config.sa_reads, "--reads");
  auto reads_of = [&](const std::string& solver) { return solver_info(solver).sampler == SamplerKind::sqa ? config.sqa_reads : config.sa_reads; };
  run_problem_experiment("tts", config.problems, config.solvers, reads_of, config.exact_time_limit_s, context,
                         fmt::format("{} sqa_reads={} sa_reads={} exact_time_limit_s={} solvers={}",
                                     problem_set_settings(config.problems), config.sqa_reads, config.sa_reads,
                                     config.exact_time_limit_s, fmt::join(config.solvers, "+")));
}

void run_residual(const ResidualConfig& config, const RunContext& context) {
  check_positive(config.reads, "--reads");
  run_problem_experiment("residual", config.problems, config.solvers, [&](const std::string&) { return config.reads; },
                         config.exact_time_limit_s, context,
                         fmt::format("{} reads={} solvers={}", problem_set_settings(config.problems), config.reads,
                                     fmt::join(config.solvers, "+")));
}

std::vector<std::pair<SampledProblem, Optimum>> calibration_problems(const CalibrateConfig& config,
                                                                    std::uint64_t seed) {
  // Nontrivial problems (the greedy plan is not optimal), at least `spacing` periods apart.
  const Plant plant = Plant::default_plant();
  const std::vector<RoutingProblem> all =
      problems_from_simulation(plant, config.agvs, config.max_periods, stream_seed(seed, "calibrate-set"));
  std::vector<std::pair<SampledProblem, Optimum>> chosen;
  for (int period = config.warmup; period < static_cast<int>(all.size()); ++period) {
    if (static_cast<int>(chosen.size()) >= config.problems) break;
    if (!chosen.empty() && period - chosen.back().first.period < config.spacing) continue;
    const Optimum optimum = solve_optimum(all[period], 60);
    const double greedy = objective(all[period], greedy_plan(all[period]));
    if (optimum.proven && !is_at_energy(greedy, optimum.energy))
      chosen.push_back({{config.agvs, static_cast<int>(chosen.size()), period, all[period]}, optimum});
  }
  if (chosen.empty())
    fail_input("calibrate", fmt::format("no nontrivial problem in {} periods of {} AGVs", config.max_periods, config.agvs));
  return chosen;
}

void run_calibrate(const CalibrateConfig& config, const RunContext& context) {
  check_positive(config.reads, "--reads");
  std::vector<double> r_values = config.r_values;
  if (r_values.empty())
    for (int k = 1; k <= 19; ++k) r_values.push_back(k * 0.05);
  for (double r : r_values)
    if (!(r > 0 && r < 1)) fail_input("calibrate", fmt::format("reversal distance {} is not in (0, 1)", r));

  std::vector<SampledProblem> chosen;
  std::vector<Optimum> optima;
  for (auto& [sampled, optimum] : calibration_problems(config, context.seed)) {
    chosen.push_back(std::move(sampled));
    optima.push_back(optimum);
  }

  std::vector<std::pair<int, double>> jobs;
  std::vector<CsvRow> inputs;
  for (int p = 0; p < static_cast<int>(chosen.size()); ++p)
    for (double r : r_values) {
      jobs.emplace_back(p, r);
      inputs.push_back({cell(p), cell(chosen[p].period), cell(chosen[p].problem.num_vars()), cell(r), cell(config.reads)});
    }
  const CsvSpec spec{context.out_dir / "calibrate.csv",
                     {"problem", "period", "num_vars", "r", "reads", "e_min", "greedy_energy", "best_energy",
                      "same", "ground", "other", "p_s", "wall_s"},
                     5};
  const JobRunStats stats = run_csv_jobs(spec, inputs, context.threads, "calibrate", 1,
                                         [&](int index, const JobTick& tick) {
    const auto [p, r] = jobs[index];
    const auto start = std::chrono::steady_clock::now();
    SolverOptions options;
    options.reads = config.reads;
    options.threads = 1;
    options.reversal_distance = r;
    options.submission = "whole";
    const AnnealerRun run = run_annealer("sqa-reverse", chosen[p].problem, options,
                                         stream_seed(context.seed, "calibrate-run", p));
    const SampleMetrics m = compute_metrics(run.samples, optima[p].energy, &*run.initial_state);
    tick(1);
    return CsvRow{cell(optima[p].energy), cell(objective(chosen[p].problem, greedy_plan(chosen[p].problem))),
                  cell(m.best_energy), cell(m.shares->same), cell(m.shares->ground), cell(m.shares->other),
                  cell(m.p_s), cell(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count())};
  });
  log_run(context, "calibrate", stats,
          fmt::format("agvs={} problems={} (found {}) reads={} r={} objective=paper", config.agvs, config.problems,
                      chosen.size(), config.reads, fmt::join(r_values, "+")));
}

void run_schedule(const ScheduleConfig& config, const RunContext& context) {
  const std::vector<std::pair<std::string, AnnealSchedule>> schedules = {
      {"forward", AnnealSchedule::forward()},
      {"reverse", AnnealSchedule::reverse(config.reversal_distance, config.pause_us)}};
  std::vector<CsvRow> inputs;
  for (const auto& [name, schedule] : schedules) {
    schedule.validate(name == "forward" ? ScheduleKind::forward : ScheduleKind::reverse, "schedule " + name);
    for (std::size_t k = 0; k < schedule.points().size(); ++k)
      inputs.push_back({name, cell(static_cast<int>(k)), cell(schedule.points()[k].t_us), cell(schedule.points()[k].s)});
  }
  const CsvSpec spec{context.out_dir / "schedule.csv", {"schedule", "point", "t_us", "s"}, 4};
  const JobRunStats stats =
      run_csv_jobs(spec, inputs, 1, "schedule", 1, [](int, const JobTick&) { return CsvRow{}; });
  log_run(context, "schedule", stats,
          fmt::format("reversal_distance={} pause_us={}", config.reversal_distance, config.pause_us));
}

}  // namespace agvroute::experiments
