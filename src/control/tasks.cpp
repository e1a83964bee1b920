#include "control/tasks.hpp"

#include <climits>

#include <fmt/format.h>

#include "control/seed_streams.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/rng.hpp"

namespace agvroute {

std::vector<Task> load_tasks(const std::filesystem::path& path, const Plant& plant) {
  const std::string source = path.string();
  nlohmann::json doc = read_json_file(path);
  const nlohmann::json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("tasks")) fail_input(source, "missing \"tasks\"");
    list = &doc["tasks"];
  }
  if (!list->is_array()) fail_input(source, "\"tasks\" must be an array");
  std::vector<Task> tasks;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const std::string where = fmt::format("{}: tasks[{}]", source, k);
    const auto& item = (*list)[k];
    if (!item.is_object() || !item.contains("pickup") || !item.contains("dropoff"))
      fail_input(where, "needs \"pickup\" and \"dropoff\" node ids");
    const auto id = item.find("id");
    if (id != item.end() &&
        (!id->is_number_integer() || (id->is_number_unsigned() ? id->get<std::uint64_t>() > INT_MAX
                                                               : id->get<std::int64_t>() < INT_MIN)))
      fail_input(where, fmt::format("\"id\" must be a whole number in {}..{}, got {}", INT_MIN, INT_MAX, id->dump()));
    Task task{id == item.end() ? static_cast<int>(k) : id->get<int>(), 0, 0};
    for (const char* key : {"pickup", "dropoff"}) {
      const nlohmann::json& node = item[key];
      if (!node.is_string() && !node.is_number_integer())
        fail_input(where, fmt::format("\"{}\" must be a node id (a whole number or a string), got {}", key, node.dump()));
      const int index = plant.find(node);
      if (index < 0) fail_input(where, fmt::format("unknown node id {}", node.dump()));
      if (!plant.node(index).station) fail_input(where, fmt::format("node {} is not a station", plant.id_text(index)));
      (key[0] == 'p' ? task.pickup : task.dropoff) = plant.node(index).id;
    }
    if (task.pickup == task.dropoff) fail_input(where, "pick-up and drop-off are the same station");
    tasks.push_back(task);
  }
  return tasks;
}

TaskSource::TaskSource(const Plant& plant, std::uint64_t seed, std::optional<std::vector<Task>> tasks)
    : plant_(plant), seed_(seed), tasks_(std::move(tasks)) {}

std::optional<Task> TaskSource::next() {
  if (tasks_) {
    if (next_ >= tasks_->size()) return std::nullopt;
    return (*tasks_)[next_++];
  }
  Rng rng(derive_seed(seed_, seed_stream::task_base + next_));
  const auto& stations = plant_.stations();
  const int p = static_cast<int>(rng.below(stations.size()));
  int d = static_cast<int>(rng.below(stations.size() - 1));
  if (d >= p) ++d;
  Task task{static_cast<int>(next_++), plant_.node(stations[p]).id, plant_.node(stations[d]).id};
  return task;
}

}  // namespace agvroute
