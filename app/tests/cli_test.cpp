// The command line as a user meets it: exit codes, one-line errors, nothing half-written.
#include <gtest/gtest.h>

#include "testing/scratch_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct CommandRun {
  int exit_code;
  std::string out, err;
};

using agvroute::testkit::slurp;

class Cli : public agvroute::testkit::ScratchDirTest {
 protected:
  CommandRun run(const std::string& args) {
    const std::string command = std::string(AGVROUTE_BINARY) + " " + args + " > " + (dir_ / "stdout").string() +
                                " 2> " + (dir_ / "stderr").string();
    const int status = std::system(command.c_str());
    return {WEXITSTATUS(status), slurp(dir_ / "stdout"), slurp(dir_ / "stderr")};
  }
  // Exit code 2, exactly one line on stderr that contains `expected`, and no output folder.
  void expect_input_error(const std::string& args, const std::string& expected) {
    const CommandRun r = run(args + " --out " + (dir_ / "out").string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << "wanted: " << expected << "\ngot: " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << "an output was written despite the error";
  }
};

const char* kGoodPlant = R"({"nodes": [{"id": 0, "x": 0, "y": 0, "station": true}, {"id": 1, "x": 1, "y": 0},
  {"id": 2, "x": 1, "y": 1, "station": true}, {"id": 3, "x": 0, "y": 1}],
  "edges": [{"from": 0, "to": 1}, {"from": 1, "to": 2}, {"from": 2, "to": 3}, {"from": 3, "to": 0}]})";

}  // namespace

TEST_F(Cli, DefaultSimulationWritesSummaryTraceAndPlant) {
  const CommandRun r = run("simulate --iterations 20 --agvs 5 --out " + (dir_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << "no progress bar when stderr is not a terminal: " << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir_ / "out" / "summary.json"));
  for (const char* key : {"solver", "agvs", "iterations", "horizon", "seed", "completed_tasks", "working_rate",
                          "collisions", "fallbacks", "max_stall_periods", "solve_ms"})
    EXPECT_TRUE(summary.contains(key)) << key;
  for (const char* key : {"mean", "p50", "p99", "max"}) EXPECT_TRUE(summary["solve_ms"].contains(key)) << key;
  const auto trace = nlohmann::json::parse(slurp(dir_ / "out" / "trace.json"));
  EXPECT_EQ(trace["format"], "agvroute-trace/1");
  EXPECT_EQ(trace["positions"].size(), 20u * summary["horizon"].get<unsigned>() + 1);
  EXPECT_TRUE(fs::exists(dir_ / "out" / "plant.json"));
}

TEST_F(Cli, DumpedProblemsSolveAgainWithTheSameOptimum) {
  const auto dump = dir_ / "problems";
  ASSERT_EQ(run("simulate --iterations 3 --solver exact --dump-problems " + dump.string()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dump / "000002.json"));
  ASSERT_TRUE(fs::exists(dump / "000002.lp"));
  const CommandRun exact = run("solve " + (dump / "000002.json").string() + " --solver exact");
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  const auto result = nlohmann::json::parse(exact.out);
  EXPECT_TRUE(result["feasible"].get<bool>());
  EXPECT_DOUBLE_EQ(result["objective"].get<double>(), result["energy"].get<double>());
  const CommandRun greedy = run("solve " + (dump / "000002.json").string() + " --solver greedy");
  EXPECT_LE(result["objective"].get<double>(), nlohmann::json::parse(greedy.out)["objective"].get<double>());
}

TEST_F(Cli, MalformedJsonNamesFileLineAndColumn) {
  const auto plant = write("plant.json", "{\"nodes\": [\n  {\"id\": 0,, }\n]}");
  expect_input_error("simulate --plant " + plant.string(), plant.string() + ": malformed JSON at line 2");
}

TEST_F(Cli, UnknownNodeIdInAnEdge) {
  auto doc = nlohmann::json::parse(kGoodPlant);
  doc["edges"][2]["to"] = 42;
  const auto plant = write("plant.json", doc.dump());
  expect_input_error("simulate --plant " + plant.string(), "edges[2]: unknown node id 42");
}

TEST_F(Cli, DuplicateNodeId) {
  auto doc = nlohmann::json::parse(kGoodPlant);
  doc["nodes"][3]["id"] = 1;
  const auto plant = write("plant.json", doc.dump());
  expect_input_error("simulate --plant " + plant.string(), "nodes[3]: duplicate node id 1");
}

TEST_F(Cli, NonPositiveAndFractionalLengths) {
  auto doc = nlohmann::json::parse(kGoodPlant);
  doc["edges"][0]["length"] = -1;
  expect_input_error("simulate --plant " + write("a.json", doc.dump()).string(), "edges[0]: \"length\" must be a positive");
  doc["edges"][0]["length"] = 2.5;
  expect_input_error("simulate --plant " + write("b.json", doc.dump()).string(),
                     "edges[0]: \"length\" must be a whole number, got 2.5");
}

TEST_F(Cli, UnreachableStation) {
  auto doc = nlohmann::json::parse(kGoodPlant);
  doc["edges"].erase(3);  // 3 -> 0 gone: nothing reaches station 0 from 1, 2 or 3
  expect_input_error("simulate --plant " + write("plant.json", doc.dump()).string(),
                     "station 0 cannot be reached from it");
}

TEST_F(Cli, MoreAgvsThanNodes) {
  expect_input_error("simulate --agvs 5 --plant " + write("plant.json", kGoodPlant).string(),
                     "--agvs: 5 AGVs do not fit on a plant of 4 nodes");
}

TEST_F(Cli, TasksNamingNonStationOrUnknownNodes) {
  const auto plant = write("plant.json", kGoodPlant).string();
  expect_input_error("simulate --agvs 2 --plant " + plant + " --tasks " +
                         write("t1.json", R"({"tasks": [{"pickup": 0, "dropoff": 2}, {"pickup": 1, "dropoff": 2}]})").string(),
                     "t1.json: tasks[1]: node 1 is not a station");
  expect_input_error("simulate --agvs 2 --plant " + plant + " --tasks " +
                         write("t2.json", R"({"tasks": [{"pickup": 0, "dropoff": 9}]})").string(),
                     "t2.json: tasks[0]: unknown node id 9");
}

TEST_F(Cli, HorizonOrCandidatesBelowOne) {
  expect_input_error("simulate --horizon 0", "--horizon: must be a whole number from 1 to 100, got 0");
  expect_input_error("simulate --candidates 0", "--candidates: must be a whole number from 1 to 100, got 0");
}

TEST_F(Cli, UnknownSolverAndBadFlags) {
  expect_input_error("simulate --solver magic", "unknown solver \"magic\"");
  expect_input_error("simulate --agvs many", "--agvs");
  const CommandRun r = run("simulate --no-such-flag");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Cli, BadInstanceFileForSolve) {
  const CommandRun r = run("solve " + write("bad.json", R"({"format": "agvroute-problem/1", "horizon": 2})").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.json: \"agvs\" must be an array"), std::string::npos) << r.err;
}
