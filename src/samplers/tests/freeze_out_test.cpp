// The freeze-out model's constant kappa (samplers/sqa.hpp) and the mean-field starts
// (samplers/mean_field.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "routing/qubo.hpp"
#include "samplers/mean_field.hpp"
#include "samplers/metrics.hpp"
#include "samplers/sqa.hpp"
#include "samplers/tests/random_problems.hpp"
#include "solvers/exact.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using agvroute::sampler_testing::random_problem;

namespace {

std::vector<std::uint8_t> all_stay(const RoutingProblem& problem) {
  return to_variables(problem, Assignment(problem.num_agvs(), 0));
}

SqaRequest reverse_from(const std::vector<std::uint8_t>& start, double r) {
  SqaRequest request;
  request.num_reads = 40;
  request.trotter_slices = 8;
  request.initial_state = std::vector<int>(start.begin(), start.end());
  request.anneal_schedule = AnnealSchedule::reverse(r, 10);
  return request;
}

}  // namespace

TEST(SqaFreezeOut, KappaZeroIsLocalMovesOnly) {
  const RoutingProblem problem = random_problem(11, 6);
  const Qubo qubo = build_qubo(problem);
  SqaRequest request = reverse_from(all_stay(problem), 0.6);
  request.worldline_kappa = 0;
  const SampleSet kappa_zero = sample_sqa(qubo, request);
  request.worldline_kappa = 1;
  request.worldline_moves = false;
  const SampleSet local_only = sample_sqa(qubo, request);
  EXPECT_EQ(kappa_zero.samples, local_only.samples);
  EXPECT_EQ(kappa_zero.info["worldline_moves"], false);
}

TEST(SqaFreezeOut, KappaSetsWhereReadsLeaveTheStart) {
  // At r = 0.6 a tiny kappa attempts almost no worldline flip and most reads keep the start;
  // kappa = 1 lets them leave it. At r = 0.5 kappa = 1 keeps every read at the start, a larger
  // kappa does not: more move attempts move the switch to smaller reversal distances. The
  // reversal distances named are those of the legacy weights' energy scale (with the tight ones
  // the switch sits elsewhere: docs/samplers.md).
  const RoutingProblem problem = random_problem(11, 6);
  const Qubo qubo = build_qubo(problem, PenaltyScheme::legacy);
  const std::vector<std::uint8_t> start = all_stay(problem);
  ASSERT_GT(qubo.energy(start), objective(problem, *enumerate_optimum(problem)));
  auto same = [&](double r, double kappa) {
    SqaRequest request = reverse_from(start, r);
    request.worldline_kappa = kappa;
    return compute_metrics(sample_sqa(qubo, request), 0, &start).shares->same;
  };
  EXPECT_GT(same(0.6, 1e-4), same(0.6, 1) + 0.2);
  EXPECT_LT(same(0.5, 100), same(0.5, 1));
}

TEST(SqaFreezeOut, NegativeOrNonFiniteKappaIsAnInputError) {
  const RoutingProblem problem = random_problem(3, 3);
  const Qubo qubo = build_qubo(problem);
  for (double kappa : {-1.0, std::nan(""), static_cast<double>(INFINITY)}) {
    SqaRequest request;
    request.num_reads = 1;
    request.worldline_kappa = kappa;
    EXPECT_THROW(sample_sqa(qubo, request), InputError) << kappa;
  }
}

TEST(MeanField, IndependentSpinsTakeTheirLowerState) {
  Qubo qubo;
  qubo.linear = {2.0, -1.5, 0.5, -3.0};
  for (bool tap : {false, true}) {
    MeanFieldRequest request;
    request.tap = tap;
    const MeanFieldResult result = solve_mean_field(qubo, request);
    EXPECT_EQ(result.x, (std::vector<std::uint8_t>{0, 1, 0, 1})) << tap;
    EXPECT_DOUBLE_EQ(result.energy, -4.5);
    for (double m : result.magnetization) EXPECT_LE(std::abs(m), 1.0);
  }
}

TEST(MeanField, OneHotPenaltyPicksTheCheapestRouteOfALoneAgv) {
  // One AGV with three routes of cost 3, 1, 2: the one-hot penalty couples them; the
  // magnetisation is largest on the cheapest route.
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0};
  p.routes = {{{{0}, 3, {0}}, {{0, 1}, 1, {1}}, {{0, 2}, 2, {2}}}};
  p.finalize();
  MeanFieldRequest request;
  const MeanFieldResult result = solve_mean_field(build_qubo(p), request);
  EXPECT_EQ(result.x, (std::vector<std::uint8_t>{0, 1, 0}));
  // TAP's reaction term is not a small correction at this coupling (J = 3 against fields of
  // 3.5-4.5) and its iteration does not settle on the one-hot state: documented, not hidden.
  request.tap = true;
  EXPECT_NE(solve_mean_field(build_qubo(p), request).x, result.x);
}

TEST(MeanField, DeterministicForASeed) {
  const Qubo qubo = build_qubo(random_problem(5, 6));
  MeanFieldRequest request;
  request.tap = true;
  request.seed = 9;
  EXPECT_EQ(solve_mean_field(qubo, request).magnetization, solve_mean_field(qubo, request).magnetization);
  request.damping = 1;
  EXPECT_THROW(solve_mean_field(qubo, request), InputError);
}
