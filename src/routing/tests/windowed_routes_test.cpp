#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/local_distances.hpp"
#include "routing/windowed_routes.hpp"
#include "testing/random_instances.hpp"
#include "testing/small_plants.hpp"
#include "util/rng.hpp"

using namespace agvroute;

namespace {

Plant random_plant(std::uint64_t seed, double one_way_share) { return testkit::random_roads(seed, one_way_share); }

constexpr long kNone = DistanceTable::kUnreachable;

// `count` random arcs get 1 .. `most` extra weight each, into `extra`; returns them per arc.
std::vector<long> random_weights(const Plant& plant, Rng& rng, int count, int most, ArcSurcharges& extra) {
  std::vector<long> dense(plant.num_arcs(), 0);
  for (int k = 0; k < count; ++k) {
    const int a = static_cast<int>(rng.below(plant.num_arcs()));
    const long w = 1 + static_cast<long>(rng.below(most));
    extra.add(a, w);
    dense[a] += w;
  }
  return dense;
}

// Every windowed path by enumeration: simple, at most `depth` arcs, ending early only at the
// goal or where no unvisited node is next; the least cost of those with a way on.
long cheapest_by_enumeration(const Plant& plant, std::vector<int>& path, int goal, int depth,
                             const ArcSurcharges& extra, const std::vector<long>& beyond, long cost) {
  const int v = path.back();
  auto leaf = [&] { return beyond[v] >= kNone ? std::numeric_limits<long>::max() : cost + beyond[v]; };
  if (v == goal || static_cast<int>(path.size()) - 1 == depth) return leaf();
  long best = std::numeric_limits<long>::max();
  bool went_on = false;
  for (int a : plant.out_arcs(v)) {
    const int w = plant.arc(a).to;
    if (std::find(path.begin(), path.end(), w) != path.end()) continue;
    went_on = true;
    path.push_back(w);
    best = std::min(best, cheapest_by_enumeration(plant, path, goal, depth, extra, beyond, cost + 1 + extra.extra(a)));
    path.pop_back();
  }
  return went_on ? best : leaf();
}

long path_cost(const Plant& plant, const std::vector<int>& path, const ArcSurcharges& extra,
               const std::vector<long>& beyond) {
  long cost = 0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const int arc = plant.arc_between(path[k], path[k + 1]);
    EXPECT_GE(arc, 0) << "no arc " << path[k] << " -> " << path[k + 1];
    if (arc < 0) return -1;
    cost += 1 + extra.extra(arc);
  }
  return cost + beyond[path.back()];
}

}  // namespace

// The windowed path is the least-cost one among all windowed paths (enumerated), with random
// extra weights and ends priced by the exact distance under them.
TEST(WindowedPath, CheapestOfEveryWindowedPathOnRandomPlants) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Plant plant = random_plant(seed + 70, seed % 2 ? 0.3 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    ArcSurcharges extra(plant.num_arcs());
    const std::vector<long> dense = random_weights(plant, rng, 12, 6, extra);
    for (int trial = 0; trial < 30; ++trial) {
      const int from = static_cast<int>(rng.below(plant.num_nodes()));
      const int goal = plant.stations()[rng.below(plant.stations().size())];
      if (from == goal || table.distance(from, goal) >= DistanceTable::kUnreachable) continue;
      const std::vector<long> exact = distances_to(plant, goal, dense);
      std::vector<long> beyond(exact.size());
      for (std::size_t v = 0; v < exact.size(); ++v)
        beyond[v] = exact[v] == std::numeric_limits<long>::max() ? kNone : exact[v];
      const int depth = 1 + static_cast<int>(rng.below(4));
      const std::vector<int> path = windowed_path(plant, from, goal, depth, extra, table.row(goal),
                                                  [&](int v) { return beyond[v]; });
      std::vector<int> start{from};
      const long best = cheapest_by_enumeration(plant, start, goal, depth, extra, beyond, 0);
      ASSERT_FALSE(path.empty());
      EXPECT_EQ(path.front(), from);
      EXPECT_LE(static_cast<int>(path.size()), depth + 1);
      std::vector<int> sorted = path;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "a node twice";
      EXPECT_EQ(path_cost(plant, path, extra, beyond), best) << "seed " << seed << " from " << from << " goal " << goal;
      // With weights only inside the window and exact ends, its cost is the penalised shortest
      // distance (the full search's route cost).
      EXPECT_GE(best, exact[from]);
      ++compared;
    }
  }
  EXPECT_GT(compared, 150);
}

// With no extra weight the windowed path is the preferred path's start: least distance to the
// goal at each step, then the lowest node index.
TEST(WindowedPath, WithoutExtraWeightItIsThePreferredPath) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Plant plant = random_plant(seed + 90, seed % 2 ? 0.3 : 0.0);
    const DistanceTable table(plant);
    const ArcSurcharges none(plant.num_arcs());
    for (int from = 0; from < plant.num_nodes(); ++from)
      for (int goal : plant.stations()) {
        if (from == goal || table.distance(from, goal) >= DistanceTable::kUnreachable) continue;
        const DistanceTable::Row row = table.row(goal);
        std::vector<int> expected = preferred_path(plant, table, from, goal);
        if (expected.size() > 4) expected.resize(4);
        EXPECT_EQ(windowed_path(plant, from, goal, 3, none, row, [&](int v) { return long{row[v]}; }), expected);
      }
  }
}

// Distances priced in a ball: never below the table, never above the exact distance with the
// weights everywhere, exact once the ball holds everything the centre reaches.
TEST(LocalDistances, BetweenTheTableAndTheExactDistanceAndExactInAWholeBall) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Plant plant = random_plant(seed + 30, seed % 2 ? 0.3 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    ArcSurcharges extra(plant.num_arcs());
    const std::vector<long> dense = random_weights(plant, rng, 10, 8, extra);
    Ball ball(plant);
    LocalDistances local(plant);
    for (int trial = 0; trial < 20; ++trial) {
      const int centre = static_cast<int>(rng.below(plant.num_nodes()));
      const int goal = plant.stations()[rng.below(plant.stations().size())];
      const std::vector<long> exact = distances_to(plant, goal, dense);
      for (int radius : {0, 1, 2, 4, plant.num_nodes()}) {
        ball.compute(centre, radius);
        local.compute(ball, goal, table.row(goal), extra);
        for (int v = 0; v < plant.num_nodes(); ++v) {
          const long d = local.at(v);
          if (table.distance(v, goal) >= DistanceTable::kUnreachable) {
            EXPECT_GE(d, DistanceTable::kUnreachable);
            continue;
          }
          EXPECT_GE(d, table.distance(v, goal));
          EXPECT_LE(d, exact[v]) << "seed " << seed << " radius " << radius << " node " << v;
          if (radius == plant.num_nodes() && ball.contains(v)) EXPECT_EQ(d, exact[v]);
          if (!ball.contains(v)) EXPECT_EQ(d, table.distance(v, goal));
        }
      }
    }
  }
}

// Windowed problems keep the restrictions (no route takes a closed arc or ends on a no-stop
// node) and do not depend on the thread count.
TEST(BuildProblem, WindowedRoutesKeepTheRestrictionsOnRandomPlants) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Plant plant = random_plant(seed + 50, seed % 2 ? 0.3 : 0.0);
    const DistanceTable table(plant);
    const std::vector<AgvPlanState> fleet = testkit::random_restricted_fleet(plant, seed, 150, true, 1, 1.0 / 3);
    CandidateOptions options;
    options.route_search = RouteSearch::windowed;
    const RoutingProblem problem = build_problem(plant, table, fleet, options);
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const auto& routes = problem.routes[i];
      ASSERT_FALSE(routes.empty());
      EXPECT_EQ(routes[0].nodes.size(), 1u);  // stay put first
      for (const CandidateRoute& route : routes) {
        EXPECT_EQ(plant.index_of(route.nodes.front()), fleet[i].node);
        EXPECT_LE(static_cast<int>(route.nodes.size()), options.horizon + 1);
        for (std::size_t k = 0; k + 1 < route.nodes.size(); ++k) {
          if (route.nodes[k] == route.nodes[k + 1]) continue;  // a wait (routing/wait_variants.hpp)
          const int arc = plant.arc_between(plant.index_of(route.nodes[k]), plant.index_of(route.nodes[k + 1]));
          ASSERT_GE(arc, 0);
          for (const auto& c : fleet[i].restrictions.closed_arcs) EXPECT_NE(arc, c.arc) << "agv " << i;
        }
        if (route.nodes.size() > 1)
          for (int v : fleet[i].restrictions.no_stop) EXPECT_NE(plant.index_of(route.nodes.back()), v);
      }
      // A moving AGV with a goal it can reach is offered a way towards it.
      if (fleet[i].goal >= 0 && fleet[i].goal != fleet[i].node && fleet[i].restrictions.closed_arcs.empty() &&
          fleet[i].restrictions.no_stop.empty() && table.distance(fleet[i].node, fleet[i].goal) < DistanceTable::kUnreachable)
        EXPECT_GE(routes.size(), 2u) << "agv " << i;
    }
    options.threads = 2;
    EXPECT_EQ(build_problem(plant, table, fleet, options).to_json().dump(), problem.to_json().dump());
  }
}
