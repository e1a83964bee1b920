#pragma once
// Validators for numeric flags, checked by CLI11 on the text as typed, before any work: a
// value outside its range, not a plain decimal number, not finite, or too large for the
// flag's type is refused with the flag named ("--sweeps: must be a whole number from 0 to
// 1000000, got 2e9"). CLI11's own conversions accept "0x10", "010" (octal) and, for unsigned
// types, "-1" (as 2^64 - 1); these do not.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace agvroute::cli {

// A whole decimal number in [lo, hi].
CLI::Validator whole_number(std::int64_t lo, std::int64_t hi);
// One of `names` (any case), else "must be one of a, b, got x".
CLI::Validator one_of(std::vector<std::string> names);

// A flag that takes one of `choices`' names (any case) and sets `target` to its value; a bad
// name gets one_of's message (CLI11's CheckedTransformer would list the enum's numbers).
template <class Enum>
CLI::Option* add_choice_option(CLI::App& cmd, const std::string& flag, Enum& target,
                               std::vector<std::pair<std::string, Enum>> choices, const std::string& help,
                               const std::string& default_name) {
  std::vector<std::string> names;
  std::string type;
  for (const auto& [name, value] : choices) {
    names.push_back(name);
    type += (type.empty() ? "" : "|") + name;
  }
  return cmd
      .add_option_function<std::string>(
          flag,
          [&target, choices](const std::string& text) {
            for (const auto& [name, value] : choices)
              if (CLI::detail::to_lower(name) == CLI::detail::to_lower(text)) target = value;
          },
          help)
      ->check(one_of(names))
      ->type_name(type)
      ->default_str(default_name);
}
// A seed: a whole decimal number in [0, 2^64 - 1].
CLI::Validator seed_number();
// A finite number in [lo, hi]; with `lo_open` it must be strictly greater than lo.
CLI::Validator finite_number(double lo, double hi, bool lo_open = false);

// An output file or folder that can be written without replacing anything not ours
// (util/files.hpp: check_output_file, check_output_dir), checked at parse time.
CLI::Validator output_file();
CLI::Validator output_dir(std::vector<std::string> names = {});

// The recorded default-plant run that `bench quality` and `bench penalties` measure on: 20 AGVs,
// 60 periods, seed 1 by default, with --agvs, --iterations, --seed and --solve-seed.
void add_recorded_run_options(CLI::App& cmd, int& agvs, int& iterations, std::uint64_t& seed,
                              std::uint64_t& solve_seed, const std::string& solve_seed_help);

// The limits stated in --help and docs; larger values would only make a run hang or run
// out of memory.
inline constexpr std::int64_t kMaxAgvs = 10'000;
inline constexpr std::int64_t kMaxIterations = 10'000'000;
inline constexpr std::int64_t kMaxHorizon = 100;
inline constexpr std::int64_t kMaxCandidates = 100;
inline constexpr std::int64_t kMaxReads = 1'000'000;
inline constexpr std::int64_t kMaxThreads = 256;
inline constexpr std::int64_t kMaxSweeps = 1'000'000;
inline constexpr std::int64_t kMaxTrotter = 1024;
inline constexpr double kMaxSweepsPerUs = 10'000;
inline constexpr double kMaxAnnealUs = 2000;  // D-Wave Advantage's longest anneal
inline constexpr double kMaxTimeLimitS = 86'400;

}  // namespace agvroute::cli
