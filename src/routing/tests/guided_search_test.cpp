#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <queue>

#include "plant/generate.hpp"
#include "plant/plant.hpp"
#include "routing/candidates.hpp"
#include "routing/guided_search.hpp"
#include "testing/small_plants.hpp"
#include "util/rng.hpp"

using namespace agvroute;

namespace {

Plant random_plant(std::uint64_t seed, double one_way_share) { return testkit::random_roads(seed, one_way_share); }

// The search the guided one replaced: Dijkstra from `from` over arcs of weight 1 + extra, ties
// to the first found (neighbours in arc order), stopping once the goal is settled.
std::vector<int> dijkstra_path(const Plant& plant, int from, int goal, const std::vector<long>& extra) {
  std::vector<long> dist(plant.num_nodes(), std::numeric_limits<long>::max());
  std::vector<int> via(plant.num_nodes(), -1);
  using Item = std::pair<long, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[from] = 0;
  queue.push({0, from});
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d != dist[v]) continue;
    if (v == goal) break;
    for (int a : plant.out_arcs(v)) {
      const int w = plant.arc(a).to;
      if (d + 1 + extra[a] < dist[w]) {
        dist[w] = d + 1 + extra[a];
        via[w] = v;
        queue.push({dist[w], w});
      }
    }
  }
  std::vector<int> path;
  for (int v = goal; v != from; v = via[v]) path.push_back(v);
  path.push_back(from);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

// The routes are those of the Dijkstra search it replaced, node for node.
TEST(GuidedSearch, SamePathsAsTheDijkstraSearch) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Plant plant = random_plant(seed + 10, seed % 2 ? 0.4 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    for (int round = 0; round < 12; ++round) {
      ArcSurcharges extra(plant.num_arcs());
      std::vector<long> dense(plant.num_arcs(), 0);
      for (int k = round % 3 == 0 ? 0 : 1 + static_cast<int>(rng.below(10)); k > 0; --k) {
        const int a = static_cast<int>(rng.below(plant.num_arcs()));
        const long w = rng.below(3) == 0 ? (1 << 20) : 1 + static_cast<long>(rng.below(6));
        extra.add(a, w);
        dense[a] += w;
      }
      const int goal = static_cast<int>(rng.below(plant.num_nodes()));
      for (int from = 0; from < plant.num_nodes(); from += 2) {
        const int all = plant.num_nodes() + 1;
        EXPECT_EQ(guided_shortest_path(plant, table, from, goal, extra, all).nodes,
                  dijkstra_path(plant, from, goal, dense))
            << "seed " << seed << " round " << round << " from " << from << " to " << goal;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 500);
}

// Against a full reverse Dijkstra under the same dense weights: the guided search finds the
// same length, and the head it returns starts an optimal path.
TEST(GuidedSearch, LengthAndHeadAreOptimalUnderAnyExtraWeights) {
  int searches = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Plant plant = random_plant(seed, seed % 2 ? 0.5 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    for (int round = 0; round < 20; ++round) {
      ArcSurcharges extra(plant.num_arcs());
      std::vector<long> dense(plant.num_arcs(), 0);
      const int dear = round % 4 == 0 ? 0 : 1 + static_cast<int>(rng.below(12));
      for (int k = 0; k < dear; ++k) {
        const int a = static_cast<int>(rng.below(plant.num_arcs()));
        const long w = rng.below(3) == 0 ? (1 << 20) : 1 + static_cast<long>(rng.below(8));
        extra.add(a, w);
        dense[a] += w;
      }
      const int goal = static_cast<int>(rng.below(plant.num_nodes()));
      const std::vector<long> exact = distances_to(plant, goal, dense);
      for (int from = 0; from < plant.num_nodes(); from += 3) {
        const GuidedPath path = guided_shortest_path(plant, table, from, goal, extra, 4);
        ASSERT_EQ(path.length, exact[from]) << "seed " << seed << " round " << round << " from " << from;
        ASSERT_FALSE(path.nodes.empty());
        EXPECT_EQ(path.nodes.front(), from);
        long walked = 0;
        for (std::size_t s = 0; s + 1 < path.nodes.size(); ++s)
          walked += 1 + dense[plant.arc_between(path.nodes[s], path.nodes[s + 1])];
        EXPECT_EQ(walked + exact[path.nodes.back()], exact[from]);
        EXPECT_TRUE(path.nodes.size() == 4 || path.nodes.back() == goal);  // cut at 4 nodes, or there
        ++searches;
      }
    }
  }
  EXPECT_GT(searches, 1000);
}

// Without extra weight the path is the one Dijkstra returns: every node reached from its
// lowest-numbered predecessor on a shortest path.
TEST(GuidedSearch, PlainPathTakesTheLowestNumberedPredecessors) {
  const Plant plant = random_plant(3, 0.3);
  const DistanceTable table(plant);
  const ArcSurcharges none(plant.num_arcs());
  for (int goal = 0; goal < plant.num_nodes(); goal += 5)
    for (int from = 0; from < plant.num_nodes(); from += 2) {
      const GuidedPath path = guided_shortest_path(plant, table, from, goal, none, plant.num_nodes());
      ASSERT_EQ(path.length, table.distance(from, goal));
      ASSERT_EQ(static_cast<long>(path.nodes.size()), path.length + 1);
      for (std::size_t k = 1; k < path.nodes.size(); ++k) {
        const int w = path.nodes[k];
        for (int a : plant.in_arcs(w)) {  // no lower-numbered node is as close to `from` on a shortest path
          const int u = plant.arc(a).from;
          if (u < path.nodes[k - 1] && table.distance(from, u) == static_cast<int>(k) - 1) {
            EXPECT_NE(table.distance(u, goal), table.distance(w, goal) + 1) << from << " -> " << goal;
          }
        }
      }
    }
}

TEST(BuildProblem, SameProblemOnAnyNumberOfThreads) {
  GenerateOptions o;
  o.family = "kiva";
  const Plant plant = Plant::from_json(generate_plant(o), "kiva");
  const DistanceTable table(plant);
  Rng rng(7);
  std::vector<AgvPlanState> fleet(400);
  for (AgvPlanState& agv : fleet) {
    agv.node = static_cast<int>(rng.below(plant.num_nodes()));
    agv.goal = plant.stations()[rng.below(plant.stations().size())];
    agv.blocked = rng.below(3) == 0;
    if (rng.below(4) == 0)
      for (int k = 0; k < 5; ++k)
        agv.restrictions.closed_arcs.push_back({static_cast<int>(rng.below(plant.num_arcs())), 6});
  }
  CandidateOptions options;
  const std::string one = build_problem(plant, table, fleet, options).to_json().dump();
  for (int threads : {2, 3, 8}) {
    options.threads = threads;
    EXPECT_EQ(build_problem(plant, table, fleet, options).to_json().dump(), one) << threads << " threads";
  }
}

namespace {

// Random base weights (closed arcs: small surcharges, a plant's size, or a route search's 2^20)
// and the same as dense weights.
void random_closures(const Plant& plant, Rng& rng, int count, ArcSurcharges& base, std::vector<long>& dense) {
  for (int k = 0; k < count; ++k) {
    const int a = static_cast<int>(rng.below(plant.num_arcs()));
    const int kind = static_cast<int>(rng.below(4));
    const long w = kind == 0 ? (1 << 20) : kind == 1 ? plant.num_nodes() : 1 + static_cast<long>(rng.below(70));
    base.add(a, w);
    dense[a] += w;
  }
}

}  // namespace

// The row under closed arcs is the reverse Dijkstra's, node for node, whatever the weights
// (small ones in the buckets, large ones in the heap).
TEST(WeightedRow, IsTheDistanceUnderTheClosedArcs) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Plant plant = random_plant(seed + 20, seed % 2 ? 0.4 : 0.0);
    Rng rng(seed);
    WeightedRow row(plant);
    for (int round = 0; round < 10; ++round) {
      ArcSurcharges base(plant.num_arcs());
      std::vector<long> dense(plant.num_arcs(), 0);
      random_closures(plant, rng, static_cast<int>(rng.below(15)), base, dense);
      const int goal = static_cast<int>(rng.below(plant.num_nodes()));
      const int toward = round % 2 ? static_cast<int>(rng.below(plant.num_nodes())) : -1;  // A* order or not
      row.compute(goal, base, toward);
      const std::vector<long> exact = distances_to(plant, goal, dense);
      for (int v = 0; v < plant.num_nodes(); ++v) {
        const long expected = exact[v] == std::numeric_limits<long>::max() ? WeightedRow::kUnreachable : exact[v];
        ASSERT_EQ(row.at(v), expected) << "seed " << seed << " round " << round << " node " << v;
      }
    }
  }
}

// What the searches ask a row for, to settle no more of it than they need: at_most(v, limit)
// is the distance where that is at most `limit` and something above `limit` otherwise, and
// lower_bound(v) never exceeds the distance (exact once known(v)), whatever was asked before.
TEST(WeightedRow, AtMostAndLowerBoundAnswerWithoutSettlingTheRow) {
  int above = 0, partial = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Plant plant = random_plant(seed + 40, seed % 2 ? 0.4 : 0.0);
    Rng rng(seed);
    WeightedRow row(plant), reference(plant);
    for (int round = 0; round < 10; ++round) {
      ArcSurcharges base(plant.num_arcs());
      std::vector<long> dense(plant.num_arcs(), 0);
      random_closures(plant, rng, static_cast<int>(rng.below(15)), base, dense);
      const int goal = static_cast<int>(rng.below(plant.num_nodes()));
      const int toward = static_cast<int>(rng.below(plant.num_nodes()));
      row.compute(goal, base, toward);
      reference.compute(goal, base);
      for (int q = 0; q < 3 * plant.num_nodes(); ++q) {
        const int v = static_cast<int>(rng.below(plant.num_nodes()));
        const long exact = reference.at(v);
        const long lower = row.lower_bound(v);
        ASSERT_LE(lower, exact) << "seed " << seed << " round " << round << " node " << v;
        if (row.known(v)) {
          ASSERT_EQ(lower, exact);
        }
        partial += !row.known(v);
        const long limit = static_cast<long>(rng.below(60));
        const long got = row.at_most(v, limit);
        if (exact <= limit) {
          ASSERT_EQ(got, exact) << "seed " << seed << " node " << v << " limit " << limit;
        } else {
          ASSERT_GT(got, limit) << "seed " << seed << " node " << v << " limit " << limit;
          ++above;
        }
      }
    }
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(partial, 100);  // questions asked of a row not yet settled there
}

// Guided by the row under the closed arcs, the searches return what they return guided by the
// plant's table: the same paths (Dijkstra's tie-break) and the same distances, also when the
// searches add weight beyond the row's (the penalty method's penalised arcs).
TEST(WeightedRow, GuidesTheSearchesToTheSameResults) {
  int compared = 0, walks = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Plant plant = random_plant(seed + 30, seed % 2 ? 0.4 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    WeightedRow row(plant);
    for (int round = 0; round < 12; ++round) {
      ArcSurcharges base(plant.num_arcs()), extra(plant.num_arcs());
      std::vector<long> dense(plant.num_arcs(), 0);
      random_closures(plant, rng, 1 + static_cast<int>(rng.below(12)), base, dense);
      for (int a : base.arcs()) extra.add(a, base.extra(a));
      const bool penalised = round % 2 == 1;
      for (int k = penalised ? 1 + static_cast<int>(rng.below(6)) : 0; k > 0; --k)
        extra.add(static_cast<int>(rng.below(plant.num_arcs())), 1 + static_cast<long>(rng.below(6)));
      const int goal = static_cast<int>(rng.below(plant.num_nodes()));
      std::vector<int> starts;
      for (int from = 0; from < plant.num_nodes(); from += 2) {
        row.compute(goal, base, from % 4 == 0 ? from : -1);
        const int all = plant.num_nodes() + 1;
        const GuidedPath by_row = guided_shortest_path(plant, row, from, extra, all);
        const GuidedPath by_table = guided_shortest_path(plant, table, from, goal, extra, all);
        ASSERT_EQ(by_row.length, by_table.length) << "seed " << seed << " round " << round << " from " << from;
        EXPECT_EQ(by_row.nodes, by_table.nodes) << "seed " << seed << " round " << round << " from " << from;
        if (!penalised) walks += 1;
        starts.push_back(from);
        ++compared;
      }
      row.compute(goal, base, starts[0]);
      EXPECT_EQ(guided_distances(plant, row, starts, extra), guided_distances(plant, table, starts, goal, extra));
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(walks, 200);
}

// With the closures' rows (the default) or without, build_problem builds the same problem on
// a kiva grid whose AGVs carry corridor-flow-like closures shared by the fleet, plus their own.
TEST(BuildProblem, ClosureRowsBuildTheSameProblem) {
  GenerateOptions o;
  o.family = "kiva";
  const Plant plant = Plant::from_json(generate_plant(o), "kiva");
  const DistanceTable table(plant);
  Rng rng(11);
  std::vector<RouteRestrictions::ClosedArc> shared;
  for (int k = 0; k < 60; ++k) shared.push_back({static_cast<int>(rng.below(plant.num_arcs())), 6});
  std::vector<AgvPlanState> fleet(300);
  for (AgvPlanState& agv : fleet) {
    agv.node = static_cast<int>(rng.below(plant.num_nodes()));
    agv.goal = rng.below(8) == 0 ? -1 : plant.stations()[rng.below(plant.stations().size())];
    agv.blocked = rng.below(3) == 0;
    if (rng.below(5) != 0) agv.restrictions.closed_arcs = shared;
    if (rng.below(4) == 0)
      agv.restrictions.closed_arcs.push_back({static_cast<int>(rng.below(plant.num_arcs())), plant.num_nodes()});
    agv.restrictions.immobile = rng.below(20) == 0;
  }
  CandidateOptions options;
  ASSERT_TRUE(options.closure_rows);  // on by default
  const std::string with_rows = build_problem(plant, table, fleet, options).to_json().dump();
  options.closure_rows = false;
  const std::string without = build_problem(plant, table, fleet, options).to_json().dump();
  EXPECT_EQ(without, with_rows);
}

// With the closures' rows or without, the same problem on random small plants (one-way roads
// too) with random closures, own and shared, and AGVs going on past the pick-up.
TEST(BuildProblem, ClosureRowsBuildTheSameProblemOnRandomPlants) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Plant plant = random_plant(seed + 50, seed % 2 ? 0.3 : 0.0);
    const DistanceTable table(plant);
    Rng rng(seed);
    std::vector<RouteRestrictions::ClosedArc> shared;
    for (int k = 0; k < 4; ++k) shared.push_back({static_cast<int>(rng.below(plant.num_arcs())), 3});
    std::vector<AgvPlanState> fleet(24);
    for (AgvPlanState& agv : fleet) {
      agv.node = static_cast<int>(rng.below(plant.num_nodes()));
      agv.goal = plant.stations()[rng.below(plant.stations().size())];
      if (rng.below(3) == 0) agv.next_goal = plant.stations()[rng.below(plant.stations().size())];
      agv.blocked = rng.below(3) == 0;
      if (rng.below(4) != 0) agv.restrictions.closed_arcs = shared;
      for (int k = static_cast<int>(rng.below(3)); k > 0; --k)
        agv.restrictions.closed_arcs.push_back(
            {static_cast<int>(rng.below(plant.num_arcs())), rng.below(2) ? plant.num_nodes() : 2});
    }
    CandidateOptions options;
    const std::string with_rows = build_problem(plant, table, fleet, options).to_json().dump();
    options.closure_rows = false;
    EXPECT_EQ(build_problem(plant, table, fleet, options).to_json().dump(), with_rows) << "seed " << seed;
  }
}
