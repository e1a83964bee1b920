#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "control/checker.hpp"
#include "control/simulator.hpp"
#include "render/render.hpp"
#include "solvers/solver.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

using namespace agvroute;
using nlohmann::json;

namespace {

int count_of(const std::string& text, const std::string& needle) {
  int count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + needle.size())) ++count;
  return count;
}

// Stations 0 and 5 joined by a two-way road of 4 m; a one-way loop back through node 9.
Plant small_two_way_plant() {
  return Plant::from_json(json::parse(R"({"name": "two-way demo",
    "nodes": [{"id": 0, "x": 0, "y": 0, "station": true}, {"id": 5, "x": 4, "y": 0, "station": true},
              {"id": 9, "x": 4, "y": 2}],
    "edges": [{"from": 0, "to": 5, "length": 4, "bidirectional": true},
              {"from": 5, "to": 9, "length": 2}, {"from": 9, "to": 0, "length": 5}]})"),
                          "two-way.json");
}

struct Shapes {
  int stations, circles, midpoints, intersections, arrows, two_way_lines, labels;
};
Shapes shapes_in(const std::string& svg) {
  return {count_of(svg, "<rect class=\"station\""), count_of(svg, "<circle"), count_of(svg, "class=\"midpoint\""),
          count_of(svg, "class=\"intersection\""), count_of(svg, "marker-end=\"url(#arrow)\""),
          count_of(svg, "class=\"twoway\""), count_of(svg, "<text class=\"label\"")};
}

int one_way_arcs(const Plant& plant) {
  int count = 0;
  for (const Arc& arc : plant.arcs()) count += !plant.segment_is_two_way(arc.segment);
  return count;
}
int two_way_segments(const Plant& plant) {
  int count = 0;
  for (int s = 0; s < plant.num_segments(); ++s) count += plant.segment_is_two_way(s);
  return count;
}

// A simulation directory as `agvroute simulate --out` writes it.
std::filesystem::path write_simulation(const std::string& name, int agvs, int iterations) {
  const Plant plant = Plant::default_plant();
  auto solver = make_controller("greedy", {});
  SimulationConfig config;
  config.agvs = agvs;
  config.iterations = iterations;
  const SimulationResult result = simulate(plant, *solver, config);
  const auto dir = std::filesystem::temp_directory_path() / ("agvroute_render_test_" + name);
  std::filesystem::remove_all(dir);
  write_text_file_atomically(dir / "plant.json", plant.to_json().dump(1) + "\n");
  write_text_file_atomically(dir / "trace.json", trace_json(result).dump() + "\n");
  write_text_file_atomically(dir / "summary.json", summary_json(result).dump(2) + "\n");
  return dir;
}

std::string load_error(const std::filesystem::path& dir) {
  try {
    load_replay(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string embedded_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) return "";
  const std::size_t end = html.find("</script>", begin);
  return html.substr(begin + open.size(), end - begin - open.size());
}

}  // namespace

TEST(RenderPlant, DefaultPlantHasOneShapePerNodeAndAnArrowPerOneWayArc) {
  const Plant plant = Plant::default_plant();
  const Shapes shapes = shapes_in(plant_svg(plant));
  EXPECT_EQ(shapes.stations, static_cast<int>(plant.stations().size()));
  EXPECT_EQ(shapes.circles, plant.num_nodes() - static_cast<int>(plant.stations().size()));
  EXPECT_EQ(shapes.intersections, 24);  // the 6 x 4 grid; everything else lies along a road
  EXPECT_EQ(shapes.arrows, one_way_arcs(plant));
  EXPECT_EQ(shapes.arrows, plant.num_arcs());  // the default floor is all one-way
  EXPECT_EQ(shapes.two_way_lines, 0);
  EXPECT_EQ(shapes.labels, 0);
}

TEST(RenderPlant, TwoWayRoadsArePlainLinesOncePerSegment) {
  const Plant plant = small_two_way_plant();
  const Shapes shapes = shapes_in(plant_svg(plant));
  EXPECT_EQ(two_way_segments(plant), 4);
  EXPECT_EQ(shapes.two_way_lines, 4);
  EXPECT_EQ(shapes.arrows, one_way_arcs(plant));
  EXPECT_EQ(shapes.arrows, 7);
  EXPECT_EQ(shapes.stations, 2);
  EXPECT_EQ(shapes.intersections, 1);  // node 9, a corner
  EXPECT_EQ(shapes.midpoints, plant.num_nodes() - 3);
}

TEST(RenderPlant, LabelsOnRequestNameEveryNode) {
  const Plant plant = small_two_way_plant();
  SvgOptions options;
  options.labels = true;
  const std::string svg = plant_svg(plant, options);
  EXPECT_EQ(shapes_in(svg).labels, plant.num_nodes());
  EXPECT_NE(svg.find(">9</text>"), std::string::npos);
}

TEST(RenderPlant, OutputIsDeterministicAndStandaloneOnlyWhenAsked) {
  const Plant plant = Plant::default_plant();
  EXPECT_EQ(plant_svg(plant), plant_svg(plant));
  EXPECT_EQ(plant_svg(plant).rfind("<?xml", 0), 0u);
  SvgOptions inline_options;
  inline_options.standalone = false;
  EXPECT_EQ(plant_svg(plant, inline_options).find("http://"), std::string::npos);
}

TEST(RenderPlant, FlipsYSoThatNorthIsUp) {
  const Plant plant = small_two_way_plant();
  const PlantLayout layout = layout_plant(plant, 10);
  const int low = plant.index_of(5), high = plant.index_of(9);  // same x, y = 0 and y = 2
  EXPECT_DOUBLE_EQ(layout.x[low], layout.x[high]);
  EXPECT_NEAR(layout.y[low] - layout.y[high], 20, 1e-9);
  for (int v = 0; v < plant.num_nodes(); ++v) {
    EXPECT_GT(layout.x[v], 0);
    EXPECT_LT(layout.x[v], layout.width);
    EXPECT_GT(layout.y[v], 0);
    EXPECT_LT(layout.y[v], layout.height);
  }
}

TEST(RenderPlant, MidpointsAreNodesOnAStraightRoad) {
  const Plant plant = Plant::default_plant();
  EXPECT_TRUE(draws_as_midpoint(plant, plant.index_of(24)));   // between 0 and 1, beside station 26
  EXPECT_FALSE(draws_as_midpoint(plant, plant.index_of(0)));   // corner
  EXPECT_FALSE(draws_as_midpoint(plant, plant.index_of(1)));   // T junction
  EXPECT_FALSE(draws_as_midpoint(plant, plant.index_of(26)));  // station
}

TEST(RenderReplay, PageIsSelfContainedAndCarriesTheRun) {
  const auto dir = write_simulation("page", 6, 12);
  const Replay replay = load_replay(dir);
  const std::string html = replay_html(replay);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find(" src="), std::string::npos);
  EXPECT_EQ(html.find("{{"), std::string::npos);  // every placeholder filled
  EXPECT_NE(html.find("<svg class=\"plant\""), std::string::npos);

  const json data = json::parse(embedded_data(html));
  const json summary = read_json_file(dir / "summary.json");
  EXPECT_EQ(data["agvs"], 6);
  EXPECT_EQ(data["steps"], 12 * summary["horizon"].get<int>());
  EXPECT_EQ(data["summary"], summary);
  EXPECT_EQ(data["node_ids"].size(), static_cast<std::size_t>(replay.plant.num_nodes()));
  EXPECT_EQ(data["events"].size(), 6 * replay.events.size());
  int completed = 0;
  for (const ReplayEvent& e : replay.events) completed += e.type == ReplayEvent::kCompleted;
  EXPECT_EQ(completed, summary["completed_tasks"].get<int>());
  const std::size_t positions = (replay.steps() + 1) * replay.agvs();
  EXPECT_EQ(data["position_bytes"], 1);
  EXPECT_EQ(data["positions"].get<std::string>().size(), (positions + 2) / 3 * 4);
  // One byte per AGV-step plus the page itself: nowhere near the JSON trace's size per step.
  EXPECT_LT(html.size(), 60'000 + 3 * positions + 40 * replay.events.size());
}

TEST(RenderReplay, MissingOrBrokenFilesAreNamed) {
  const auto dir = write_simulation("broken", 3, 2);
  std::filesystem::remove(dir / "summary.json");
  EXPECT_NE(load_error(dir).find("summary.json: missing"), std::string::npos) << load_error(dir);

  write_text_file_atomically(dir / "summary.json", "{\"agvs\": 4, \"completed_tasks\": 0}");
  EXPECT_NE(load_error(dir).find("summary.json: \"agvs\" is 4 but trace.json has 3 AGVs"), std::string::npos)
      << load_error(dir);

  json trace = read_json_file(dir / "trace.json");
  const json original = trace["positions"][1][2];
  trace["positions"][1][2] = 999;
  write_text_file_atomically(dir / "trace.json", trace.dump());
  EXPECT_NE(load_error(dir).find("trace.json: positions[1][2]: node id 999 is not in plant.json"), std::string::npos)
      << load_error(dir);

  trace["positions"][1][2] = original;
  trace["events"][0]["type"] = "teleported";
  write_text_file_atomically(dir / "trace.json", trace.dump());
  EXPECT_NE(load_error(dir).find("trace.json: events[0]: \"type\" must be"), std::string::npos) << load_error(dir);

  write_text_file_atomically(dir / "trace.json", "{\"format\": ");
  EXPECT_NE(load_error(dir).find("trace.json: malformed JSON"), std::string::npos) << load_error(dir);
}

TEST(RenderReplay, TraceJumpsAlongNoArcAreRefused) {
  const auto dir = write_simulation("jump", 2, 2);
  json trace = read_json_file(dir / "trace.json");
  trace["positions"][1][0] = 23;  // far corner of the grid: no arc reaches it in one step
  trace["positions"][0][0] = 0;
  write_text_file_atomically(dir / "trace.json", trace.dump());
  EXPECT_NE(load_error(dir).find("along no arc"), std::string::npos) << load_error(dir);
}

TEST(RenderCli, BadSimulationDirectoryExitsTwoAndWritesNothing) {
  const auto dir = write_simulation("cli", 2, 2);
  std::filesystem::remove(dir / "trace.json");
  const auto out = dir / "replay.html";
  const std::string command = std::string(AGVROUTE_BINARY) + " render replay " + dir.string() + " --out " +
                              out.string() + " 2>" + (dir / "stderr.txt").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string message = read_text_file(dir / "stderr.txt");
  EXPECT_EQ(count_of(message, "\n"), 1) << message;
  EXPECT_NE(message.find("trace.json: missing"), std::string::npos) << message;
}

TEST(RenderReplay, PlantNamesCannotBreakOutOfTheirElements) {
  const auto dir = write_simulation("names", 2, 2);
  json plant = read_json_file(dir / "plant.json");
  plant["name"] = "a<b & \"c\" </script>{{DATA_JSON}}";
  write_text_file_atomically(dir / "plant.json", plant.dump());
  const Replay replay = load_replay(dir);
  const std::string html = replay_html(replay);
  EXPECT_EQ(count_of(html, "</script>"), 2);  // the data's and the player's, nothing else
  EXPECT_NE(html.find("<title>agvroute replay: a&lt;b &amp; &quot;c&quot; &lt;/script&gt;"), std::string::npos);
  EXPECT_EQ(json::parse(embedded_data(html))["title"], plant["name"]);
  EXPECT_NE(plant_svg(replay.plant).find("<title>a&lt;b &amp;"), std::string::npos);
}

namespace {

// A ring of named points (openTCS style), two-way, with a station at every corner.
Plant named_ring_plant() {
  return Plant::from_json(json::parse(R"({"name": "named ring",
    "nodes": [{"id": "Point-0001", "x": 0, "y": 0, "station": true}, {"id": "Point-0002", "x": 3, "y": 0, "station": true},
              {"id": "<w&1>", "x": 3, "y": 3, "station": true}, {"id": 4, "x": 0, "y": 3, "station": true}],
    "edges": [{"from": "Point-0001", "to": "Point-0002", "length": 3, "bidirectional": true},
              {"from": "Point-0002", "to": "<w&1>", "length": 3, "bidirectional": true},
              {"from": "<w&1>", "to": 4, "length": 3, "bidirectional": true},
              {"from": 4, "to": "Point-0001", "length": 3, "bidirectional": true}]})"),
                          "named.json");
}

}  // namespace

TEST(RenderStringIds, LabelsShowTheIdsEscaped) {
  const Plant plant = named_ring_plant();
  SvgOptions options;
  options.labels = true;
  const std::string svg = plant_svg(plant, options);
  EXPECT_EQ(shapes_in(svg).labels, plant.num_nodes());
  EXPECT_NE(svg.find(">Point-0001</text>"), std::string::npos);
  EXPECT_NE(svg.find(">Point-0001~Point-0002/2</text>"), std::string::npos);  // a mid-point's derived name
  EXPECT_NE(svg.find(">&lt;w&amp;1&gt;</text>"), std::string::npos);
  EXPECT_EQ(svg.find("<w&1>"), std::string::npos);
}

TEST(RenderStringIds, ReplayReadsAndShowsStringIds) {
  const Plant plant = named_ring_plant();
  auto solver = make_controller("greedy", {});
  SimulationConfig config;
  config.agvs = 3;
  config.iterations = 20;
  // Tasks name stations by their ids, strings or integers ("4" is the text of 4).
  const auto tasks_file = std::filesystem::temp_directory_path() / "agvroute_render_test_named_tasks.json";
  write_text_file_atomically(tasks_file, R"([{"pickup": "Point-0001", "dropoff": "<w&1>"}, {"pickup": 4, "dropoff": "Point-0002"},
    {"pickup": "4", "dropoff": "Point-0001"}])");
  config.tasks = load_tasks(tasks_file, plant);
  std::filesystem::remove(tasks_file);
  ASSERT_EQ(config.tasks->size(), 3u);
  EXPECT_EQ((*config.tasks)[2].pickup, plant.node(plant.find(json(4))).id);
  const SimulationResult result = simulate(plant, *solver, config);
  ASSERT_EQ(result.completed_tasks, 3);
  const json trace = trace_json(result);
  // The trace names nodes by their ids: strings stay strings, integers stay integers.
  bool saw_string = false, saw_integer = false;
  for (const auto& row : trace["positions"])
    for (const auto& id : row) {
      EXPECT_GE(plant.find(id), 0) << id;
      saw_string = saw_string || id.is_string();
      saw_integer = saw_integer || id.is_number_integer();
    }
  EXPECT_TRUE(saw_string);
  // The trace lists the tasks in hand-out order, which the dispatch chooses: find the first one.
  bool listed = false;
  for (const auto& task : trace["tasks"]) listed = listed || (task["pickup"] == "Point-0001" && task["dropoff"] == "<w&1>");
  EXPECT_TRUE(listed);
  EXPECT_EQ(trace["tasks"][1]["pickup"], 4);
  EXPECT_TRUE(replay_trace(plant, trace).errors.empty());
  for (const auto& task : trace["tasks"]) {
    EXPECT_TRUE(plant.node(plant.find(task["pickup"])).station);
    EXPECT_TRUE(plant.node(plant.find(task["dropoff"])).station);
  }
  (void)saw_integer;

  const auto dir = std::filesystem::temp_directory_path() / "agvroute_render_test_named";
  std::filesystem::remove_all(dir);
  write_text_file_atomically(dir / "plant.json", plant.to_json().dump(1) + "\n");
  write_text_file_atomically(dir / "trace.json", trace.dump() + "\n");
  write_text_file_atomically(dir / "summary.json", summary_json(result).dump(2) + "\n");
  const Replay replay = load_replay(dir);
  EXPECT_EQ(replay.agvs(), 3);
  const std::string html = replay_html(replay);
  const json data = json::parse(embedded_data(html));
  ASSERT_EQ(data["node_ids"].size(), static_cast<std::size_t>(plant.num_nodes()));
  EXPECT_EQ(data["node_ids"][0], "Point-0001");
  EXPECT_EQ(data["node_ids"][3], 4);
  EXPECT_EQ(data["node_ids"][4], "Point-0001~Point-0002/1");
  EXPECT_EQ(embedded_data(html).find("<w"), std::string::npos);  // "<" is escaped inside the script

  // A trace naming a node the plant does not have is refused, naming it.
  json bad = trace;
  bad["positions"][1][0] = "Point-9999";
  write_text_file_atomically(dir / "trace.json", bad.dump() + "\n");
  EXPECT_NE(load_error(dir).find("positions[1][0]: node id \"Point-9999\" is not in plant.json"), std::string::npos)
      << load_error(dir);
  std::filesystem::remove_all(dir);
}
