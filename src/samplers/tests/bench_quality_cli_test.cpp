// `agvroute bench quality` end to end on a small run: one table row per solver, exact solvers
// at 100 %, bad --submission values refused with exit 2.
#include <gtest/gtest.h>

#include "testing/cli_runner.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

namespace {

using agvroute::testing::CommandResult;
CommandResult run_cli(const std::string& arguments) { return agvroute::testing::run_agvroute(arguments); }

}  // namespace

TEST(BenchQualityCli, PrintsOneRowPerSolver) {
  const CommandResult r = run_cli(
      "bench quality --agvs 8 --iterations 6 --seed 2 --solvers exact,greedy,sqa-reverse --reads 3 --trotter 4 "
      "--postprocess");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::regex periods(R"((\d+) non-trivial periods)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.output, match, periods)) << r.output;
  const std::string n = match[1];
  EXPECT_NE(r.output.find("| exact | time limit 10 s | " + n + " | 100.0 % |"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| greedy | - | " + n + " | "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("| sqa-reverse | 3 reads"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("by components, dominated routes dropped, + one-hot descent"), std::string::npos) << r.output;
}

TEST(BenchQualityCli, BadSubmissionIsAnInputError) {
  const CommandResult r = run_cli("bench quality --submission sideways");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--submission: sideways"), std::string::npos) << r.output;
}

TEST(BenchQualityCli, ReverseRowsCountThePeriodsWhoseStartIsNotOptimal) {
  // sqa-reverse starts from the greedy plan: its "start not optimal" count is the number of
  // periods greedy misses, and its same/ground/other shares there sum to 1.
  const CommandResult r = run_cli(
      "bench quality --agvs 20 --iterations 20 --seed 3 --solvers greedy,sqa-reverse --reads 4 --trotter 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch greedy, reverse;
  ASSERT_TRUE(std::regex_search(r.output, greedy, std::regex(R"(\| greedy \| - \| (\d+) \| ([0-9.]+) % \|)"))) << r.output;
  ASSERT_TRUE(std::regex_search(
      r.output, reverse,
      std::regex(R"(\| sqa-reverse \|[^\n]*\| (\d+) \| ([0-9.]+) % \| ([0-9.]+) / ([0-9.]+) / ([0-9.]+) \|)")))
      << r.output;
  const int periods = std::stoi(greedy[1]);
  const int greedy_hits = static_cast<int>(std::lround(std::stod(greedy[2]) * periods / 100.0));
  EXPECT_EQ(std::stoi(reverse[1]), periods - greedy_hits) << r.output;
  EXPECT_NEAR(std::stod(reverse[3]) + std::stod(reverse[4]) + std::stod(reverse[5]), 1.0, 0.002) << r.output;
}
