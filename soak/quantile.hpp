// SimRip — the reports' quantiles: the nearest-rank value, 0 for no values.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace simrip {

//! The value at fraction `q` (0.5 the median, 0.95 the p95) of `values`, rounded to the
//! nearest rank.
inline double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)))];
}

}  // namespace simrip
