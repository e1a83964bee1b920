#pragma once
// The samples a sampler returns, in D-Wave Ocean's vocabulary (dimod.SampleSet): one row per
// distinct sample with its energy and num_occurrences, plus info (sampler, schedule, timing).
// Samples are always BINARY (the QUBO's 0/1 variables, numbered as in the RoutingProblem).
//
// How to call:
//   SampleSet set = sample_sa(qubo, request);        // or sample_sqa / sample_onehot
//   int best = set.lowest();                         // row of the lowest energy
//   std::vector<std::uint8_t> x = set.sample(best);  // 0/1 per variable
//   save_sample_set("samples.json", set);            // Ocean's to_serializable() shape
//   SampleSet back = load_sample_set("samples.json"); // ours, or one written by dimod
//
// JSON (dimod SampleSet.to_serializable(), sampleset_schema 3.2.0, use_bytes = false):
//   {"type": "SampleSet", "version": {"sampleset_schema": "3.2.0"},
//    "num_variables": 3, "num_rows": 2,
//    "sample_data": {"type": "array", "data": [[0,1,0],[1,0,0]], "data_type": "int8",
//                    "shape": [2, 3], "use_bytes": false},
//    "sample_type": "int8", "sample_packed": false,
//    "vectors": {"energy": {"type": "array", "data": [3.0, 4.0], "data_type": "float64", "shape": [2], "use_bytes": false},
//                "num_occurrences": {"type": "array", "data": [7, 3], "data_type": "int64", "shape": [2], "use_bytes": false}},
//    "variable_labels": [0, 1, 2], "variable_type": "BINARY",
//    "info": {"sampler": "sqa", "timing": {"qpu_anneal_time_per_sample": 20.0, ...}, ...}}
// We write unpacked samples; on reading we also accept dimod's packed form (sample_packed
// true: uint32 words, bit j of word w = variable 32 w + j), SPIN samples (-1/+1, mapped to
// 0/1) and integer variable labels in any order (a permutation of 0..n-1), or, given the
// instance's labels, q_<agv>_<route> labels in any order.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace agvroute {

// Limits load_sample_set checks before allocating (InputError naming the file and item).
inline constexpr int kMaxSampleVariables = 10'000'000;
inline constexpr int kMaxSampleRows = 10'000'000;
inline constexpr std::int64_t kMaxSampleValues = 200'000'000;  // num_rows x num_variables

struct SampleTiming {
  double total_wall_us = 0;          // sampling only (after the model is built), all threads
  double wall_time_per_read_us = 0;  // total_wall_us / num_reads: what one read costs here
  // QPU-equivalent anneal time of one read: the schedule's length (D-Wave's
  // qpu_anneal_time_per_sample). Set by sqa; empty for the classical samplers.
  std::optional<double> qpu_anneal_time_per_sample_us;
};

struct SampleSet {
  int num_variables = 0;
  std::vector<std::uint8_t> samples;       // num_rows() x num_variables, row-major, 0/1
  std::vector<double> energies;            // per row, QUBO energy (offset included)
  std::vector<std::int64_t> num_occurrences;  // per row
  SampleTiming timing;
  nlohmann::json info = nlohmann::json::object();  // sampler, parameters; timing is added on output

  int num_rows() const { return static_cast<int>(energies.size()); }
  std::int64_t num_reads() const;  // sum of num_occurrences
  std::vector<std::uint8_t> sample(int row) const;
  const std::uint8_t* row_data(int row) const { return samples.data() + static_cast<std::size_t>(row) * num_variables; }
  void append(const std::vector<std::uint8_t>& x, double energy, std::int64_t occurrences = 1);
  int lowest() const;  // first row of minimum energy; -1 when empty
  // Merges identical samples (summing num_occurrences), keeping first-seen order.
  void aggregate();
};

nlohmann::json to_serializable(const SampleSet& set);
// `source` names the file in errors: "samples.json: vectors.energy: expected 12 values, got 11".
// `labels`, when given, are the names of the variables in order (the instance's
// q_<agv>_<route>, io/qubo_formats.hpp): variable_labels may then be these names, in any
// order, as dimod returns them for our bqm-json export. Without them only integer labels are read.
SampleSet sample_set_from_serializable(const nlohmann::json& doc, const std::string& source,
                                       const std::vector<std::string>& labels = {});
SampleSet load_sample_set(const std::filesystem::path& path, const std::vector<std::string>& labels = {});
void save_sample_set(const std::filesystem::path& path, const SampleSet& set);  // atomic

}  // namespace agvroute
