#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "io/dwave_params.hpp"
#include "io/qubo_formats.hpp"
#include "io/tests/io_test_support.hpp"
#include "solvers/greedy.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using namespace agvroute::io_test;
using nlohmann::json;

namespace {

void expect_same_qubo(const Qubo& a, const Qubo& b) {
  ASSERT_EQ(a.num_vars(), b.num_vars());
  for (int v = 0; v < a.num_vars(); ++v) EXPECT_EQ(a.linear[v], b.linear[v]) << "linear " << v;
  ASSERT_EQ(a.quadratic.size(), b.quadratic.size());
  for (std::size_t k = 0; k < a.quadratic.size(); ++k) {
    EXPECT_EQ(a.quadratic[k].i, b.quadratic[k].i);
    EXPECT_EQ(a.quadratic[k].j, b.quadratic[k].j);
    EXPECT_EQ(a.quadratic[k].bias, b.quadratic[k].bias);
  }
  EXPECT_EQ(a.offset, b.offset);
}

// Energy of the BQM as dimod computes it from the serialized fields alone.
double bqm_energy(const json& bqm, const std::vector<std::uint8_t>& x) {
  double e = bqm["offset"].get<double>();
  for (std::size_t v = 0; v < x.size(); ++v) e += x[v] * bqm["linear_biases"][v].get<double>();
  for (std::size_t k = 0; k < bqm["quadratic_head"].size(); ++k)
    e += x[bqm["quadratic_head"][k].get<int>()] * x[bqm["quadratic_tail"][k].get<int>()] *
         bqm["quadratic_biases"][k].get<double>();
  return e;
}

// Energy of COO text read the way dimod reads it: every "i j bias" line, comments ignored.
double coo_energy(const std::string& text, const std::vector<std::uint8_t>& x) {
  double e = 0;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    int i, j;
    double bias;
    f >> i >> j >> bias;
    e += x[i] * x[j] * bias;
  }
  return e;
}

}  // namespace

TEST(IoQubo, LabelsNameAgvAndRouteLikeTheLpExport) {
  const RoutingProblem problem = small_instance();
  const auto labels = variable_labels(problem);
  ASSERT_EQ(labels.size(), 8u);
  EXPECT_EQ(labels[0], "q_0_0");
  EXPECT_EQ(labels[5], "q_1_2");
  EXPECT_EQ(labels[7], "q_5_1");
  for (const auto& label : labels) EXPECT_NE(to_lp(problem).find(label), std::string::npos) << label;
}

TEST(IoQubo, EveryFormatRoundTripsTheDumpedProblems) {
  for (const RoutingProblem& problem : dumped_default_plant_problems()) {
    const Qubo qubo = build_qubo(problem);
    const LabelledQubo labelled{variable_labels(problem), qubo};
    expect_same_qubo(read_coo(write_coo(qubo), "p.coo"), qubo);
    expect_same_qubo(read_qbsolv(write_qbsolv(qubo), "p.qubo"), qubo);
    const LabelledQubo bqm = read_bqm_json(json::parse(bqm_json(labelled).dump()), "p.json");
    EXPECT_EQ(bqm.labels, labelled.labels);
    expect_same_qubo(bqm.qubo, qubo);

    const Ising ising = to_ising(qubo);
    const LabelledIsing back = read_ising_json(json::parse(ising_json({labelled.labels, ising}).dump()), "i.json");
    EXPECT_EQ(back.labels, labelled.labels);
    EXPECT_EQ(back.ising.h, ising.h);
    ASSERT_EQ(back.ising.J.size(), ising.J.size());
    for (std::size_t k = 0; k < ising.J.size(); ++k) EXPECT_EQ(back.ising.J[k].bias, ising.J[k].bias);
    EXPECT_EQ(back.ising.offset, ising.offset);
  }
}

TEST(IoQubo, EnergiesOfEveryAssignmentMatchAsDocumented) {
  const RoutingProblem problem = small_instance();
  const Qubo qubo = build_qubo(problem);
  const json bqm = bqm_json({variable_labels(problem), qubo});
  const std::string coo = write_coo(qubo);
  const Qubo from_qbsolv = read_qbsolv(write_qbsolv(qubo), "p.qubo");
  const Ising ising = to_ising(qubo);
  const int n = qubo.num_vars();
  ASSERT_EQ(n, 8);
  ASSERT_GT(qubo.offset, 0);
  int feasible = 0;
  for (unsigned code = 0; code < (1u << n); ++code) {
    const auto x = binary_vector(code, n);
    const double energy = qubo.energy(x);
    EXPECT_DOUBLE_EQ(bqm_energy(bqm, x), energy);               // the BQM carries the offset
    EXPECT_DOUBLE_EQ(coo_energy(coo, x), energy - qubo.offset); // COO does not
    Qubo without_offset = from_qbsolv;
    without_offset.offset = 0;
    EXPECT_DOUBLE_EQ(without_offset.energy(x), energy - qubo.offset);
    std::vector<std::int8_t> spins(n);
    for (int v = 0; v < n; ++v) spins[v] = x[v] ? 1 : -1;
    EXPECT_NEAR(ising.energy(spins), energy, 1e-9);
    const Assignment assignment = from_variables(problem, x);
    if (std::find(assignment.begin(), assignment.end(), -1) == assignment.end() && is_feasible(problem, assignment)) {
      ++feasible;
      EXPECT_DOUBLE_EQ(energy, objective(problem, assignment));
    }
  }
  EXPECT_GT(feasible, 3);
}

TEST(IoQubo, CooLinesAreWhatDimodsReaderAccepts) {
  const std::string coo = write_coo(build_qubo(dumped_default_plant_problems().front()));
  EXPECT_EQ(coo.rfind("# vartype=BINARY\n", 0), 0u);
  std::istringstream lines(coo);
  std::string line;
  while (std::getline(lines, line)) {
    if (line[0] == '#') continue;
    // dimod.serialization.coo: ^\s*(\d+)\s+(\d+)\s+([+-]?\d*(?:\.\d+)?)\s*$ — no exponents.
    EXPECT_EQ(line.find_first_of("eE"), std::string::npos) << line;
    std::istringstream f(line);
    int i, j;
    f >> i >> j;
    EXPECT_LE(i, j) << line;
  }
}

TEST(IoQubo, BadFilesGetOneErrorNamingTheFileAndLine) {
  EXPECT_EQ(input_error_of([] { read_coo("0 0 1.5\n", "a.coo"); }), "a.coo: missing the \"# vartype=BINARY\" header");
  EXPECT_EQ(input_error_of([] { read_coo("# vartype=BINARY\n0 0 1\n2 1 3\n", "a.coo"); }),
            "a.coo: line 3: expected i <= j, got 2 > 1");
  EXPECT_EQ(input_error_of([] { read_coo("# vartype=SPIN\n", "a.coo"); }),
            "a.coo: line 1: only vartype=BINARY (a QUBO) is supported");
  EXPECT_EQ(input_error_of([] { read_coo("# vartype=BINARY\n0 0 x\n", "a.coo"); }), "a.coo: line 2: bias \"x\" is not a number");
  EXPECT_EQ(input_error_of([] { read_qbsolv("p qubo 0 2 2 1\n0 0 1\n1 1 2\n", "a.qubo"); }),
            "a.qubo: line 1: announces 2 nodes and 1 couplers, the file has 2 and 0");
  EXPECT_EQ(input_error_of([] { read_qbsolv("p qubo 0 2 2 1\n0 1 1\n1 1 2\n", "a.qubo"); }),
            "a.qubo: line 3: node (diagonal) lines must come before coupler lines");
  EXPECT_EQ(input_error_of([] { read_qbsolv("0 0 1\n", "a.qubo"); }), "a.qubo: line 1: data before the \"p qubo ...\" line");
  EXPECT_EQ(input_error_of([] { read_qbsolv("p qubo 0 1 1 0\n0 3 1\n", "a.qubo"); }),
            "a.qubo: line 2: index 3 is not below maxNodes 1");

  json bqm = bqm_json({variable_labels(small_instance()), build_qubo(small_instance())});
  json bad = bqm;
  bad["quadratic_head"][0] = 99;
  EXPECT_EQ(input_error_of([&] { read_bqm_json(bad, "b.json"); }), "b.json: interaction 0: index out of range 0..7");
  bad = bqm;
  bad["variable_type"] = "SPIN";
  EXPECT_NE(input_error_of([&] { read_bqm_json(bad, "b.json"); }).find("b.json: \"variable_type\" must be \"BINARY\""), std::string::npos);
  bad = bqm;
  bad["linear_biases"].erase(0);
  EXPECT_NE(input_error_of([&] { read_bqm_json(bad, "b.json"); }).find("b.json: \"linear_biases\" must be an array of 8"),
            std::string::npos);
  bad = bqm;
  bad["version"]["bqm_schema"] = "1.0.0";
  EXPECT_NE(input_error_of([&] { read_bqm_json(bad, "b.json"); }).find("b.json: \"version\""), std::string::npos);

  json ising = ising_json({variable_labels(small_instance()), to_ising(build_qubo(small_instance()))});
  ising["J"][0][1] = "q_9_9";
  EXPECT_EQ(input_error_of([&] { read_ising_json(ising, "i.json"); }), "i.json: J[0]: unknown variable \"q_9_9\"");
}

TEST(IoDwave, ReverseAnnealFollowsThePaperAndStartsFromTheGreedyPlan) {
  const RoutingProblem problem = small_instance();
  const json d = dwave_params(problem, {});
  const json& params = d["params"];
  const json schedule = params["anneal_schedule"];
  ASSERT_EQ(schedule.size(), 4u);
  EXPECT_EQ(schedule[0], json::array({0.0, 1.0}));  // D-Wave: a reverse schedule starts at s = 1 ...
  EXPECT_EQ(schedule[3][1], 1.0);                     // ... and ends there
  EXPECT_DOUBLE_EQ(schedule[3][0].get<double>(), 13.3);
  EXPECT_DOUBLE_EQ(schedule[1][1].get<double>(), 1 - 0.45);
  EXPECT_DOUBLE_EQ(schedule[2][0].get<double>() - schedule[1][0].get<double>(), 10.0);
  for (std::size_t k = 1; k < schedule.size(); ++k) EXPECT_GT(schedule[k][0].get<double>(), schedule[k - 1][0].get<double>());
  EXPECT_EQ(params["reinitialize_state"], true);
  EXPECT_EQ(params["num_reads"], 1000);
  EXPECT_FALSE(params.contains("annealing_time"));  // D-Wave refuses it beside anneal_schedule

  const auto greedy = to_variables(problem, greedy_plan(problem));
  const auto labels = variable_labels(problem);
  ASSERT_EQ(params["initial_state"].size(), labels.size());
  for (std::size_t v = 0; v < labels.size(); ++v) EXPECT_EQ(params["initial_state"][labels[v]], greedy[v]);

  // Q holds the QUBO itself: its energy plus the offset is our energy for every assignment.
  const Qubo qubo = build_qubo(problem);
  std::map<std::string, int> index;
  for (std::size_t v = 0; v < labels.size(); ++v) index[labels[v]] = static_cast<int>(v);
  for (unsigned code = 0; code < (1u << labels.size()); code += 7) {
    const auto x = binary_vector(code, static_cast<int>(labels.size()));
    double e = d["offset"].get<double>();
    for (const auto& term : d["Q"]) e += x[index[term[0]]] * x[index[term[1]]] * term[2].get<double>();
    EXPECT_DOUBLE_EQ(e, qubo.energy(x));
  }
}

TEST(IoDwave, ForwardAnnealAndBadOptions) {
  DWaveParamsOptions forward;
  forward.mode = "forward";
  forward.reads = 50;
  const json d = dwave_params(small_instance(), forward);
  EXPECT_EQ(d["params"]["annealing_time"], 20.0);
  EXPECT_EQ(d["params"]["num_reads"], 50);
  EXPECT_FALSE(d["params"].contains("initial_state"));

  auto error = [](DWaveParamsOptions o) { return input_error_of([&] { dwave_params(small_instance(), o); }); };
  DWaveParamsOptions o;
  o.reversal_distance = 1.2;
  EXPECT_EQ(error(o).rfind("--reversal-distance: ", 0), 0u);
  o = {};
  o.pause_us = 20;
  EXPECT_EQ(error(o).rfind("--anneal-us: ", 0), 0u);
  o = {};
  o.mode = "sideways";
  EXPECT_EQ(error(o).rfind("--mode: ", 0), 0u);
  o = {};
  o.reads = 0;
  EXPECT_EQ(error(o), "--reads: must be from 1 to 10000 (D-Wave's num_reads), got 0");
  o = {};
  o.reads = 10001;
  EXPECT_EQ(error(o).rfind("--reads: ", 0), 0u);
  o = {};
  o.total_us = 2001;  // longer than any D-Wave anneal
  EXPECT_EQ(error(o).rfind("--anneal-us: ", 0), 0u);
  o = {};
  o.total_us = std::nan("");
  EXPECT_EQ(error(o).rfind("--anneal-us: ", 0), 0u);
  o = {};
  o.pause_us = 13.2995;  // ramps of half a nanosecond would round to a repeated time
  EXPECT_EQ(error(o).rfind("--anneal-us: ", 0), 0u);
  o = {};
  o.pause_us = 0.0004;
  EXPECT_EQ(error(o).rfind("--pause-us: ", 0), 0u);
  // The checks run before any work: check_dwave_params_options throws the same.
  EXPECT_EQ(input_error_of([&] { check_dwave_params_options(o); }).rfind("--pause-us: ", 0), 0u);
}

TEST(IoDwave, NoPauseGivesThreePointsWithTimesStrictlyIncreasing) {
  DWaveParamsOptions o;
  o.pause_us = 0;
  const json schedule = dwave_params(small_instance(), o)["params"]["anneal_schedule"];
  ASSERT_EQ(schedule.size(), 3u);  // down and straight back up: D-Wave refuses a repeated time
  for (std::size_t k = 1; k < schedule.size(); ++k) EXPECT_GT(schedule[k][0].get<double>(), schedule[k - 1][0].get<double>());
  EXPECT_DOUBLE_EQ(schedule[1][0].get<double>(), 6.65);
  EXPECT_DOUBLE_EQ(schedule[2][0].get<double>(), 13.3);
}
