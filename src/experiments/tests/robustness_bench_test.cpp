#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "experiments/benchmarks.hpp"

using namespace agvroute;

TEST(RobustnessBench, CoversEveryFamilyWithThirtyGeneratedPlantsAndTheRepoPlants) {
  const auto plants = experiments::robustness_plants(3, false);
  int generated = 0, repo = 0;
  for (const auto& p : plants) {
    generated += p.family != "repo";
    repo += p.family == "repo";
    EXPECT_FALSE(p.fleets.empty()) << p.name;
    for (int agvs : p.fleets) EXPECT_LT(agvs, p.plant.num_nodes()) << p.name;
  }
  EXPECT_GE(generated, 30);
  EXPECT_EQ(repo, 3);
}

TEST(RobustnessBench, PrintsARowPerSolverAgainstPibt) {
  experiments::RobustnessBenchConfig config;
  config.plants = experiments::robustness_plants(1, true);
  config.plants.resize(2);
  config.solvers = {"greedy"};
  config.simulation.iterations = 5;
  std::FILE* out = std::tmpfile();
  experiments::run_robustness_bench(config, out);
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  EXPECT_NE(text.find("| greedy | 2 |"), std::string::npos) << text;
  EXPECT_EQ(text.find("| pibt |"), std::string::npos) << text;  // the reference runs, but was not asked for
}
