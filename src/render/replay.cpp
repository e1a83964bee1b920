// Reading a simulation directory and packing it into the replay page (replay_template.html).
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "render/render.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::embedded {
extern const std::string_view replay_template_html;
}

namespace agvroute {

namespace {

using nlohmann::json;

// Reads a JSON file that must exist; a missing file is named in the error.
json read_required_json(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) fail_input(path.string(), "missing (run `agvroute simulate --out DIR`)");
  return read_json_file(path);
}

int integer_at(const json& object, const char* key, const std::string& file, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number_integer())
    fail_input(file, fmt::format("{}\"{}\" must be an integer", where, key));
  return it->get<int>();
}

int node_index(const Plant& plant, const json& id, const std::string& file, const std::string& where) {
  if (!id.is_number_integer() && !id.is_string())
    fail_input(file, where + ": node ids must be whole numbers or strings");
  const int index = plant.find(id);
  if (index < 0) fail_input(file, fmt::format("{}: node id {} is not in plant.json", where, id.dump()));
  return index;
}

std::vector<std::vector<int>> read_positions(const Plant& plant, const json& trace, const std::string& file) {
  const auto it = trace.find("positions");
  if (it == trace.end() || !it->is_array() || it->empty())
    fail_input(file, "\"positions\" must be a non-empty list of steps");
  std::vector<std::vector<int>> positions;
  for (std::size_t t = 0; t < it->size(); ++t) {
    const json& row = (*it)[t];
    const std::string where = fmt::format("positions[{}]", t);
    if (!row.is_array() || row.empty()) fail_input(file, where + ": must be a non-empty list of node ids");
    if (t > 0 && row.size() != positions.front().size())
      fail_input(file, fmt::format("{}: {} AGVs, but positions[0] has {}", where, row.size(), positions.front().size()));
    std::vector<int> step;
    for (std::size_t i = 0; i < row.size(); ++i) {
      step.push_back(node_index(plant, row[i], file, fmt::format("{}[{}]", where, i)));
      if (t > 0) {
        const int before = positions.back()[i];
        if (before != step.back() && plant.arc_between(before, step.back()) < 0)
          fail_input(file, fmt::format("{}[{}]: AGV {} moves from node {} to node {} along no arc of plant.json", where,
                                       i, i, plant.id_text(before), plant.id_text(step.back())));
      }
    }
    positions.push_back(std::move(step));
  }
  return positions;
}

// Events, each carrying its task's stations: the k-th "assigned" event hands out tasks[k].
std::vector<ReplayEvent> read_events(const Plant& plant, const json& trace, int agvs, int steps,
                                     const std::string& file) {
  const auto tasks = trace.find("tasks");
  const auto events = trace.find("events");
  if (tasks == trace.end() || !tasks->is_array()) fail_input(file, "\"tasks\" must be a list");
  if (events == trace.end() || !events->is_array()) fail_input(file, "\"events\" must be a list");
  std::vector<ReplayEvent> out;
  std::vector<int> current(agvs, -1);  // per AGV: index into tasks of the task it holds
  std::size_t handed_out = 0;
  for (std::size_t k = 0; k < events->size(); ++k) {
    const json& e = (*events)[k];
    const std::string where = fmt::format("events[{}]: ", k);
    if (!e.is_object()) fail_input(file, where + "must be an object");
    ReplayEvent event;
    event.t = integer_at(e, "t", file, where);
    event.agv = integer_at(e, "agv", file, where);
    event.task = integer_at(e, "task", file, where);
    if (event.t < 0 || event.t > steps) fail_input(file, fmt::format("{}t = {} is outside 0..{}", where, event.t, steps));
    if (!out.empty() && event.t < out.back().t) fail_input(file, where + "events must be in time order");
    if (event.agv < 0 || event.agv >= agvs)
      fail_input(file, fmt::format("{}agv = {} is outside 0..{}", where, event.agv, agvs - 1));
    const auto type = e.find("type");
    const std::string type_name = type != e.end() && type->is_string() ? type->get<std::string>() : "";
    if (type_name == "assigned") {
      event.type = ReplayEvent::kAssigned;
      if (handed_out >= tasks->size()) fail_input(file, where + "more \"assigned\" events than tasks");
      current[event.agv] = static_cast<int>(handed_out++);
    } else if (type_name == "picked_up" || type_name == "completed") {
      event.type = type_name == "picked_up" ? ReplayEvent::kPickedUp : ReplayEvent::kCompleted;
    } else {
      fail_input(file, where + "\"type\" must be assigned, picked_up or completed");
    }
    if (current[event.agv] < 0) fail_input(file, fmt::format("{}AGV {} holds no task", where, event.agv));
    const json& task = (*tasks)[current[event.agv]];
    const std::string task_where = fmt::format("tasks[{}]", current[event.agv]);
    if (!task.is_object()) fail_input(file, task_where + ": must be an object");
    if (integer_at(task, "id", file, task_where + ": ") != event.task)
      fail_input(file, fmt::format("{}task {} is not the task AGV {} holds ({})", where, event.task, event.agv,
                                   task.at("id").get<int>()));
    event.pickup = node_index(plant, task.value("pickup", json()), file, task_where + ".pickup");
    event.dropoff = node_index(plant, task.value("dropoff", json()), file, task_where + ".dropoff");
    if (event.type == ReplayEvent::kCompleted) current[event.agv] = -1;
    out.push_back(event);
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t chunk = 0;
    for (std::size_t k = 0; k < 3; ++k)
      chunk = (chunk << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(chunk >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

double tenth(double value) { return std::round(value * 10) / 10; }

// Substitutes each {{KEY}} of the template once; the inserted text is never scanned again.
std::string fill_template(std::string_view text, const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find("{{", at);
    if (open == std::string_view::npos) break;
    const std::size_t close = text.find("}}", open);
    if (close == std::string_view::npos) break;
    const std::string_view key = text.substr(open + 2, close - open - 2);
    out.append(text.substr(at, open - at));
    bool found = false;
    for (const auto& [name, value] : values)
      if (key == name) {
        out += value;
        found = true;
      }
    if (!found) out.append(text.substr(open, close + 2 - open));
    at = close + 2;
  }
  out.append(text.substr(at));
  return out;
}

}  // namespace

Replay load_replay(const std::filesystem::path& simdir) {
  const std::filesystem::path plant_file = simdir / "plant.json", trace_file = simdir / "trace.json",
                              summary_file = simdir / "summary.json";
  read_required_json(plant_file);  // a missing plant is reported as such, not as unreadable
  Replay replay{Plant::load(plant_file), 1, 1, {}, {}, {}};
  const json trace = read_required_json(trace_file);
  const std::string trace_name = trace_file.string();
  if (!trace.is_object() || trace.value("format", "") != "agvroute-trace/1")
    fail_input(trace_name, "not an agvroute trace (\"format\" must be \"agvroute-trace/1\")");
  replay.horizon = integer_at(trace, "horizon", trace_name, "");
  if (replay.horizon < 1) fail_input(trace_name, "\"horizon\" must be at least 1");
  const auto step_seconds = trace.find("step_seconds");
  if (step_seconds == trace.end() || !step_seconds->is_number() || step_seconds->get<double>() <= 0)
    fail_input(trace_name, "\"step_seconds\" must be a positive number");
  replay.step_seconds = step_seconds->get<double>();
  replay.positions = read_positions(replay.plant, trace, trace_name);
  replay.events = read_events(replay.plant, trace, replay.agvs(), replay.steps(), trace_name);

  replay.summary = read_required_json(summary_file);
  const std::string summary_name = summary_file.string();
  if (!replay.summary.is_object()) fail_input(summary_name, "must be a JSON object");
  integer_at(replay.summary, "completed_tasks", summary_name, "");
  if (integer_at(replay.summary, "agvs", summary_name, "") != replay.agvs())
    fail_input(summary_name, fmt::format("\"agvs\" is {} but trace.json has {} AGVs",
                                         replay.summary["agvs"].get<int>(), replay.agvs()));
  return replay;
}

std::string replay_html(const Replay& replay) {
  const Plant& plant = replay.plant;
  SvgOptions svg;
  svg.labels = true;  // hidden by the page until asked for
  svg.standalone = false;
  const PlantLayout layout = layout_plant(plant, svg.pixels_per_metre);

  json node_xy = json::array(), node_ids = json::array(), arcs = json::array();
  for (int v = 0; v < plant.num_nodes(); ++v) {
    node_xy.push_back(tenth(layout.x[v]));
    node_xy.push_back(tenth(layout.y[v]));
    node_ids.push_back(plant.id_json(v));
  }
  for (const Arc& arc : plant.arcs()) {
    arcs.push_back(arc.from);
    arcs.push_back(arc.to);
    arcs.push_back(arc.segment);
  }
  // Node indices packed little-endian, one byte each when the plant is small enough.
  const int bytes_per_position = plant.num_nodes() <= 256 ? 1 : 2;
  std::string packed;
  packed.reserve(replay.positions.size() * replay.agvs() * bytes_per_position);
  for (const auto& step : replay.positions)
    for (int node : step) {
      packed += static_cast<char>(node & 0xff);
      if (bytes_per_position == 2) packed += static_cast<char>((node >> 8) & 0xff);
    }
  json events = json::array();
  for (const ReplayEvent& e : replay.events)
    for (int value : {e.t, e.agv, static_cast<int>(e.type), e.task, e.pickup, e.dropoff}) events.push_back(value);

  const json data = {{"title", plant.name().empty() ? "plant" : plant.name()},
                     {"summary", replay.summary},
                     {"agvs", replay.agvs()},
                     {"steps", replay.steps()},
                     {"horizon", replay.horizon},
                     {"step_seconds", replay.step_seconds},
                     {"node_xy", node_xy},
                     {"node_ids", node_ids},
                     {"arcs", arcs},
                     {"segments", plant.num_segments()},
                     {"metre_px", svg.pixels_per_metre},
                     {"position_bytes", bytes_per_position},
                     {"positions", base64(packed)},
                     {"events", events}};
  // Inside <script>, "</" could end the element early; "<" only ever occurs inside JSON
  // strings, where \u003c means the same.
  std::string data_text;
  for (char c : data.dump()) {
    if (c == '<') data_text += "\\u003c";
    else data_text += c;
  }
  return fill_template(embedded::replay_template_html,
                       {{"TITLE", xml_escape(data["title"].get<std::string>())},
                        {"PLANT_SVG", plant_svg(plant, svg)},
                        {"DATA_JSON", data_text}});
}

}  // namespace agvroute
