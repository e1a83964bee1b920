// Sampling by conflict components (samplers/components.hpp), the one-hot descent
// (samplers/polish.hpp) and sqa-reverse, which uses the first, as a controller solver.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "routing/dominated_routes.hpp"
#include "routing/qubo.hpp"
#include "samplers/components.hpp"
#include "samplers/metrics.hpp"
#include "samplers/polish.hpp"
#include "samplers/sa.hpp"
#include "samplers/sparse_model.hpp"
#include "samplers/tests/random_problems.hpp"
#include "solvers/annealers.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

using namespace agvroute;
using agvroute::sampler_testing::random_problem;

namespace {

// `blocks` independent random problems of `agvs_per_block` AGVs side by side (disjoint
// resources; each AGV's costs raised by 0, 10 or 20 as if it were farther from its goal),
// then one AGV alone with two equally cheap routes and a dearer one.
RoutingProblem multi_component_problem(std::uint64_t seed, int blocks, int agvs_per_block) {
  RoutingProblem problem;
  problem.horizon = 2;
  for (int b = 0; b < blocks; ++b) {
    const RoutingProblem block = random_problem(seed * 31 + b, agvs_per_block, 4, 4);
    const std::int64_t shift = static_cast<std::int64_t>(b + 1) * 100000 * problem.horizon;
    for (const auto& group : block.routes) {
      std::vector<CandidateRoute> routes = group;
      const double distance = 10.0 * static_cast<double>(problem.agv_ids.size() % 3);
      for (auto& route : routes) {
        route.cost += distance;
        for (auto& claim : route.claims) claim += shift;
      }
      problem.agv_ids.push_back(static_cast<int>(problem.agv_ids.size()));
      problem.routes.push_back(std::move(routes));
    }
  }
  const std::int64_t own = 9'000'000LL * problem.horizon;
  std::vector<CandidateRoute> alone(3);
  const double costs[] = {6, 2, 2};
  for (int r = 0; r < 3; ++r) {
    alone[r].nodes = {500, 600 + r};
    alone[r].cost = costs[r];
    alone[r].claims = {own + 2 * r, own + 2 * r + 1};
  }
  problem.agv_ids.push_back(static_cast<int>(problem.agv_ids.size()));
  problem.routes.push_back(alone);
  problem.finalize();
  return problem;
}

double enumerated_minimum(const RoutingProblem& problem) {
  const auto optimum = enumerate_optimum(problem);
  EXPECT_TRUE(optimum.has_value());
  return optimum ? objective(problem, *optimum) : 0;
}

bool one_hot(const RoutingProblem& problem, const std::uint8_t* x) {
  for (int i = 0; i < problem.num_agvs(); ++i) {
    int count = 0;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) count += x[v];
    if (count != 1) return false;
  }
  return true;
}

// A component sampler whose every read is the component's part of the initial state.
ComponentSampler returns_its_start(int reads) {
  return [reads](const ProblemComponent& c, const Qubo&, const std::optional<std::vector<std::uint8_t>>& initial,
                 std::uint64_t, int) {
    EXPECT_TRUE(initial.has_value());
    SampleSet set;
    set.num_variables = c.problem.num_vars();
    for (int k = 0; k < reads; ++k) set.append(*initial, 0);
    return set;
  };
}

SolverOptions sqa_options(int reads, int threads = 1) {
  SolverOptions options;
  options.reads = reads;
  options.threads = threads;
  options.trotter_slices = 8;
  return options;
}

}  // namespace

TEST(ComponentsSplit, ComponentsMapBackToTheWholeProblem) {
  const RoutingProblem problem = multi_component_problem(2, 3, 3);
  const auto components = multi_agv_components(problem, false);
  ASSERT_GE(components.size(), 2u);
  std::set<int> seen;
  for (const auto& c : components) {
    EXPECT_GE(c.agvs.size(), 2u);
    ASSERT_EQ(static_cast<int>(c.variables.size()), c.problem.num_vars());
    for (int v = 0; v < c.problem.num_vars(); ++v) {
      EXPECT_EQ(c.problem.cost[v], problem.cost[c.variables[v]]);
      EXPECT_TRUE(seen.insert(c.variables[v]).second);
    }
  }
  // The lone AGV (the last one) is in no component.
  EXPECT_FALSE(seen.count(problem.group_begin[problem.num_agvs() - 1]));
  // Relative costs: the same feasible energies, smaller penalties.
  const auto relative_components = multi_agv_components(problem, true);
  ASSERT_EQ(relative_components.size(), components.size());
  for (const auto& c : relative_components) {
    EXPECT_LT(legacy_penalties(c.problem).a, legacy_penalties(components[&c - &relative_components[0]].problem).a);
    EXPECT_GT(c.cost_shift, 0);
    EXPECT_DOUBLE_EQ(*std::min_element(c.problem.cost.begin(), c.problem.cost.begin() + c.problem.group_size(0)), 0);
    const Qubo relative = component_qubo(c);
    Rng rng(5);
    for (int trial = 0; trial < 20; ++trial) {
      Assignment a(c.problem.num_agvs());
      for (int i = 0; i < c.problem.num_agvs(); ++i) a[i] = static_cast<int>(rng.below(c.problem.group_size(i)));
      if (!is_feasible(c.problem, a)) continue;
      double whole = 0;
      for (int i = 0; i < c.problem.num_agvs(); ++i) whole += problem.routes[c.agvs[i]][a[i]].cost;
      EXPECT_DOUBLE_EQ(relative.energy(to_variables(c.problem, a)), whole);
    }
  }
}

TEST(ComponentsSampling, ReadKIsTheUnionOfTheComponentsReadsK) {
  const RoutingProblem problem = multi_component_problem(3, 3, 3);
  const Qubo qubo = build_qubo(problem);
  const int reads = 6;
  auto sa_on = [&](const Qubo& part, std::uint64_t seed) {
    SaRequest request;
    request.num_reads = reads;
    request.seed = seed;
    request.sweeps = 30;
    return sample_sa(part, request);
  };
  const ComponentSampling run = sample_by_components(
      problem, qubo, reads, std::nullopt, 77, false,
      [&](const ProblemComponent&, const Qubo& part, const std::optional<std::vector<std::uint8_t>>& initial,
          std::uint64_t seed, int) {
        EXPECT_FALSE(initial.has_value());
        return sa_on(part, seed);
      });
  ASSERT_EQ(run.samples.num_rows(), reads);
  ASSERT_EQ(run.samples.num_variables, problem.num_vars());
  const auto components = multi_agv_components(problem, false);
  for (std::size_t c = 0; c < components.size(); ++c) {
    const SampleSet alone = sa_on(component_qubo(components[c]), derive_seed(77, c));
    for (int k = 0; k < reads; ++k)
      for (std::size_t v = 0; v < components[c].variables.size(); ++v)
        EXPECT_EQ(run.samples.row_data(k)[components[c].variables[v]], alone.row_data(k)[v]);
    const std::uint8_t* lowest = alone.row_data(alone.lowest());
    for (std::size_t v = 0; v < components[c].variables.size(); ++v)
      EXPECT_EQ(run.best[components[c].variables[v]], lowest[v]);
  }
  const int lone = problem.num_agvs() - 1, begin = problem.group_begin[lone];
  for (int k = 0; k < reads; ++k) {
    EXPECT_DOUBLE_EQ(run.samples.energies[k], qubo.energy(run.samples.sample(k)));
    EXPECT_EQ(run.samples.row_data(k)[begin + 1], 1);  // the first of the two cheapest routes
    EXPECT_EQ(run.samples.num_occurrences[k], 1);
  }
  EXPECT_EQ(run.best[begin + 1], 1);
}

TEST(ComponentsSampling, LoneAgvKeepsACheapestInitialRoute) {
  const RoutingProblem problem = multi_component_problem(4, 2, 2);
  const int lone = problem.num_agvs() - 1, begin = problem.group_begin[lone];
  std::vector<std::uint8_t> start = to_variables(problem, Assignment(problem.num_agvs(), 0));
  start[begin] = 0;
  start[begin + 2] = 1;  // the second of the cheapest routes
  const ComponentSampling run = sample_by_components(
      problem, build_qubo(problem), 2, start, 1, false,
      returns_its_start(2));
  EXPECT_EQ(run.samples.sample(0), start);
  EXPECT_EQ(run.best, start);
}

TEST(ComponentsSampling, SqaByComponentsFindsTheEnumeratedOptimumOfMultiComponentInstances) {
  // Relative costs: the AGVs' distances (0, 10, 20) would otherwise set the penalty scale, and
  // after auto-scaling a cost step of 1 would be lost in the 12 mK noise.
  AnnealerSubmission by_components;
  by_components.by_components = true;
  by_components.relative_costs = true;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RoutingProblem problem = multi_component_problem(seed, 3, 3);
    const double e_min = enumerated_minimum(problem);
    const Qubo qubo = build_qubo(problem);
    // Forward: every component from the uniform superposition.
    const AnnealerRun run = run_annealer("sqa-forward", problem, sqa_options(100), seed, by_components);
    const Assignment plan = from_variables(problem, run.plan);
    ASSERT_TRUE(is_valid_assignment(problem, plan));
    EXPECT_TRUE(is_feasible(problem, plan)) << "instance " << seed;
    EXPECT_DOUBLE_EQ(objective(problem, plan), e_min) << "instance " << seed;
    EXPECT_LE(qubo.energy(run.plan), run.samples.energies[run.samples.lowest()] + 1e-9);  // no worse than any read
    EXPECT_TRUE(run.samples.info["by_components"].get<bool>());
    EXPECT_DOUBLE_EQ(*run.samples.timing.qpu_anneal_time_per_sample_us, 20.0);
  }
}

TEST(ComponentsSqaReverse, DefaultIsByComponentsAndPolishedReadsReachTheOptimum) {
  EXPECT_TRUE(default_submission("sqa-reverse").by_components);
  EXPECT_FALSE(default_submission("sqa-reverse").polish);
  EXPECT_FALSE(default_submission("sqa-forward").by_components);
  EXPECT_TRUE(default_submission("sqa-reverse").presolve);
  // Components and the descent, without the presolve (with it, instance 1's plan is 1 above the
  // optimum: the smaller components are auto-scaled differently).
  AnnealerSubmission polished = default_submission("sqa-reverse");
  polished.polish = true;
  polished.presolve = false;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RoutingProblem problem = multi_component_problem(seed, 3, 3);
    const double e_min = enumerated_minimum(problem);
    SolverOptions options = sqa_options(20);
    options.reversal_distance = 0.55;
    const AnnealerRun run = run_annealer("sqa-reverse", problem, options, seed, polished);
    EXPECT_DOUBLE_EQ(objective(problem, from_variables(problem, run.plan)), e_min) << "instance " << seed;
    EXPECT_DOUBLE_EQ(*run.samples.timing.qpu_anneal_time_per_sample_us, 13.3);
    for (int k = 0; k < run.samples.num_rows(); ++k) EXPECT_TRUE(one_hot(problem, run.samples.row_data(k)));
    EXPECT_EQ(run.samples.info["postprocess"], "onehot-descent");
  }
}

TEST(ComponentsSqaReverse, SminNearOneReturnsTheInitialState) {
  const RoutingProblem problem = multi_component_problem(5, 3, 3);
  SolverOptions options = sqa_options(30);
  options.anneal_schedule = "[[0,1],[1,0.99],[2,1]]";
  const AnnealerRun run = run_annealer("sqa-reverse", problem, options, 3);
  EXPECT_GE(compute_metrics(run.samples, 0, &*run.initial_state).shares->same, 0.95);
}

TEST(ComponentsSqaReverse, IdenticalForOneAndTwoThreads) {
  const RoutingProblem problem = multi_component_problem(6, 3, 5);
  AnnealerSubmission polished = default_submission("sqa-reverse");
  polished.polish = true;
  AnnealerSubmission kept = default_submission("sqa-reverse");
  kept.presolve = false;
  for (const AnnealerSubmission& submission : {default_submission("sqa-reverse"), polished, kept}) {
    SolverOptions one_thread = sqa_options(9, 1), two_threads = sqa_options(9, 2);
    one_thread.reversal_distance = two_threads.reversal_distance = 0.6;  // so that reads differ
    const AnnealerRun one = run_annealer("sqa-reverse", problem, one_thread, 11, submission);
    const AnnealerRun two = run_annealer("sqa-reverse", problem, two_threads, 11, submission);
    EXPECT_EQ(one.samples.samples, two.samples.samples);
    EXPECT_EQ(one.samples.energies, two.samples.energies);
    EXPECT_EQ(one.plan, two.plan);
    const AnnealerRun other = run_annealer("sqa-reverse", problem, one_thread, 12, submission);
    EXPECT_NE(one.samples.samples, other.samples.samples);  // the comparison above could fail
  }
}

TEST(ComponentsSqaReverse, ChainedReadsAreRefused) {
  const RoutingProblem problem = multi_component_problem(1, 2, 2);
  SolverOptions options = sqa_options(4);
  options.reinitialize_state = false;
  EXPECT_THROW(run_annealer("sqa-reverse", problem, options, 1), InputError);
  AnnealerSubmission whole;
  EXPECT_NO_THROW(run_annealer("sqa-reverse", problem, options, 1, whole));
}

TEST(PolishDescent, EndsOneHotNoWorseAndLocallyOptimal) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const RoutingProblem problem = random_problem(seed, 5, 4, 4);
    const Qubo qubo = build_qubo(problem);
    const SparseQubo model(qubo);
    Rng rng(seed);
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<std::uint8_t> x(problem.num_vars());
      const bool start_one_hot = trial % 2 == 0;
      if (start_one_hot) {
        Assignment a(problem.num_agvs());
        for (int i = 0; i < problem.num_agvs(); ++i) a[i] = static_cast<int>(rng.below(problem.group_size(i)));
        x = to_variables(problem, a);
      } else {
        for (auto& b : x) b = static_cast<std::uint8_t>(rng.below(2));
      }
      const double before = qubo.energy(x);
      onehot_descent(problem, model, x.data());
      ASSERT_TRUE(one_hot(problem, x.data()));
      const double after = qubo.energy(x);
      if (start_one_hot) {
        EXPECT_LE(after, before + 1e-9);
      }
      // No single re-route and no re-route of two conflicting AGVs lowers the energy.
      const Assignment a = from_variables(problem, x);
      for (int i = 0; i < problem.num_agvs(); ++i)
        for (int j = i; j < problem.num_agvs(); ++j) {
          bool linked = i == j;
          for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1] && !linked; ++v)
            for (const auto& c : problem.conflicts[v]) linked = linked || problem.agv_of[c.var] == j;
          if (!linked) continue;
          for (int ri = 0; ri < problem.group_size(i); ++ri)
            for (int rj = 0; rj < problem.group_size(j); ++rj) {
              Assignment b = a;
              b[i] = ri;
              if (j != i) b[j] = rj;
              EXPECT_GE(qubo.energy(to_variables(problem, b)), after - 1e-9) << "instance " << seed;
            }
        }
    }
  }
}

TEST(PolishDescent, PairMoveUndoesAJamThatSingleMovesCannot) {
  // A on route 1 (cost 0) holds the resource B's cheap route needs; B stays (cost 5).
  // Optimum: A takes route 2 (cost 1), B route 1 (cost 0). A alone moving costs 1, B alone collides.
  RoutingProblem problem;
  problem.horizon = 1;
  problem.agv_ids = {0, 1};
  problem.routes = {{{{0}, 6, {10}}, {{0, 1}, 0, {30}}, {{0, 2}, 1, {40}}},
                    {{{5}, 5, {20}}, {{5, 1}, 0, {30}}}};
  problem.finalize();
  // The legacy weights: with the tight ones the collision {1, 1} is already below the jam.
  const Qubo qubo = build_qubo(problem, PenaltyScheme::legacy);
  std::vector<std::uint8_t> x = to_variables(problem, {1, 0});
  for (const Assignment& single : {Assignment{0, 0}, Assignment{2, 0}, Assignment{1, 1}})
    ASSERT_GT(qubo.energy(to_variables(problem, single)), qubo.energy(x));
  EXPECT_EQ(onehot_descent(problem, SparseQubo(qubo), x.data()), 1);
  EXPECT_EQ(from_variables(problem, x), (Assignment{2, 1}));
  EXPECT_DOUBLE_EQ(qubo.energy(x), enumerated_minimum(problem));
}

TEST(ComponentsSampling, PresolveKeepsTheOptimumAndSamplesOnlyLiveRoutes) {
  // Each component solved by enumeration: the joined plan must be the whole problem's optimum,
  // with the dominated routes 0 in every read, on fewer variables than without the presolve.
  int reduced = 0, smaller = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const RoutingProblem problem = multi_component_problem(seed, 3, 3);
    const DominatedRoutes dominated = drop_dominated_routes(problem);
    reduced += !dominated.drops.empty();
    int sampled_variables = 0;
    const ComponentSampling run = sample_by_components(
        problem, build_qubo(problem), 2, std::nullopt, seed, false,
        [&](const ProblemComponent& c, const Qubo&, const std::optional<std::vector<std::uint8_t>>&, std::uint64_t,
            int) {
          for (int v : c.variables) EXPECT_TRUE(dominated.alive[v]) << "seed " << seed;
          sampled_variables += c.problem.num_vars();
          const auto optimum = enumerate_optimum(c.problem);
          EXPECT_TRUE(optimum.has_value());
          SampleSet set;
          set.num_variables = c.problem.num_vars();
          for (int k = 0; k < 2; ++k) set.append(to_variables(c.problem, *optimum), 0);
          return set;
        },
        1, PenaltyScheme::tight, /*presolve=*/true);
    const Assignment plan = from_variables(problem, run.best);
    ASSERT_TRUE(is_feasible(problem, plan)) << "seed " << seed;
    EXPECT_DOUBLE_EQ(objective(problem, plan), enumerated_minimum(problem)) << "seed " << seed;
    for (int k = 0; k < 2; ++k)
      for (int v = 0; v < problem.num_vars(); ++v)
        if (!dominated.alive[v]) EXPECT_EQ(run.samples.row_data(k)[v], 0) << "seed " << seed << " variable " << v;
    int whole_variables = 0;
    for (const auto& c : multi_agv_components(problem, false)) whole_variables += c.problem.num_vars();
    EXPECT_LE(sampled_variables, whole_variables);
    smaller += sampled_variables < whole_variables;
    EXPECT_EQ(run.samples.info["presolved_routes"], dominated.drops.size());
  }
  EXPECT_GT(reduced, 20);  // the presolve is exercised, not only harmless
  EXPECT_GT(smaller, 20);
}

TEST(ComponentsSampling, PresolveMovesADroppedInitialRouteToTheOneKept) {
  // Two AGVs; AGV 0's route 1 costs more than its route 0 and meets AGV 1 wherever route 0
  // does (and more): the presolve drops it, and a reverse start on it begins on route 0.
  RoutingProblem problem;
  problem.horizon = 2;
  problem.agv_ids = {0, 1};
  auto route = [](double cost, std::vector<std::int64_t> claims) {
    CandidateRoute r;
    r.nodes = {1, 2};
    r.cost = cost;
    r.claims = std::move(claims);
    return r;
  };
  problem.routes = {{route(1, {10, 11}), route(3, {10, 12})}, {route(1, {10, 20}), route(2, {30, 31})}};
  problem.finalize();
  const DominatedRoutes dominated = drop_dominated_routes(problem);
  ASSERT_FALSE(dominated.alive[1]);
  EXPECT_EQ(dominated.kept_instead(1), 0);
  const std::vector<std::uint8_t> start = to_variables(problem, Assignment{1, 1});
  const ComponentSampling run = sample_by_components(
      problem, build_qubo(problem), 1, start, 3, false,
      returns_its_start(1), 1, PenaltyScheme::tight, /*presolve=*/true);
  EXPECT_EQ(from_variables(problem, run.best), (Assignment{0, 1}));
}

TEST(ComponentsSampling, SaOnehotPlansByComponentsWithThePresolveByDefault) {
  const AnnealerSubmission submission = default_submission("sa-onehot");
  EXPECT_TRUE(submission.by_components);
  EXPECT_TRUE(submission.presolve);
  SolverOptions options;
  options.presolve = "false";
  EXPECT_FALSE(submission_for("sa-onehot", options).presolve);
  options.presolve = "true";
  options.submission = "whole";
  EXPECT_THROW(submission_for("sa-onehot", options), InputError);
  EXPECT_FALSE(default_submission("sa").by_components);
}
