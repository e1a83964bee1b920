#pragma once
// Checks a message against the VDA 5050 2.0 text (sections 6.3 header, 6.6 order, 6.7 actions,
// 6.9 instantActions, 6.10 state, 6.11 connection): required fields and their JSON types, the
// enumerations, integer ranges (uint32) and, for orders, the graph rules of section 6.6: nodes
// carry even sequenceIds and edges odd ones, in one chain node-edge-node where every edge joins
// the nodes beside it; the first node is released; the released nodes and edges (the base) come
// before the unreleased ones (the horizon), and the base ends on a node; actionIds are unique.
// Written from the text, not from the published JSON schemas.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "vda5050/topics.hpp"

namespace agvroute::vda5050 {

// What is wrong with a message, one line per problem ("nodes[2].sequenceId: must be even");
// empty when it is valid.
std::vector<std::string> validate_order(const nlohmann::json& message);
std::vector<std::string> validate_instant_actions(const nlohmann::json& message);
std::vector<std::string> validate_state(const nlohmann::json& message);
std::vector<std::string> validate_connection(const nlohmann::json& message);
// By topic; factsheet and visualization get the header check only.
std::vector<std::string> validate(TopicKind kind, const nlohmann::json& message);

}  // namespace agvroute::vda5050
