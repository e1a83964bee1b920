// Shared machinery of the experiments (Haba, Ohzeki & Tanaka 2022, Results): problem sets
// drawn from simulations, optimum by CBC, one solver measured on one problem, run log.
#include "experiments/common.hpp"

#include <chrono>
#include <fstream>

#include <fmt/format.h>

#include "control/simulator.hpp"
#include "experiments/mpi_world.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/rng.hpp"

namespace agvroute::experiments {

Scale parse_scale(const std::string& text) {
  if (text == "smoke") return Scale::smoke;
  if (text == "quick") return Scale::quick;
  if (text == "full") return Scale::full;
  fail_input("--scale", "unknown scale \"" + text + "\" (known: smoke, quick, full)");
}

std::string scale_name(Scale scale) {
  switch (scale) {
    case Scale::smoke: return "smoke";
    case Scale::quick: return "quick";
    case Scale::full: return "full";
  }
  return "full";
}

CandidateOptions paper_candidates() {
  CandidateOptions options;
  options.objective = Objective::paper;
  return options;
}

std::uint64_t stream_seed(std::uint64_t seed, const std::string& tag, std::uint64_t index) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the tag: fixed across platforms
  for (unsigned char c : tag) h = (h ^ c) * 1099511628211ULL;
  return derive_seed(derive_seed(seed, h), index);
}

void log_run(const RunContext& context, const std::string& experiment, const JobRunStats& stats,
             const std::string& settings) {
  if (!mpi_world().root()) return;  // under mpirun, rank 0 writes the files
  const auto path = context.out_dir / "runs.csv";
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream out(path, std::ios::app);
  if (!out) fail_input(path.string(), "cannot open for appending");
  if (fresh) out << "experiment,scale,seed,threads,jobs,already_done,ran,wall_s,settings,command\n";
  auto quoted = [](std::string text) {
    for (char& c : text)
      if (c == ',' || c == '\n') c = ';';
    return text;
  };
  out << fmt::format("{},{},{},{},{},{},{},{:.1f},{},{}\n", experiment, context.scale, context.seed, context.threads,
                     stats.jobs, stats.already_done, stats.ran, stats.wall_s, quoted(settings),
                     quoted(context.command));
}

std::vector<RoutingProblem> problems_from_simulation(const Plant& plant, int agvs, int periods, std::uint64_t seed) {
  SimulationConfig config;
  config.agvs = agvs;
  config.iterations = periods;
  config.candidates = paper_candidates();
  config.seed = seed;
  return record_greedy_problems(plant, config);
}

std::vector<SampledProblem> sample_problem_set(const ProblemSetConfig& config, std::uint64_t seed) {
  const Plant plant = Plant::default_plant();
  std::vector<SampledProblem> set;
  for (int agvs : config.fleet_sizes) {
    if (agvs > plant.num_nodes())
      fail_input("problem set", fmt::format("{} AGVs do not fit on the plant's {} nodes", agvs, plant.num_nodes()));
    const int periods = config.warmup + config.per_size * config.spacing;
    const std::vector<RoutingProblem> problems =
        problems_from_simulation(plant, agvs, periods, stream_seed(seed, "problem-set", agvs));
    for (int k = 0; k < config.per_size; ++k) {
      const int period = config.warmup + k * config.spacing;
      if (period >= static_cast<int>(problems.size())) break;
      set.push_back({agvs, k, period, problems[period]});
    }
  }
  return set;
}

Optimum solve_optimum(const RoutingProblem& problem, double time_limit_s) {
  const auto start = std::chrono::steady_clock::now();
  const ExactResult result = solve_exact_cbc(problem, time_limit_s);
  Optimum optimum;
  optimum.wall_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  optimum.energy = objective(problem, result.assignment);
  optimum.proven = result.proven_optimal;
  return optimum;
}

std::vector<std::string> problem_run_columns() {
  return {"agvs", "problem", "period", "num_vars", "solver", "reads",
          "e_min", "e_min_proven", "greedy_energy", "best_energy", "mean_energy", "p_s", "residual_energy",
          "time_to_optimum_wall_us", "tts99_qpu_us", "wall_per_read_us", "same", "ground", "other", "wall_s"};
}

CsvRow problem_run_inputs(const SampledProblem& sampled, const std::string& solver, int reads) {
  return {cell(sampled.agvs), cell(sampled.index), cell(sampled.period), cell(sampled.problem.num_vars()), solver,
          cell(is_annealer(solver) ? reads : 0)};
}

std::string optional_cell(const std::optional<double>& value) { return value ? cell(*value) : ""; }

CsvRow run_on_problem(const SampledProblem& sampled, const std::string& solver, int reads, double exact_time_limit_s,
                      std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  const RoutingProblem& problem = sampled.problem;
  const Optimum optimum = solve_optimum(problem, exact_time_limit_s);
  const double greedy_energy = objective(problem, greedy_plan(problem));
  auto relative = [&](double energy) -> std::optional<double> {
    if (optimum.energy == 0) return energy == 0 ? std::optional<double>(0.0) : std::nullopt;
    return (energy - optimum.energy) / std::abs(optimum.energy);
  };
  auto finish = [&](CsvRow row) {
    row.push_back(cell(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
    return row;
  };
  CsvRow row = {cell(optimum.energy), cell(optimum.proven), cell(greedy_energy)};
  const SolverInfo& info = solver_info(solver);
  if (info.kind == SolverKind::exact) {
    row.insert(row.end(), {cell(optimum.energy), cell(optimum.energy), "1", "0", cell(optimum.wall_us), "", "", "",
                           "", ""});
    return finish(row);
  }
  if (info.kind == SolverKind::heuristic) {
    const double energy = objective(problem, make_solver(solver, {})->solve(problem, seed).assignment);
    const bool optimal = is_at_energy(energy, optimum.energy);
    row.insert(row.end(), {cell(energy), cell(energy), optimal ? "1" : "0", optional_cell(relative(energy)), "", "", "",
                           "", "", ""});
    return finish(row);
  }
  SolverOptions options;
  options.reads = reads;
  options.threads = 1;  // the experiment parallelises over jobs
  options.submission = "whole";  // as the paper put each period to the QPU
  const AnnealerRun run = run_annealer(solver, problem, options, seed);
  const SampleMetrics m =
      compute_metrics(run.samples, optimum.energy, run.initial_state ? &*run.initial_state : nullptr);
  row.insert(row.end(), {cell(m.best_energy), cell(m.mean_energy), cell(m.p_s), optional_cell(m.residual_energy),
                         cell(m.tts99_wall_us), optional_cell(m.tts99_qpu_us),
                         cell(run.samples.timing.wall_time_per_read_us), m.shares ? cell(m.shares->same) : "",
                         m.shares ? cell(m.shares->ground) : "", m.shares ? cell(m.shares->other) : ""});
  return finish(row);
}

std::vector<std::string> experiment_csv_names() {
  return {"table.csv", "tts.csv", "residual.csv", "calibrate.csv", "schedule.csv", "freeze_out.csv",
          "initial_states.csv"};
}

}  // namespace agvroute::experiments
