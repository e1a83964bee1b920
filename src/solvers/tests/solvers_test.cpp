#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/qubo.hpp"
#include "solvers/exact.hpp"
#include "solvers/greedy.hpp"
#include "solvers/solver.hpp"
#include "testing/random_instances.hpp"
#include "util/errors.hpp"

using namespace agvroute;

using testkit::agv_at;
using testkit::options;

TEST(Greedy, AlwaysEndsFeasible) {
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const RoutingProblem p = seed % 2 ? testkit::random_synthetic_problem(seed, 2 + seed % 5, 5)
                                      : testkit::random_plant_problem(plant, seed, 2 + seed % 12, 3, 3);
    EXPECT_TRUE(is_feasible(p, greedy_plan(p))) << "seed " << seed;
  }
}

TEST(Greedy, CollidingStayPutRoutesGiveAValidInfeasiblePlan) {
  // Both AGVs' stay-put routes claim resource 5 at step 1: no plan is collision-free. Greedy
  // must still return one route per AGV within its group (it used to read past the end of
  // the route order) and leave the verdict to is_feasible().
  for (const GreedyTieBreak tie : {GreedyTieBreak::more_routes_left_yields, GreedyTieBreak::higher_index_yields}) {
    RoutingProblem p;
    p.horizon = 1;
    p.agv_ids = {0, 1, 2};
    p.routes = {{{{5}, 3, {5}}},
                {{{5}, 3, {5}}, {{4, 5}, 1, {5}}},
                {{{9}, 2, {9}}, {{9, 8}, 1, {8}}}};
    p.finalize();
    const Assignment plan = greedy_plan(p, tie);
    ASSERT_TRUE(is_valid_assignment(p, plan));
    EXPECT_FALSE(is_feasible(p, plan));
    EXPECT_EQ(count_conflicts(p, plan), 1);  // only the two stay-put routes collide
    EXPECT_EQ(plan, (Assignment{0, 0, 1}));  // the free AGV still moves
  }
}

TEST(Greedy, MovesTheAgvWithTheSmallerImpact) {
  // Two AGVs both want the shared resource 10 in step 1. AGV 0's next route is free, AGV 1's
  // next route would hit AGV 0's current one again: AGV 0 has the smaller impact and yields.
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {0, 1};
  p.routes = {{{{0}, 9, {0}}, {{0, 10}, 1, {10}}, {{0, 11}, 2, {11}}},
              {{{1}, 9, {1}}, {{1, 10}, 1, {10}}, {{1, 12}, 2, {10}}}};
  p.finalize();
  EXPECT_EQ(greedy_plan(p), (Assignment{2, 1}));
}

TEST(Greedy, QueueBehindAStoppedAgvDoesNotJamTheOneAhead) {
  // The busy-station case the literal reading jams on: AGV 0 (ahead) and AGV 1 (behind)
  // both want node 2 then node 3; AGV 2 crosses node 3 at step 2. With impact ties broken
  // towards the AGV with more routes left, the one with options yields and the fleet keeps
  // moving: someone still advances.
  const Plant plant = Plant::from_json(nlohmann::json::parse(R"({"nodes": [
      {"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0}, {"id": 2, "x": 2, "y": 0},
      {"id": 3, "x": 3, "y": 0, "station": true}, {"id": 4, "x": 3, "y": 1}, {"id": 5, "x": 3, "y": -1}],
    "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 2}, {"from": 2, "to": 3}, {"from": 5, "to": 3},
              {"from": 3, "to": 4}, {"from": 4, "to": 0, "length": 4}, {"from": 4, "to": 5, "length": 2}]})"),
                                       "queue");
  const DistanceTable d(plant);
  const int goal = plant.index_of(0);
  const RoutingProblem p = build_problem(
      plant, d, {agv_at(plant.index_of(2), goal, 0), agv_at(plant.index_of(1), goal, 0), agv_at(plant.index_of(5), goal, 0)}, options(2, 2));
  const Assignment plan = greedy_plan(p);
  ASSERT_TRUE(is_feasible(p, plan));
  int movers = 0;
  for (int i = 0; i < 3; ++i) movers += plan[i] != 0;
  EXPECT_GE(movers, 2);
}

namespace {

// greedy_plan as it was before its queue of AGVs with conflicts: each step scans the fleet
// from AGV 0 for the first conflict (quadratic in the fleet). The oracle of the test below.
Assignment scanning_greedy_plan(const RoutingProblem& problem, GreedyTieBreak tie_break, int& steps) {
  const int n = problem.num_agvs();
  std::vector<std::vector<int>> order(n);
  for (int i = 0; i < n; ++i) {
    const auto& routes = problem.routes[i];
    std::vector<int>& o = order[i];
    for (int j = 1; j < static_cast<int>(routes.size()); ++j) o.push_back(j);
    std::stable_sort(o.begin(), o.end(), [&](int x, int y) {
      if (routes[x].cost != routes[y].cost) return routes[x].cost < routes[y].cost;
      return routes[x].nodes.size() > routes[y].nodes.size();
    });
    o.push_back(0);
  }
  std::vector<int> place(n, 0);
  Assignment plan(n);
  for (int i = 0; i < n; ++i) plan[i] = order[i][0];
  auto var_of = [&](int i, int route) { return problem.group_begin[i] + route; };
  auto on = [&](int var) { return var_of(problem.agv_of[var], plan[problem.agv_of[var]]) == var; };
  auto left = [&](int i) { return static_cast<int>(order[i].size()) - 1 - place[i]; };
  while (true) {
    int first = -1, second = -1;
    for (int i = 0; i < n && first < 0; ++i)
      for (const auto& c : problem.conflicts[var_of(i, plan[i])]) {
        const int k = problem.agv_of[c.var];
        if (on(c.var) && (left(i) > 0 || left(k) > 0) && (second < 0 || k < second)) {
          first = i;
          second = k;
        }
      }
    if (first < 0) return plan;
    auto impact = [&](int i) {
      if (left(i) == 0) return n + 1;
      int count = 0;
      for (const auto& c : problem.conflicts[var_of(i, order[i][place[i] + 1])]) count += on(c.var);
      return count;
    };
    const int a = impact(first), b = impact(second);
    int yields;
    if (left(first) == 0) yields = second;
    else if (left(second) == 0) yields = first;
    else if (a != b) yields = a < b ? first : second;
    else if (tie_break == GreedyTieBreak::more_routes_left_yields && left(first) != left(second))
      yields = left(first) > left(second) ? first : second;
    else yields = std::max(first, second);
    plan[yields] = order[yields][++place[yields]];
    ++steps;
  }
}

}  // namespace

TEST(Greedy, QueueOfConflictsGivesThePlanOfTheFleetScan) {
  // The same plan, step for step, as scanning the fleet from AGV 0 for the first conflict:
  // dense synthetic problems (many AGVs over few resources) and crowded plant problems.
  const Plant plant = Plant::default_plant();
  int steps = 0, busy = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const RoutingProblem p = seed % 2 ? testkit::random_synthetic_problem(seed, 10 + seed % 50, 6, 8 + seed % 30)
                                      : testkit::random_plant_problem(plant, seed, 6 + seed % 14, 3, 3);
    for (const GreedyTieBreak tie : {GreedyTieBreak::more_routes_left_yields, GreedyTieBreak::higher_index_yields}) {
      const int before = steps;
      EXPECT_EQ(greedy_plan(p, tie), scanning_greedy_plan(p, tie, steps)) << "seed " << seed;
      busy += steps - before >= 5;
    }
  }
  EXPECT_GT(busy, 100);  // the instances do make AGVs yield, many times over
}

TEST(Exact, AgreesWithExhaustiveEnumeration) {
  const Plant plant = Plant::default_plant();
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const RoutingProblem p = seed % 2 ? testkit::random_synthetic_problem(seed, 2 + seed % 5, 5)
                                      : testkit::random_plant_problem(plant, seed, 3 + seed % 4, 3, 3);
    const auto reference = enumerate_optimum(p, 2'000'000);
    if (!reference) continue;
    const ExactResult exact = solve_exact_cbc(p, 10);
    ASSERT_TRUE(is_feasible(p, exact.assignment)) << "seed " << seed;
    EXPECT_TRUE(exact.proven_optimal);
    EXPECT_DOUBLE_EQ(objective(p, exact.assignment), objective(p, *reference)) << "seed " << seed;
    ++compared;
  }
  EXPECT_GE(compared, 120);
}

TEST(Exact, NeverWorseThanGreedyOnBusyPlantProblems) {
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const RoutingProblem p = testkit::random_plant_problem(plant, seed, 20, 3, 3);
    const ExactResult exact = solve_exact_cbc(p, 10);
    ASSERT_TRUE(is_feasible(p, exact.assignment));
    EXPECT_LE(objective(p, exact.assignment), objective(p, greedy_plan(p)));
  }
}

namespace {

// Runs the `cbc` command-line solver on an LP file and returns the objective it reports.
double cbc_objective(const std::filesystem::path& lp) {
  const auto solution = lp.string() + ".sol";
  const std::string command = "cbc " + lp.string() + " solve solu " + solution + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(solution);
  std::string first_line;
  std::getline(in, first_line);
  std::smatch m;
  EXPECT_TRUE(std::regex_search(first_line, m, std::regex("Optimal - objective value ([-0-9.eE+]+)"))) << first_line;
  return m.empty() ? -1 : std::stod(m[1]);
}

}  // namespace

TEST(Exact, LpFilesSolveToTheSameOptimumWithTheCbcCommandLine) {
  if (std::system("command -v cbc > /dev/null 2>&1") != 0) GTEST_FAIL() << "cbc command-line solver not installed";
  const auto dir = std::filesystem::temp_directory_path() / ("agvroute-lp-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Plant plant = Plant::default_plant();
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const RoutingProblem p = testkit::random_plant_problem(plant, seed, 20, 3, 3);
    const auto file = dir / ("p" + std::to_string(seed) + ".lp");
    std::ofstream(file) << to_lp(p);
    const ExactResult exact = solve_exact_cbc(p, 10);
    EXPECT_NEAR(cbc_objective(file), objective(p, exact.assignment), 1e-6) << "seed " << seed;
  }
  std::filesystem::remove_all(dir);
}

TEST(Registry, UnknownSolverIsAnInputError) {
  EXPECT_THROW(make_solver("no-such-solver", {}), InputError);
  for (const auto& name : {"greedy", "exact"}) EXPECT_EQ(make_solver(name, {})->name(), name);
}

TEST(Registry, AnnealerOptionsAreCheckedWhenTheSolverIsMade) {
  // Before any problem is seen (simulate writes --dump-problems files only after this).
  auto error = [](const std::string& name, const SolverOptions& o) {
    try {
      make_solver(name, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SolverOptions o;
  o.anneal_schedule = "[[0,0],[20,1]]";  // a reverse anneal must start at s = 1
  EXPECT_EQ(error("sqa-reverse", o).rfind("--anneal-schedule: ", 0), 0u);
  EXPECT_EQ(error("sa", o), "");
  o.anneal_schedule = "[[0,1],[2,0.5],[4,1]]";  // a forward anneal must start at s = 0
  EXPECT_EQ(error("sa", o).rfind("--anneal-schedule: ", 0), 0u);
  o.anneal_schedule = "not json";
  EXPECT_EQ(error("sa-onehot", o).rfind("--anneal-schedule: ", 0), 0u);
  o = {};
  o.sweeps_per_us = 10'000;
  o.anneal_schedule = "[[0,0],[1000,1]]";  // 1e7 sweeps per read
  EXPECT_EQ(error("sqa-forward", o).rfind("--sweeps-per-us: ", 0), 0u);
  o = {};
  o.reads = 0;
  EXPECT_EQ(error("sa", o).rfind("--reads: ", 0), 0u);
  o = {};
  o.reinitialize_state = false;  // chained reads, but sqa-reverse samples by components
  EXPECT_EQ(error("sqa-reverse", o).rfind("--no-reinitialize-state: ", 0), 0u);
  EXPECT_EQ(error("sa-reverse", o), "");
}
