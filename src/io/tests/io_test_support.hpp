#pragma once
// Shared fixtures of the io tests: problems dumped by a short simulation of the default
// plant, a hand-made instance small enough to enumerate, temporary folders and running the
// command line.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "control/simulator.hpp"
#include "routing/problem.hpp"
#include "solvers/solver.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::io_test {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary directory, removed again by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() / fmt::format("agvroute-io-{}-{}", name, ::getpid())) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

// Every period's problem of a short greedy run of 12 AGVs on the default plant, as written
// by --dump-problems (read once per test binary).
inline const std::vector<RoutingProblem>& dumped_default_plant_problems() {
  static const std::vector<RoutingProblem> problems = [] {
    TempDir dir("dump");
    SimulationConfig config;
    config.agvs = 12;
    config.iterations = 6;
    config.seed = 7;
    config.dump_problems = dir.path();
    auto solver = make_controller("greedy", {});
    simulate(Plant::default_plant(), *solver, config);
    std::vector<RoutingProblem> out;
    for (int period = 0; period < config.iterations; ++period)
      out.push_back(RoutingProblem::load((dir / fmt::format("{:06d}.json", period)).string()));
    return out;
  }();
  return problems;
}

// Three AGVs whose moves meet on resources 2 and 3: 8 variables, 256 binary vectors.
inline RoutingProblem small_instance() {
  return RoutingProblem::from_json(nlohmann::json::parse(R"({"format": "agvroute-problem/1", "horizon": 2, "agvs": [
    {"id": 0, "routes": [{"nodes": [1], "cost": 5, "claims": [[1, 1], [1, 2]]},
                         {"nodes": [1, 2], "cost": 4, "claims": [[2, 1], [2, 2]]},
                         {"nodes": [1, 2, 3], "cost": 2.5, "claims": [[2, 1], [3, 2]]}]},
    {"id": 1, "routes": [{"nodes": [4], "cost": 6, "claims": [[4, 1], [4, 2]]},
                         {"nodes": [4, 2], "cost": 5, "claims": [[2, 1], [2, 2]]},
                         {"nodes": [4, 3], "cost": 4, "claims": [[3, 1], [3, 2]]}]},
    {"id": 5, "routes": [{"nodes": [7], "cost": 2, "claims": [[7, 1], [7, 2]]},
                         {"nodes": [7, 3], "cost": 1, "claims": [[3, 1], [3, 2]]}]}]})"),
                                   "small.json");
}

// Bit k of `code` as variable k.
inline std::vector<std::uint8_t> binary_vector(unsigned code, int n) {
  std::vector<std::uint8_t> x(n);
  for (int k = 0; k < n; ++k) x[k] = (code >> k) & 1u;
  return x;
}

// The message of the InputError `f` throws, or "" when it throws none.
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct CliResult {
  int exit_code = 0;
  std::string out, err;
};

// Runs the agvroute binary with `arguments` (already shell-quoted where needed).
inline CliResult run_cli(const std::string& arguments, const TempDir& dir) {
  const fs::path out = dir / "cli.stdout", err = dir / "cli.stderr";
  const std::string command =
      fmt::format("'{}' {} > '{}' 2> '{}'", AGVROUTE_BINARY, arguments, out.string(), err.string());
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text_file(out);
  result.err = read_text_file(err);
  return result;
}

inline std::string source_path(const std::string& relative) {
  return (fs::path(AGVROUTE_SOURCE_DIR) / relative).string();
}

}  // namespace agvroute::io_test
