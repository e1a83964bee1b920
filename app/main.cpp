// agvroute: the command line. Flags are read here; the work is done by the library.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"

namespace {

// "simulate, solve, ..." : the subcommands of `app`.
std::string command_names(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names += (names.empty() ? "" : ", ") + sub->get_name();
  return names;
}

// CLI11 says only "A subcommand is required" or "The following arguments were not expected":
// name the unknown command and the known ones instead.
void check_command_names(CLI::App& app, int argc, char** argv) {
  CLI::App* current = &app;
  std::string path;  // "" for agvroute itself, then "plant", "experiment", ...
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.empty() || arg[0] == '-') return;  // options: CLI11 checks them (and --help)
    if (current->get_subcommands([](const CLI::App*) { return true; }).empty()) return;
    CLI::App* next = nullptr;
    try {
      next = current->get_subcommand(arg);
    } catch (const CLI::OptionNotFound&) {
    }
    if (!next) {
      if (current->get_require_subcommand_min() == 0) return;
      agvroute::fail_input(path, "unknown command \"" + arg + "\" (known: " + command_names(*current) + ")");
    }
    current = next;
    path += (path.empty() ? "" : " ") + arg;
  }
  if (current->get_require_subcommand_min() > 0)
    agvroute::fail_input(path, "a command is required (known: " + command_names(*current) + ")");
}

// "[json.exception.type_error.302] type must be number, but is string" -> the part after "] ".
std::string json_error_text(const nlohmann::json::exception& e) {
  const std::string text = e.what();
  const auto end = text.find("] ");
  return end == std::string::npos ? text : text.substr(end + 2);
}

int input_error(const std::string& message) {
  fmt::print(stderr, "agvroute: error: {}\n", message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // With standard output closed, a file opened later would get descriptor 1 and receive what
  // is printed; hold it with a read-only /dev/null so that printing fails instead.
  if (::fcntl(STDOUT_FILENO, F_GETFD) == -1) {
    const int fd = ::open("/dev/null", O_RDONLY);
    if (fd >= 0 && fd != STDOUT_FILENO) {
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
  }
  CLI::App app{"agvroute: collision-free routing of AGV fleets by MILP and QUBO optimisation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "agvroute 0.1.0");
  agvroute::cli::add_registered_commands(app);
  try {
    check_command_names(app, argc, argv);
    app.parse(argc, argv);
    agvroute::finish_standard_output();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return input_error(e.what());
  } catch (const agvroute::InputError& e) {
    return input_error(e.what());
  } catch (const nlohmann::json::exception& e) {
    // A loader that did not check a value's type: name the last JSON file read.
    const std::string file = agvroute::last_json_file_read();
    return input_error((file.empty() ? std::string("input") : file) + ": " + json_error_text(e));
  } catch (const std::filesystem::filesystem_error& e) {
    return input_error(e.path1().string() + ": " + e.code().message());
  } catch (const std::system_error& e) {
    // fmt::print reports a failed write to standard output this way.
    return input_error("standard output: cannot write: " + e.code().message());
  } catch (const std::exception& e) {
    fmt::print(stderr, "agvroute: internal error: {}\n", e.what());
    return 1;
  }
  return 0;
}
