#include "testing/small_plants.hpp"

#include "plant/generate.hpp"

namespace agvroute::testkit {

Plant corridor_with_pocket() {
  nlohmann::json doc = {{"name", "corridor"}, {"nodes", nlohmann::json::array()}, {"edges", nlohmann::json::array()}};
  for (int i = 0; i < 9; ++i) doc["nodes"].push_back({{"id", i}, {"x", i}, {"y", 0}, {"station", i == 0 || i == 8}});
  doc["nodes"].push_back({{"id", 9}, {"x", 4}, {"y", 1}});
  for (int i = 0; i < 8; ++i) doc["edges"].push_back({{"from", i}, {"to", i + 1}, {"bidirectional", true}});
  doc["edges"].push_back({{"from", 4}, {"to", 9}, {"bidirectional", true}});
  return Plant::from_json(doc, "corridor");
}

Plant generated(const std::string& family, int width, int height, std::uint64_t seed) {
  GenerateOptions o;
  o.family = family;
  o.width = width;
  o.height = height;
  o.seed = seed;
  return Plant::from_json(generate_plant(o), family);
}

Plant random_roads(std::uint64_t seed, double one_way_share) {
  GenerateOptions o;
  o.family = "random";
  o.seed = seed;
  o.width = 6;
  o.height = 5;
  o.one_way_share = one_way_share;
  return Plant::from_json(generate_plant(o), "random");
}

Plant kiva_map() { return generated("kiva", 3, 8); }

}  // namespace agvroute::testkit
