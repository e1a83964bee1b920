#include "io/plant_formats.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "io/text.hpp"
#include "plant/strong_components.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute {

using nlohmann::json;
using namespace io_text;

namespace {

// ------------------------------------------------------------------ draft plant
// What every importer produces before the roads are merged and checked: nodes and directed
// arcs of whole-metre length between them.
struct DraftNode {
  int id = 0;
  double x = 0, y = 0;
  bool station = false;
  std::string name;  // the other tool's name for it, kept in the JSON for traceability
  bool parking = false;  // openTCS: a PARK_POSITION point
};

struct DraftArc {
  int from = 0, to = 0;  // indices into Draft::nodes
  int length = 1;
  std::string origin;  // where it came from, for errors
};

struct Draft {
  std::string name;
  std::vector<DraftNode> nodes;
  std::vector<DraftArc> arcs;
};

ImportedPlant finish(const Draft& draft, const std::string& source) {
  const int n = static_cast<int>(draft.nodes.size());
  if (n == 0) fail_input(source, "no free cell or point to make a plant of");
  std::vector<std::vector<int>> out(n);
  for (const DraftArc& a : draft.arcs) out[a.from].push_back(a.to);
  const std::vector<int> component = strong_components(out).of;
  std::map<int, int> sizes;
  for (int c : component) ++sizes[c];
  int keep = component[0];
  for (int v = 0; v < n; ++v)
    if (sizes[component[v]] > sizes[keep]) keep = component[v];

  ImportedPlant result;
  json nodes = json::array();
  int stations = 0;
  for (const DraftNode& node : draft.nodes) {
    if (component[&node - draft.nodes.data()] != keep) {
      ++result.dropped_nodes;
      continue;
    }
    json j = {{"id", node.id}, {"x", node.x}, {"y", node.y}};
    if (node.station) {
      j["station"] = true;
      ++stations;
    }
    if (node.parking) j["parking"] = true;
    if (!node.name.empty()) j["name"] = node.name;
    nodes.push_back(std::move(j));
  }
  if (stations < 2)
    fail_input(source, fmt::format("the largest connected part of the roads ({} nodes) holds {} station(s); a plant "
                                   "needs at least two",
                                   sizes[keep], stations));

  // A pair of opposite arcs of one length is one two-way road (AGVs cannot pass on it).
  std::map<std::pair<int, int>, std::size_t> arc_of;
  for (std::size_t k = 0; k < draft.arcs.size(); ++k) {
    const DraftArc& a = draft.arcs[k];
    if (component[a.from] != keep || component[a.to] != keep) continue;
    if (auto [it, fresh] = arc_of.emplace(std::pair{a.from, a.to}, k); !fresh)
      fail_input(source, fmt::format("{} and {} both lead from {} to {}", draft.arcs[it->second].origin, a.origin,
                                     draft.nodes[a.from].id, draft.nodes[a.to].id));
  }
  json edges = json::array();
  long long nodes_with_midpoints = static_cast<long long>(nodes.size());
  std::vector<bool> written(draft.arcs.size(), false);
  for (const auto& [key, k] : arc_of) {
    if (written[k]) continue;
    written[k] = true;
    const DraftArc& a = draft.arcs[k];
    json e = {{"from", draft.nodes[a.from].id}, {"to", draft.nodes[a.to].id}};
    if (a.length != 1) e["length"] = a.length;
    auto reverse = arc_of.find({a.to, a.from});
    if (reverse != arc_of.end() && draft.arcs[reverse->second].length == a.length) {
      written[reverse->second] = true;
      e["bidirectional"] = true;
    }
    edges.push_back(std::move(e));
    nodes_with_midpoints += a.length - 1;
  }
  if (nodes_with_midpoints > kMaxImportedNodes)
    fail_input(source, fmt::format("splitting the roads into 1 m arcs gives {} nodes, more than the limit of {}",
                                   nodes_with_midpoints, kMaxImportedNodes));
  result.plant = {{"name", draft.name}, {"nodes", nodes}, {"edges", edges}};
  Plant::from_json(result.plant, source);  // the same checks as any plant file
  return result;
}

// ------------------------------------------------------------------ grid maps
struct CellGrid {
  int rows = 0, cols = 0;
  std::vector<bool> free, station;
  int id(int r, int c) const { return r * cols + c; }  // < kMaxGridCells, so no overflow
};

// Free cells become nodes, and each pair of free 4-neighbours a two-way road.
Draft draft_from_cells(const CellGrid& grid, const std::string& name) {
  Draft draft;
  draft.name = name;
  std::vector<int> node_of(static_cast<std::size_t>(grid.rows) * grid.cols, -1);
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c)
      if (grid.free[grid.id(r, c)]) {
        node_of[grid.id(r, c)] = static_cast<int>(draft.nodes.size());
        draft.nodes.push_back({grid.id(r, c), double(c), double(r), grid.station[grid.id(r, c)], ""});
      }
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      const int u = node_of[grid.id(r, c)];
      if (u < 0) continue;
      for (auto [dr, dc] : {std::pair{0, 1}, std::pair{1, 0}}) {
        if (r + dr >= grid.rows || c + dc >= grid.cols) continue;
        const int v = node_of[grid.id(r + dr, c + dc)];
        if (v < 0) continue;
        const std::string origin = fmt::format("cells ({}, {}) and ({}, {})", r, c, r + dr, c + dc);
        draft.arcs.push_back({u, v, 1, origin});
        draft.arcs.push_back({v, u, 1, origin});
      }
    }
  return draft;
}

std::string stem_of(const std::string& source) { return std::filesystem::path(source).stem().string(); }

int grid_side(const std::string& text, const std::string& where, const std::string& what) {
  const auto value = parse_integer(text);
  if (!value || *value < 1 || *value > kMaxGridSide)
    fail_input(where, fmt::format("{} must be a whole number from 1 to {}, got \"{}\"", what, kMaxGridSide, text));
  return static_cast<int>(*value);
}

// Refuses a grid of more than kMaxGridCells cells, or one the file has too few lines for,
// before anything of that size is allocated.
void check_grid_size(int rows, int cols, std::size_t lines_left, bool line_per_cell, const std::string& where,
                     const std::string& source) {
  const long long cells = static_cast<long long>(rows) * cols;
  if (cells > kMaxGridCells)
    fail_input(where, fmt::format("a {}x{} grid has {} cells, more than the limit of {}", rows, cols, cells,
                                  kMaxGridCells));
  const long long needed = line_per_cell ? cells : rows;
  if (static_cast<long long>(lines_left) < needed)
    fail_input(source, fmt::format("the file has {} {} lines after the header, the {}x{} grid needs {} (file cut short?)",
                                   lines_left, line_per_cell ? "cell" : "map row", rows, cols, needed));
}

// Reads `rows` map rows of `cols` characters starting at lines[first]; `kind` classifies a
// character as 'free', 'station', 'blocked' or 0 for unknown.
CellGrid read_cell_rows(const std::vector<Line>& lines, std::size_t first, int rows, int cols,
                        char (*kind)(char), const std::string& source) {
  const std::size_t cells = static_cast<std::size_t>(rows) * cols;
  CellGrid grid{rows, cols, std::vector<bool>(cells, false), std::vector<bool>(cells, false)};
  for (int r = 0; r < rows; ++r) {
    if (first + r >= lines.size())
      fail_input(source, fmt::format("the map has {} of its {} rows (file cut short?)", r, rows));
    const Line& line = lines[first + r];
    if (static_cast<int>(line.text.size()) != cols)
      fail_input(at_line(source, line.number),
                 fmt::format("map row {} has {} characters, the header says width {}", r, line.text.size(), cols));
    for (int c = 0; c < cols; ++c) {
      const char k = kind(line.text[c]);
      if (k == 0)
        fail_input(at_line(source, line.number), fmt::format("column {}: unknown map character '{}'", c + 1, line.text[c]));
      grid.free[grid.id(r, c)] = k != 'b';
      grid.station[grid.id(r, c)] = k == 's';
    }
  }
  for (std::size_t k = first + rows; k < lines.size(); ++k)
    if (!trim(lines[k].text).empty()) fail_input(at_line(source, lines[k].number), "text after the last map row");
  return grid;
}

char movingai_kind(char c) {
  switch (c) {
    case '.': case 'G': return 'f';
    case 'S': case 'E': return 's';
    case '@': case 'O': case 'T': case 'W': return 'b';
    default: return 0;
  }
}

char kiva_kind(char c) {
  switch (c) {
    case '.': case 'r': return 'f';
    case 'e': return 's';
    case '@': return 'b';
    default: return 0;
  }
}

ImportedPlant import_movingai(const std::string& text, const std::string& source) {
  const std::vector<Line> lines = split_lines(text);
  int height = 0, width = 0;
  bool typed = false;
  std::size_t k = 0, height_line = 0;
  for (; k < lines.size(); ++k) {
    const auto f = fields(lines[k].text);
    const std::string where = at_line(source, lines[k].number);
    if (f.empty()) continue;
    if (f[0] == "map" && f.size() == 1) break;
    if (f.size() != 2) fail_input(where, "expected \"type octile\", \"height H\", \"width W\" or \"map\"");
    if (f[0] == "type") typed = true;
    else if (f[0] == "height") height = grid_side(f[1], where, "height"), height_line = k;
    else if (f[0] == "width") width = grid_side(f[1], where, "width");
    else fail_input(where, "unknown header line \"" + lines[k].text + "\"");
  }
  if (k == lines.size()) fail_input(source, "no \"map\" line: not a MovingAI map");
  if (!typed || height == 0 || width == 0)
    fail_input(source, "the header needs \"type\", \"height\" and \"width\" lines before \"map\"");
  check_grid_size(height, width, lines.size() - k - 1, false, at_line(source, lines[height_line].number), source);
  CellGrid grid = read_cell_rows(lines, k + 1, height, width, movingai_kind, source);
  if (std::none_of(grid.station.begin(), grid.station.end(), [](bool s) { return s; })) grid.station = grid.free;
  return finish(draft_from_cells(grid, stem_of(source)), source);
}

// The "rows,cols" line of the RHCR formats.
std::pair<int, int> rhcr_size(const Line& line, const std::string& source) {
  const auto parts = split(line.text, ',');
  const std::string where = at_line(source, line.number);
  if (parts.size() != 2) fail_input(where, "expected \"rows,cols\", got \"" + line.text + "\"");
  return {grid_side(parts[0], where, "rows"), grid_side(parts[1], where, "cols")};
}

ImportedPlant import_rhcr_map(const std::string& text, const std::string& source) {
  const std::vector<Line> lines = split_lines(text);
  if (lines.size() < 4) fail_input(source, "an RHCR .map starts with \"rows,cols\" and three count lines");
  const auto [rows, cols] = rhcr_size(lines[0], source);
  for (int k = 1; k <= 3; ++k)
    if (!parse_integer(lines[k].text))
      fail_input(at_line(source, lines[k].number), "expected a whole number (endpoints, agents, max time)");
  check_grid_size(rows, cols, lines.size() - 4, false, at_line(source, lines[0].number), source);
  CellGrid grid = read_cell_rows(lines, 4, rows, cols, kiva_kind, source);
  return finish(draft_from_cells(grid, stem_of(source)), source);
}

ImportedPlant import_rhcr_grid(const std::string& text, const std::string& source) {
  const std::vector<Line> lines = split_lines(text);
  if (lines.size() < 3) fail_input(source, "an RHCR .grid starts with \"Grid size (x, y)\", \"rows,cols\" and a header");
  const auto [rows, cols] = rhcr_size(lines[1], source);
  check_grid_size(rows, cols, lines.size() - 3, true, at_line(source, lines[1].number), source);
  const int cells = rows * cols;
  for (std::size_t k = 3 + static_cast<std::size_t>(cells); k < lines.size(); ++k)
    if (!trim(lines[k].text).empty()) fail_input(at_line(source, lines[k].number), "text after the last cell line");

  Draft draft;
  draft.name = stem_of(source);
  std::vector<int> node_of(cells, -1);
  std::vector<std::array<double, 4>> weights(cells);
  const int move[4] = {1, -cols, -1, cols};  // RHCR's neighbour order (its NORTH, WEST, SOUTH, EAST)
  const char* move_name[4] = {"first (NORTH)", "second (WEST)", "third (SOUTH)", "fourth (EAST)"};
  for (int i = 0; i < cells; ++i) {
    const Line& line = lines[3 + i];
    const std::string where = at_line(source, line.number);
    const auto f = split(line.text, ',');
    if (f.size() != 10) fail_input(where, fmt::format("expected 10 comma-separated fields, got {}", f.size()));
    const auto id = parse_integer(f[0]), x = parse_integer(f[3]), y = parse_integer(f[4]);
    if (!id || *id != i) fail_input(where, fmt::format("cell id must be {} (cells are listed in order), got \"{}\"", i, f[0]));
    if (!x || !y || *x != i / cols || *y != i % cols)
      fail_input(where, fmt::format("cell {} must be at x={}, y={} (x = id / cols), got {},{}", i, i / cols, i % cols,
                                    f[3], f[4]));
    const std::string& type = f[1];
    if (type != "Obstacle" && type != "Travel" && type != "Endpoint" && type != "Home" && type != "Induct" &&
        type != "Eject")
      fail_input(where, "unknown cell type \"" + type + "\" (Obstacle, Travel, Endpoint, Home, Induct or Eject)");
    for (int d = 0; d < 4; ++d) {
      if (f[5 + d] == "inf") {
        weights[i][d] = -1;
        continue;
      }
      const auto w = parse_double(f[5 + d]);
      if (!w || !(*w >= 1 && *w <= kMaxRoadMetres) || std::floor(*w) != *w)
        fail_input(where, fmt::format("{} weight \"{}\" must be \"inf\" or a whole number of metres from 1 to {}",
                                      move_name[d], f[5 + d], kMaxRoadMetres));
      weights[i][d] = *w;
    }
    if (type == "Obstacle") continue;
    node_of[i] = static_cast<int>(draft.nodes.size());
    const bool station = type == "Induct" || type == "Eject" || type == "Endpoint";
    draft.nodes.push_back({i, double(i % cols), double(i / cols), station, ""});
  }
  for (int i = 0; i < cells; ++i) {
    if (node_of[i] < 0) continue;
    for (int d = 0; d < 4; ++d) {
      if (weights[i][d] < 0) continue;
      const int j = i + move[d];
      const bool same_row_or_column = d % 2 == 1 || (j >= 0 && j / cols == i / cols);
      const std::string where = at_line(source, lines[3 + i].number);
      if (j < 0 || j >= cells || !same_row_or_column)
        fail_input(where, fmt::format("the {} weight leads off the grid", move_name[d]));
      if (node_of[j] < 0) fail_input(where, fmt::format("the {} weight leads into obstacle cell {}", move_name[d], j));
      draft.arcs.push_back({node_of[i], node_of[j], static_cast<int>(weights[i][d]),
                            fmt::format("cell {} ({} weight)", i, move_name[d])});
    }
  }
  return finish(draft, source);
}

// ------------------------------------------------------------------ openTCS
std::string xml_where(const std::string& source, const tinyxml2::XMLElement* e) {
  return fmt::format("{}: line {}: <{}{}>", source, e->GetLineNum(), e->Name(),
                     e->Attribute("name") ? fmt::format(" name=\"{}\"", e->Attribute("name")) : "");
}

const char* required_attribute(const tinyxml2::XMLElement* e, const char* name, const std::string& source) {
  const char* value = e->Attribute(name);
  if (!value) fail_input(xml_where(source, e), std::string("missing attribute ") + name);
  return value;
}

double number_attribute(const tinyxml2::XMLElement* e, std::initializer_list<const char*> names, const std::string& source) {
  for (const char* name : names) {
    if (const char* value = e->Attribute(name)) {
      const auto number = parse_double(value);
      if (!number || !std::isfinite(*number))
        fail_input(xml_where(source, e), fmt::format("{}=\"{}\" is not a number", name, value));
      return *number;
    }
  }
  fail_input(xml_where(source, e), std::string("missing attribute ") + *names.begin());
}

ImportedPlant import_opentcs(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail_input(at_line(source, doc.ErrorLineNum()), std::string("malformed XML: ") + doc.ErrorName());
  const tinyxml2::XMLElement* model = doc.RootElement();
  if (!model || std::string(model->Name()) != "model")
    fail_input(source, "not an openTCS plant model: the root element must be <model>");
  Draft draft;
  draft.name = model->Attribute("name") ? model->Attribute("name") : stem_of(source);
  std::map<std::string, int> point_of;
  for (auto* p = model->FirstChildElement("point"); p; p = p->NextSiblingElement("point")) {
    const std::string name = required_attribute(p, "name", source);
    const double x = number_attribute(p, {"positionX", "xPosition"}, source);
    const double y = number_attribute(p, {"positionY", "yPosition"}, source);
    if (std::abs(x) > kMaxPositionMm || std::abs(y) > kMaxPositionMm)
      fail_input(xml_where(source, p), fmt::format("position ({}, {}) mm is beyond the limit of +-{} mm", x, y, kMaxPositionMm));
    if (!point_of.emplace(name, static_cast<int>(draft.nodes.size())).second)
      fail_input(xml_where(source, p), "duplicate point name");
    const char* type = p->Attribute("type");
    draft.nodes.push_back({static_cast<int>(draft.nodes.size()), x / 1000, y / 1000, false, name,
                           type != nullptr && std::string_view(type) == "PARK_POSITION"});
  }
  auto point = [&](const tinyxml2::XMLElement* e, const char* attribute) {
    const std::string name = required_attribute(e, attribute, source);
    auto it = point_of.find(name);
    if (it == point_of.end()) fail_input(xml_where(source, e), fmt::format("{}=\"{}\" is no <point>", attribute, name));
    return it->second;
  };
  for (auto* p = model->FirstChildElement("path"); p; p = p->NextSiblingElement("path")) {
    const int from = point(p, "sourcePoint"), to = point(p, "destinationPoint");
    const std::string where = xml_where(source, p);
    if (from == to) fail_input(where, "a path must join two different points");
    if (p->BoolAttribute("locked", false)) continue;  // openTCS routes no vehicle over a locked path
    const DraftNode &a = draft.nodes[from], &b = draft.nodes[to];
    double length_mm = p->Attribute("length") ? number_attribute(p, {"length"}, source) : 0;
    const bool straight = length_mm <= 0;
    if (straight) length_mm = 1000 * std::hypot(b.x - a.x, b.y - a.y);
    if (length_mm > 1000.0 * kMaxRoadMetres)
      fail_input(where, fmt::format("{} of {} mm is longer than the limit of {} m for one path",
                                    straight ? "the straight distance" : "the length", length_mm,
                                    kMaxRoadMetres));
    const int metres = std::max(1, static_cast<int>(std::lround(length_mm / 1000)));
    const bool forward = !p->Attribute("maxVelocity") || number_attribute(p, {"maxVelocity"}, source) != 0;
    const bool backward = !p->Attribute("maxReverseVelocity") || number_attribute(p, {"maxReverseVelocity"}, source) != 0;
    const std::string origin = fmt::format("line {} (path \"{}\")", p->GetLineNum(), p->Attribute("name") ? p->Attribute("name") : "");
    if (forward) draft.arcs.push_back({from, to, metres, origin});
    if (backward) draft.arcs.push_back({to, from, metres, origin});
  }
  for (auto* l = model->FirstChildElement("location"); l; l = l->NextSiblingElement("location"))
    for (auto* link = l->FirstChildElement("link"); link; link = link->NextSiblingElement("link"))
      draft.nodes[point(link, "point")].station = true;
  if (draft.nodes.empty()) fail_input(source, "the model has no <point>");
  return finish(draft, source);
}

// ------------------------------------------------------------------ grid export
struct GridLayout {
  int min_x = 0, min_y = 0, width = 0, height = 0;
  std::vector<int> node_at;  // row-major, node index or -1
  int at(int col, int row) const {
    if (col < 0 || row < 0 || col >= width || row >= height) return -1;
    return node_at[row * width + col];
  }
};

std::string node_name(const Plant& plant, int v) {
  return fmt::format("node {} at ({}, {})", plant.node(v).id, plant.node(v).x, plant.node(v).y);
}

GridLayout grid_layout(const Plant& plant, const std::string& source) {
  GridLayout g;
  std::vector<std::pair<int, int>> cell(plant.num_nodes());
  for (int v = 0; v < plant.num_nodes(); ++v) {
    const Node& node = plant.node(v);
    if (std::round(node.x) != node.x || std::round(node.y) != node.y || std::abs(node.x) > 1e5 || std::abs(node.y) > 1e5)
      fail_input(source, node_name(plant, v) + " is not on an integer grid; only such plants become grid maps");
    cell[v] = {static_cast<int>(node.x), static_cast<int>(node.y)};
  }
  auto [min_x, max_x] = std::minmax_element(cell.begin(), cell.end(), [](auto a, auto b) { return a.first < b.first; });
  auto [min_y, max_y] = std::minmax_element(cell.begin(), cell.end(), [](auto a, auto b) { return a.second < b.second; });
  // Keep the origin where it is when the plant lies at x, y >= 0, so that ids survive a round trip.
  g.min_x = std::min(0, min_x->first);
  g.min_y = std::min(0, min_y->second);
  const long long width = max_x->first - g.min_x + 1, height = max_y->second - g.min_y + 1;
  if (width > kMaxGridSide || height > kMaxGridSide || width * height > kMaxGridCells)
    fail_input(source, fmt::format("the nodes span {}x{} cells; a grid map may have sides up to {} and {} cells", height,
                                   width, kMaxGridSide, kMaxGridCells));
  g.width = static_cast<int>(width);
  g.height = static_cast<int>(height);
  g.node_at.assign(static_cast<std::size_t>(g.width) * g.height, -1);
  for (int v = 0; v < plant.num_nodes(); ++v) {
    int& slot = g.node_at[(cell[v].second - g.min_y) * g.width + (cell[v].first - g.min_x)];
    if (slot >= 0) fail_input(source, node_name(plant, v) + " shares its cell with node " + std::to_string(plant.node(slot).id));
    slot = v;
  }
  for (const Arc& arc : plant.arcs()) {
    const int dx = std::abs(cell[arc.from].first - cell[arc.to].first);
    const int dy = std::abs(cell[arc.from].second - cell[arc.to].second);
    if (dx + dy != 1)
      fail_input(source, fmt::format("the arc from {} to {} does not join neighbouring cells", node_name(plant, arc.from),
                                     node_name(plant, arc.to)));
  }
  return g;
}

}  // namespace

std::string sniff_plant_format(const std::string& text) {
  std::size_t begin = 0;
  std::string_view first;
  while (begin < text.size() && first.empty()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    first = trim(std::string_view(text).substr(begin, end - begin));
    begin = end + 1;
  }
  if (first.starts_with("<")) return "opentcs";
  if (first.starts_with("Grid size")) return "rhcr-grid";
  const auto f = fields(first);
  if (!f.empty() && f[0] == "type") return "movingai";
  const auto parts = split(first, ',');
  if (parts.size() == 2 && parse_integer(parts[0]) && parse_integer(parts[1])) return "rhcr-map";
  return "";
}

ImportedPlant import_plant(const std::string& text, const std::string& format, const std::string& source) {
  static const char* const names[][2] = {{"movingai", "a MovingAI map"},
                                         {"rhcr-grid", "an RHCR .grid"},
                                         {"rhcr-map", "an RHCR KIVA .map"},
                                         {"opentcs", "an openTCS XML model"}};
  auto described = [&](const std::string& f) {
    for (const auto& [name, text] : names)
      if (f == name) return std::string(text);
    return f;
  };
  if (const std::string shown = sniff_plant_format(text); !shown.empty() && shown != format && described(format) != format)
    fail_input(source, fmt::format("this is not {}: it starts like {}; use --from {}", described(format),
                                   described(shown), shown));
  if (format == "movingai") return import_movingai(text, source);
  if (format == "rhcr-grid") return import_rhcr_grid(text, source);
  if (format == "rhcr-map") return import_rhcr_map(text, source);
  if (format == "opentcs") return import_opentcs(text, source);
  fail_input("--from", "unknown plant format \"" + format + "\" (movingai, rhcr-grid, rhcr-map, opentcs)");
}

ImportedPlant import_plant_file(const std::filesystem::path& path, const std::string& format) {
  return import_plant(read_text_file(path), format, path.string());
}

std::string guess_plant_format(const std::filesystem::path& path, const std::string& text) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".grid") return "rhcr-grid";
  if (ext == ".xml") return "opentcs";
  if (ext == ".json") return "json";
  if (ext == ".map") return sniff_plant_format(text) == "movingai" ? "movingai" : "rhcr-map";
  return "";
}

std::string export_movingai(const Plant& plant, const std::string& source) {
  const GridLayout g = grid_layout(plant, source);
  for (const Arc& arc : plant.arcs())
    if (!plant.segment_is_two_way(arc.segment))
      fail_input(source, fmt::format("the road from {} to {} is one-way; MovingAI maps are undirected (use rhcr-grid)",
                                     node_name(plant, arc.from), node_name(plant, arc.to)));
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const int u = g.at(c, r);
      for (const int v : {g.at(c + 1, r), g.at(c, r + 1)})
        if (u >= 0 && v >= 0 && plant.arc_between(u, v) < 0)
          fail_input(source, fmt::format("{} and {} are neighbouring cells without a road between them; a MovingAI map "
                                         "would join them",
                                         node_name(plant, u), node_name(plant, v)));
    }
  const bool all_stations = static_cast<int>(plant.stations().size()) == plant.num_nodes();
  std::string out = fmt::format("type octile\nheight {}\nwidth {}\nmap\n", g.height, g.width);
  for (int r = 0; r < g.height; ++r) {
    for (int c = 0; c < g.width; ++c) {
      const int v = g.at(c, r);
      out += v < 0 ? '@' : (plant.node(v).station && !all_stations ? 'E' : '.');
    }
    out += '\n';
  }
  return out;
}

std::string export_rhcr_grid(const Plant& plant, const std::string& source) {
  const GridLayout g = grid_layout(plant, source);
  const int rows = g.height, cols = g.width;
  std::string out = fmt::format("Grid size (x, y)\n{},{}\n", rows, cols);
  out += "id,type,station,x,y,weight_to_NORTH,weight_to_WEST,weight_to_SOUTH,weight_to_EAST,weight_for_WAIT\n";
  const std::pair<int, int> step[4] = {{1, 0}, {0, -1}, {-1, 0}, {0, 1}};  // RHCR's move order as (dcol, drow)
  for (int id = 0; id < rows * cols; ++id) {
    const int r = id / cols, c = id % cols;
    const int v = g.at(c, r);
    const char* type = v < 0 ? "Obstacle" : plant.node(v).station ? "Endpoint" : "Travel";
    out += fmt::format("{},{},None,{},{}", id, type, r, c);
    for (const auto& [dc, dr] : step) {
      const int w = g.at(c + dc, r + dr);
      out += v >= 0 && w >= 0 && plant.arc_between(v, w) >= 0 ? ",1" : ",inf";
    }
    out += ",1\n";
  }
  return out;
}

}  // namespace agvroute
