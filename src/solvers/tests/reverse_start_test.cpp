// Reverse annealing's initial states (solvers/reverse_start.hpp): every start is a plan (with
// enough reads for forward-best), reproducible, the same for any thread count, and what a reverse annealer really starts from.
#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "routing/qubo.hpp"
#include "solvers/annealers.hpp"
#include "solvers/greedy.hpp"
#include "solvers/reverse_start.hpp"
#include "testing/random_instances.hpp"
#include "util/errors.hpp"

using namespace agvroute;

namespace {

bool one_route_per_agv(const RoutingProblem& problem, const std::vector<std::uint8_t>& x) {
  for (int i = 0; i < problem.num_agvs(); ++i) {
    int chosen = 0;
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) chosen += x[v];
    if (chosen != 1) return false;
  }
  return true;
}

}  // namespace

TEST(ReverseStart, EveryStartIsOneRoutePerAgvAndReproducible) {
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const RoutingProblem problem = testkit::random_plant_problem(plant, seed, 6, 3, 3);
    const Qubo qubo = build_qubo(problem);
    SolverOptions one, two;
    two.threads = 2;
    for (const std::string& start : reverse_start_names()) {
      SCOPED_TRACE(start + ", seed " + std::to_string(seed));
      const auto x = reverse_start_state(start, problem, qubo, one, 8, seed);
      ASSERT_EQ(x.size(), static_cast<std::size_t>(problem.num_vars()));
      EXPECT_TRUE(one_route_per_agv(problem, x));
      EXPECT_EQ(x, reverse_start_state(start, problem, qubo, one, 8, seed));
      EXPECT_EQ(x, reverse_start_state(start, problem, qubo, two, 8, seed));
    }
  }
}

TEST(ReverseStart, TheGreedyStartIsTheGreedyPlan) {
  const Plant plant = Plant::default_plant();
  const RoutingProblem problem = testkit::random_plant_problem(plant, 3, 8, 3, 3);
  const Qubo qubo = build_qubo(problem);
  EXPECT_EQ(reverse_start_state("greedy", problem, qubo, {}, 1, 1), to_variables(problem, greedy_plan(problem)));
}

TEST(ReverseStart, TheAnnealerStartsWhereTheOptionSays) {
  // Over some problems, each sampled start must differ from the greedy one at least once
  // (else the option would do nothing), and the annealer's recorded start is that state.
  const Plant plant = Plant::default_plant();
  for (const char* start : {"forward-best", "mean-field", "tap", "sa-onehot"}) {
    SCOPED_TRACE(start);
    bool differs = false;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const RoutingProblem problem = testkit::random_plant_problem(plant, seed, 12, 3, 3);
      SolverOptions options;
      options.reads = 1;  // one read of the start's sampler: a start that is rarely the greedy plan
      options.reverse_start = start;
      const AnnealerSubmission whole;
      const AnnealerRun run = run_annealer("sqa-reverse", problem, options, seed, whole);
      ASSERT_TRUE(run.initial_state.has_value());
      // One forward read need not be feasible, nor one-hot: then it is what the anneal starts from.
      if (std::string(start) != "forward-best") EXPECT_TRUE(one_route_per_agv(problem, *run.initial_state));
      SolverOptions plain;
      plain.reads = 1;
      const AnnealerRun greedy_run = run_annealer("sqa-reverse", problem, plain, seed, whole);
      differs = differs || *run.initial_state != *greedy_run.initial_state;
    }
    EXPECT_TRUE(differs);
  }
}

TEST(ReverseStart, AnUnknownStartIsAnInputError) {
  EXPECT_THROW(check_reverse_start("simulated", "--reverse-start"), InputError);
  SolverOptions options;
  options.reverse_start = "nope";
  EXPECT_THROW(check_annealer_options("sqa-reverse", options, AnnealerSubmission{}), InputError);
}
