#include "commands/flag_checks.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/files.hpp"

namespace agvroute::cli {

namespace {

// The number as a short text: 1e+06 rather than 1000000.000000, never 310 digits.
std::string short_number(double value) { return fmt::format("{:g}", value); }

template <typename T>
bool parse_whole(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

}  // namespace

CLI::Validator whole_number(std::int64_t lo, std::int64_t hi) {
  const std::string range = fmt::format("a whole number from {} to {}", lo, hi);
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        std::int64_t value = 0;
        if (!parse_whole(text, value) || value < lo || value > hi) return "must be " + range + ", got " + text;
        return "";
      },
      fmt::format("INT in [{}, {}]", lo, hi));
}

CLI::Validator one_of(std::vector<std::string> names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return CLI::Validator(
      [names, list](std::string& text) -> std::string {
        for (const std::string& name : names)
          if (CLI::detail::to_lower(text) == CLI::detail::to_lower(name)) return "";
        return "must be one of " + list + ", got " + text;
      },
      "");
}

CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        if (text.empty() || text[0] == '-' || text[0] == '+' || !parse_whole(text, value))
          return "must be a whole number from 0 to 18446744073709551615, got " + text;
        return "";
      },
      "UINT64");
}

CLI::Validator finite_number(double lo, double hi, bool lo_open) {
  const std::string range =
      fmt::format("a finite number {} {} and <= {}", lo_open ? ">" : ">=", short_number(lo), short_number(hi));
  return CLI::Validator(
      [lo, hi, lo_open, range](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        const bool parsed = ec == std::errc() && ptr == end && std::isfinite(value);
        if (!parsed || value < lo || (lo_open && value == lo) || value > hi) return "must be " + range + ", got " + text;
        return "";
      },
      fmt::format("NUMBER in {}{}, {}]", lo_open ? "(" : "[", short_number(lo), short_number(hi)));
}

CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          check_output_file(text);
        } catch (const InputError& e) {
          return e.what();
        }
        return "";
      },
      "FILE");
}

CLI::Validator output_dir(std::vector<std::string> names) {
  return CLI::Validator(
      [names](std::string& text) -> std::string {
        try {
          check_output_dir(text, names);
        } catch (const InputError& e) {
          return e.what();
        }
        return "";
      },
      "DIR");
}

void add_recorded_run_options(CLI::App& cmd, int& agvs, int& iterations, std::uint64_t& seed,
                              std::uint64_t& solve_seed, const std::string& solve_seed_help) {
  agvs = 20;
  iterations = 60;
  seed = 1;
  cmd.add_option("--agvs", agvs, "number of AGVs")->capture_default_str()->check(CLI::PositiveNumber);
  cmd.add_option("--iterations", iterations, "number of periods recorded")->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd.add_option("--seed", seed, "seed of the recorded run (start nodes, tasks)")->capture_default_str()
      ->check(seed_number());
  cmd.add_option("--solve-seed", solve_seed, solve_seed_help)->capture_default_str()->check(seed_number());
}

}  // namespace agvroute::cli
