// The command line of the io layer: agvroute export, agvroute plant convert, and bad task
// files given to agvroute simulate.
#include <algorithm>

#include <gtest/gtest.h>

#include "io/milp_formats.hpp"
#include "io/qubo_formats.hpp"
#include "routing/qubo.hpp"
#include "io/tests/io_test_support.hpp"

using namespace agvroute;
using namespace agvroute::io_test;

namespace {

int line_count(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST(IoCli, ExportWritesEachFormatToAFileOrStandardOutput) {
  TempDir dir("export");
  const RoutingProblem problem = dumped_default_plant_problems().front();
  write_text_file_atomically(dir / "p.json", problem.to_json().dump());
  for (const char* format : {"coo", "bqm-json", "qbsolv", "ising-json", "lp", "mps", "dwave-params"}) {
    SCOPED_TRACE(format);
    const std::string out = (dir / (std::string("p.") + format)).string();
    const CliResult to_file = run_cli(fmt::format("export '{}' --format {} --out '{}'", (dir / "p.json").string(), format, out), dir);
    ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
    const CliResult to_stdout = run_cli(fmt::format("export '{}' --format {}", (dir / "p.json").string(), format), dir);
    ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
    EXPECT_EQ(read_text_file(out), to_stdout.out);
  }
  // What the command wrote is the model of the instance.
  const Qubo qubo = build_qubo(problem);
  EXPECT_EQ(read_coo(read_text_file(dir / "p.coo"), "p.coo").linear, qubo.linear);
  const LabelledQubo bqm = read_bqm_json(read_json_file(dir / "p.bqm-json"), "p.bqm-json");
  EXPECT_EQ(bqm.labels, variable_labels(problem));
  EXPECT_EQ(read_mps(read_text_file(dir / "p.mps"), "p.mps").rows.size(), milp_model(problem).rows.size());
}

TEST(IoCli, ExportRejectsBadFlagsWithExitCode2) {
  TempDir dir("export-bad");
  write_text_file_atomically(dir / "p.json", small_instance().to_json().dump());
  const std::string instance = (dir / "p.json").string();
  const CliResult bad_format = run_cli(fmt::format("export '{}' --format xlsx", instance), dir);
  EXPECT_EQ(bad_format.exit_code, 2);
  const CliResult bad_r = run_cli(
      fmt::format("export '{}' --format dwave-params --reversal-distance 1.5 --out '{}'", instance, (dir / "d.json").string()), dir);
  EXPECT_EQ(bad_r.exit_code, 2);
  EXPECT_EQ(line_count(bad_r.err), 1);
  EXPECT_NE(bad_r.err.find("--reversal-distance"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "d.json"));
}

TEST(IoCli, PlantConvertImportsAndExportsGridMaps) {
  TempDir dir("convert");
  const std::string json_out = (dir / "w.json").string();
  const CliResult imported = run_cli(fmt::format("plant convert '{}' --out '{}'", source_path("plants/samples/warehouse.map"), json_out), dir);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_NE(imported.err.find("67 nodes (9 stations)"), std::string::npos) << imported.err;
  const Plant plant = Plant::load(json_out);
  EXPECT_EQ(plant.num_nodes(), 67);

  const std::string grid_out = (dir / "w.grid").string();
  const CliResult exported = run_cli(fmt::format("plant convert '{}' --to rhcr-grid --out '{}'", json_out, grid_out), dir);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const CliResult again = run_cli(fmt::format("plant convert '{}'", grid_out), dir);  // format from the name
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(Plant::from_json(nlohmann::json::parse(again.out), "again").num_arcs(), plant.num_arcs());
}

TEST(IoCli, PlantConvertGivesOneErrorLineAndWritesNothing) {
  TempDir dir("convert-bad");
  write_text_file_atomically(dir / "bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.?.\n");
  write_text_file_atomically(dir / "bad.xml", "<model>\n<point name=\"A\"\n</model>\n");
  write_text_file_atomically(dir / "bad.grid", "Grid size (x, y)\n1,1\nheader\n0,Travel,None,0,0\n");
  for (const char* file : {"bad.map", "bad.xml", "bad.grid"}) {
    SCOPED_TRACE(file);
    const std::string in = (dir / file).string(), out = (dir / "out.json").string();
    const CliResult result = run_cli(fmt::format("plant convert '{}' --out '{}'", in, out), dir);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find(in + ": line "), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const CliResult default_plant = run_cli("plant default", dir);
  write_text_file_atomically(dir / "default.json", default_plant.out);
  const CliResult off_grid = run_cli(fmt::format("plant convert '{}' --to movingai --out '{}'",
                                                 (dir / "default.json").string(), (dir / "d.map").string()), dir);
  EXPECT_EQ(off_grid.exit_code, 2);
  EXPECT_NE(off_grid.err.find("not on an integer grid"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "d.map"));
}

TEST(IoCli, BadTaskFilesGetExitCode2AndOneLineNamingFileAndItem) {
  TempDir dir("tasks");
  // Default plant: 26 and 29 are stations, 0 is a crossing, 9999 is no node.
  const std::pair<const char*, const char*> cases[] = {
      {R"({"tasks": [{"pickup": 26, "dropoff": 29}, {"pickup": 0, "dropoff": 29}]})", "tasks[1]: node 0 is not a station"},
      {R"({"tasks": [{"pickup": 9999, "dropoff": 29}]})", "tasks[0]: unknown node id 9999"},
      {R"({"tasks": [{"pickup": 26, "dropoff": 26}]})", "tasks[0]: pick-up and drop-off are the same station"},
      {R"({"tasks": [{"pickup": true, "dropoff": 29}]})", "tasks[0]: \"pickup\" must be a node id"},
      {R"({"tasks": [{"pickup": "W", "dropoff": 29}]})", "tasks[0]: unknown node id \"W\""},
      {R"({"tasks": [{"pickup": 26, "dropoff": 29},)", "malformed JSON at line 1"},
      {R"({"jobs": []})", "missing \"tasks\""},
  };
  int k = 0;
  for (const auto& [content, expected] : cases) {
    SCOPED_TRACE(content);
    const fs::path file = dir / fmt::format("tasks{}.json", k++);
    write_text_file_atomically(file, content);
    const CliResult result =
        run_cli(fmt::format("simulate --tasks '{}' --agvs 2 --iterations 2 --out '{}'", file.string(), (dir / "run").string()), dir);
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_EQ(line_count(result.err), 1) << result.err;
    EXPECT_NE(result.err.find(file.string() + ": " + expected), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(dir / "run"));
  }
  // A good task file runs.
  write_text_file_atomically(dir / "good.json", R"([{"pickup": 26, "dropoff": 29, "id": 7}])");
  EXPECT_EQ(run_cli(fmt::format("simulate --tasks '{}' --agvs 2 --iterations 2", (dir / "good.json").string()), dir).exit_code, 0);
}
