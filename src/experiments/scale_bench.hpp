#pragma once
// `agvroute bench scale`: the CPU cost of a whole period as the fleet grows. Per solver and
// fleet size it runs a few periods of the simulator in a child process (so each run's peak
// memory is its own) and reports CPU ms per period split into candidates (policies, candidate
// routes, problem), solve and simulate (the world's step), the child's peak resident memory,
// tasks completed per step, the periods an exact solver did not prove optimal, and the ratio to
// a stored baseline (docs/bench/scale-baseline.json).
//
// How the split is measured: process CPU time is read around every plan() call and at the end
// of every period; the solver's share of plan() is its wall time (PlannedMoves::solve_ms) scaled
// by plan()'s CPU/wall ratio, the rest of plan() is candidates. The controller's set-up (its
// corridor map) is not counted; distance-table rows filled lazily are, in candidates.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "solvers/solver.hpp"

namespace agvroute::experiments {

struct ScaleBenchConfig {
  std::string plant_label;  // printed with the table
  std::vector<std::string> solvers = {"greedy", "pibt", "sa-onehot", "exact"};
  std::vector<int> fleets = {20, 100, 500, 1000, 2000, 5000, 10000};
  int periods = 3;
  double budget_s = 120;    // a run whose estimated CPU exceeds this is skipped (and said so)
  SimulationConfig simulation;  // seed, horizon, objective; agvs and iterations are set per run
  SolverOptions solver_options;
  nlohmann::json baseline;  // {"nodes": N, "rows": [{"solver", "agvs", "period_ms"}]}, or null
  std::string json_out;     // the rows as JSON here, when not empty
};

struct ScaleRow {
  std::string solver;
  int agvs = 0;
  bool ran = false;
  std::string note;  // why it was skipped
  double candidates_ms = 0, solve_ms = 0, simulate_ms = 0, period_ms = 0;  // CPU per period
  double peak_mb = 0, tasks_per_step = 0;
  // Periods whose plan the solver did not prove optimal (a time limit hit in some component;
  // exact only, 0 elsewhere) and the largest relative gap left then.
  int limit_hits = 0;
  double worst_gap = 0;
  double baseline_ms = 0;  // 0: no baseline for it
};

// One run in this process (what the child runs).
ScaleRow run_scale_case(const Plant& plant, const std::string& solver, int agvs, const ScaleBenchConfig& config);

std::vector<ScaleRow> run_scale_bench(const Plant& plant, const ScaleBenchConfig& config, std::FILE* out);

}  // namespace agvroute::experiments
