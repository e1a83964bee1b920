#pragma once
// Runs the agvroute CLI built beside the tests (AGVROUTE_BINARY) and captures what it prints.
#include <string>

namespace agvroute::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

CommandResult run_agvroute(const std::string& arguments);

}  // namespace agvroute::testing
