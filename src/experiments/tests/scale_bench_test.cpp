#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "experiments/scale_bench.hpp"
#include "testing/small_plants.hpp"

using namespace agvroute;
using namespace agvroute::experiments;

TEST(ScaleBench, SplitsThePeriodAndComparesWithTheBaseline) {
  const Plant plant = testkit::generated("kiva", 2, 3);
  ScaleBenchConfig config;
  config.solvers = {"greedy", "pibt"};
  config.fleets = {8, 16};
  config.periods = 2;
  config.baseline = {{"nodes", plant.num_nodes()}, {"rows", {{{"solver", "greedy"}, {"agvs", 8}, {"period_ms", 1e6}}}}};
  std::FILE* out = std::tmpfile();
  const std::vector<ScaleRow> rows = run_scale_bench(plant, config, out);
  std::fclose(out);
  ASSERT_EQ(rows.size(), 4u);
  for (const ScaleRow& row : rows) {
    ASSERT_TRUE(row.ran) << row.note;
    EXPECT_GE(row.candidates_ms, 0);
    EXPECT_GE(row.solve_ms, 0);
    EXPECT_GE(row.simulate_ms, 0);
    EXPECT_GE(row.period_ms + 1e-9, row.candidates_ms + row.solve_ms);
    EXPECT_GT(row.peak_mb, 1);  // the child's own resident memory
  }
  EXPECT_EQ(rows[0].baseline_ms, 1e6);
  EXPECT_EQ(rows[1].baseline_ms, 0);  // no stored number for 16 AGVs
  EXPECT_LT(rows[2].candidates_ms, rows[0].candidates_ms + 1);  // pibt builds no candidate routes
}

TEST(ScaleBench, SkipsRunsOverTheBudgetAndSaysSo) {
  const Plant plant = testkit::generated("kiva", 2, 3);
  ScaleBenchConfig config;
  config.solvers = {"greedy"};
  config.fleets = {4, 40, plant.num_nodes()};
  config.periods = 1;
  config.budget_s = 1e-9;  // anything after the first run is over it
  std::FILE* out = std::tmpfile();
  const std::vector<ScaleRow> rows = run_scale_bench(plant, config, out);
  std::fclose(out);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].ran);
  EXPECT_FALSE(rows[1].ran);
  EXPECT_NE(rows[1].note.find("budget"), std::string::npos);
  EXPECT_FALSE(rows[2].ran);
}

TEST(ScaleBench, ShowsWhetherExactProvedEveryPeriodOptimal) {
  // exact's rows say how many periods it did not prove optimal (0 here, well inside its limit);
  // the other solvers prove nothing and show "-".
  const Plant plant = testkit::generated("kiva", 2, 3);
  ScaleBenchConfig config;
  config.solvers = {"exact", "greedy"};
  config.fleets = {24};
  config.periods = 3;
  std::FILE* out = std::tmpfile();
  const std::vector<ScaleRow> rows = run_scale_bench(plant, config, out);
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text.push_back(static_cast<char>(c));
  std::fclose(out);
  ASSERT_TRUE(rows[0].ran && rows[1].ran) << rows[0].note << rows[1].note;
  EXPECT_EQ(rows[0].limit_hits, 0);
  EXPECT_EQ(rows[0].worst_gap, 0);
  EXPECT_NE(text.find("periods not proven optimal"), std::string::npos) << text;
  EXPECT_NE(text.find(" | 0 | -"), std::string::npos) << text;  // exact: 0, no baseline
  EXPECT_NE(text.find(" | - | -"), std::string::npos) << text;  // greedy
}
