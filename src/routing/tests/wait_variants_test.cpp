// Timed routes (routing/wait_variants.hpp): every timing of a route's arcs with waits before its
// last arc, against enumeration; and what they give the period's problem: a crossing that
// prefixes alone can only settle by one AGV standing out the period.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "routing/candidates.hpp"
#include "routing/wait_variants.hpp"
#include "testing/random_instances.hpp"
#include "testing/small_plants.hpp"

namespace agvroute {
namespace {

// Every move/wait string of at most `horizon` steps ending in a move, its moves within the
// path, 1..max_waits waits, none where `may_wait` says no.
std::set<std::vector<int>> enumerate(const std::vector<int>& path, int horizon, int max_waits,
                                     const std::function<bool(int)>& may_wait) {
  std::set<std::vector<int>> all;
  for (int steps = 1; steps <= horizon; ++steps)
    for (int bits = 0; bits < (1 << steps); ++bits) {
      if (!(bits >> (steps - 1) & 1)) continue;  // the last step moves
      std::vector<int> seq{path.front()};
      std::size_t at = 0;
      int waits = 0;
      bool ok = true;
      for (int s = 0; s < steps && ok; ++s) {
        if (bits >> s & 1) {
          ok = at + 1 < path.size();
          if (ok) seq.push_back(path[++at]);
        } else {
          ++waits;
          ok = may_wait(path[at]);
          seq.push_back(path[at]);
        }
      }
      if (ok && waits >= 1 && waits <= max_waits) all.insert(seq);
    }
  return all;
}

TEST(WaitVariants, EveryTimingOfTheArcsWithWaitsBeforeTheLastOne) {
  const std::vector<int> path{7, 3, 9, 4, 8};
  for (int horizon = 1; horizon <= 6; ++horizon)
    for (int max_waits = 0; max_waits <= 3; ++max_waits)
      for (int forbidden : {-1, 3, 7}) {
        auto may_wait = [&](int v) { return v != forbidden; };
        const auto got = wait_variants(path, horizon, max_waits, may_wait);
        const std::set<std::vector<int>> unique(got.begin(), got.end());
        EXPECT_EQ(unique.size(), got.size()) << "repeats";
        EXPECT_EQ(unique, enumerate(path, horizon, max_waits, may_wait))
            << "horizon " << horizon << ", waits " << max_waits << ", no wait at " << forbidden;
        // Fewest waits first.
        auto waits = [](const std::vector<int>& s) {
          int w = 0;
          for (std::size_t i = 1; i < s.size(); ++i) w += s[i] == s[i - 1];
          return w;
        };
        EXPECT_TRUE(std::is_sorted(got.begin(), got.end(),
                                   [&](const auto& a, const auto& b) { return waits(a) < waits(b); }));
      }
  EXPECT_TRUE(wait_variants({5}, 3, 2, [](int) { return true; }).empty());
}

TEST(WaitVariants, CappedOnLongHorizons) {
  std::vector<int> path;
  for (int v = 0; v <= 60; ++v) path.push_back(v);
  EXPECT_EQ(wait_variants(path, 60, 3, [](int) { return true; }).size(), static_cast<std::size_t>(kMaxWaitVariants));
}

// Two one-way roads crossing at junction 12: A at 11 heading east to 14, B at 21 heading south to
// 24. With prefixes only one of them stands the period out (total d* 3); with timed routes B
// waits a step while A crosses, then follows it over (total d* 1, plus the wait's tie-break).
TEST(WaitVariants, ACrossingIsSharedInsteadOfStoodOut) {
  nlohmann::json doc = {{"name", "cross"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  auto node = [&](int id, int x, int y) { doc["nodes"].push_back({{"id", id}, {"x", x}, {"y", y}, {"station", id == 14 || id == 24 || id == 10 || id == 20}}); };
  for (int i = 0; i < 5; ++i) node(10 + i, i, 2);  // 12 is (2, 2)
  for (int i : {0, 1, 3, 4}) node(20 + i, 2, 4 - i);
  auto edge = [&](int a, int b) { doc["edges"].push_back({{"from", a}, {"to", b}}); };
  for (int i = 0; i < 4; ++i) edge(10 + i, 11 + i);
  edge(20, 21); edge(21, 12); edge(12, 23); edge(23, 24);
  edge(14, 24); edge(24, 20); edge(14, 10);  // ways back, so the plant is strongly connected
  const Plant plant = Plant::from_json(doc, "cross");
  const DistanceTable distances(plant);
  std::vector<AgvPlanState> fleet(2);
  fleet[0].node = plant.index_of(11);
  fleet[0].goal = plant.index_of(14);
  fleet[1].node = plant.index_of(21);
  fleet[1].goal = plant.index_of(24);
  fleet[0].after_goal = fleet[1].after_goal = 0;
  auto best = [&](int max_waits) {
    CandidateOptions options;
    options.max_waits = max_waits;
    options.onward_past_pickup = options.onward_past_dropoff = false;
    const RoutingProblem problem = build_problem(plant, distances, fleet, options);
    double lowest = 1e18;
    Assignment a(2);
    for (a[0] = 0; a[0] < problem.group_size(0); ++a[0])
      for (a[1] = 0; a[1] < problem.group_size(1); ++a[1])
        if (is_feasible(problem, a)) lowest = std::min(lowest, objective(problem, a));
    return lowest;
  };
  EXPECT_DOUBLE_EQ(best(0), 3);
  EXPECT_NEAR(best(1), 1, 0.01);
}

}  // namespace
}  // namespace agvroute

namespace agvroute {
namespace {

bool contains(const std::vector<int>& values, int value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

// On random plants with closures, no-stop nodes and give-way paths, both route searches: timed
// routes keep every restriction (no closed arc, never waiting on or ending on a no-stop node),
// each is one of the plain problem's routes with waits put in, the plain routes are all still
// there, in the same order and first, and the problem is the same on 1 and 2 threads.
// (Dropping the no-stop check on a timed route's end fails this test: checked.)
TEST(WaitVariants, TimedRoutesKeepTheRestrictionsOnRandomPlants) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (RouteSearch search : {RouteSearch::full, RouteSearch::windowed}) {
      const Plant plant = testkit::random_roads(seed + 70, seed % 2 ? 0.3 : 0.0);
      const DistanceTable table(plant);
      const std::vector<AgvPlanState> fleet = testkit::random_restricted_fleet(plant, seed, 120, false, 3, 0.5);
      CandidateOptions plain_options;
      plain_options.route_search = search;
      plain_options.max_waits = 0;
      CandidateOptions options = plain_options;
      options.max_waits = 2;
      const RoutingProblem plain = build_problem(plant, table, fleet, plain_options);
      const RoutingProblem timed = build_problem(plant, table, fleet, options);
      auto without_waits = [](std::vector<int> nodes) {
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        return nodes;
      };
      int timed_routes = 0;
      for (std::size_t i = 0; i < fleet.size(); ++i) {
        const auto& routes = timed.routes[i];
        const auto& plain_routes = plain.routes[i];
        ASSERT_GE(routes.size(), plain_routes.size());
        for (std::size_t k = 0; k < plain_routes.size(); ++k) EXPECT_EQ(routes[k].nodes, plain_routes[k].nodes);
        const RouteRestrictions& r = fleet[i].restrictions;
        for (const CandidateRoute& route : routes) {
          ASSERT_LE(static_cast<int>(route.nodes.size()), options.horizon + 1);
          EXPECT_EQ(plant.index_of(route.nodes.front()), fleet[i].node);
          bool waits = false;
          for (std::size_t k = 0; k + 1 < route.nodes.size(); ++k) {
            const int from = plant.index_of(route.nodes[k]), to = plant.index_of(route.nodes[k + 1]);
            if (from == to) {
              waits = true;
              EXPECT_FALSE(contains(r.no_stop, from)) << "waits on a no-stop node, agv " << i;
              continue;
            }
            const int arc = plant.arc_between(from, to);
            ASSERT_GE(arc, 0);
            for (const auto& c : r.closed_arcs) EXPECT_NE(arc, c.arc) << "agv " << i;
          }
          if (route.nodes.size() > 1) {
            EXPECT_FALSE(contains(r.no_stop, plant.index_of(route.nodes.back())));
          }
          if (!waits) continue;
          ++timed_routes;
          EXPECT_NE(route.nodes.back(), route.nodes[route.nodes.size() - 2]) << "a timed route ends on a move";
          const std::vector<int> moves = without_waits(route.nodes);
          const bool from_plain = std::any_of(plain_routes.begin(), plain_routes.end(),
                                              [&](const CandidateRoute& p) { return without_waits(p.nodes) == moves; });
          EXPECT_TRUE(from_plain) << "agv " << i;
        }
      }
      EXPECT_GT(timed_routes, 100);
      options.threads = 2;
      EXPECT_EQ(build_problem(plant, table, fleet, options).to_json().dump(), timed.to_json().dump());
    }
}

}  // namespace
}  // namespace agvroute
