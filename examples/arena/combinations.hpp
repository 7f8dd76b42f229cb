// The distractor values the scorer averages over: every combination of the
// K distractors' labels while there are at most `limit` of them, else a
// fixed seeded sample of `limit` distinct combinations (docs/ARENA.md,
// "Scoring across distractor values").
#pragma once

#include <cstdint>
#include <vector>

namespace arena {

constexpr std::size_t kMaxCombinations = 729;  // 3^6

struct Combinations {
  std::vector<std::vector<double>> values;  // one row per combination, K labels each
  bool sampled = false;                     // false: every combination
  double total = 1.0;                       // labels^K, the number there are
};

// K = 0 gives one empty combination.  Every combination comes in odometer
// order (the last distractor varies fastest); a sample keeps the order of
// its draws and depends only on `seed`.
Combinations distractor_combinations(int count, int labels, std::size_t limit, std::uint64_t seed);

}  // namespace arena
