// The per-step interlock (control/interlock.hpp): whatever the plan and the faults, what it lets
// through is collision-free; it stops only what it must.
#include <gtest/gtest.h>

#include "control/checker.hpp"
#include "control/interlock.hpp"
#include "testing/small_plants.hpp"
#include "util/rng.hpp"

namespace agvroute {
namespace {

InterlockResult run(const Plant& plant, std::vector<int> before, std::vector<int> wanted, std::vector<bool> may_move,
                    const std::vector<bool>* node_blocked = nullptr) {
  for (int& v : before) v = plant.index_of(v);
  for (int& v : wanted) v = plant.index_of(v);
  InterlockResult r = interlock(plant, {&before, &wanted, &may_move, node_blocked, nullptr});
  for (int& v : r.after) v = plant.node(v).id;
  return r;
}

// A one-way ring 0 -> 1 -> 2 -> 3 -> 0.
Plant ring() {
  nlohmann::json doc = {{"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int i = 0; i < 4; ++i) doc["nodes"].push_back({{"id", i}, {"x", i % 2}, {"y", i / 2}, {"station", true}});
  for (int i = 0; i < 4; ++i) doc["edges"].push_back({{"from", i}, {"to", (i + 1) % 4}});
  return Plant::from_json(doc, "ring");
}

TEST(Interlock, AFollowerStopsWhenTheOneAheadIsDelayed) {
  const Plant plant = testkit::corridor_with_pocket();
  // 1 follows 2 along the corridor; 2 is delayed: 1 must not run into it.
  const auto r = run(plant, {1, 2}, {2, 3}, {true, false});
  EXPECT_EQ(r.after, (std::vector<int>{1, 2}));
  EXPECT_TRUE(r.held[0]);
  EXPECT_FALSE(r.held[1]);  // a delayed AGV is not held by the interlock
  // Without the delay both go.
  EXPECT_EQ(run(plant, {1, 2}, {2, 3}, {true, true}).after, (std::vector<int>{2, 3}));
}

TEST(Interlock, ARotationStopsWholeWhenOneOfItIsDelayed) {
  const Plant plant = ring();
  EXPECT_EQ(run(plant, {0, 1, 2, 3}, {1, 2, 3, 0}, {true, true, true, true}).after, (std::vector<int>{1, 2, 3, 0}));
  const auto r = run(plant, {0, 1, 2, 3}, {1, 2, 3, 0}, {true, true, false, true});
  EXPECT_EQ(r.after, (std::vector<int>{0, 1, 2, 3}));
}

TEST(Interlock, TwoIntoOneNodeSwapsAndBlockedNodesAreRefused) {
  const Plant plant = testkit::corridor_with_pocket();
  // Both into 4 (stale plans): neither goes.
  EXPECT_EQ(run(plant, {3, 5}, {4, 4}, {true, true}).after, (std::vector<int>{3, 5}));
  // A head-on swap on the two-way corridor: neither goes.
  EXPECT_EQ(run(plant, {3, 4}, {4, 3}, {true, true}).after, (std::vector<int>{3, 4}));
  // A move along no arc (a plan made from an old position): held.
  EXPECT_TRUE(run(plant, {3}, {6}, {true}).held[0]);
  // A blocked node is not entered.
  std::vector<bool> blocked(plant.num_nodes(), false);
  blocked[plant.index_of(4)] = true;
  EXPECT_EQ(run(plant, {3, 6}, {4, 7}, {true, true}, &blocked).after, (std::vector<int>{3, 7}));
}

// Random plans, random faults: the result never breaks the step checker's rules.
TEST(Interlock, NothingItLetsThroughCollides) {
  const Plant plant = testkit::corridor_with_pocket();
  Rng rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(5));
    std::vector<int> nodes(plant.num_nodes());
    for (int v = 0; v < plant.num_nodes(); ++v) nodes[v] = v;
    for (int k = 0; k < n; ++k) std::swap(nodes[k], nodes[k + rng.below(nodes.size() - k)]);
    std::vector<int> before(nodes.begin(), nodes.begin() + n), wanted(n);
    std::vector<bool> may_move(n);
    for (int i = 0; i < n; ++i) {
      const auto& arcs = plant.out_arcs(before[i]);
      wanted[i] = rng.below(4) == 0 ? before[i] : plant.arc(arcs[rng.below(arcs.size())]).to;
      if (rng.below(10) == 0) wanted[i] = static_cast<int>(rng.below(plant.num_nodes()));  // off the roads
      may_move[i] = rng.below(5) != 0;
    }
    const InterlockResult r = interlock(plant, {&before, &wanted, &may_move, nullptr, nullptr});
    ASSERT_EQ(count_step_violations(plant, before, r.after), 0) << "trial " << trial;
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(r.after[i] == before[i] || r.after[i] == wanted[i]);
      if (!may_move[i]) {
        ASSERT_EQ(r.after[i], before[i]);
      }
    }
  }
}

}  // namespace
}  // namespace agvroute
