#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "samplers/metrics.hpp"
#include "samplers/sample_set.hpp"
#include "util/errors.hpp"

using namespace agvroute;
using nlohmann::json;

namespace {

SampleSet small_set() {
  SampleSet set;
  set.num_variables = 3;
  set.append({0, 1, 0}, 3.0);
  set.append({1, 0, 0}, 4.0);
  set.append({0, 1, 0}, 3.0);
  set.append({0, 0, 1}, 5.0, 2);
  set.timing = {100, 20, 13.3};
  set.info = {{"sampler", "test"}};
  return set;
}

std::string read_error(const json& doc) {
  try {
    sample_set_from_serializable(doc, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SamplersSampleSet, RoundTripsThroughOceansShape) {
  const SampleSet set = small_set();
  const json doc = to_serializable(set);
  EXPECT_EQ(doc["type"], "SampleSet");
  EXPECT_EQ(doc["variable_type"], "BINARY");
  EXPECT_EQ(doc["vectors"]["energy"]["data_type"], "float64");
  EXPECT_EQ(doc["info"]["timing"]["qpu_anneal_time_per_sample"], 13.3);
  const SampleSet back = sample_set_from_serializable(json::parse(doc.dump()), "s.json");
  EXPECT_EQ(back.samples, set.samples);
  EXPECT_EQ(back.energies, set.energies);
  EXPECT_EQ(back.num_occurrences, set.num_occurrences);
  EXPECT_EQ(back.timing.qpu_anneal_time_per_sample_us, 13.3);
  EXPECT_EQ(back.info["sampler"], "test");
  SampleSet merged = set;
  merged.aggregate();
  EXPECT_EQ(merged.num_rows(), 3);
  EXPECT_EQ(merged.num_reads(), set.num_reads());
  EXPECT_EQ(merged.num_occurrences[0], 2);
}

TEST(SamplersSampleSet, ReadsDimodsPackedSpinFormWithPermutedLabels) {
  // 34 variables, so the packing needs two uint32 words per row; labels reversed.
  const int n = 34;
  std::vector<int> spins(n, -1);
  spins[0] = spins[5] = spins[33] = 1;  // columns
  std::uint32_t w0 = 0, w1 = 0;
  for (int c = 0; c < n; ++c)
    if (spins[c] > 0) (c < 32 ? w0 : w1) |= 1u << (c % 32);
  json labels = json::array();
  for (int c = 0; c < n; ++c) labels.push_back(n - 1 - c);
  const json doc = {{"type", "SampleSet"}, {"version", {{"sampleset_schema", "3.1.0"}}}, {"num_variables", n},
                    {"num_rows", 1}, {"variable_type", "SPIN"}, {"sample_packed", true}, {"sample_type", "int8"},
                    {"sample_data", {{"type", "array"}, {"data", {{w0, w1}}}, {"data_type", "uint32"},
                                     {"shape", {1, 2}}, {"use_bytes", false}}},
                    {"vectors", {{"energy", {{"type", "array"}, {"data", {-1.5}}, {"data_type", "float64"},
                                             {"shape", {1}}, {"use_bytes", false}}}}},
                    {"variable_labels", labels}, {"info", json::object()}};
  const SampleSet set = sample_set_from_serializable(doc, "ocean.json");
  ASSERT_EQ(set.num_variables, n);
  for (int c = 0; c < n; ++c) EXPECT_EQ(set.samples[n - 1 - c], spins[c] > 0 ? 1 : 0) << c;
  EXPECT_EQ(set.num_occurrences, std::vector<std::int64_t>{1});
}

TEST(SamplersSampleSet, BadFilesNameTheItem) {
  json doc = to_serializable(small_set());
  json wrong = doc;
  wrong["sample_data"]["data"][1][2] = 7;
  EXPECT_EQ(read_error(wrong), "s.json: sample_data row 1 variable 2: 7 is not a 0/1 value");
  wrong = doc;
  wrong["variable_labels"] = {0, 0, 1};
  EXPECT_NE(read_error(wrong).find("s.json: variable_labels[1]"), std::string::npos);
  wrong = doc;
  wrong["vectors"]["num_occurrences"]["data"] = {1, 1};
  EXPECT_EQ(read_error(wrong), "s.json: vectors.num_occurrences: expected 4 values, got 2");
  wrong = doc;
  wrong["version"]["sampleset_schema"] = "2.0.0";
  EXPECT_NE(read_error(wrong).find("s.json: version.sampleset_schema"), std::string::npos);
  wrong = doc;
  wrong["sample_data"]["use_bytes"] = true;
  EXPECT_NE(read_error(wrong).find("use_bytes"), std::string::npos);
  EXPECT_NE(read_error(json::array()).find("s.json: expected a SampleSet"), std::string::npos);
}

TEST(SamplersSampleSet, SizesTypesAndRangesAreCheckedBeforeAllocating) {
  const json doc = to_serializable(small_set());
  auto with = [&](const std::function<void(json&)>& change) {
    json d = doc;
    change(d);
    return read_error(d);
  };
  // A claim of 1e9 rows is refused from the counts alone, before any row is allocated.
  EXPECT_EQ(with([](json& d) { d["num_rows"] = 1000000000; }),
            "s.json: num_rows must be a whole number from 0 to 10000000, got 1000000000");
  EXPECT_EQ(with([](json& d) { d["num_rows"] = 1e9; }), "s.json: num_rows must be a whole number from 0 to 10000000, got 1000000000.0");
  EXPECT_EQ(with([](json& d) { d["num_rows"] = 4294967300ULL; }),
            "s.json: num_rows must be a whole number from 0 to 10000000, got 4294967300");
  EXPECT_EQ(with([](json& d) { d["num_rows"] = "4"; }), "s.json: num_rows must be a whole number from 0 to 10000000, got \"4\"");
  EXPECT_EQ(with([](json& d) { d["num_rows"] = 1000000; d["num_variables"] = 1000000; }),
            "s.json: num_rows x num_variables = 1000000 x 1000000 is more than the limit of 200000000 sample values");
  // Within the limits but more rows than the data holds: refused by the size check, not by bad_alloc.
  EXPECT_EQ(with([](json& d) { d["num_rows"] = 9000000; }), "s.json: sample_data: expected 27000000 values, got 12");
  EXPECT_EQ(with([](json& d) { d["type"] = 7; }), "s.json: \"type\" must be a string, got 7");
  EXPECT_EQ(with([](json& d) { d["variable_type"] = 1; }), "s.json: \"variable_type\" must be a string, got 1");
  EXPECT_EQ(with([](json& d) { d["version"]["sampleset_schema"] = 3.2; }),
            "s.json: version: \"sampleset_schema\" must be a string, got 3.2");
  EXPECT_EQ(with([](json& d) { d["sample_packed"] = "no"; }), "s.json: \"sample_packed\" must be true or false, got \"no\"");
  EXPECT_EQ(with([](json& d) { d["vectors"]["energy"]["data"][0] = "3"; }), "s.json: vectors.energy: expected numbers, got \"3\"");
  EXPECT_EQ(with([](json& d) { d["vectors"]["num_occurrences"]["data"][0] = 1e300; }),
            "s.json: vectors.num_occurrences: expected whole numbers from 0 to 2^53");
  EXPECT_EQ(with([](json& d) {
              d["sample_packed"] = true;
              d["sample_data"]["data"] = {-1, 2, 1, 4};
            }),
            "s.json: sample_data word 0: -1 is not a packed uint32 word");
}

TEST(SamplersMetrics, SuccessTtsResidualAndShares) {
  const SampleSet set = small_set();  // energies 3, 4, 3, 5x2 over 5 reads
  const std::vector<std::uint8_t> initial = {1, 0, 0};
  const SampleMetrics m = compute_metrics(set, 3.0, &initial);
  EXPECT_EQ(m.reads, 5);
  EXPECT_DOUBLE_EQ(m.p_s, 0.4);
  EXPECT_DOUBLE_EQ(m.mean_energy, (3 + 4 + 3 + 10) / 5.0);
  EXPECT_DOUBLE_EQ(*m.residual_energy, (4.0 - 3.0) / 3.0);
  EXPECT_NEAR(m.tts99_wall_us, 20 * std::log(0.01) / std::log(0.6), 1e-9);
  EXPECT_NEAR(*m.tts99_qpu_us, 13.3 * std::log(0.01) / std::log(0.6), 1e-9);
  EXPECT_DOUBLE_EQ(m.shares->same, 0.2);
  EXPECT_DOUBLE_EQ(m.shares->ground, 0.4);
  EXPECT_NEAR(m.shares->other, 0.4, 1e-12);
  // Nobody at the optimum: infinite TTS, written as null.
  const SampleMetrics none = compute_metrics(set, 1.0);
  EXPECT_TRUE(std::isinf(none.tts99_wall_us));
  EXPECT_TRUE(metrics_json(none)["tts99_wall_us"].is_null());
  EXPECT_DOUBLE_EQ(time_to_solution(7, 0.995), 7);  // at least one read
  // E_min = 0: the ratio is undefined unless every read is at 0.
  SampleSet zero;
  zero.num_variables = 1;
  zero.append({0}, 0.0);
  zero.append({1}, 2.0);
  const SampleMetrics z = compute_metrics(zero, 0.0);
  EXPECT_FALSE(z.residual_energy.has_value());
  EXPECT_DOUBLE_EQ(z.residual_energy_abs, 1.0);
  zero.energies[1] = 0;
  EXPECT_EQ(compute_metrics(zero, 0.0).residual_energy, 0.0);
}

TEST(SamplersSampleSet, DeeplyNestedDataIsRefusedWithoutRecursingIntoIt) {
  json doc = to_serializable(small_set());
  const int depth = 200000;
  doc["sample_data"]["data"] = json::parse(std::string(depth, '[') + std::string(depth, ']'));
  EXPECT_EQ(read_error(doc), "s.json: sample_data: expected a list of numbers or of rows of numbers, nested deeper");
  doc = to_serializable(small_set());
  doc["variable_labels"][0] = json::parse(std::string(depth, '[') + std::string(depth, ']'));
  EXPECT_EQ(read_error(doc), "s.json: variable_labels[0]: expected each of the variable numbers 0..2 once, got an array of 1");
}
