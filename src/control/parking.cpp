#include "control/parking.hpp"

#include <deque>

#include "plant/strong_components.hpp"

namespace agvroute {

namespace {

// Whether removing `cut` splits the strongly connected part that holds it.
bool splits_its_part(const Plant& plant, const StrongComponents& whole, int cut) {
  const int n = plant.num_nodes(), part = whole.of[cut];
  std::vector<std::vector<int>> out(n);
  int members = 0;
  for (int v = 0; v < n; ++v) {
    if (v == cut || whole.of[v] != part) continue;
    ++members;
    for (int a : plant.out_arcs(v))
      if (const int w = plant.arc(a).to; w != cut && whole.of[w] == part) out[v].push_back(w);
  }
  if (members <= 1) return false;
  const StrongComponents rest = strong_components(out);
  int first = -1;
  for (int v = 0; v < n; ++v) {
    if (v == cut || whole.of[v] != part) continue;
    if (first < 0) first = rest.of[v];
    else if (rest.of[v] != first) return true;
  }
  return false;
}

}  // namespace

std::vector<int> parking_places(const Plant& plant, ParkingMode mode) {
  std::vector<int> places;
  if (mode == ParkingMode::off) return places;
  for (int v = 0; v < plant.num_nodes(); ++v)
    if (plant.node(v).parking) places.push_back(v);
  if (!places.empty() || mode == ParkingMode::marked) return places;
  std::vector<std::vector<int>> out(plant.num_nodes());
  for (int v = 0; v < plant.num_nodes(); ++v)
    for (int a : plant.out_arcs(v)) out[v].push_back(plant.arc(a).to);
  const StrongComponents whole = strong_components(out);
  for (int v = 0; v < plant.num_nodes(); ++v)
    if (!plant.node(v).station && !splits_its_part(plant, whole, v)) places.push_back(v);
  return places;
}

void Parking::start(const Plant& plant, int agvs, ParkingMode mode) {
  plant_ = &plant;
  places_ = parking_places(plant, mode);
  is_place_.assign(plant.num_nodes(), false);
  for (int v : places_) is_place_[v] = true;
  target_.assign(agvs, -1);
}

int Parking::nearest_free(const FleetSnapshot& fleet, int from, const std::vector<bool>& taken) const {
  std::vector<bool> seen(plant_->num_nodes(), false);
  std::deque<int> queue{from};
  seen[from] = true;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    if (is_place_[v] && !taken[v] && fleet.standing(v) < 0) return v;
    for (int a : plant_->out_arcs(v))
      if (const int w = plant_->arc(a).to; !seen[w]) {
        seen[w] = true;
        queue.push_back(w);
      }
  }
  return -1;
}

void Parking::assign(const FleetSnapshot& fleet, std::vector<AgvPlanState>& states) {
  if (places_.empty()) return;
  std::vector<bool> taken(plant_->num_nodes(), false);
  for (int i = 0; i < fleet.size(); ++i) {
    const AgvStatus& agv = fleet.agv(i);
    const bool parks = agv.goal < 0 && agv.broken_steps == 0 && !is_place_[agv.node];
    if (!parks) {
      target_[i] = -1;
      continue;
    }
    int& place = target_[i];
    if (place < 0 || taken[place] || fleet.standing(place) >= 0) place = nearest_free(fleet, agv.node, taken);
    if (place < 0) continue;  // every place is taken: it stays where it is
    taken[place] = true;
    AgvPlanState& s = states[i];
    s.goal = place;
    s.parking = true;
  }
}

}  // namespace agvroute
