// Reading SampleSets as dimod writes them for our bqm-json export (q_<agv>_<route> labels in any
// order) and judging them by the instance's own QUBO, never by the energies the file claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/qubo_formats.hpp"
#include "routing/problem.hpp"
#include "routing/qubo.hpp"
#include "samplers/report.hpp"
#include "samplers/sample_set.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using nlohmann::json;

namespace {

// Two AGVs whose moving routes both claim resource 5: 4 variables, one conflict.
RoutingProblem two_agvs() {
  RoutingProblem p;
  p.horizon = 1;
  p.agv_ids = {3, 8};
  p.routes = {{{{4}, 5, {4}}, {{4, 5}, 4, {5}}}, {{{6}, 3, {6}}, {{6, 5}, 2, {5}}}};
  p.finalize();
  return p;
}

json serialized_array(json data, const std::string& type, std::vector<std::size_t> shape) {
  return {{"type", "array"}, {"data", std::move(data)}, {"data_type", type}, {"shape", shape}, {"use_bytes", false}};
}

// A SampleSet as dimod's to_serializable() writes it (samples unpacked), with these labels and
// rows (0/1 per label) and energies.
json ocean_set(const std::vector<std::string>& labels, const std::vector<std::vector<int>>& rows,
               const std::vector<double>& energies) {
  return {{"type", "SampleSet"},
          {"version", {{"sampleset_schema", "3.2.0"}}},
          {"num_variables", labels.size()},
          {"num_rows", rows.size()},
          {"sample_data", serialized_array(rows, "int8", {rows.size(), labels.size()})},
          {"sample_type", "int8"},
          {"sample_packed", false},
          {"vectors",
           {{"energy", serialized_array(energies, "float64", {energies.size()})},
            {"num_occurrences", serialized_array(std::vector<int>(rows.size(), 1), "int64", {rows.size()})}}},
          {"variable_labels", labels},
          {"variable_type", "BINARY"},
          {"info", json::object()}};
}

std::string error_of(const json& doc, const std::vector<std::string>& labels) {
  try {
    sample_set_from_serializable(doc, "s.json", labels);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SamplersEvaluate, InstanceLabelsInAnyOrderMapToTheirVariables) {
  const RoutingProblem p = two_agvs();
  const std::vector<std::string> labels = variable_labels(p);
  ASSERT_EQ(labels, (std::vector<std::string>{"q_3_0", "q_3_1", "q_8_0", "q_8_1"}));
  // Sorted as dimod sorts string labels would not change this order, so shuffle it by hand.
  const json doc = ocean_set({"q_8_1", "q_3_0", "q_8_0", "q_3_1"}, {{1, 1, 0, 0}, {0, 0, 1, 1}}, {0, 0});
  const SampleSet set = sample_set_from_serializable(doc, "s.json", labels);
  EXPECT_EQ(set.sample(0), (std::vector<std::uint8_t>{1, 0, 0, 1}));  // q_3_0 and q_8_1
  EXPECT_EQ(set.sample(1), (std::vector<std::uint8_t>{0, 1, 1, 0}));  // q_3_1 and q_8_0
}

TEST(SamplersEvaluate, UnknownRepeatedOrUnmappedLabelsAreRefused) {
  const std::vector<std::string> labels = variable_labels(two_agvs());
  const std::vector<std::vector<int>> rows = {{1, 0, 1, 0}};
  EXPECT_NE(error_of(ocean_set({"q_3_0", "q_3_1", "q_8_0", "q_9_9"}, rows, {0}), labels).find("variable_labels[3]"),
            std::string::npos);
  EXPECT_NE(error_of(ocean_set({"q_3_0", "q_3_1", "q_8_0", "q_3_0"}, rows, {0}), labels).find("again"),
            std::string::npos);
  // Without the instance's labels only integers can be read.
  EXPECT_NE(error_of(ocean_set({"q_3_0", "q_3_1", "q_8_0", "q_8_1"}, rows, {0}), {}).find("without the instance"),
            std::string::npos);
}

TEST(SamplersEvaluate, HugeRowCountsAreRefusedBeforeAnythingIsAllocated) {
  json doc = ocean_set({"q_3_0", "q_3_1", "q_8_0", "q_8_1"}, {{1, 0, 1, 0}}, {0});
  doc["num_rows"] = 1'000'000'000;
  EXPECT_NE(error_of(doc, {}).find("num_rows"), std::string::npos);
  doc["num_rows"] = 1;
  doc["type"] = 7;  // a member of the wrong type names the file
  EXPECT_EQ(error_of(doc, {}).rfind("s.json: ", 0), 0u);
}

TEST(SamplersEvaluate, EnergiesAreRecomputedAndLiesCounted) {
  const RoutingProblem p = two_agvs();
  const Qubo qubo = build_qubo(p);
  // Row 0 feasible (AGV 3 moves, AGV 8 stays), row 1 infeasible (both move into resource 5).
  const std::vector<std::vector<int>> rows = {{0, 1, 1, 0}, {0, 1, 0, 1}};
  const std::vector<std::uint8_t> x0 = {0, 1, 1, 0}, x1 = {0, 1, 0, 1};
  const std::vector<std::string> labels = variable_labels(p);

  SampleSet honest = sample_set_from_serializable(ocean_set(labels, rows, {qubo.energy(x0), qubo.energy(x1)}), "s", labels);
  EnergyCheck check = recompute_energies(p, honest);
  EXPECT_EQ(check.disagreeing_rows, 0);
  EXPECT_FALSE(check.offset_omitted);

  // The infeasible sample claims -1000: counted, and its real energy used.
  SampleSet lying = sample_set_from_serializable(ocean_set(labels, rows, {qubo.energy(x0), -1000}), "s", labels);
  check = recompute_energies(p, lying);
  EXPECT_EQ(check.disagreeing_rows, 1);
  EXPECT_EQ(check.first_row, 1);
  EXPECT_EQ(check.first_claimed, -1000);
  EXPECT_DOUBLE_EQ(lying.energies[1], qubo.energy(x1));
  EXPECT_EQ(lying.lowest(), 0);
  const json report = sample_report(p, lying, objective(p, {1, 0}), nullptr);
  EXPECT_EQ(report["best"]["feasible"], true);
  EXPECT_DOUBLE_EQ(report["feasible_share"].get<double>(), 0.5);

  // sample_qubo(Q, ...) on our dwave-params Q returns energies without the offset.
  ASSERT_NE(qubo.offset, 0);
  SampleSet bare = sample_set_from_serializable(
      ocean_set(labels, rows, {qubo.energy(x0) - qubo.offset, qubo.energy(x1) - qubo.offset}), "s", labels);
  check = recompute_energies(p, bare);
  EXPECT_TRUE(check.offset_omitted);
  EXPECT_EQ(check.disagreeing_rows, 0);
  EXPECT_DOUBLE_EQ(bare.energies[0], qubo.energy(x0));
}
