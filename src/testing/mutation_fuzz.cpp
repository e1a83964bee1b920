#include "testing/mutation_fuzz.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <exception>
#include <typeinfo>

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/rng.hpp"

namespace agvroute::fuzz {

namespace {

// Values that have broken loaders: wrap-around, overflow, huge sizes, wrong types.
const char* const kTroublesome[] = {"4294967299", "4294967296", "2147483648", "-2147483649", "-1", "0", "1e400",
                                    "-1e400", "1e8", "999999999", "999999999000", "60000", "1e9", "18446744073709551616",
                                    "9223372036854775808", "nan", "inf", "-0", "0.5", "\"x\"", "null", "true", "[]",
                                    "{}", ",", "", "inf,inf", "\n", "<", ">"};

// The span [begin, end) of the number (digits, sign, dot, exponent) or word at `at`.
std::pair<std::size_t, std::size_t> token_at(const std::string& text, std::size_t at) {
  auto inside = [&](std::size_t i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    return std::isalnum(c) || c == '.' || c == '-' || c == '+' || c == '_';
  };
  std::size_t begin = at, end = at;
  while (begin > 0 && inside(begin - 1)) --begin;
  while (end < text.size() && inside(end)) ++end;
  return {begin, end};
}

}  // namespace

std::string mutate(const std::string& text, std::uint64_t seed) {
  Rng rng(seed);
  std::string out = text;
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int e = 0; e < edits; ++e) {
    if (out.empty()) {
      out = kTroublesome[rng.below(std::size(kTroublesome))];
      continue;
    }
    const std::size_t at = rng.below(out.size());
    switch (rng.below(6)) {
      case 0:  // flip a bit
        out[at] = static_cast<char>(out[at] ^ (1 << rng.below(8)));
        break;
      case 1: {  // delete a short span
        out.erase(at, 1 + rng.below(8));
        break;
      }
      case 2: {  // duplicate a span (up to 64 bytes)
        const std::size_t length = 1 + rng.below(64);
        out.insert(at, out.substr(at, length));
        break;
      }
      case 3: {  // insert one printable or structural byte
        static const char bytes[] = "0123456789-+.eE,;:[]{}\"<>/@.ETS\n\t ";
        out.insert(out.begin() + static_cast<std::ptrdiff_t>(at), bytes[rng.below(sizeof bytes - 1)]);
        break;
      }
      default: {  // replace the token there by a troublesome value
        const auto [begin, end] = token_at(out, at);
        out.replace(begin, end - begin, kTroublesome[rng.below(std::size(kTroublesome))]);
        break;
      }
    }
  }
  return out;
}

FuzzReport fuzz_loader(const std::vector<std::string>& seeds, int count, std::uint64_t seed,
                       const std::function<void(const std::string&)>& load, double budget_s) {
  FuzzReport report;
  auto shown = [](const std::string& text) { return text.size() > 300 ? text.substr(0, 300) + "..." : text; };
  for (int k = 0; k < count; ++k) {
    const std::string input = mutate(seeds[static_cast<std::size_t>(k) % seeds.size()], derive_seed(seed, k));
    const auto start = std::chrono::steady_clock::now();
    try {
      load(input);
      ++report.accepted;
    } catch (const InputError&) {
      ++report.refused;
    } catch (const std::exception& e) {
      report.failures.push_back(fmt::format("mutation {}: {} ({})\n{}", k, e.what(), typeid(e).name(), shown(input)));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.slowest_s = std::max(report.slowest_s, seconds);
    if (seconds > budget_s) report.failures.push_back(fmt::format("mutation {}: took {:.2f} s\n{}", k, seconds, shown(input)));
  }
  return report;
}

}  // namespace agvroute::fuzz
