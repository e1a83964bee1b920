#include "control/policies/congestion_pricing.hpp"

#include <algorithm>
#include <cmath>

#include "control/policies/steerable_arcs.hpp"

namespace agvroute {

CongestionPricing::CongestionPricing(const Plant& plant, double price, int lookahead, int cap, bool steerable_only)
    : price_(price),
      lookahead_(lookahead),
      cap_(cap),
      steerable_(steerable_only ? steerable_arcs(plant) : std::vector<bool>(plant.num_arcs(), true)) {}

std::vector<RouteRestrictions::ClosedArc> CongestionPricing::prices(const FleetSnapshot& fleet) const {
  const Plant& plant = fleet.plant();
  std::vector<int> heading(plant.num_arcs(), 0);  // AGVs whose next `lookahead` arcs take the arc
  for (int i = 0; i < fleet.size(); ++i) {
    if (fleet.agv(i).goal < 0) continue;
    const std::vector<int>& path = fleet.preferred_path(i);
    const std::size_t arcs = std::min<std::size_t>(path.size() - 1, static_cast<std::size_t>(lookahead_));
    for (std::size_t s = 0; s < arcs; ++s) {
      const int a = plant.arc_between(path[s], path[s + 1]);
      if (a >= 0) ++heading[a];
    }
  }
  std::vector<RouteRestrictions::ClosedArc> priced;
  for (int a = 0; a < plant.num_arcs(); ++a) {
    const int back = plant.arc_between(plant.arc(a).to, plant.arc(a).from);
    if (back < 0 || heading[back] == 0 || !steerable_[a]) continue;
    const long price = std::min<long>(cap_, std::lround(price_ * heading[back]));
    if (price > 0) priced.push_back({a, price});
  }
  return priced;
}

void CongestionPricing::apply(const FleetSnapshot& fleet, TrafficDecisions& decisions) {
  if (price_ <= 0 || lookahead_ <= 0) return;
  auto priced = std::make_shared<const std::vector<RouteRestrictions::ClosedArc>>(prices(fleet));
  if (priced->empty()) return;
  for (int i = 0; i < fleet.size(); ++i)
    if (fleet.agv(i).goal >= 0) decisions.restrictions[i].priced_arcs = priced;
}

}  // namespace agvroute
