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

Plant kiva_map() {
  GenerateOptions o;
  o.family = "kiva";
  o.width = 3;
  o.height = 8;
  return Plant::from_json(generate_plant(o), "kiva");
}

}  // namespace agvroute::testkit
