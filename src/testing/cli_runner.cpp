#include "testing/cli_runner.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>

namespace agvroute::testing {

CommandResult run_agvroute(const std::string& arguments) {
  const std::string command = std::string(AGVROUTE_BINARY) + " " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace agvroute::testing
