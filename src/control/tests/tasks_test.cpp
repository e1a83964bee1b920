// The task file loader: type and range checks on every number, and seeded mutations that
// must load or be refused with an InputError.
#include <unistd.h>

#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "control/tasks.hpp"
#include "plant/plant.hpp"
#include "testing/mutation_fuzz.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

using namespace agvroute;

namespace {

class TaskFile {
 public:
  TaskFile()
      : path_(std::filesystem::temp_directory_path() / ("agvroute-tasks-" + std::to_string(::getpid()) + ".json")) {}
  ~TaskFile() { std::filesystem::remove(path_); }
  std::vector<Task> load(const std::string& text, const Plant& plant) const {
    write_text_file_atomically(path_, text);
    return load_tasks(path_, plant);
  }
  std::string error(const std::string& text, const Plant& plant) const {
    try {
      load(text, plant);
    } catch (const InputError& e) {
      const std::string what = e.what();
      return what.substr(what.find(": ") + 2);  // without the temporary path
    }
    return "";
  }

 private:
  std::filesystem::path path_;
};

}  // namespace

TEST(Tasks, NumbersAreCheckedForTypeAndRange) {
  const Plant plant = Plant::default_plant();
  const std::string a = plant.id_text(plant.stations()[0]), b = plant.id_text(plant.stations()[1]);
  const TaskFile file;
  auto task = [&](const std::string& id) {
    return fmt::format(R"({{"tasks": [{{"id": {}, "pickup": {}, "dropoff": {}}}]}})", id, a, b);
  };
  EXPECT_EQ(file.error(task("7"), plant), "");
  EXPECT_EQ(file.load(task("7"), plant)[0].id, 7);
  // A string id was an internal error; a huge one wrapped.
  EXPECT_EQ(file.error(task("\"t1\""), plant),
            "tasks[0]: \"id\" must be a whole number in -2147483648..2147483647, got \"t1\"");
  EXPECT_EQ(file.error(task("4294967303"), plant),
            "tasks[0]: \"id\" must be a whole number in -2147483648..2147483647, got 4294967303");
  EXPECT_EQ(file.error(fmt::format(R"([{{"pickup": {}, "dropoff": 4294967296}}])", a), plant),
            "tasks[0]: unknown node id 4294967296");
  EXPECT_NE(file.error(R"({"tasks": [{"id": 1e400, "pickup": 1, "dropoff": 2}]})", plant)
                .find("malformed JSON: number overflow parsing"),
            std::string::npos);
}

TEST(TasksFuzz, MutatedTaskFilesLoadOrAreRefused) {
  const Plant plant = Plant::default_plant();
  const auto& s = plant.stations();
  const std::vector<std::string> seeds = {
      fmt::format(R"({{"tasks": [{{"id": 0, "pickup": {}, "dropoff": {}}}, {{"pickup": {}, "dropoff": {}}}]}})",
                  plant.id_text(s[0]), plant.id_text(s[1]), plant.id_text(s[2]), plant.id_text(s[0])),
      fmt::format(R"([{{"pickup": {}, "dropoff": {}, "id": 5}}])", plant.id_text(s[3]), plant.id_text(s[4]))};
  const TaskFile file;
  const auto report =
      fuzz::fuzz_loader(seeds, 1500, 0x7a5c, [&](const std::string& mutant) { file.load(mutant, plant); });
  EXPECT_TRUE(report.failures.empty()) << report.failures.size() << " failures; the first:\n" << report.failures[0];
  EXPECT_GT(report.refused, 0);
  EXPECT_GT(report.accepted, 0);
}
