// Sample statistics for the benchmark tables.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

namespace trajgen::bench {

// Nearest-rank percentile of a sample (NaN when empty); non-finite values count.
inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t k = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
}

inline double median(const std::vector<double>& v) { return percentile(v, 50); }

}  // namespace trajgen::bench
