#include "samplers/sample_set.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/json_number.hpp"

namespace agvroute {

using nlohmann::json;

std::int64_t SampleSet::num_reads() const {
  return std::accumulate(num_occurrences.begin(), num_occurrences.end(), std::int64_t{0});
}

std::vector<std::uint8_t> SampleSet::sample(int row) const {
  return std::vector<std::uint8_t>(row_data(row), row_data(row) + num_variables);
}

void SampleSet::append(const std::vector<std::uint8_t>& x, double energy, std::int64_t occurrences) {
  samples.insert(samples.end(), x.begin(), x.end());
  energies.push_back(energy);
  num_occurrences.push_back(occurrences);
}

int SampleSet::lowest() const {
  if (energies.empty()) return -1;
  return static_cast<int>(std::min_element(energies.begin(), energies.end()) - energies.begin());
}

void SampleSet::aggregate() {
  SampleSet merged;
  merged.num_variables = num_variables;
  merged.timing = timing;
  merged.info = info;
  std::map<std::string, int> row_of;  // a sample's bytes as the key
  for (int r = 0; r < num_rows(); ++r) {
    std::string key(reinterpret_cast<const char*>(row_data(r)), static_cast<std::size_t>(num_variables));
    auto [it, inserted] = row_of.emplace(std::move(key), merged.num_rows());
    if (inserted)
      merged.append(sample(r), energies[r], num_occurrences[r]);
    else
      merged.num_occurrences[it->second] += num_occurrences[r];
  }
  *this = std::move(merged);
}

namespace {

json array_json(json data, const std::string& data_type, std::vector<std::size_t> shape) {
  return {{"type", "array"}, {"data", std::move(data)}, {"data_type", data_type}, {"shape", shape}, {"use_bytes", false}};
}

json timing_json(const SampleTiming& t) {
  json out = {{"total_wall_time_us", t.total_wall_us}, {"wall_time_per_read_us", t.wall_time_per_read_us}};
  if (t.qpu_anneal_time_per_sample_us) out["qpu_anneal_time_per_sample"] = *t.qpu_anneal_time_per_sample_us;
  return out;
}

}  // namespace

json to_serializable(const SampleSet& set) {
  json rows = json::array();
  for (int r = 0; r < set.num_rows(); ++r) {
    json row = json::array();
    for (int v = 0; v < set.num_variables; ++v) row.push_back(static_cast<int>(set.row_data(r)[v]));
    rows.push_back(std::move(row));
  }
  const auto n = static_cast<std::size_t>(set.num_rows());
  std::vector<int> labels(set.num_variables);
  std::iota(labels.begin(), labels.end(), 0);
  json info = set.info.is_object() ? set.info : json::object();
  if (!info.contains("timing") || !info["timing"].is_object()) info["timing"] = json::object();
  info["timing"].update(timing_json(set.timing));
  return {{"type", "SampleSet"},
          {"version", {{"sampleset_schema", "3.2.0"}}},
          {"num_variables", set.num_variables},
          {"num_rows", set.num_rows()},
          {"sample_data", array_json(std::move(rows), "int8", {n, static_cast<std::size_t>(set.num_variables)})},
          {"sample_type", "int8"},
          {"sample_packed", false},
          {"vectors",
           {{"energy", array_json(set.energies, "float64", {n})},
            {"num_occurrences", array_json(set.num_occurrences, "int64", {n})}}},
          {"variable_labels", labels},
          {"variable_type", "BINARY"},
          {"info", std::move(info)}};
}

namespace {

// Reads one of dimod's serialized arrays ({"type": "array", "data": ..., "shape": ...}) as a
// flat list of numbers, checking it has `expected` entries.
std::vector<double> read_array(const json& doc, const std::string& where, const std::string& item, std::size_t expected) {
  if (!doc.is_object() || !doc.contains("data"))
    fail_input(where, item + ": expected a serialized array {\"type\": \"array\", \"data\": [...], ...}");
  if (json_bool_field(doc, "use_bytes", false, where + ": " + item))
    fail_input(where, item + ": use_bytes = true (binary arrays) cannot be read from JSON; serialize with use_bytes=False");
  std::vector<double> flat;
  // dimod's arrays nest at most two deep (rows of values); deeper is refused, not recursed into.
  auto collect = [&](auto&& self, const json& node, int depth) -> void {
    if (node.is_array()) {
      if (depth == 2) fail_input(where, item + ": expected a list of numbers or of rows of numbers, nested deeper");
      for (const auto& child : node) self(self, child, depth + 1);
    } else if (node.is_number()) {
      flat.push_back(node.get<double>());
    } else {
      fail_input(where, item + ": expected numbers, got " + json_shown(node));
    }
  };
  collect(collect, doc["data"], 0);
  if (flat.size() != expected)
    fail_input(where, fmt::format("{}: expected {} values, got {}", item, expected, flat.size()));
  return flat;
}

int read_count(const json& doc, const std::string& key, int limit, const std::string& where) {
  if (!doc.contains(key)) fail_input(where, key + ": missing");
  return json_int(doc[key], 0, limit, where, key);
}

}  // namespace

namespace {

SampleSet read_sample_set(const json& doc, const std::string& source, const std::vector<std::string>& known_labels) {
  if (!doc.is_object()) fail_input(source, "expected a SampleSet object (dimod to_serializable())");
  if (json_string_field(doc, "type", "", source) != "SampleSet") fail_input(source, "type: expected \"SampleSet\"");
  const std::string version = doc.contains("version") && doc["version"].is_object()
                                  ? json_string_field(doc["version"], "sampleset_schema", "", source + ": version")
                                  : "";
  if (version.empty() || version < "3.0.0")
    fail_input(source, "version.sampleset_schema: expected 3.x (dimod >= 0.9), got \"" + version + "\"");
  const int n = read_count(doc, "num_variables", kMaxSampleVariables, source);
  const int rows = read_count(doc, "num_rows", kMaxSampleRows, source);
  if (static_cast<std::int64_t>(rows) * n > kMaxSampleValues)
    fail_input(source, fmt::format("num_rows x num_variables = {} x {} is more than the limit of {} sample values", rows,
                                   n, kMaxSampleValues));
  const std::string vartype = json_string_field(doc, "variable_type", "", source);
  if (vartype != "BINARY" && vartype != "SPIN")
    fail_input(source, "variable_type: expected \"BINARY\" or \"SPIN\", got \"" + vartype + "\"");
  if (!doc.contains("sample_data")) fail_input(source, "sample_data: missing");

  // Column order: variable_labels are the integers 0..n-1, or (given the instance's labels)
  // its q_<agv>_<route> labels, each once in any order.
  std::vector<int> column_var(n);
  std::iota(column_var.begin(), column_var.end(), 0);
  if (doc.contains("variable_labels")) {
    const json& labels = doc["variable_labels"];
    if (!labels.is_array() || static_cast<long long>(labels.size()) != n)
      fail_input(source, fmt::format("variable_labels: expected a list of {} labels", n));
    std::map<std::string, int> var_of_label;
    for (int v = 0; v < static_cast<int>(known_labels.size()); ++v) var_of_label.emplace(known_labels[v], v);
    std::vector<bool> seen(n, false);
    for (int c = 0; c < n; ++c) {
      const json& label = labels[c];
      int var = -1;
      if (label.is_number_integer()) {
        const long long value = label.get<long long>();
        if (value >= 0 && value < n) var = static_cast<int>(value);
      } else if (label.is_string()) {
        if (known_labels.empty())
          fail_input(source, fmt::format("variable_labels[{}]: {} is a name; only the integers 0..{} can be read "
                                         "without the instance",
                                         c, json_shown(label), n - 1));
        auto it = var_of_label.find(label.get<std::string>());
        if (it != var_of_label.end() && it->second < n) var = it->second;
      }
      if (var < 0 || seen[var])
        fail_input(source, fmt::format("variable_labels[{}]: expected each of the variable numbers 0..{}{} once, got {}{}",
                                       c, n - 1, known_labels.empty() ? "" : " or the instance's labels q_<agv>_<route>",
                                       json_shown(label), var >= 0 ? " again" : ""));
      column_var[c] = var;
      seen[var] = true;
    }
  }

  SampleSet set;
  set.num_variables = n;
  const bool packed = json_bool_field(doc, "sample_packed", true, source);
  if (packed) {
    const std::size_t words = (static_cast<std::size_t>(n) + 31) / 32;
    const std::vector<double> data = read_array(doc["sample_data"], source, "sample_data", rows * words);
    for (std::size_t k = 0; k < data.size(); ++k)
      if (!(data[k] >= 0 && data[k] <= 4294967295.0 && std::floor(data[k]) == data[k]))
        fail_input(source, fmt::format("sample_data word {}: {} is not a packed uint32 word", k, data[k]));
    set.samples.assign(static_cast<std::size_t>(rows) * n, 0);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < n; ++c) {
        const double word = data[r * words + c / 32];
        if (!(word >= 0 && word <= 4294967295.0) || word != std::floor(word))
          fail_input(source, fmt::format("sample_data row {}: {:g} is not a packed uint32 word", r, word));
        set.samples[static_cast<std::size_t>(r) * n + column_var[c]] =
            (static_cast<std::uint32_t>(word) >> (c % 32)) & 1u;
      }
  } else {
    const std::vector<double> data =
        read_array(doc["sample_data"], source, "sample_data", static_cast<std::size_t>(rows) * n);
    set.samples.assign(static_cast<std::size_t>(rows) * n, 0);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < n; ++c) {
        const double value = data[static_cast<std::size_t>(r) * n + c];
        const bool ok = vartype == "BINARY" ? (value == 0 || value == 1) : (value == -1 || value == 1);
        if (!ok)
          fail_input(source, fmt::format("sample_data row {} variable {}: {:g} is not a {} value", r, column_var[c],
                                         value, vartype == "BINARY" ? "0/1" : "-1/+1"));
        set.samples[static_cast<std::size_t>(r) * n + column_var[c]] = value > 0 ? 1 : 0;
      }
  }
  if (!doc.contains("vectors") || !doc["vectors"].is_object()) fail_input(source, "vectors: missing");
  const json& vectors = doc["vectors"];
  if (!vectors.contains("energy")) fail_input(source, "vectors.energy: missing");
  set.energies = read_array(vectors["energy"], source, "vectors.energy", rows);
  for (std::size_t r = 0; r < set.energies.size(); ++r)
    if (!std::isfinite(set.energies[r]))
      fail_input(source, fmt::format("vectors.energy row {}: not a finite number", r));
  if (vectors.contains("num_occurrences")) {
    std::int64_t reads = 0;
    for (double c : read_array(vectors["num_occurrences"], source, "vectors.num_occurrences", rows)) {
      if (!(c >= 0 && c <= 9007199254740992.0 && std::floor(c) == c))  // 2^53: every such double is whole
        fail_input(source, "vectors.num_occurrences: expected whole numbers from 0 to 2^53");
      reads += static_cast<std::int64_t>(c);
      if (reads > (std::int64_t{1} << 53)) fail_input(source, "vectors.num_occurrences: more than 2^53 reads in all");
      set.num_occurrences.push_back(static_cast<std::int64_t>(c));
    }
  } else {
    set.num_occurrences.assign(rows, 1);
  }
  if (doc.contains("info") && doc["info"].is_object()) {
    set.info = doc["info"];
    if (set.info.contains("timing") && set.info["timing"].is_object()) {
      const json& t = set.info["timing"];
      auto number = [&](const char* key) -> std::optional<double> {
        if (t.contains(key) && t[key].is_number()) return t[key].get<double>();
        return std::nullopt;
      };
      set.timing.total_wall_us = number("total_wall_time_us").value_or(0);
      set.timing.wall_time_per_read_us = number("wall_time_per_read_us").value_or(0);
      // D-Wave's QPU timing names this the same way (microseconds).
      set.timing.qpu_anneal_time_per_sample_us = number("qpu_anneal_time_per_sample");
    }
  }
  return set;
}

}  // namespace

SampleSet sample_set_from_serializable(const json& doc, const std::string& source,
                                       const std::vector<std::string>& labels) {
  try {
    return read_sample_set(doc, source, labels);
  } catch (const json::exception& e) {
    // A member of the wrong type ("type": 3, "sample_packed": "yes", ...).
    const std::string text = e.what();
    const auto cut = text.find("] ");
    fail_input(source, "a member has the wrong type (" + (cut == std::string::npos ? text : text.substr(cut + 2)) + ")");
  }
}

SampleSet load_sample_set(const std::filesystem::path& path, const std::vector<std::string>& labels) {
  return sample_set_from_serializable(read_json_file(path), path.string(), labels);
}

void save_sample_set(const std::filesystem::path& path, const SampleSet& set) {
  write_text_file_atomically(path, to_serializable(set).dump() + "\n");
}

}  // namespace agvroute
