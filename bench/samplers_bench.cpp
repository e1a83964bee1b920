// Sampler speed and quality (docs/samplers.md). Run:
//   ./build/agvroute_bench --benchmark_filter='Samplers'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>

#include "control/simulator.hpp"
#include "plant/plant.hpp"
#include "routing/qubo.hpp"
#include "samplers/metrics.hpp"
#include "samplers/onehot.hpp"
#include "samplers/sa.hpp"
#include "samplers/sqa.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"

using namespace agvroute;

namespace {

// 50 AGVs x 4 routes = 200 variables; each moving route claims two (resource, step) keys out
// of a pool sized so that a variable has about 7 QUBO neighbours (3 in its group, ~4 outside).
const RoutingProblem& generated_problem() {
  static const RoutingProblem problem = [] {
    Rng rng(2022);
    RoutingProblem p;
    p.horizon = 2;
    for (int i = 0; i < 50; ++i) {
      p.agv_ids.push_back(i);
      std::vector<CandidateRoute> routes;
      routes.push_back({{i}, 6, {(1000 + i) * 2, (1000 + i) * 2 + 1}});
      for (int r = 0; r < 3; ++r) {
        CandidateRoute route{{i, r}, static_cast<double>(rng.below(6)), {}};
        for (int t = 0; t < 2; ++t) route.claims.push_back(static_cast<std::int64_t>(rng.below(60)) * 2 + t);
        routes.push_back(route);
      }
      p.routes.push_back(routes);
    }
    p.finalize();
    return p;
  }();
  return problem;
}

struct PlantProblem {
  RoutingProblem problem;
  double e_min;
};

// 20-AGV default-plant periods (seed 1, 60 periods), the non-trivial ones (two or more
// AGVs in a conflict component), with their exact optima.
const std::vector<PlantProblem>& plant_problems() {
  static const std::vector<PlantProblem> list = [] {
    SimulationConfig config;
    config.agvs = 20;
    config.iterations = 60;
    config.seed = 1;
    std::vector<PlantProblem> out;
    for (auto& p : record_greedy_problems(Plant::default_plant(), config)) {
      if (p.claim_rows.empty()) continue;
      const double e_min = objective(p, solve_exact_cbc(p, 30).assignment);
      out.push_back({std::move(p), e_min});
    }
    return out;
  }();
  return list;
}

const RoutingProblem& largest_plant_problem() {
  const auto& list = plant_problems();
  return std::max_element(list.begin(), list.end(), [](const auto& a, const auto& b) {
           return a.problem.num_vars() < b.problem.num_vars();
         })->problem;
}

double average_degree(const Qubo& qubo) { return 2.0 * qubo.quadratic.size() / qubo.num_vars(); }

void per_item(benchmark::State& state, double items, const char* name, const Qubo& qubo) {
  state.counters[name] = benchmark::Counter(items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["vars"] = qubo.num_vars();
  state.counters["degree"] = average_degree(qubo);
}

void SamplersSaFlip(benchmark::State& state, const RoutingProblem& problem) {
  const Qubo qubo = build_qubo(problem);
  SaRequest request;
  request.num_reads = 10;
  request.sweeps = 1000;
  double flips = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_sa(qubo, request));
    flips += 1.0 * request.num_reads * request.sweeps * qubo.num_vars();
  }
  per_item(state, flips, "s_per_flip", qubo);
}

void SamplersSqaSpinSlice(benchmark::State& state, const RoutingProblem& problem, bool reverse) {
  const Qubo qubo = build_qubo(problem);
  SqaRequest request;
  request.num_reads = 4;
  request.trotter_slices = 16;
  request.sweeps_per_us = 5;
  if (reverse) {
    const std::vector<std::uint8_t> greedy = to_variables(problem, greedy_plan(problem));
    request.initial_state = std::vector<int>(greedy.begin(), greedy.end());
  }
  const double sweeps = std::lround((reverse ? 13.3 : 20.0) * request.sweeps_per_us);
  double updates = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_sqa(qubo, request));
    updates += request.num_reads * sweeps * request.trotter_slices * qubo.num_vars();
  }
  per_item(state, updates, "s_per_spin_slice", qubo);
}

void SamplersOnehotMove(benchmark::State& state, const RoutingProblem& problem) {
  const Qubo qubo = build_qubo(problem);
  OnehotRequest request;
  request.num_reads = 10;
  request.sweeps = 1000;
  int alternatives = 0;
  for (int i = 0; i < problem.num_agvs(); ++i) alternatives += problem.group_size(i) - 1;
  double moves = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_onehot(problem, qubo, request));
    moves += 1.0 * request.num_reads * request.sweeps * alternatives;
  }
  per_item(state, moves, "s_per_move", qubo);
}

void SamplersSqaThreads(benchmark::State& state) {
  const Qubo qubo = build_qubo(generated_problem());
  SqaRequest request;
  request.num_reads = 16;
  request.trotter_slices = 8;
  request.sweeps_per_us = 2;
  request.threads = static_cast<int>(state.range(0));
  double reads = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sample_sqa(qubo, request));
    reads += request.num_reads;
  }
  state.counters["reads_per_s"] = benchmark::Counter(reads, benchmark::Counter::kIsRate);
}

// Share of 20-AGV periods where the plan (lowest sample, or components' bests joined) is the
// exact optimum, and time per period. `agvroute bench quality` is the fuller measurement.
void SamplersQuality(benchmark::State& state, const std::string& solver, int reads, int sweeps, double sweeps_per_us) {
  const auto& list = plant_problems();
  SolverOptions options;
  options.reads = reads;
  options.sweeps = sweeps;
  options.sweeps_per_us = sweeps_per_us;
  double hits = 0, seconds = 0, periods = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < list.size(); ++k) {
      const auto started = std::chrono::steady_clock::now();
      const AnnealerRun run = run_annealer(solver, list[k].problem, options, derive_seed(1, k));
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      hits += is_at_energy(run.plan_energy, list[k].e_min);  // the plan the controller would execute
      ++periods;
    }
  }
  state.counters["optimum_share"] = hits / periods;
  state.counters["ms_per_period"] = 1e3 * seconds / periods;
  state.counters["periods"] = static_cast<double>(list.size());
}

}  // namespace

BENCHMARK_CAPTURE(SamplersSaFlip, generated200, generated_problem())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersSaFlip, plant20, largest_plant_problem())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersSqaSpinSlice, generated200_forward, generated_problem(), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersSqaSpinSlice, plant20_reverse, largest_plant_problem(), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersOnehotMove, generated200, generated_problem())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersOnehotMove, plant20, largest_plant_problem())->Unit(benchmark::kMillisecond);
BENCHMARK(SamplersSqaThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(SamplersQuality, onehot_reverse_r20_s100, "sa-onehot-reverse", 20, 100, 0)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersQuality, onehot_forward_r20_s100, "sa-onehot", 20, 100, 0)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersQuality, sqa_reverse_r20_spu5, "sqa-reverse", 20, 0, 5)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersQuality, sqa_reverse_r40_spu2, "sqa-reverse", 40, 0, 2)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SamplersQuality, sqa_reverse_r100_spu5, "sqa-reverse", 100, 0, 5)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
