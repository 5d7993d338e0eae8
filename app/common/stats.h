// app/common/stats.h — the one definition of a median and a percentile that the capture summary,
// the bench, the report and the viewer's stats all use, so their figures mean the same thing.
#pragma once

#include <span>
#include <vector>

namespace app {

/// The p-quantile (p in [0, 1]) of `values`, interpolated linearly between the two closest ranks
/// (rank p·(n−1): NumPy's default, R's type 7). The median of an even count is the mean of the
/// middle two. 0 for no values. Sorts a copy; use quantile_of_sorted for several quantiles of one
/// sample.
double quantile(std::vector<double> values, double p);

/// quantile(values, 0.5).
double median(std::vector<double> values);

/// quantile for values already sorted ascending: no copy, no allocation.
double quantile_of_sorted(std::span<const double> sorted, double p);

}  // namespace app
