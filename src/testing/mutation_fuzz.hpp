#pragma once
// A seeded mutation fuzzer for the file loaders' tests: it takes a valid input, applies a few
// random byte and token edits (flips, deletions, duplicated spans, numbers swapped for
// troublesome ones such as 4294967299, 1e400 or -1), and checks that the loader either
// accepts the result or refuses it with an InputError — never any other exception — within a
// time budget. Deterministic for a given seed.
//
//   fuzz_loader({valid_text}, 2000, 7, [](const std::string& text) { load_from_text(text); });
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace agvroute::fuzz {

// One mutated copy of `text` (1 to 4 edits).
std::string mutate(const std::string& text, std::uint64_t seed);

struct FuzzReport {
  int accepted = 0, refused = 0;            // loads, InputErrors
  std::vector<std::string> failures;        // "other exception" or "too slow", with the input
  double slowest_s = 0;
};

// Runs `load` on `count` mutations of the seeds (round robin), mutation k with seed
// derive(seed, k). A failure is any exception other than InputError, or one input taking
// longer than `budget_s`.
FuzzReport fuzz_loader(const std::vector<std::string>& seeds, int count, std::uint64_t seed,
                       const std::function<void(const std::string&)>& load, double budget_s = 1.0);

}  // namespace agvroute::fuzz
