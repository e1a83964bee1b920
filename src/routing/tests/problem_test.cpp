#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "solvers/exact.hpp"
#include "testing/random_instances.hpp"
#include "util/errors.hpp"

using namespace agvroute;

using testkit::agv_at;
using testkit::options;

namespace {

// A one-way corridor 0 -> 1 -> 2 -> 3 -> 4 with stations at both ends and a way back.
Plant corridor() {
  return Plant::from_json(nlohmann::json::parse(R"({"nodes": [
      {"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0}, {"id": 2, "x": 2, "y": 0},
      {"id": 3, "x": 3, "y": 0}, {"id": 4, "x": 4, "y": 0, "station": true}, {"id": 5, "x": 2, "y": 1}],
    "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 2}, {"from": 2, "to": 3}, {"from": 3, "to": 4},
              {"from": 4, "to": 5, "length": 1}, {"from": 5, "to": 0}]})"),
                          "corridor");
}

std::vector<std::uint8_t> bits(long long k, int n) {
  std::vector<std::uint8_t> x(n);
  for (int v = 0; v < n; ++v) x[v] = (k >> v) & 1;
  return x;
}

}  // namespace

TEST(Candidates, PrefixesClaimsAndRemainingDistance) {
  const Plant plant = corridor();
  const DistanceTable d(plant);
  const RoutingProblem p = build_problem(plant, d, {agv_at(plant.index_of(0), plant.index_of(4), 5)}, options(3, 2));
  ASSERT_EQ(p.num_agvs(), 1);
  // Only one way forward, so the candidates merge into one route and its prefixes.
  ASSERT_EQ(p.group_size(0), 4);
  EXPECT_EQ(p.routes[0][0].nodes, std::vector<int>{0});  // stay put first
  EXPECT_EQ(p.routes[0][3].nodes, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(p.routes[0][0].cost, 4 + 5);
  EXPECT_EQ(p.routes[0][3].cost, 1 + 5);
  // The full route claims node 1, 2, 3 and the three segments, one step each.
  EXPECT_EQ(p.routes[0][3].claims.size(), 6u);
  // Stay put claims its node in every step.
  const auto& stay = p.routes[0][0].claims;
  EXPECT_EQ(stay, (std::vector<std::int64_t>{0, 1, 2}));  // node 0 at steps 1..3
}

TEST(Candidates, FollowingIsAllowedButEnteringAWaitingAgvIsNot) {
  const Plant plant = corridor();
  const DistanceTable d(plant);
  const int goal = plant.index_of(4);
  const RoutingProblem p =
      build_problem(plant, d, {agv_at(plant.index_of(1), goal, 0), agv_at(plant.index_of(0), goal, 0)}, options(2, 1));
  // AGV 0 at node 1 goes ahead; AGV 1 follows one node behind: both full routes together are fine.
  const int full0 = p.group_size(0) - 1, full1 = p.group_size(1) - 1;
  EXPECT_TRUE(is_feasible(p, {full0, full1}));
  // If the one ahead stays, the one behind cannot enter its node.
  EXPECT_FALSE(is_feasible(p, {0, full1}));
  EXPECT_TRUE(is_feasible(p, {0, 0}));
}

TEST(Candidates, AlternativeRoutesAreDissimilarWhereTheyStart) {
  const Plant plant = Plant::default_plant();
  const DistanceTable d(plant);
  // At an intersection with two ways out, K = 3 gives routes leaving by both arcs.
  int junction = -1;
  for (int v = 0; v < plant.num_nodes() && junction < 0; ++v)
    if (plant.out_arcs(v).size() == 2 && !plant.node(v).station) junction = v;
  ASSERT_GE(junction, 0);
  const RoutingProblem p = build_problem(plant, d, {agv_at(junction, plant.stations().front(), 0)}, options(3, 3));
  std::set<int> first_steps;
  for (const auto& r : p.routes[0])
    if (r.nodes.size() > 1) first_steps.insert(r.nodes[1]);
  EXPECT_EQ(first_steps.size(), 2u);
}

TEST(Problem, FinalizeSortsClaimsAndDropsRepeats) {
  RoutingProblem problem;
  problem.horizon = 1;
  problem.agv_ids = {0, 1};
  problem.routes = {{{{0}, 1, {7, 3, 7}}}, {{{1}, 0, {3}}}};
  problem.finalize();
  EXPECT_EQ(problem.routes[0][0].claims, (std::vector<std::int64_t>{3, 7}));
  ASSERT_EQ(problem.conflicts[0].size(), 1u);
  EXPECT_EQ(problem.conflicts[0][0].var, 1);
  EXPECT_EQ(problem.conflicts[0][0].shared_rows, 1);  // the repeated claim counts once
}

TEST(Instance, RoundTripsThroughJson) {
  const RoutingProblem p = testkit::random_plant_problem(Plant::default_plant(), 7, 5, 3, 3);
  const RoutingProblem q = RoutingProblem::from_json(p.to_json(), "round-trip");
  ASSERT_EQ(q.num_vars(), p.num_vars());
  EXPECT_EQ(q.cost, p.cost);
  EXPECT_EQ(q.claim_rows, p.claim_rows);
  EXPECT_EQ(q.group_begin, p.group_begin);
}

// The error an instance text gets from the loader, or "" when it loads.
static std::string instance_error(const std::string& text) {
  try {
    RoutingProblem::from_json(nlohmann::json::parse(text), "x.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Instance, BadFilesNameTheItem) {
  auto error = instance_error;
  EXPECT_EQ(error(R"({"format": "agvroute-problem/1", "horizon": 0, "agvs": []})"),
            "x.json: \"horizon\" must be a whole number from 1 to 10000, got 0");
  EXPECT_EQ(error(R"({"format": "agvroute-problem/1", "horizon": 2, "agvs": [{"routes": []}]})"),
            "x.json: agvs[0]: needs a non-empty \"routes\" array");
  EXPECT_EQ(error(R"({"format": "agvroute-problem/1", "horizon": 2, "agvs": [{"routes": [{"cost": 1, "claims": [[0, 3]]}]}]})"),
            "x.json: agvs[0].routes[0]: claims[0] step must be a whole number from 1 to 2, got 3");
  EXPECT_EQ(error(R"({"horizon": 2})"), "x.json: \"format\" must be \"agvroute-problem/1\"");
}

TEST(Instance, NumbersAreCheckedForTypeAndRangeBeforeUse) {
  auto error = instance_error;
  auto doc = [](const std::string& horizon, const std::string& agvs) {
    return R"({"format": "agvroute-problem/1", "horizon": )" + horizon + R"(, "agvs": [)" + agvs + "]}";
  };
  const std::string stay0 = R"({"id": 0, "routes": [{"nodes": [4], "cost": 1, "claims": [[4, 1]]}]})";
  const std::string stay1 = R"({"id": 1, "routes": [{"nodes": [5], "cost": 1, "claims": [[5, 1]]}]})";
  EXPECT_EQ(error(doc("2", stay0 + "," + stay1)), "");
  // 2^32 + 3 would wrap to 3 through get<int>().
  EXPECT_EQ(error(doc("4294967299", stay0)), "x.json: \"horizon\" must be a whole number from 1 to 10000, got 4294967299");
  EXPECT_EQ(error(doc("\"3\"", stay0)), "x.json: \"horizon\" must be a whole number from 1 to 10000, got \"3\"");
  EXPECT_EQ(error(doc("2.5", stay0)), "x.json: \"horizon\" must be a whole number from 1 to 10000, got 2.5");
  EXPECT_EQ(error(doc("2.0", stay0 + "," + stay1)), "");
  EXPECT_EQ(error(R"({"format": 1, "horizon": 2, "agvs": []})"), "x.json: \"format\" must be a string, got 1");
  EXPECT_EQ(error(doc("2", R"({"id": "zero", "routes": [{"cost": 1}]})")),
            "x.json: agvs[0]: \"id\" must be a whole number from 0 to 2147483647, got \"zero\"");
  EXPECT_EQ(error(doc("2", R"({"id": 8589934592, "routes": [{"cost": 1}]})")),
            "x.json: agvs[0]: \"id\" must be a whole number from 0 to 2147483647, got 8589934592");
  EXPECT_EQ(error(doc("2", stay0 + "," + R"({"id": 0, "routes": [{"cost": 1}]})")),
            "x.json: agvs[1]: duplicate AGV id 0 (also agvs[0])");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"cost": 1}]}, {"id": 0, "routes": [{"cost": 1}]})")),
            "x.json: agvs[1]: duplicate AGV id 0 (also agvs[0])");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"nodes": [4, 4294967301], "cost": 1}]})")),
            "x.json: agvs[0].routes[0]: node ids must be whole numbers or strings, got 4294967301");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"cost": "1"}]})")),
            "x.json: agvs[0].routes[0]: \"cost\" must be a number from -1000000000000 to 1000000000000, got \"1\"");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"cost": 1, "claims": [[4611686018427387904, 1]]}]})")),
            "x.json: agvs[0].routes[0]: claims[0] resource must be a whole number from 0 to 2147483647, got "
            "4611686018427387904");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"cost": 1, "claims": [[1, 4294967297]]}]})")),
            "x.json: agvs[0].routes[0]: claims[0] step must be a whole number from 1 to 2, got 4294967297");
  EXPECT_EQ(error(doc("2", R"({"routes": [{"cost": 1, "claims": {"1": 1}}]})")),
            "x.json: agvs[0].routes[0]: \"claims\" must be an array of [resource, step]");
  EXPECT_EQ(error(doc("2", R"({"routes": [3]})")), "x.json: agvs[0].routes[0]: a route must be an object");
}

TEST(Instance, TheStayPutRoutesMustBeAFeasiblePlan) {
  const std::string text = R"({"format": "agvroute-problem/1", "horizon": 2, "agvs": [
      {"id": 3, "routes": [{"nodes": [4], "cost": 1, "claims": [[4, 1], [4, 2]]}]},
      {"id": 5, "routes": [{"nodes": [5], "cost": 1, "claims": [[5, 1]]}, {"nodes": [5, 4], "cost": 0, "claims": [[4, 2]]}]},
      {"id": 7, "routes": [{"nodes": [4], "cost": 1, "claims": [[4, 2]]}]}]})";
  try {
    RoutingProblem::from_json(nlohmann::json::parse(text), "x.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "x.json: agvs[2].routes[0]: shares a claim with agvs[0].routes[0]; the first routes (stay put) of all "
                 "AGVs must be free of conflicts");
  }
}

TEST(Instance, PairsOfRoutesSharingAClaimAreBounded) {
  // 10,001 routes claiming one (resource, step): 50,005,000 pairs, over the limit.
  nlohmann::json routes = nlohmann::json::array();
  routes.push_back({{"cost", 0}, {"claims", {{0, 1}}}});
  for (int k = 0; k < 9999; ++k) routes.push_back({{"cost", 1}, {"claims", {{7, 1}}}});
  nlohmann::json doc = {{"format", "agvroute-problem/1"}, {"horizon", 1},
                        {"agvs", {{{"id", 0}, {"routes", routes}}, {{"id", 1}, {"routes", {{{"cost", 0}, {"claims", {{7, 1}}}}}}}}}};
  doc["agvs"][1]["routes"][0]["claims"] = {{1, 1}};
  doc["agvs"][1]["routes"].push_back({{"cost", 1}, {"claims", {{7, 1}}}});
  doc["agvs"][1]["routes"].push_back({{"cost", 1}, {"claims", {{7, 1}}}});
  try {
    RoutingProblem::from_json(doc, "x.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the limit of 50000000 pairs of routes sharing a claim"),
              std::string::npos)
        << e.what();
  }
}

// The contract of the default penalties: over every assignment of the QUBO's variables, the
// minimum energy is reached only by feasible one-route-per-AGV assignments, and equals the
// MILP optimum found by enumerating the assignments.
void expect_qubo_minima_are_milp_optima(const RoutingProblem& p) {
  ASSERT_LE(p.num_vars(), 20);
  const Qubo qubo = build_qubo(p);
  const Ising ising = to_ising(qubo);
  const auto optimum = enumerate_optimum(p);
  ASSERT_TRUE(optimum.has_value());
  const double milp = objective(p, *optimum);
  double best = 1e300;
  std::vector<std::vector<std::uint8_t>> minima;
  for (long long k = 0; k < (1LL << p.num_vars()); ++k) {
    const auto x = bits(k, p.num_vars());
    const double e = qubo.energy(x);
    std::vector<std::int8_t> s(x.begin(), x.end());
    for (auto& v : s) v = static_cast<std::int8_t>(2 * v - 1);
    ASSERT_NEAR(ising.energy(s), e, 1e-9);
    const Assignment a = from_variables(p, x);
    if (is_feasible(p, a)) {
      ASSERT_NEAR(e, objective(p, a), 1e-9) << "feasible energy must equal the objective";
    }
    if (e < best - 1e-9) {
      best = e;
      minima.clear();
    }
    if (e <= best + 1e-9) minima.push_back(x);
  }
  EXPECT_NEAR(best, milp, 1e-9);
  for (const auto& x : minima) EXPECT_TRUE(is_feasible(p, from_variables(p, x)));
}

TEST(Qubo, EveryMinimumIsFeasibleAndEqualsTheMilpOptimumOnSyntheticInstances) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE(seed);
    const RoutingProblem p = testkit::random_synthetic_problem(seed, 2 + seed % 3, 4);
    if (p.num_vars() > 14) continue;
    expect_qubo_minima_are_milp_optima(p);
  }
}

TEST(Qubo, EveryMinimumIsFeasibleAndEqualsTheMilpOptimumOnPlantInstances) {
  const Plant plant = Plant::default_plant();
  int checked = 0;
  for (std::uint64_t seed = 1; checked < 25 && seed < 400; ++seed) {
    const RoutingProblem p = testkit::random_plant_problem(plant, seed, 3, 2, 2);
    if (p.num_vars() > 16 || conflict_components(p).size() == 3) continue;  // want real conflicts
    SCOPED_TRACE(seed);
    expect_qubo_minima_are_milp_optima(p);
    ++checked;
  }
  EXPECT_EQ(checked, 25);
}

TEST(Qubo, EnergyMatchesTheFormulaTermByTerm) {
  const RoutingProblem p = testkit::random_synthetic_problem(3, 3, 4);
  const PenaltyWeights w{5, 3};
  const Qubo qubo = build_qubo(p, w);
  for (long long k = 0; k < (1LL << p.num_vars()); k += 7) {
    const auto x = bits(k, p.num_vars());
    double expected = 0;
    for (int v = 0; v < p.num_vars(); ++v) expected += p.cost[v] * x[v];
    for (int i = 0; i < p.num_agvs(); ++i) {
      int chosen = 0;
      for (int v = p.group_begin[i]; v < p.group_begin[i + 1]; ++v) chosen += x[v];
      expected += w.a * (chosen - 1) * (chosen - 1);
    }
    for (const auto& row : p.claim_rows) {
      int m = 0;
      for (int v : row) m += x[v];
      expected += w.b * m * (m - 1);
    }
    EXPECT_NEAR(qubo.energy(x), expected, 1e-9);
  }
}

TEST(Instance, DeeplyNestedValuesAreRefusedWithoutRecursingIntoThem) {
  const int depth = 200000;
  const std::string nested = std::string(depth, '[') + std::string(depth, ']');
  try {
    RoutingProblem::from_json(nlohmann::json::parse(R"({"format": "agvroute-problem/1", "horizon": )" + nested + "}"), "x.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "x.json: \"horizon\" must be a whole number from 1 to 10000, got an array of 1");
  }
}

TEST(RoutingProblemFile, CollidingStayPutRoutesAreRefused) {
  // Both AGVs stay on resource 4: the all-stay plan, every solver's fallback, would collide.
  const auto doc = nlohmann::json::parse(R"({"format": "agvroute-problem/1", "horizon": 1, "agvs": [
      {"id": 0, "routes": [{"nodes": [4], "cost": 1, "claims": [[4, 1]]}]},
      {"id": 1, "routes": [{"nodes": [4], "cost": 1, "claims": [[4, 1]]}, {"nodes": [4, 5], "cost": 0, "claims": [[5, 1]]}]}]})");
  try {
    RoutingProblem::from_json(doc, "p.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("p.json: agvs[1].routes[0]: ", 0), 0u) << e.what();
  }
}

TEST(ProblemFile, StringNodeIdsAreWrittenAndReadBack) {
  // The corridor with named nodes: routes must name them in the instance file.
  nlohmann::json doc = corridor().to_json();
  auto named = [](const nlohmann::json& id) {
    std::string name("n");
    name += id.dump();
    return name;
  };
  for (auto& node : doc["nodes"]) node["id"] = named(node["id"]);
  for (auto& edge : doc["edges"]) {
    edge["from"] = named(edge["from"]);
    edge["to"] = named(edge["to"]);
  }
  const Plant plant = Plant::from_json(doc, "named corridor");
  const DistanceTable d(plant);
  const RoutingProblem p =
      build_problem(plant, d, {agv_at(plant.find(nlohmann::json("n0")), plant.find(nlohmann::json("n4")), 5)}, options(3, 2));
  const nlohmann::json file = p.to_json();
  const auto& routes = file["agvs"][0]["routes"];
  EXPECT_EQ(routes[0]["nodes"], nlohmann::json::array({"n0"}));
  EXPECT_EQ(routes[3]["nodes"], nlohmann::json::array({"n0", "n1", "n2", "n3"}));
  const RoutingProblem again = RoutingProblem::from_json(file, "instance.json");
  EXPECT_EQ(again.to_json(), file);
  EXPECT_EQ(again.num_vars(), p.num_vars());
  // Integer ids stay as they were, with no table.
  const RoutingProblem plain = RoutingProblem::from_json(
      build_problem(corridor(), DistanceTable(corridor()), {agv_at(0, 4, 5)}, options(3, 2)).to_json(), "plain.json");
  EXPECT_EQ(plain.node_ids, nullptr);
  EXPECT_EQ(plain.routes[0][3].nodes, (std::vector<int>{0, 1, 2, 3}));
}
