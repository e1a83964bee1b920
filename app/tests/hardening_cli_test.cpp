// The command line's promises that need a shell around it: the README's own examples run as
// written (the demo plant, the D-Wave Ocean round trip), output failures exit 2, limits are
// stated in --help, and `bench deadlock` runs from any folder.
#include <gtest/gtest.h>

#include "testing/scratch_dir.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct CliRun {
  int exit_code;
  std::string out, err;
};

using agvroute::testkit::slurp;

class Hardening : public agvroute::testkit::ScratchDirTest {
 protected:
  // Runs `agvroute ARGS` in dir_ through the shell; `redirect` replaces "> stdout" when given.
  CliRun run(const std::string& args, const std::string& redirect = "") {
    const std::string out = (dir_ / ".stdout").string(), err = (dir_ / ".stderr").string();
    const std::string command = "cd '" + dir_.string() + "' && " + AGVROUTE_BINARY + " " + args + " " +
                                (redirect.empty() ? "> '" + out + "'" : redirect) + " 2> '" + err + "'";
    const int status = std::system(command.c_str());
    CliRun r{WEXITSTATUS(status), redirect.empty() ? slurp(out) : "", slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  static std::string readme() { return slurp(fs::path(AGVROUTE_SOURCE_DIR) / "README.md"); }
};

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

// The agvroute commands of the ```sh blocks in the README section that starts with `heading`,
// comments dropped.
std::vector<std::string> readme_commands(const std::string& text, const std::string& heading) {
  const auto start = text.find(heading);
  const auto end = text.find("\n## ", start + heading.size());
  std::istringstream section(text.substr(start, end - start));
  std::vector<std::string> commands;
  bool in_sh = false;
  for (std::string line; std::getline(section, line);) {
    if (line.rfind("```", 0) == 0) {
      in_sh = !in_sh && line == "```sh";
      continue;
    }
    if (!in_sh || line.rfind("agvroute ", 0) != 0) continue;
    line = line.substr(0, line.find('#'));
    line.erase(line.find_last_not_of(' ') + 1);
    commands.push_back(line.substr(std::string("agvroute ").size()));
  }
  return commands;
}

// A SampleSet as dimod writes it for `sampleset.to_serializable()` (dimod 0.12, sampleset_schema
// 3.2.0, pack_samples=True): variables in sorted label order, samples packed into uint32 words
// (bit j of word w is variable 32 w + j), vectors energy and num_occurrences.
json dimod_sampleset(std::vector<std::string> labels, const std::vector<std::map<std::string, int>>& samples,
                     const std::vector<double>& energies) {
  std::sort(labels.begin(), labels.end());
  const std::size_t words = (labels.size() + 31) / 32;
  json data = json::array();
  for (const auto& sample : samples) {
    std::vector<std::uint32_t> row(words, 0);
    for (std::size_t c = 0; c < labels.size(); ++c)
      if (sample.at(labels[c])) row[c / 32] |= std::uint32_t{1} << (c % 32);
    data.push_back(row);
  }
  auto array = [](json values, const std::string& type, std::vector<std::size_t> shape) {
    return json{{"type", "array"}, {"data", std::move(values)}, {"data_type", type}, {"shape", shape}, {"use_bytes", false}};
  };
  const std::size_t rows = samples.size();
  return {{"type", "SampleSet"},
          {"version", {{"sampleset_schema", "3.2.0"}}},
          {"num_variables", labels.size()},
          {"num_rows", rows},
          {"sample_data", array(data, "uint32", {rows, words})},
          {"sample_type", "int8"},
          {"sample_packed", true},
          {"vectors",
           {{"energy", array(energies, "float64", {rows})},
            {"num_occurrences", array(std::vector<std::int64_t>(rows, 1), "int64", {rows})},
            {"chain_break_fraction", array(std::vector<double>(rows, 0.0), "float64", {rows})}}},
          {"variable_labels", labels},
          {"variable_type", "BINARY"},
          {"info", {{"timing", {{"qpu_anneal_time_per_sample", 13.3}}}, {"problem_id", "test"}}}};
}

// The energy dimod gives a sample of a BQM in our bqm-json form: offset + linear + quadratic.
double bqm_energy(const json& bqm, const std::map<std::string, int>& sample) {
  const auto& labels = bqm["variable_labels"];
  double e = bqm["offset"].get<double>();
  for (std::size_t v = 0; v < labels.size(); ++v) e += bqm["linear_biases"][v].get<double>() * sample.at(labels[v]);
  for (std::size_t k = 0; k < bqm["quadratic_biases"].size(); ++k)
    e += bqm["quadratic_biases"][k].get<double>() * sample.at(labels[bqm["quadratic_head"][k].get<int>()]) *
         sample.at(labels[bqm["quadratic_tail"][k].get<int>()]);
  return e;
}

}  // namespace

TEST_F(Hardening, ReadmeDemoPlantServesTwoAgvs) {
  const std::string text = readme();
  const auto start = text.find("```json\n{\"name\": \"demo\"");
  ASSERT_NE(start, std::string::npos) << "the README's demo plant";
  const auto body = start + std::string("```json\n").size();
  std::ofstream(dir_ / "demo.json") << text.substr(body, text.find("```", body) - body);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("`agvroute (simulate --plant demo\\.json[^`]*)`")));
  const CliRun r = run(m[1].str() + " --out sim");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(slurp(dir_ / "sim" / "summary.json"));
  EXPECT_GT(summary["completed_tasks"].get<int>(), 0) << summary.dump();
  EXPECT_EQ(summary["collisions"], 0);
}

TEST_F(Hardening, OceanRoundTripWorksAsTheReadmeWritesIt) {
  const std::vector<std::string> commands = readme_commands(readme(), "## Use with D-Wave Ocean");
  ASSERT_EQ(commands.size(), 4u);  // simulate, export bqm-json, export dwave-params, evaluate
  for (int k = 0; k < 3; ++k) {
    const CliRun r = run(commands[k]);
    ASSERT_EQ(r.exit_code, 0) << commands[k] << "\n" << r.err;
  }
  // What the Python lines do: sample the BQM with the parameters (here: the greedy initial
  // state, every AGV staying put, and one sample per variable set alone) and dump the SampleSet.
  const json bqm = json::parse(slurp(dir_ / "p.bqm.json"));
  const json params = json::parse(slurp(dir_ / "p.params.json"))["params"];
  std::vector<std::string> labels = bqm["variable_labels"].get<std::vector<std::string>>();
  std::vector<std::map<std::string, int>> samples;
  std::map<std::string, int> greedy, stay;
  for (const auto& label : labels) {
    greedy[label] = params["initial_state"][label].get<int>();
    stay[label] = label.ends_with("_0") ? 1 : 0;
  }
  samples.push_back(greedy);
  samples.push_back(stay);
  for (std::size_t v = 0; v < labels.size(); v += 3) {
    std::map<std::string, int> one;
    for (const auto& label : labels) one[label] = label == labels[v];
    samples.push_back(one);
  }
  std::vector<double> energies;
  for (const auto& s : samples) energies.push_back(bqm_energy(bqm, s));
  std::ofstream(dir_ / "p.samples.json") << dimod_sampleset(labels, samples, energies).dump();

  CliRun r = run(commands[3]);
  ASSERT_EQ(r.exit_code, 0) << commands[3] << "\n" << r.err;
  EXPECT_EQ(r.err, "");
  json report = json::parse(r.out);
  EXPECT_EQ(report["energy_check"]["disagreeing_rows"], 0) << r.out;
  EXPECT_EQ(report["energy_check"]["offset_omitted"], false);
  EXPECT_EQ(report["reads"], samples.size());
  EXPECT_EQ(report["best"]["feasible"], true);
  EXPECT_DOUBLE_EQ(report["feasible_share"].get<double>() * static_cast<double>(samples.size()), 2.0);  // greedy, stay

  // sample_qubo(Q, **params) with our dwave-params Q: the energies lack the offset.
  const double offset = bqm["offset"].get<double>();
  std::vector<double> bare = energies;
  for (double& e : bare) e -= offset;
  std::ofstream(dir_ / "p.samples.json") << dimod_sampleset(labels, samples, bare).dump();
  r = run(commands[3]);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  report = json::parse(r.out);
  EXPECT_EQ(report["energy_check"]["offset_omitted"], true);
  EXPECT_EQ(report["energy_check"]["disagreeing_rows"], 0);
  EXPECT_NE(r.err.find("omit the QUBO offset"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1);

  // Lying energies: an infeasible sample claiming -1000 is neither best nor at E_min.
  std::vector<double> lies = energies;
  lies.back() = -1000;
  lies[1] = -999;
  std::ofstream(dir_ / "p.samples.json") << dimod_sampleset(labels, samples, lies).dump();
  r = run(commands[3]);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  report = json::parse(r.out);
  EXPECT_EQ(report["energy_check"]["disagreeing_rows"], 2);
  EXPECT_NE(r.err.find("2 of " + std::to_string(samples.size()) + " samples"), std::string::npos) << r.err;
  EXPECT_EQ(report["best"]["feasible"], true);
  EXPECT_LT(report["p_s"].get<double>(), 1.0);
}

TEST_F(Hardening, AFullOrClosedStandardOutputExits2NamingIt) {
  for (const std::string redirect : {"> /dev/full", ">&-"}) {
    const CliRun r = run("plant default", redirect);
    EXPECT_EQ(r.exit_code, 2) << redirect << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("agvroute: error: standard output: cannot write", 0), 0u) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
  }
}

TEST_F(Hardening, PlantConvertPrintsOneErrorLineAndNoSummaryWhenTheWriteFails) {
  std::ofstream(dir_ / "tiny.map") << "type octile\nheight 2\nwidth 3\nmap\nE.E\n...\n";
  std::ofstream(dir_ / "blocker") << "a file where a folder is needed";
  CliRun r = run("plant convert tiny.map --from movingai --out blocker/p.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.find("plant convert:"), std::string::npos) << r.err;
  r = run("plant convert tiny.map --from movingai --out p.json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("plant convert: ", 0), 0u) << r.err;  // the summary, once it is written
}

TEST_F(Hardening, HelpStatesTheLimits) {
  const CliRun r = run("simulate --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* text : {"1 to 100", "1 to 10000", "at most 1000000", "at most 1024", "0 to 2^64 - 1"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

TEST_F(Hardening, UnknownCommandsAreNamedWithTheKnownOnes) {
  const CliRun r = run("simualte");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "agvroute: error: unknown command \"simualte\" (known: simulate, solve, evaluate, export, plant, "
                   "render, serve, fleet-sim, bench, experiment)\n");
}

TEST_F(Hardening, BenchDeadlockRunsFromAnyFolder) {
  const CliRun r = run("bench deadlock --agvs 2 --iterations 2 --solvers greedy");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("warehouse-two-way"), std::string::npos) << r.out;
}
