// The plant drawn as in the paper's figures (Haba, Ohzeki & Tanaka, Sci. Rep. 2022): nodes as
// circles, stations as squares, one-way arcs as arrows and two-way roads as plain lines.
#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "render/render.hpp"

namespace agvroute {

namespace {

// Drawing sizes in metres, so that they scale with the plant's 1 m arcs.
constexpr double kIntersectionRadius = 0.2;
constexpr double kMidpointRadius = 0.09;
constexpr double kStationHalfSide = 0.19;
constexpr double kMargin = 0.8;

// How far from a node's centre a road line stops, so arrow heads end at the node's outline.
double node_extent(const Plant& plant, int node) {
  if (plant.node(node).station) return kStationHalfSide;
  return draws_as_midpoint(plant, node) ? kMidpointRadius : kIntersectionRadius;
}

std::string number(double value) {
  const double rounded = std::round(value * 10) / 10;
  return fmt::format("{:.1f}", rounded == 0 ? 0.0 : rounded);  // never "-0.0"
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool draws_as_midpoint(const Plant& plant, int node) {
  const Node& self = plant.node(node);
  if (self.station) return false;
  if (self.midpoint) return true;
  std::set<int> neighbours;
  for (int a : plant.out_arcs(node))
    if (!plant.node(plant.arc(a).to).station) neighbours.insert(plant.arc(a).to);
  for (int a : plant.in_arcs(node))
    if (!plant.node(plant.arc(a).from).station) neighbours.insert(plant.arc(a).from);
  if (neighbours.size() != 2) return false;
  const Node& a = plant.node(*neighbours.begin());
  const Node& b = plant.node(*neighbours.rbegin());
  // Collinear and between: the two neighbours lie on opposite sides.
  const double cross = (a.x - self.x) * (b.y - self.y) - (a.y - self.y) * (b.x - self.x);
  const double dot = (a.x - self.x) * (b.x - self.x) + (a.y - self.y) * (b.y - self.y);
  return std::abs(cross) < 1e-9 && dot < 0;
}

PlantLayout layout_plant(const Plant& plant, double pixels_per_metre) {
  PlantLayout layout;
  layout.scale = pixels_per_metre;
  if (plant.num_nodes() == 0) return layout;
  double min_x = plant.node(0).x, max_x = min_x, min_y = plant.node(0).y, max_y = min_y;
  for (const Node& node : plant.nodes()) {
    min_x = std::min(min_x, node.x);
    max_x = std::max(max_x, node.x);
    min_y = std::min(min_y, node.y);
    max_y = std::max(max_y, node.y);
  }
  layout.width = (max_x - min_x + 2 * kMargin) * pixels_per_metre;
  layout.height = (max_y - min_y + 2 * kMargin) * pixels_per_metre;
  for (const Node& node : plant.nodes()) {
    // Plants have y up; SVG has y down.
    layout.x.push_back((node.x - min_x + kMargin) * pixels_per_metre);
    layout.y.push_back((max_y - node.y + kMargin) * pixels_per_metre);
  }
  return layout;
}

std::string plant_svg(const Plant& plant, const SvgOptions& options) {
  const PlantLayout layout = layout_plant(plant, options.pixels_per_metre);
  const double s = layout.scale;
  std::string out;
  if (options.standalone) out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<svg{} class=\"plant\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" font-family=\"sans-serif\">\n",
      options.standalone ? " xmlns=\"http://www.w3.org/2000/svg\"" : "", number(layout.width),
      number(layout.height), number(layout.width), number(layout.height));
  out += fmt::format("<title>{}</title>\n", xml_escape(plant.name().empty() ? "plant" : plant.name()));
  out += fmt::format(
      "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" markerWidth=\"{0}\" "
      "markerHeight=\"{0}\" markerUnits=\"userSpaceOnUse\" orient=\"auto\">"
      "<path d=\"M0,0 L10,5 L0,10 z\" fill=\"#555\"/></marker></defs>\n",
      number(0.2 * s));
  out += fmt::format("<rect class=\"background\" width=\"{}\" height=\"{}\" fill=\"#fff\"/>\n", number(layout.width),
                     number(layout.height));

  out += "<g class=\"roads\" stroke=\"#555\" fill=\"none\">\n";
  std::vector<bool> drawn(plant.num_segments(), false);
  for (const Arc& arc : plant.arcs()) {
    const bool two_way = plant.segment_is_two_way(arc.segment);
    if (two_way && drawn[arc.segment]) continue;
    drawn[arc.segment] = true;
    const double x0 = layout.x[arc.from], y0 = layout.y[arc.from];
    const double x1 = layout.x[arc.to], y1 = layout.y[arc.to];
    const double length = std::hypot(x1 - x0, y1 - y0);
    if (length == 0) continue;
    const double ux = (x1 - x0) / length, uy = (y1 - y0) / length;
    const double start = node_extent(plant, arc.from) * s, end = node_extent(plant, arc.to) * s;
    const std::string coordinates =
        fmt::format("x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"", number(x0 + ux * start), number(y0 + uy * start),
                    number(x1 - ux * end), number(y1 - uy * end));
    if (two_way) {
      out += fmt::format("<line class=\"twoway\" {} stroke-width=\"{}\"/>\n", coordinates, number(0.07 * s));
    } else {
      out += fmt::format("<line class=\"oneway\" {} stroke-width=\"{}\" marker-end=\"url(#arrow)\"/>\n", coordinates,
                         number(0.035 * s));
    }
  }
  out += "</g>\n";

  out += fmt::format("<g class=\"nodes\" stroke=\"#333\" stroke-width=\"{}\">\n", number(0.03 * s));
  for (int v = 0; v < plant.num_nodes(); ++v) {
    const double x = layout.x[v], y = layout.y[v];
    if (plant.node(v).station) {
      const double half = kStationHalfSide * s;
      out += fmt::format("<rect class=\"station\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f2a541\"/>\n",
                         number(x - half), number(y - half), number(2 * half), number(2 * half));
    } else if (draws_as_midpoint(plant, v)) {
      out += fmt::format("<circle class=\"midpoint\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#999\"/>\n", number(x),
                         number(y), number(kMidpointRadius * s));
    } else {
      out += fmt::format("<circle class=\"intersection\" cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#fff\"/>\n", number(x),
                         number(y), number(kIntersectionRadius * s));
    }
  }
  out += "</g>\n";

  if (options.labels) {
    // A white halo keeps the ids readable where they cross a road.
    out += fmt::format(
        "<g class=\"labels\" font-size=\"{}\" fill=\"#1a4f8b\" stroke=\"#fff\" stroke-width=\"{}\" "
        "paint-order=\"stroke\">\n",
        number(0.22 * s), number(0.06 * s));
    for (int v = 0; v < plant.num_nodes(); ++v) {
      const double offset = node_extent(plant, v) * s * 0.8;
      out += fmt::format("<text class=\"label\" x=\"{}\" y=\"{}\">{}</text>\n", number(layout.x[v] + offset),
                         number(layout.y[v] - offset), xml_escape(plant.id_text(v)));
    }
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace agvroute
