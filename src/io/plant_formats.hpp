#pragma once
// Plants drawn in other tools, converted to our plant JSON (plant/plant.hpp), and our plant
// written as a grid map for lifelong-MAPF planners.
//
// Grid maps put cell (row, col) at x = col, y = row, node id = row * width + col.
//  - movingai: MovingAI .map ("type octile", "height H", "width W", "map", H rows of W
//    characters). Free cells . G S E become nodes joined to their 4-neighbours by two-way
//    roads; @ O T W are blocked (W, water, cannot be entered from land). Cells marked E or S,
//    as in the League of Robot Runners maps, are the stations; a map with no marked cell lets
//    every free cell be a station, as MAPF benchmarks draw goals anywhere.
//  - rhcr-grid: RHCR's weighted .grid (Li et al., "Lifelong MAPF in large-scale warehouses",
//    AAAI 2021): "Grid size (x, y)", "rows,cols", a header, then one line per cell
//    "id,type,station,x,y,w0,w1,w2,w3,wait". A finite weight wk is a one-way arc of that many
//    metres to the cell id + move[k], move = [+1, -cols, -1, +cols] (RHCR's own order, named
//    NORTH, WEST, SOUTH, EAST in its header). Induct, Eject and Endpoint cells are stations.
//  - rhcr-map: RHCR's KIVA .map: "rows,cols", three count lines (endpoints, agents, max
//    time), then the rows: @ blocked, e endpoint (a station), r robot home, . travel; all
//    4-neighbour roads are two-way.
//  - opentcs: an openTCS plant model (XML, versions 0.0.x to 7): <point>s become nodes at
//    positionX/positionY (or xPosition/yPosition) in mm divided by 1000; each <path> becomes a
//    road of its length (mm, else the straight distance) rounded to whole metres (at least
//    1), split into 1 m arcs by Plant; one-way where maxReverseVelocity="0" (reverse only
//    where maxVelocity="0"); locked paths are left out. A point linked from a <location>
//    (<link point="..."/>) is a station.
// Every importer keeps the largest strongly connected part of the roads (a plant must let
// every node reach every station) and reports how many nodes it dropped.
//
// Limits, checked before anything is allocated (InputError naming the file and line): a grid
// side (rows, cols, height, width) from 1 to kMaxGridSide, at most kMaxGridCells cells; a
// road (RHCR weight, openTCS length or straight distance) at most kMaxRoadMetres; openTCS
// positions within +-kMaxPositionMm; at most kMaxImportedNodes nodes once long roads are split
// into 1 m arcs. A file whose first line plainly shows another format (an XML tag, "type
// octile", "Grid size", a KIVA "rows,cols") is refused with the --from to use.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "plant/plant.hpp"

namespace agvroute {

inline constexpr int kMaxGridSide = 10000;
inline constexpr long long kMaxGridCells = 1'048'576;  // 1024 x 1024
inline constexpr int kMaxRoadMetres = 10000;
inline constexpr double kMaxPositionMm = 1e9;  // 1000 km
inline constexpr long long kMaxImportedNodes = 1'048'576;

struct ImportedPlant {
  nlohmann::json plant;   // our plant JSON, already checked by Plant::from_json
  int dropped_nodes = 0;  // cells/points outside the largest strongly connected part
};

// `format`: movingai | rhcr-grid | rhcr-map | opentcs. `source` names the file in errors.
ImportedPlant import_plant(const std::string& text, const std::string& format, const std::string& source);
ImportedPlant import_plant_file(const std::filesystem::path& path, const std::string& format);
// The format the text's first non-blank line plainly shows (see above), or "".
std::string sniff_plant_format(const std::string& text);
// The format a file's name and first line suggest (.grid, .xml, .map with or without a
// "type" line), or "" when unsure.
std::string guess_plant_format(const std::filesystem::path& path, const std::string& text);

// Our plant as a MovingAI map or an RHCR .grid. Needs every node on an integer (x, y) cell,
// one node per cell and every arc between 4-neighbours; a MovingAI map also needs every road
// two-way and every pair of neighbouring nodes joined (a grid map joins them anyway). Throws
// InputError naming the node or arc that does not fit.
std::string export_movingai(const Plant& plant, const std::string& source);
std::string export_rhcr_grid(const Plant& plant, const std::string& source);

}  // namespace agvroute
