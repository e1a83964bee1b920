#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <map>
#include <sstream>
#include <vector>

#include "experiments/benchmarks.hpp"
#include "testing/scratch_dir.hpp"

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

// `bench robustness --families random,repo`: those plants only, every seed of every size.
TEST(RobustnessBench, FamiliesSelectThePlants) {
  const auto plants = experiments::robustness_plants(3, false, {"random", "repo"});
  std::map<std::string, int> per_family;
  for (const auto& p : plants) ++per_family[p.family];
  EXPECT_EQ(per_family.size(), 2u);
  EXPECT_EQ(per_family["random"], 6);  // 2 sizes x 3 seeds
  EXPECT_EQ(per_family["repo"], 3);
  EXPECT_EQ(experiments::robustness_plants(3, false, {"kiva"}).size(), 6u);
}

namespace {

// Greedy against PIBT on the first two plants of the quick benchmark.
experiments::RobustnessBenchConfig two_plants_greedy(int periods) {
  experiments::RobustnessBenchConfig config;
  config.plants = experiments::robustness_plants(1, true);
  config.plants.resize(2);
  config.solvers = {"greedy"};
  config.simulation.iterations = periods;
  return config;
}

}  // namespace

TEST(RobustnessBench, PrintsARowPerSolverAgainstPibt) {
  experiments::RobustnessBenchConfig config = two_plants_greedy(5);
  std::FILE* out = std::tmpfile();
  experiments::run_robustness_bench(config, out);
  std::rewind(out);
  std::string text;
  for (int c; (c = std::fgetc(out)) != EOF;) text += static_cast<char>(c);
  std::fclose(out);
  EXPECT_NE(text.find("| greedy | 2 |"), std::string::npos) << text;
  EXPECT_EQ(text.find("| pibt |"), std::string::npos) << text;  // the reference runs, but was not asked for
}

// The runs file gives every run's steps per shortest step (lifelong_stats' detour) beside
// PIBT's on the same plant, fleet and tasks: whether a run below PIBT lost by its routing or by
// the tasks it happened to get. No route is shorter than the shortest way: every figure >= 1.
class RobustnessBenchRuns : public testkit::ScratchDirTest {
 protected:
  // Runs the benchmark with a runs file; the file's lines, its header first.
  std::vector<std::string> runs_file(experiments::RobustnessBenchConfig config) {
    config.runs_csv = (dir_ / "runs.csv").string();
    std::FILE* out = std::tmpfile();
    experiments::run_robustness_bench(config, out);
    std::fclose(out);
    std::istringstream csv(testkit::slurp(config.runs_csv));
    std::vector<std::string> lines;
    for (std::string line; std::getline(csv, line);) lines.push_back(line);
    return lines;
  }
};

TEST_F(RobustnessBenchRuns, TheRunsFileGivesStepsPerShortestStepBesidePibts) {
  const std::vector<std::string> lines = runs_file(two_plants_greedy(40));
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find(",steps_per_shortest,pibt_steps_per_shortest,max_no_progress_periods"), std::string::npos)
      << lines.front();
  std::map<std::string, double> pibt;  // plant -> PIBT's own figure
  std::vector<std::pair<std::string, double>> greedy_pibt;
  int rows = 0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    std::vector<std::string> cells;
    for (std::stringstream s(line); std::getline(s, cells.emplace_back(), ',');) {}
    cells.pop_back();
    ASSERT_EQ(cells.size(), 16u) << line;
    const double own = std::stod(cells[13]), reference = std::stod(cells[14]);
    EXPECT_GE(std::stoi(cells[15]), 0) << line;  // the longest an AGV got no closer to its goal
    EXPECT_GE(own, 1.0) << line;
    EXPECT_GE(reference, 1.0) << line;
    if (cells[3] == "pibt") {
      EXPECT_EQ(own, reference) << line;
      pibt[cells[0]] = own;
    } else {
      greedy_pibt.emplace_back(cells[0], reference);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  for (const auto& [plant, reference] : greedy_pibt) EXPECT_EQ(pibt.at(plant), reference) << plant;
}

// kiva's seeds give the same layout (its sizes fix it), so each of its seeds draws its own
// tasks and start nodes (RobustnessPlant::task_stream): three seeds are three runs, not one
// repeated. The first seed keeps the benchmark's task seed; the seeded families all do.
TEST_F(RobustnessBenchRuns, EachKivaSeedIsARunOfItsOwn) {
  for (const auto& p : experiments::robustness_plants(3, false, {"grid", "fishbone"})) EXPECT_EQ(p.task_stream, 0u) << p.name;
  experiments::RobustnessBenchConfig config;
  for (const auto& p : experiments::robustness_plants(3, false, {"kiva"}))
    if (p.name.rfind("kiva-1x2-", 0) == 0) config.plants.push_back(p);
  ASSERT_EQ(config.plants.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(config.plants[k].task_stream, k) << config.plants[k].name;
  for (auto& p : config.plants) p.fleets = {p.fleets.front()};
  config.solvers = {"greedy"};
  config.simulation.iterations = 30;
  std::map<std::string, std::string> greedy;  // plant -> the rest of its greedy row
  for (const std::string& line : runs_file(config)) {
    const std::size_t at = line.find(",greedy,");
    if (at != std::string::npos) greedy[line.substr(0, line.find(','))] = line.substr(at);
  }
  ASSERT_EQ(greedy.size(), 3u);
  EXPECT_NE(greedy["kiva-1x2-s1"], greedy["kiva-1x2-s2"]);
  EXPECT_NE(greedy["kiva-1x2-s2"], greedy["kiva-1x2-s3"]);
  EXPECT_NE(greedy["kiva-1x2-s1"], greedy["kiva-1x2-s3"]);
}
