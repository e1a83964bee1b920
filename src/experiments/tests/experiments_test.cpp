// The experiments layer: resumable CSV jobs, determinism across thread counts, the smoke
// reproduction end to end (every CSV, figure and a report that matches its CSVs).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <fmt/format.h>

#include "experiments/experiments.hpp"
#include "experiments/resumable_csv.hpp"
#include "util/errors.hpp"

namespace fs = std::filesystem;
using namespace agvroute::experiments;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("agvroute-experiments-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The CSV with every column whose name contains "wall" (measured times) blanked.
std::string without_wall_columns(const fs::path& path) {
  const auto lines = lines_of(slurp(path));
  if (lines.empty()) return "";
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::string item;
    std::istringstream in(line + ",");
    while (std::getline(in, item, ',')) cells.push_back(item);
    return cells;
  };
  const auto header = split(lines[0]);
  std::string out;
  for (const auto& line : lines) {
    auto cells = split(line);
    for (std::size_t k = 0; k < cells.size() && k < header.size(); ++k)
      if (header[k].find("wall") != std::string::npos && &line != &lines[0]) cells[k].assign(1, '*');
    for (const auto& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

void keep_first_lines(const fs::path& path, int lines, const std::string& partial_tail) {
  const auto all = lines_of(slurp(path));
  std::ofstream out(path, std::ios::trunc);
  for (int k = 0; k < lines && k < static_cast<int>(all.size()); ++k) out << all[k] << '\n';
  out << partial_tail;  // a row cut off by a kill: no newline
}

CsvSpec square_spec(const fs::path& dir) { return {dir / "squares.csv", {"x", "square", "wall_s"}, 1}; }

std::vector<CsvRow> square_inputs(int n) {
  std::vector<CsvRow> inputs;
  for (int x = 0; x < n; ++x) inputs.push_back({cell(x)});
  return inputs;
}

}  // namespace

TEST(ExperimentsCsv, ResumesAfterTruncationAndRunsOnlyTheMissingRows) {
  const fs::path dir = fresh_dir("resume");
  std::atomic<int> calls{0};
  auto job = [&](int x, const JobTick& tick) {
    ++calls;
    tick(1);
    return CsvRow{cell(x * x), cell(0.001 * x)};
  };
  run_csv_jobs(square_spec(dir), square_inputs(12), 2, "squares", 1, job);
  const std::string complete = slurp(dir / "squares.csv");
  EXPECT_EQ(calls, 12);
  EXPECT_EQ(lines_of(complete).size(), 13u);

  keep_first_lines(dir / "squares.csv", 1 + 5, "5,2");  // header + 5 rows + half a row
  calls = 0;
  const JobRunStats stats = run_csv_jobs(square_spec(dir), square_inputs(12), 1, "squares", 1, job);
  EXPECT_EQ(stats.already_done, 5);
  EXPECT_EQ(stats.ran, 7);
  EXPECT_EQ(calls, 7);
  EXPECT_EQ(slurp(dir / "squares.csv"), complete);

  calls = 0;  // nothing left to do
  run_csv_jobs(square_spec(dir), square_inputs(12), 2, "squares", 1, job);
  EXPECT_EQ(calls, 0);
  fs::remove_all(dir);
}

TEST(ExperimentsCsv, RowsAreWrittenInJobOrderWhateverTheThreadCount) {
  const fs::path one = fresh_dir("order-1"), two = fresh_dir("order-2");
  // Later jobs finish first: the file must still be in job order.
  auto job = [](int x, const JobTick&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(x % 2 == 0 ? 6 : 0));
    return CsvRow{cell(x * x), "0"};
  };
  run_csv_jobs(square_spec(one), square_inputs(10), 1, "squares", 1, job);
  run_csv_jobs(square_spec(two), square_inputs(10), 2, "squares", 1, job);
  EXPECT_EQ(slurp(one / "squares.csv"), slurp(two / "squares.csv"));
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(ExperimentsCsv, RefusesAFileWrittenWithOtherSettings) {
  const fs::path dir = fresh_dir("mismatch");
  auto job = [](int x, const JobTick&) { return CsvRow{cell(x), "0"}; };
  run_csv_jobs(square_spec(dir), square_inputs(3), 1, "squares", 1, job);
  std::vector<CsvRow> other = square_inputs(3);
  other[1] = {"7"};
  EXPECT_THROW(run_csv_jobs(square_spec(dir), other, 1, "squares", 1, job), agvroute::InputError);
  EXPECT_THROW(run_csv_jobs(square_spec(dir), square_inputs(2), 1, "squares", 1, job), agvroute::InputError);
  CsvSpec renamed = square_spec(dir);
  renamed.columns[1] = "cube";
  try {
    run_csv_jobs(renamed, square_inputs(3), 1, "squares", 1, job);
    FAIL() << "a different header was accepted";
  } catch (const agvroute::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("squares.csv"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ExperimentsCsv, AFailingJobKeepsTheRowsBeforeIt) {
  const fs::path dir = fresh_dir("failure");
  auto job = [](int x, const JobTick&) {
    if (x == 4) throw agvroute::InputError("job 4 failed");
    return CsvRow{cell(x), "0"};
  };
  EXPECT_THROW(run_csv_jobs(square_spec(dir), square_inputs(8), 1, "squares", 1, job), agvroute::InputError);
  EXPECT_EQ(lines_of(slurp(dir / "squares.csv")).size(), 5u);  // header + jobs 0..3
  fs::remove_all(dir);
}

namespace {

TtsConfig tiny_tts() {
  TtsConfig config = tts_config(Scale::smoke);
  config.problems.fleet_sizes = {4};
  config.problems.per_size = 2;
  config.sqa_reads = config.sa_reads = 8;
  return config;
}

}  // namespace

TEST(Experiments, TtsIsTheSameForOneAndTwoThreadsAndResumesToTheSameRows) {
  const fs::path one = fresh_dir("tts-1"), two = fresh_dir("tts-2");
  run_tts(tiny_tts(), {one, 5, 1, "test", "smoke"});
  run_tts(tiny_tts(), {two, 5, 2, "test", "smoke"});
  const std::string reference = without_wall_columns(one / "tts.csv");
  EXPECT_EQ(lines_of(reference).size(), 1u + 2 * tiny_tts().solvers.size());  // 2 problems x the solvers
  EXPECT_EQ(reference, without_wall_columns(two / "tts.csv"));

  keep_first_lines(two / "tts.csv", 1 + 3, "4,1,2");
  run_tts(tiny_tts(), {two, 5, 2, "test", "smoke"});
  EXPECT_EQ(reference, without_wall_columns(two / "tts.csv"));
  EXPECT_EQ(lines_of(slurp(two / "runs.csv")).size(), 3u);  // header + two invocations
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Experiments, CalibrationSharesSumToOneAndDependOnTheSeed) {
  const fs::path a = fresh_dir("cal-a"), b = fresh_dir("cal-b");
  CalibrateConfig config = calibrate_config(Scale::smoke);
  config.problems = 1;
  config.r_values = {0.2, 0.8};
  run_calibrate(config, {a, 1, 2, "test", "smoke"});
  run_calibrate(config, {b, 2, 2, "test", "smoke"});
  const auto rows = lines_of(slurp(a / "calibrate.csv"));
  ASSERT_EQ(rows.size(), 3u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<double> values;
    std::istringstream in(rows[k]);
    for (std::string item; std::getline(in, item, ',');) values.push_back(item.empty() ? 0 : std::stod(item));
    EXPECT_NEAR(values[8] + values[9] + values[10], 1.0, 1e-9) << rows[k];
    EXPECT_GT(values[6], values[5]) << "the chosen problem must be nontrivial: " << rows[k];
  }
  EXPECT_NE(without_wall_columns(a / "calibrate.csv"), without_wall_columns(b / "calibrate.csv"));
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Experiments, PaperSameShareIsTheTextsReading) {
  EXPECT_DOUBLE_EQ(paper_same_share(0.05), 0.9);
  EXPECT_NEAR(paper_same_share(0.45), 0.1, 1e-12);
  EXPECT_NEAR(paper_same_share(0.25), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(paper_same_share(0.75), 0.0);
  for (double r = 0.05; r < 0.95; r += 0.05) EXPECT_GE(paper_same_share(r), paper_same_share(r + 0.05)) << r;
}

TEST(Experiments, FreezeOutFitDoesNotDependOnTheThreadCountAndPrintsItsResiduals) {
  const fs::path one = fresh_dir("freeze-1"), two = fresh_dir("freeze-2");
  const FreezeOutConfig config = freeze_out_config(Scale::smoke);
  run_freeze_out(config, {one, 1, 1, "test", "smoke"});
  run_freeze_out(config, {two, 1, 2, "test", "smoke"});
  EXPECT_EQ(without_wall_columns(one / "freeze_out.csv"), without_wall_columns(two / "freeze_out.csv"));
  const auto rows = lines_of(slurp(one / "freeze_out.csv"));
  // kappas x sweep rates x problems x r values, and the target in every row
  EXPECT_EQ(rows.size(), 1u + config.kappas.size() * config.sweeps_per_us.size() * 1 * 2);
  EXPECT_NE(rows[1].find(",0.5,"), std::string::npos) << rows[1];  // paper_same at r = 0.25
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Experiments, InitialStatesRunEveryStartOnTheSameProblems) {
  const fs::path dir = fresh_dir("initial-states");
  const InitialStatesConfig config = initial_states_config(Scale::smoke);
  run_initial_states(config, {dir, 1, 2, "test", "smoke"});
  const auto rows = lines_of(slurp(dir / "initial_states.csv"));
  ASSERT_EQ(rows.size(), 1u + 2 * config.starts.size());
  for (std::size_t k = 1; k < rows.size(); ++k) {
    std::vector<std::string> cells;
    std::istringstream in(rows[k]);
    for (std::string item; std::getline(in, item, ',');) cells.push_back(item);
    EXPECT_EQ(cells[4], config.starts[(k - 1) % config.starts.size()]);
    EXPECT_GE(std::stod(cells[11]), std::stod(cells[6]) - 1e-9) << "no read below the optimum: " << rows[k];
    EXPECT_GE(std::stod(cells[10]), -1e-12) << "no start below the optimum: " << rows[k];
  }
  fs::remove_all(dir);
}

TEST(Experiments, ScheduleCsvHoldsTheForwardAndReverseSchedules) {
  const fs::path dir = fresh_dir("schedule");
  run_schedule({0.45, 10}, {dir, 1, 1, "test", "smoke"});
  const auto rows = lines_of(slurp(dir / "schedule.csv"));
  ASSERT_EQ(rows.size(), 1u + 2 + 4);
  EXPECT_EQ(rows[2], "forward,1,20,1");
  EXPECT_EQ(rows.back(), "reverse,3,13.3,1");
  fs::remove_all(dir);
}

namespace {

int run_command(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

// The reproduction pipeline as CI runs it: every CSV, every figure (matplotlib must be
// installed: scripts/setup.sh does it), a report whose tables match the CSVs, and a check
// that notices when they do not.
TEST(ExperimentsReproduce, SmokeProducesEveryCsvFigureAndAConsistentReport) {
  const fs::path dir = fresh_dir("reproduce");
  const std::string binary = AGVROUTE_BINARY;
  const std::string script = std::string(AGVROUTE_SOURCE_DIR) + "/tools/plot_results.py";
  ASSERT_EQ(run_command(fmt::format("'{}' experiment reproduce --smoke --out '{}' --script '{}' > '{}/log.txt' 2>&1",
                                    binary, dir.string(), script, dir.string())),
            0)
      << slurp(dir / "log.txt");
  for (const std::string csv : {"table.csv", "tts.csv", "residual.csv", "calibrate.csv", "schedule.csv",
                                 "freeze_out.csv", "initial_states.csv", "runs.csv"})
    EXPECT_GT(lines_of(slurp(dir / csv)).size(), 1u) << csv;
  for (const std::string stem : {"table", "tts", "residual", "calibrate", "schedule", "freeze_out", "initial_states"})
    for (const std::string ext : {".png", ".svg"}) EXPECT_GT(fs::file_size(dir / "figures" / (stem + ext)), 1000u);
  const std::string report = slurp(dir / "report.md");
  EXPECT_NE(report.find("Where we agree and where we differ"), std::string::npos);
  EXPECT_NE(report.find("603.0"), std::string::npos);  // the paper's greedy, next to ours

  // A hand-edited number in Table 1 must be caught.
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string check = fmt::format("{} '{}' --check '{}' > /dev/null 2>&1", python, script, dir.string());
  EXPECT_EQ(run_command(check), 0);
  std::string edited = report;
  const auto row = edited.find("| greedy |");
  ASSERT_NE(row, std::string::npos);
  const auto cell_start = edited.find("| ", edited.find("| ", edited.find("| ", row + 2) + 2) + 2) + 2;
  edited.insert(cell_start, "1");  // "598.0" -> "1598.0"
  std::ofstream(dir / "report.md", std::ios::trunc) << edited;
  EXPECT_EQ(run_command(check), 1);

  // Rerunning resumes: nothing is run again and the CSVs stay as they are.
  const std::string table_before = slurp(dir / "table.csv");
  ASSERT_EQ(run_command(fmt::format("'{}' experiment table --smoke --out '{}' > /dev/null 2>&1", binary, dir.string())), 0);
  EXPECT_EQ(slurp(dir / "table.csv"), table_before);
  fs::remove_all(dir);
}
