#pragma once
// Pictures of plants and simulations: the plant as an SVG drawing in the style of the paper's
// figures (Haba, Ohzeki & Tanaka, Sci. Rep. 2022, Fig. 1 and 4), and a self-contained HTML
// page that replays a simulation directory written by `agvroute simulate --out`.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "plant/plant.hpp"

namespace agvroute {

struct SvgOptions {
  bool labels = false;              // node ids beside the nodes
  double pixels_per_metre = 48;
  bool standalone = true;           // XML prolog and namespace; off when inlined in HTML
};

// Plant files do not say which nodes are mere points along a road, so the drawing decides:
// a generated mid-point, or a non-station node with exactly two road neighbours lying on a
// straight line through it. Everything else that is not a station is an intersection.
bool draws_as_midpoint(const Plant& plant, int node);

// Text made safe inside XML and HTML elements and attributes (&, <, > and ").
std::string xml_escape(const std::string& text);

// Where each node (by index) sits in the drawing, in pixels, with y pointing down.
struct PlantLayout {
  double width = 0, height = 0, scale = 0;
  std::vector<double> x, y;
};
PlantLayout layout_plant(const Plant& plant, double pixels_per_metre);

// Circles for intersections (mid-points smaller), squares for stations, an arrow per one-way
// arc and one plain line per two-way road. The same plant gives byte-identical output.
std::string plant_svg(const Plant& plant, const SvgOptions& options = {});

// A simulation directory, read and checked: positions are node indices.
struct ReplayEvent {
  enum Type { kAssigned = 0, kPickedUp = 1, kCompleted = 2, kReleased = 3 };
  int t = 0, agv = 0;
  Type type = kAssigned;
  int task = 0;
  int pickup = 0, dropoff = 0;  // node indices of the event's task
};
struct Replay {
  Plant plant;
  nlohmann::json faults;  // trace.json's "faults" (control/faults.hpp), or null
  int horizon = 1;
  double step_seconds = 1;
  std::vector<std::vector<int>> positions;  // [t][agv], t = 0 .. steps
  std::vector<ReplayEvent> events;
  nlohmann::json summary;
  int agvs() const { return positions.empty() ? 0 : static_cast<int>(positions.front().size()); }
  int steps() const { return static_cast<int>(positions.size()) - 1; }
};

// Reads SIMDIR/plant.json, trace.json and summary.json. Anything missing or inconsistent
// (unknown node ids, jumps along no arc, events out of order) is an InputError naming the file.
Replay load_replay(const std::filesystem::path& simdir);

// One HTML file with no outside references: the plant drawing inline, the data as embedded
// JSON (positions packed as base64 bytes) and the player script.
std::string replay_html(const Replay& replay);

}  // namespace agvroute
