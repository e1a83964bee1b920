#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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
