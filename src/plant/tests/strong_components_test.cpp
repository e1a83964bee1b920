#include "plant/strong_components.hpp"

#include <gtest/gtest.h>

#include "util/rng.hpp"

namespace agvroute {
namespace {

// Mutual reachability by brute force: v and w share a component iff each reaches the other.
std::vector<std::vector<bool>> reachability(const std::vector<std::vector<int>>& out) {
  const int n = static_cast<int>(out.size());
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (int s = 0; s < n; ++s) {
    std::vector<int> todo{s};
    reach[s][s] = true;
    while (!todo.empty()) {
      const int v = todo.back();
      todo.pop_back();
      for (int w : out[v])
        if (!reach[s][w]) reach[s][w] = true, todo.push_back(w);
    }
  }
  return reach;
}

TEST(StrongComponents, TwoCyclesJoinedOneWayAndALoneNode) {
  // 0 <-> 1 -> 2 <-> 3, node 4 alone
  const std::vector<std::vector<int>> out = {{1}, {0, 2}, {3}, {2}, {}};
  const StrongComponents c = strong_components(out);
  EXPECT_EQ(c.count, 3);
  EXPECT_EQ(c.of[0], c.of[1]);
  EXPECT_EQ(c.of[2], c.of[3]);
  EXPECT_NE(c.of[0], c.of[2]);
  EXPECT_NE(c.of[4], c.of[0]);
  EXPECT_NE(c.of[4], c.of[2]);
  // {2, 3} is reached from {0, 1}, so Tarjan closes it first.
  EXPECT_LT(c.of[2], c.of[0]);
}

TEST(StrongComponents, MatchesMutualReachabilityOnRandomGraphs) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(12));
    std::vector<std::vector<int>> out(n);
    const int arcs = static_cast<int>(rng.below(3 * n));
    for (int a = 0; a < arcs; ++a) out[rng.below(n)].push_back(static_cast<int>(rng.below(n)));
    const StrongComponents c = strong_components(out);
    const auto reach = reachability(out);
    for (int v = 0; v < n; ++v) {
      ASSERT_GE(c.of[v], 0);
      ASSERT_LT(c.of[v], c.count);
      for (int w = 0; w < n; ++w) ASSERT_EQ(c.of[v] == c.of[w], reach[v][w] && reach[w][v]) << trial;
    }
  }
}

TEST(StrongComponents, ALongPathDoesNotOverflowTheStack) {
  const int n = 1'000'000;
  std::vector<std::vector<int>> out(n);
  for (int v = 0; v + 1 < n; ++v) out[v].push_back(v + 1);
  out[n - 1].push_back(0);
  EXPECT_EQ(strong_components(out).count, 1);
}

}  // namespace
}  // namespace agvroute
