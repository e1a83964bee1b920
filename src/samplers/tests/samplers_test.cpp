#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "routing/qubo.hpp"
#include "samplers/metrics.hpp"
#include "samplers/onehot.hpp"
#include "samplers/report.hpp"
#include "samplers/sa.hpp"
#include "samplers/sqa.hpp"
#include "samplers/tests/random_problems.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using agvroute::sampler_testing::random_problem;

namespace {

double enumerated_minimum(const RoutingProblem& problem) {
  const auto optimum = enumerate_optimum(problem);
  EXPECT_TRUE(optimum.has_value());
  return objective(problem, *optimum);
}

std::vector<int> ints(const std::vector<std::uint8_t>& x) { return std::vector<int>(x.begin(), x.end()); }

std::string error_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A feasible but (on these instances) usually poor start: every AGV stays put.
std::vector<std::uint8_t> all_stay(const RoutingProblem& problem) {
  return to_variables(problem, Assignment(problem.num_agvs(), 0));
}

}  // namespace

TEST(SamplersGround, SaFindsTheEnumeratedOptimum) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const RoutingProblem problem = random_problem(seed);
    SaRequest request;
    request.num_reads = 100;
    request.seed = seed;
    request.sweeps = 1000;
    const SampleSet set = sample_sa(build_qubo(problem), request);
    const SampleMetrics m = compute_metrics(set, enumerated_minimum(problem));
    // Single flips must cross the one-hot barrier: p_s is low but the optimum is found.
    EXPECT_GE(m.p_s, 0.02) << "instance " << seed;
    EXPECT_DOUBLE_EQ(m.best_energy, m.e_min) << "instance " << seed;
    EXPECT_GE(m.best_energy, m.e_min - 1e-9);  // nothing below the optimum: the QUBO is exact
  }
}

TEST(SamplersGround, OnehotFindsTheEnumeratedOptimum) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const RoutingProblem problem = random_problem(seed, 6);
    OnehotRequest request;
    request.num_reads = 60;
    request.seed = seed;
    request.sweeps = 1000;
    const SampleSet set = sample_onehot(problem, build_qubo(problem), request);
    const SampleMetrics m = compute_metrics(set, enumerated_minimum(problem));
    EXPECT_GE(m.p_s, 0.4) << "instance " << seed;
    EXPECT_DOUBLE_EQ(feasible_share(problem, set), 1.0 - 0.0) << "one-hot moves keep one route per AGV";
  }
}

TEST(SamplersGround, SqaForwardFindsTheEnumeratedOptimum) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const RoutingProblem problem = random_problem(seed, 4);
    SqaRequest request;
    request.num_reads = 40;
    request.seed = seed;
    request.trotter_slices = 8;
    request.sweeps_per_us = 10;
    const SampleSet set = sample_sqa(build_qubo(problem), request);
    const SampleMetrics m = compute_metrics(set, enumerated_minimum(problem));
    EXPECT_GE(m.p_s, 0.05) << "instance " << seed;
    EXPECT_DOUBLE_EQ(m.best_energy, m.e_min) << "instance " << seed;
    ASSERT_TRUE(m.tts99_qpu_us.has_value());
    EXPECT_DOUBLE_EQ(set.timing.qpu_anneal_time_per_sample_us.value(), 20.0);
  }
}

TEST(SamplersReverse, SminNearOneReturnsTheInitialState) {
  const RoutingProblem problem = random_problem(7, 6);
  const Qubo qubo = build_qubo(problem);
  // sqa from a poor state: the QPU is frozen at s = 0.99. The classical samplers are cold
  // there, so they keep a state only if no downhill move exists: start them at the optimum.
  const std::vector<std::uint8_t> start = all_stay(problem);
  const std::vector<std::uint8_t> optimum = to_variables(problem, *enumerate_optimum(problem));
  const AnnealSchedule shallow({{0, 1}, {1, 0.99}, {2, 1}});
  SqaRequest sqa;
  sqa.num_reads = 40;
  sqa.initial_state = ints(start);
  sqa.anneal_schedule = shallow;
  SaRequest sa;
  sa.num_reads = 40;
  sa.initial_state = ints(optimum);
  sa.anneal_schedule = shallow;
  OnehotRequest onehot;
  onehot.num_reads = 40;
  onehot.initial_state = ints(optimum);
  onehot.anneal_schedule = shallow;
  EXPECT_GE(compute_metrics(sample_sqa(qubo, sqa), 0, &start).shares->same, 0.95);
  EXPECT_GE(compute_metrics(sample_sa(qubo, sa), 0, &optimum).shares->same, 0.95);
  EXPECT_GE(compute_metrics(sample_onehot(problem, qubo, onehot), 0, &optimum).shares->same, 0.95);
}

TEST(SamplersReverse, LargeReversalDistanceBehavesLikeForward) {
  const RoutingProblem problem = random_problem(3, 4);
  const Qubo qubo = build_qubo(problem);
  const double e_min = enumerated_minimum(problem);
  const std::vector<std::uint8_t> start = all_stay(problem);
  SqaRequest forward;
  forward.num_reads = 60;
  forward.trotter_slices = 8;
  forward.sweeps_per_us = 10;
  SqaRequest reverse = forward;
  reverse.initial_state = ints(start);
  reverse.anneal_schedule = AnnealSchedule::reverse(1.0, 10);  // down to s = 0, like a forward start
  const SampleMetrics f = compute_metrics(sample_sqa(qubo, forward), e_min, &start);
  const SampleMetrics r = compute_metrics(sample_sqa(qubo, reverse), e_min, &start);
  EXPECT_NEAR(r.p_s, f.p_s, 0.3);
  EXPECT_NEAR(r.shares->same, f.shares->same, 0.3);  // the start is forgotten
}

TEST(SamplersReverse, ModerateReversalLeavesTheInitialStateThroughWorldlineMoves) {
  const RoutingProblem problem = random_problem(11, 6);
  // The legacy weights: with the tight ones a metre weighs ~30x more after auto-scaling, and
  // local moves alone leave the all-stay start too.
  const Qubo qubo = build_qubo(problem, PenaltyScheme::legacy);
  const std::vector<std::uint8_t> start = all_stay(problem);
  ASSERT_GT(build_qubo(problem).energy(start), enumerated_minimum(problem));  // there is somewhere better to go
  SqaRequest request;
  request.num_reads = 40;
  request.trotter_slices = 8;
  request.initial_state = ints(start);
  request.anneal_schedule = AnnealSchedule::reverse(0.6, 10);
  const double with_worldlines = compute_metrics(sample_sqa(qubo, request), 0, &start).shares->same;
  request.worldline_moves = false;
  const double local_only = compute_metrics(sample_sqa(qubo, request), 0, &start).shares->same;
  EXPECT_LE(with_worldlines, 0.8);
  EXPECT_GT(local_only, with_worldlines);
}

TEST(SamplersBookkeeping, IncrementalEqualsRecomputeAfterEveryKindOfMove) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const RoutingProblem problem = random_problem(seed, 3 + static_cast<int>(seed % 5), 5);
    const Qubo qubo = build_qubo(problem);
    const BookkeepingError sa = sa_self_check(qubo, seed, 30);
    EXPECT_LT(sa.field, 1e-9);
    EXPECT_LT(sa.energy, 1e-9);
    const BookkeepingError onehot = onehot_self_check(problem, qubo, seed, 30);
    EXPECT_LT(onehot.field, 1e-9);
    EXPECT_LT(onehot.energy, 1e-9);
    EXPECT_LT(sqa_self_check(qubo, seed, 20, 4).field, 1e-9);
  }
}

TEST(SamplersThreads, SampleSetsDoNotDependOnTheThreadCount) {
  const RoutingProblem problem = random_problem(5, 6);
  const Qubo qubo = build_qubo(problem);
  auto same = [](const SampleSet& a, const SampleSet& b) { return a.samples == b.samples && a.energies == b.energies; };
  SaRequest sa;
  sa.num_reads = 9;
  sa.sweeps = 50;
  SaRequest sa2 = sa;
  sa2.threads = 2;
  EXPECT_TRUE(same(sample_sa(qubo, sa), sample_sa(qubo, sa2)));
  SqaRequest sqa;
  sqa.num_reads = 7;
  sqa.trotter_slices = 4;
  sqa.sweeps_per_us = 2;
  SqaRequest sqa3 = sqa;
  sqa3.threads = 3;
  EXPECT_TRUE(same(sample_sqa(qubo, sqa), sample_sqa(qubo, sqa3)));
  OnehotRequest onehot;
  onehot.num_reads = 11;
  onehot.sweeps = 20;
  onehot.initial_state = ints(all_stay(problem));
  OnehotRequest onehot2 = onehot;
  onehot2.threads = 2;
  EXPECT_TRUE(same(sample_onehot(problem, qubo, onehot), sample_onehot(problem, qubo, onehot2)));
  // Different seeds do differ (the comparison above could fail).
  SaRequest other = sa;
  other.seed = 99;
  EXPECT_FALSE(same(sample_sa(qubo, sa), sample_sa(qubo, other)));
}

TEST(SamplersInput, BadInitialStatesAreInputErrors) {
  const RoutingProblem problem = random_problem(2, 3);
  const Qubo qubo = build_qubo(problem);
  SaRequest request;
  request.num_reads = 1;
  request.initial_state = std::vector<int>(qubo.num_vars() + 1, 0);
  EXPECT_NE(error_of([&] { sample_sa(qubo, request); }).find("initial_state: expected"), std::string::npos);
  request.initial_state = std::vector<int>(qubo.num_vars(), 0);
  (*request.initial_state)[1] = 2;
  EXPECT_NE(error_of([&] { sample_sa(qubo, request); }).find("initial_state[1]: 2 is not 0 or 1"), std::string::npos);
  SqaRequest spins;
  spins.num_reads = 1;
  spins.initial_state = std::vector<int>(qubo.num_vars(), 1);
  spins.initial_state_vartype = Vartype::spin;
  (*spins.initial_state)[0] = 0;
  EXPECT_NE(error_of([&] { sample_sqa(qubo, spins); }).find("initial_state[0]: 0 is not -1 or +1"), std::string::npos);
  OnehotRequest onehot;
  onehot.num_reads = 1;
  onehot.initial_state = std::vector<int>(qubo.num_vars(), 0);
  EXPECT_NE(error_of([&] { sample_onehot(problem, qubo, onehot); }).find("needs exactly one"), std::string::npos);
  // A forward schedule with an initial state is not a reverse anneal.
  request.initial_state = ints(all_stay(problem));
  request.anneal_schedule = AnnealSchedule::forward();
  EXPECT_NE(error_of([&] { sample_sa(qubo, request); }).find("must start and end at s = 1"), std::string::npos);
}

TEST(SamplersSqa, AnnealingFunctionsAndScaling) {
  const auto& f = AnnealingFunctions::advantage_system4_1();
  EXPECT_NEAR(f.A(0), 9.839417, 1e-6);
  EXPECT_NEAR(f.B(1), 8.47707, 1e-5);
  EXPECT_GT(f.A(0.3), f.A(0.6));
  EXPECT_LT(f.B(0.3), f.B(0.6));
  Ising ising;
  ising.h = {8, -2};
  ising.J = {{0, 1, 1.5}};
  EXPECT_DOUBLE_EQ(auto_scale_factor(ising), 2.0);  // h/4 = 2 beats |J| = 1.5
  ising.J[0].bias = -3;
  EXPECT_DOUBLE_EQ(auto_scale_factor(ising), 3.0);
}
