#pragma once
// Helpers shared by the experiment files (not part of the public header).
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/experiments.hpp"
#include "experiments/resumable_csv.hpp"
#include "routing/problem.hpp"
#include "samplers/metrics.hpp"
#include "solvers/solver.hpp"

namespace agvroute::experiments {

// Seeds: every experiment derives its streams from the master seed with its own tag, so
// that adding an experiment never changes another's numbers.
std::uint64_t stream_seed(std::uint64_t seed, const std::string& tag, std::uint64_t index = 0);

// Appends one line to DIR/runs.csv: what was run, with which settings, how long it took.
void log_run(const RunContext& context, const std::string& experiment, const JobRunStats& stats,
             const std::string& settings);

// A problem taken from a simulation, with where it came from.
struct SampledProblem {
  int agvs = 0;
  int index = 0;   // within its fleet size
  int period = 0;  // of the simulation
  RoutingProblem problem;
};
std::vector<SampledProblem> sample_problem_set(const ProblemSetConfig& config, std::uint64_t seed);

// The optimum of a problem by CBC, and how long it took.
struct Optimum {
  double energy = 0;
  bool proven = false;
  double wall_us = 0;
};
Optimum solve_optimum(const RoutingProblem& problem, double time_limit_s);

// One solver on one problem, measured the way tts.csv and residual.csv record it.
std::vector<std::string> problem_run_columns();  // inputs first (problem_run_input_columns of them)
constexpr int problem_run_input_columns = 6;
CsvRow problem_run_inputs(const SampledProblem& sampled, const std::string& solver, int reads);
CsvRow run_on_problem(const SampledProblem& sampled, const std::string& solver, int reads, double exact_time_limit_s,
                      std::uint64_t seed);

// The calibration's problems: nontrivial (greedy not optimal, optimum proven) periods of a
// greedy-controlled run of config.agvs AGVs, at least config.spacing periods apart.
std::vector<std::pair<SampledProblem, Optimum>> calibration_problems(const CalibrateConfig& config, std::uint64_t seed);

std::string optional_cell(const std::optional<double>& value);

}  // namespace agvroute::experiments
