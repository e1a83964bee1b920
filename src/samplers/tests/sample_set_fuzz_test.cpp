// Seeded mutations of SampleSet files (ours, and dimod's packed form): each mutant loads or
// is refused with an InputError, never another exception, a crash or a hang.
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "samplers/sample_set.hpp"
#include "testing/mutation_fuzz.hpp"
#include "util/files.hpp"

using namespace agvroute;

TEST(SamplersSampleSetFuzz, MutatedSampleSetsLoadOrAreRefused) {
  SampleSet set;
  set.num_variables = 5;
  set.append({0, 1, 0, 1, 1}, 3.5);
  set.append({1, 0, 0, 0, 1}, -2.0, 4);
  set.info = {{"sampler", "sa"}, {"timing", {{"qpu_anneal_time_per_sample", 20.0}}}};
  nlohmann::json packed = to_serializable(set);
  packed["sample_packed"] = true;
  packed["sample_data"]["data"] = {{26}, {17}};
  packed["variable_labels"] = {4, 3, 2, 1, 0};
  const std::vector<std::string> seeds = {to_serializable(set).dump(), packed.dump(1)};
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("agvroute-sampleset-fuzz-" + std::to_string(::getpid()) + ".json");
  const auto report = fuzz::fuzz_loader(seeds, 1500, 0x5a5e, [&](const std::string& mutant) {
    write_text_file_atomically(file, mutant);
    load_sample_set(file);
  });
  std::filesystem::remove(file);
  EXPECT_TRUE(report.failures.empty()) << report.failures.size() << " failures; the first:\n" << report.failures[0];
  EXPECT_GT(report.refused, 0);
  EXPECT_GT(report.accepted, 0);
}
