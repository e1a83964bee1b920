// Seeded mutations of instance files: each mutant loads or is refused with an InputError,
// never another exception, a crash or a hang.
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "plant/plant.hpp"
#include "routing/problem.hpp"
#include "testing/mutation_fuzz.hpp"
#include "testing/random_instances.hpp"
#include "util/files.hpp"

using namespace agvroute;

TEST(InstanceFuzz, MutatedInstancesLoadOrAreRefused) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("agvroute-instance-fuzz-" + std::to_string(::getpid()) + ".json");
  const std::vector<std::string> seeds = {
      testkit::random_plant_problem(Plant::default_plant(), 7, 3, 3, 3).to_json().dump(),
      testkit::random_plant_problem(Plant::default_plant(), 8, 2, 2, 4).to_json().dump(1),
      R"({"format": "agvroute-problem/1", "horizon": 2, "agvs": [{"id": 0, "routes": [{"nodes": [4], "cost": 1,
          "claims": [[4, 1], [4, 2]]}, {"nodes": [4, 5], "cost": 0, "claims": [[4, 1], [5, 2]]}]},
          {"id": 1, "routes": [{"nodes": [5], "cost": 2, "claims": [[5, 1], [5, 2]]}]}]})"};
  const auto report = fuzz::fuzz_loader(seeds, 1500, 0x1257, [&](const std::string& mutant) {
    write_text_file_atomically(file, mutant);
    RoutingProblem::load(file.string());
  });
  std::filesystem::remove(file);
  EXPECT_TRUE(report.failures.empty()) << report.failures.size() << " failures; the first:\n" << report.failures[0];
  EXPECT_GT(report.refused, 0);
  EXPECT_GT(report.accepted, 0);
}
