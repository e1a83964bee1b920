#pragma once
// Small random routing problems for tests that compare solvers with exhaustive enumeration.
// Two kinds: synthetic (random claims over a few resources, so conflicts are dense) and
// drawn from the default plant (a few AGVs placed close together, so routes really meet).
#include <cstdint>
#include <vector>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/problem.hpp"

namespace agvroute::testkit {

// Plan states and options with every other field at its default.
AgvPlanState agv_at(int node, int goal, int after_goal);
CandidateOptions options(int horizon, int candidates);

// `agvs` AGVs with 2..max_routes routes each over `resources` shared resources and horizon 2.
// Route 0 of each AGV claims only that AGV's own node, so staying put is always feasible.
RoutingProblem random_synthetic_problem(std::uint64_t seed, int agvs, int max_routes, int resources = 6);

// `agvs` AGVs on distinct nodes of `plant` drawn within a small neighbourhood, each with a
// random station goal (and a random load state); candidates from build_problem.
RoutingProblem random_plant_problem(const Plant& plant, std::uint64_t seed, int agvs, int horizon, int candidates);

// `agvs` AGVs at random nodes of `plant` under random route restrictions, for the property tests
// of build_problem: one in 8 idle, else a random station goal (with `next_goals`, one in 3 also a
// drop-off after it); one in 3 blocked; three in 4 share 4 random closed arcs (surcharge 3);
// each of `no_stop_draws` draws adds a random no-stop node with probability `no_stop_share`.
std::vector<AgvPlanState> random_restricted_fleet(const Plant& plant, std::uint64_t seed, int agvs, bool next_goals,
                                                  int no_stop_draws, double no_stop_share);

}  // namespace agvroute::testkit
