#include "combinations.hpp"

#include <cmath>
#include <set>
#include <vector>

#include "rng.hpp"

namespace arena {

Combinations distractor_combinations(int count, int labels, std::size_t limit, std::uint64_t seed) {
  Combinations c;
  const std::size_t k = static_cast<std::size_t>(count > 0 ? count : 0);
  c.total = std::pow(static_cast<double>(labels), static_cast<double>(k));
  if (c.total <= static_cast<double>(limit)) {
    std::vector<double> row(k, 0.0);
    const std::size_t n = static_cast<std::size_t>(c.total);
    for (std::size_t r = 0; r < n; ++r) {
      c.values.push_back(row);
      for (std::size_t i = k; i-- > 0;) {  // odometer: the last varies fastest
        if (++row[i] < labels) break;
        row[i] = 0.0;
      }
    }
    return c;
  }
  // More than `limit`: draw uniformly, keeping the first `limit` distinct.
  c.sampled = true;
  Rng rng(seed);
  std::set<std::vector<double>> seen;
  while (c.values.size() < limit) {
    std::vector<double> row(k);
    for (double& v : row) v = static_cast<double>(rng.below(static_cast<std::uint32_t>(labels)));
    if (seen.insert(row).second) c.values.push_back(std::move(row));
  }
  return c;
}

}  // namespace arena
