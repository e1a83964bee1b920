#include "plant/generate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "plant/strong_components.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute {

namespace {

using nlohmann::json;

// A plant under construction: nodes by their (x, y) position, unit edges by node pair with
// the directions that exist.
class PlantBuilder {
 public:
  int node(double x, double y, bool station = false) {
    const auto key = std::pair{std::lround(x * 10), std::lround(y * 10)};
    auto [it, fresh] = at_.emplace(key, static_cast<int>(xy_.size()));
    if (fresh) {
      xy_.push_back({x, y});
      station_.push_back(false);
    }
    if (station) station_[it->second] = true;
    return it->second;
  }
  bool has_node(double x, double y) const { return at_.count({std::lround(x * 10), std::lround(y * 10)}) > 0; }
  int node_at(double x, double y) const { return at_.at({std::lround(x * 10), std::lround(y * 10)}); }
  void mark_station(int v) { station_[v] = true; }
  int num_nodes() const { return static_cast<int>(xy_.size()); }
  bool is_station(int v) const { return station_[v]; }

  void edge(int u, int v, bool two_way) {
    const auto key = std::minmax(u, v);
    int& dirs = edges_[{key.first, key.second}];
    dirs |= two_way ? 3 : (u < v ? 1 : 2);
  }
  // A straight road from (x0, y0) to (x1, y1) in unit steps (axis-parallel, whole metres).
  void line(int x0, int y0, int x1, int y1, bool two_way) {
    const int dx = (x1 > x0) - (x1 < x0), dy = (y1 > y0) - (y1 < y0);
    int x = x0, y = y0;
    while (x != x1 || y != y1) {
      const int u = node(x, y);
      x += dx;
      y += dy;
      edge(u, node(x, y), two_way);
    }
  }
  // A lay-by: one-way u -> station -> v beside a one-way road from u to v.
  void lay_by(int u, double sx, double sy, int v) {
    const int s = node(sx, sy, true);
    edge(u, s, false);
    edge(s, v, false);
  }

  // Turns one-way roads joining different strongly connected parts into two-way roads, one at
  // a time, until the plant is strongly connected (the road network must be connected).
  void make_strongly_connected() {
    while (true) {
      const std::vector<int> part = components();
      if (*std::max_element(part.begin(), part.end()) == 0) return;
      bool changed = false;
      for (auto& [key, dirs] : edges_) {
        if (dirs != 3 && part[key.first] != part[key.second]) {
          dirs = 3;
          changed = true;
          break;
        }
      }
      if (!changed) throw std::logic_error("generated road network is not connected");
    }
  }

  json to_json(const std::string& name) const {
    json nodes = json::array(), edges = json::array();
    for (int v = 0; v < num_nodes(); ++v) {
      json n = {{"id", v}, {"x", xy_[v].first}, {"y", xy_[v].second}};
      if (station_[v]) n["station"] = true;
      nodes.push_back(std::move(n));
    }
    for (const auto& [key, dirs] : edges_) {
      if (dirs == 3)
        edges.push_back({{"from", key.first}, {"to", key.second}, {"bidirectional", true}});
      else if (dirs == 1)
        edges.push_back({{"from", key.first}, {"to", key.second}});
      else
        edges.push_back({{"from", key.second}, {"to", key.first}});
    }
    return {{"name", name}, {"nodes", nodes}, {"edges", edges}};
  }

 private:
  // Strongly connected component of every node, numbered from 0.
  std::vector<int> components() const {
    std::vector<std::vector<int>> out(num_nodes());
    for (const auto& [key, dirs] : edges_) {
      if (dirs & 1) out[key.first].push_back(key.second);
      if (dirs & 2) out[key.second].push_back(key.first);
    }
    return strong_components(out).of;
  }

  std::map<std::pair<long, long>, int> at_;
  std::vector<std::pair<double, double>> xy_;
  std::vector<bool> station_;
  std::map<std::pair<int, int>, int> edges_;  // (low, high) -> 1: low->high, 2: high->low, 3: both
};

// `count` stations among `candidates` (node indices), drawn without replacement.
void place_stations(PlantBuilder& plant, std::vector<int> candidates, int count, Rng& rng) {
  if (count > static_cast<int>(candidates.size()))
    fail_input("--stations", fmt::format("{} stations do not fit: this plant has {} places for them", count,
                                         candidates.size()));
  for (int k = 0; k < count; ++k) {
    std::swap(candidates[k], candidates[k + rng.below(candidates.size() - k)]);
    plant.mark_station(candidates[k]);
  }
}

// Road nodes that are not intersections of a grid `spacing` apart.
std::vector<int> midpoints(const PlantBuilder& plant, int width, int height, int spacing) {
  std::vector<int> out;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      for (int m = 1; m < spacing; ++m) {
        const int x = i * spacing, y = j * spacing;
        if (i + 1 < width && plant.has_node(x + m, y)) out.push_back(plant.node_at(x + m, y));
        if (j + 1 < height && plant.has_node(x, y + m)) out.push_back(plant.node_at(x, y + m));
      }
  return out;
}

void grid(PlantBuilder& plant, const GenerateOptions& o, Rng& rng) {
  const int s = o.spacing, xmax = (o.width - 1) * s, ymax = (o.height - 1) * s;
  for (int j = 0; j < o.height; ++j) plant.line(0, j * s, xmax, j * s, true);
  for (int i = 0; i < o.width; ++i) plant.line(i * s, 0, i * s, ymax, true);
  place_stations(plant, midpoints(plant, o.width, o.height, s), o.stations, rng);
}

void aisles(PlantBuilder& plant, const GenerateOptions& o, Rng& rng) {
  const int s = o.spacing, xmax = (o.width - 1) * s, bottom = o.height + 1;
  const bool ring2 = o.ring_two_way;
  // The ring, clockwise when one-way: top road east, east side south, bottom road west, west side north.
  plant.line(-2, 0, xmax + 2, 0, ring2);
  plant.line(xmax + 2, 0, xmax + 2, bottom, ring2);
  plant.line(xmax + 2, bottom, -2, bottom, ring2);
  plant.line(-2, bottom, -2, 0, ring2);
  // Cross aisles at distinct rows drawn from the seed (evenly spread when they fill the aisle).
  std::vector<int> rows(o.height);
  std::iota(rows.begin(), rows.end(), 1);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) std::swap(rows[k], rows[k + rng.below(rows.size() - k)]);
  std::vector<int> cross_rows(rows.begin(), rows.begin() + std::min<long>(o.cross, static_cast<long>(rows.size()) - 1));
  std::sort(cross_rows.begin(), cross_rows.end());
  for (int i = 0; i < o.width; ++i) plant.line(i * s, 0, i * s, bottom, true);
  for (int y : cross_rows) plant.line(0, y, xmax, y, true);
  // Two stations inside every aisle, at places drawn from the seed, off the cross aisles.
  for (int i = 0; i < o.width; ++i) {
    std::vector<int> free;
    for (int y = 1; y <= o.height; ++y)
      if (!std::count(cross_rows.begin(), cross_rows.end(), y)) free.push_back(y);
    for (int k = 0; k < 2 && k < static_cast<int>(free.size()); ++k) {
      std::swap(free[k], free[k + rng.below(free.size() - k)]);
      plant.node(i * s, free[k], true);
    }
  }
}

void fishbone(PlantBuilder& plant, const GenerateOptions& o, Rng& rng) {
  const int s = o.spacing, xmax = (o.width + 1) * s, loop = o.height + 2;
  plant.line(0, 0, xmax, 0, true);
  // Every spur position has a spur on each side with its length drawn from 1 .. height (one
  // side may be missing, never both), a station at its end and one halfway on long spurs.
  for (int i = 1; i <= o.width; ++i) {
    const int missing = rng.below(4) == 0 ? static_cast<int>(rng.below(2)) : -1;
    for (int k = 0; k < 2; ++k) {
      if (k == missing) continue;
      const int side = k == 0 ? -1 : 1, length = 1 + static_cast<int>(rng.below(o.height));
      plant.line(i * s, 0, i * s, side * length, true);
      plant.node(i * s, side * length, true);
      if (length >= 3) plant.node(i * s, side * (1 + static_cast<int>(rng.below(length - 1))), true);
    }
  }
  // The one-way return loop below the spurs: east end down, west along the bottom, up.
  plant.line(xmax, 0, xmax, loop, false);
  plant.line(xmax, loop, 0, loop, false);
  plant.line(0, loop, 0, 0, false);
}

void sorting(PlantBuilder& plant, const GenerateOptions& o, Rng& rng) {
  const int s = o.spacing, xmax = (o.width - 1) * s, ymax = (o.height - 1) * s;
  for (int j = 0; j < o.height; ++j) {
    const bool east = j % 2 == 0;
    plant.line(east ? 0 : xmax, j * s, east ? xmax : 0, j * s, false);
  }
  // Even columns run north (y decreasing), odd ones south, so that the border is a ring: row 0
  // east, the last column south (when the width is even), the last row west, column 0 north.
  for (int i = 0; i < o.width; ++i) {
    const bool south = i % 2 == 1;
    plant.line(i * s, south ? 0 : ymax, i * s, south ? ymax : 0, false);
  }
  // Induct stations: a lay-by in the blocks of the west column, on its west side; each block
  // has one with probability 3/4 (the first always).
  for (int j = 0; j + 1 < o.height; ++j) {
    if (j > 0 && rng.below(4) == 0) continue;
    const int y0 = j * s + (s - 2) / 2;  // the lay-by spans y0 .. y0 + 2 along the column
    const int from = plant.node_at(0, y0 + 2), to = plant.node_at(0, y0);
    plant.lay_by(from, -0.7, y0 + 1, to);  // column 0 runs north
  }
  // Eject stations: a lay-by in every other block of the inner rows, on the north side.
  for (int j = 1; j + 1 < o.height; ++j) {
    const bool east = j % 2 == 0;
    for (int i = 1 + j % 2; i + 1 < o.width; i += 2) {
      if (rng.below(4) == 0) continue;  // three blocks in four have one, drawn from the seed
      const int x0 = i * s + (s - 2) / 2, y = j * s;
      const int a = plant.node_at(x0, y), b = plant.node_at(x0 + 2, y);
      if (east)
        plant.lay_by(a, x0 + 1, y - 0.7, b);
      else
        plant.lay_by(b, x0 + 1, y - 0.7, a);
    }
  }
}

void random_mix(PlantBuilder& plant, const GenerateOptions& o, Rng& rng) {
  const int s = o.spacing, w = o.width, h = o.height;
  // Block roads between neighbouring intersections; drop about a fifth of them while the
  // network stays connected.
  struct Road { int i, j, di, dj; };
  std::vector<Road> roads;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (i + 1 < w) roads.push_back({i, j, 1, 0});
      if (j + 1 < h) roads.push_back({i, j, 0, 1});
    }
  std::vector<bool> kept(roads.size(), true);
  auto connected = [&] {
    std::vector<int> parent(w * h);
    std::iota(parent.begin(), parent.end(), 0);
    std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
    int parts = w * h;
    for (std::size_t r = 0; r < roads.size(); ++r) {
      if (!kept[r]) continue;
      const int a = find(roads[r].j * w + roads[r].i), b = find((roads[r].j + roads[r].dj) * w + roads[r].i + roads[r].di);
      if (a != b) parent[a] = b, --parts;
    }
    return parts == 1;
  };
  std::vector<std::size_t> order(roads.size());
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t k = 0; k + 1 < order.size(); ++k) std::swap(order[k], order[k + rng.below(order.size() - k)]);
  for (std::size_t k = 0; k < order.size() / 5; ++k) {
    kept[order[k]] = false;
    if (!connected()) kept[order[k]] = true;
  }
  for (std::size_t r = 0; r < roads.size(); ++r) {
    if (!kept[r]) continue;
    const Road& road = roads[r];
    int x0 = road.i * s, y0 = road.j * s, x1 = (road.i + road.di) * s, y1 = (road.j + road.dj) * s;
    const bool one_way = rng.uniform() < o.one_way_share;
    if (one_way && rng.below(2)) std::swap(x0, x1), std::swap(y0, y1);
    plant.line(x0, y0, x1, y1, !one_way);
  }
  place_stations(plant, midpoints(plant, w, h, s), o.stations, rng);
}

// RHCR's kiva.map (Li et al., AAAI 2021) is this layout with 3 x 8 shelf blocks of 10:
// bands of (endpoint row, shelf row, endpoint row, aisle row) between a top aisle and the
// bottom one, shelf blocks one column apart, and a 6-column margin each side for the
// work stations. Shelves are not nodes; every endpoint (a free cell beside a shelf) is a
// station. One-way: rows alternate east/west and columns north/south (Manhattan).
void kiva(PlantBuilder& plant, const GenerateOptions& o, Rng&) {
  const int shelf = o.spacing, margin = 6;
  const int width = 2 * margin + o.width * shelf + o.width + 1, height = 4 * o.height + 1;
  auto is_shelf = [&](int x, int y) {
    if (y % 4 != 2) return false;
    const int inner = x - margin;
    return inner >= 0 && inner < o.width * (shelf + 1) + 1 && inner % (shelf + 1) != 0;
  };
  auto is_endpoint = [&](int x, int y) {
    return !is_shelf(x, y) && ((y > 0 && is_shelf(x, y - 1)) || (y + 1 < height && is_shelf(x, y + 1)));
  };
  std::vector<int> id(static_cast<std::size_t>(width) * height, -1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (!is_shelf(x, y)) id[y * width + x] = plant.node(x, y, is_endpoint(x, y));
  const bool two_way = !o.one_way_aisles;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int v = id[y * width + x];
      if (v < 0) continue;
      if (x + 1 < width && id[y * width + x + 1] >= 0) {  // along the row
        const int w = id[y * width + x + 1];
        if (y % 2 == 0) plant.edge(v, w, two_way); else plant.edge(w, v, two_way);
      }
      if (y + 1 < height && id[(y + 1) * width + x] >= 0) {  // along the column
        const int w = id[(y + 1) * width + x];
        if (x % 2 == 0) plant.edge(w, v, two_way); else plant.edge(v, w, two_way);
      }
    }
}

struct Family {
  const char* name;
  void (*build)(PlantBuilder&, const GenerateOptions&, Rng&);
  int width, height, spacing, stations;  // defaults
  int min_width, min_height, min_spacing;
  bool seeded = true;  // the seed draws the layout (kiva: the sizes alone fix it)
};

const std::vector<Family>& families() {
  static const std::vector<Family> table = {
      {"grid", grid, 5, 4, 3, 12, 2, 2, 2},
      {"aisles", aisles, 8, 8, 3, 0, 2, 3, 2},
      {"fishbone", fishbone, 6, 3, 2, 0, 1, 1, 1},
      {"sorting", sorting, 6, 6, 3, 0, 2, 3, 3},
      {"random", random_mix, 5, 5, 3, 12, 2, 2, 2},
      {"kiva", kiva, 3, 8, 10, 0, 1, 1, 1, false},
  };
  return table;
}

const Family& family_of(const std::string& name) {
  for (const Family& f : families())
    if (name == f.name) return f;
  std::vector<std::string> names = plant_families();
  fail_input("--family", fmt::format("unknown family \"{}\" (known: {})", name, fmt::join(names, ", ")));
}

void check_range(const char* flag, int value, int low, int high) {
  if (value < low || value > high)
    fail_input(flag, fmt::format("must be between {} and {}, got {}", low, high, value));
}

}  // namespace

std::vector<std::string> plant_families() {
  std::vector<std::string> names;
  for (const Family& f : families()) names.push_back(f.name);
  return names;
}

bool seed_draws_layout(const std::string& family) { return family_of(family).seeded; }

GenerateOptions checked_generate_options(GenerateOptions o) {
  const Family& f = family_of(o.family);
  if (o.width == 0) o.width = f.width;
  if (o.height == 0) o.height = f.height;
  if (o.spacing == 0) o.spacing = f.spacing;
  const bool is_kiva = o.family == "kiva";
  check_range("--width", o.width, f.min_width, is_kiva ? 40 : 60);
  check_range("--height", o.height, f.min_height, is_kiva ? 80 : 60);
  check_range("--spacing", o.spacing, f.min_spacing, is_kiva ? 20 : 10);
  const bool places_stations = f.stations > 0;
  if (o.stations != 0 && !places_stations)
    fail_input("--stations", fmt::format("the {} family places its own stations", o.family));
  if (places_stations) {
    if (o.stations == 0) o.stations = f.stations;
    check_range("--stations", o.stations, 2, 1000);
  }
  if (o.family == "aisles") {
    check_range("--cross-aisles", o.cross, 0, (o.height - 1) / 2);
  } else if (o.cross != 1) {
    fail_input("--cross-aisles", "only the aisles family has cross aisles");
  }
  if (o.one_way_aisles && !is_kiva) fail_input("--aisles", "only the kiva family has one-way aisles");
  if (o.ring_two_way && o.family != "aisles") fail_input("--ring", "only the aisles family has a ring");
  if (!(o.one_way_share >= 0 && o.one_way_share <= 1))
    fail_input("--one-way-share", fmt::format("must be between 0 and 1, got {}", o.one_way_share));
  if (o.one_way_share != 0.5 && o.family != "random")
    fail_input("--one-way-share", "only the random family mixes one-way and two-way roads at random");
  return o;
}

json generate_plant(const GenerateOptions& options) {
  const GenerateOptions o = checked_generate_options(options);
  PlantBuilder plant;
  Rng rng(derive_seed(o.seed, 0x9e4e7a7e));
  family_of(o.family).build(plant, o, rng);
  plant.make_strongly_connected();
  return plant.to_json(fmt::format("{}-{}", o.family, o.seed));
}

}  // namespace agvroute
