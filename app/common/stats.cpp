// app/common/stats.cpp — quantiles (app/common/stats.h).
#include "app/common/stats.h"

#include <algorithm>
#include <cstddef>

namespace app {

double quantile_of_sorted(std::span<const double> sorted, double p) {
    if (sorted.empty()) {
        return 0.0;
    }
    const double rank = std::clamp(p, 0.0, 1.0) * double(sorted.size() - 1);
    const auto lo = static_cast<size_t>(rank);
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - double(lo));
}

double quantile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    return quantile_of_sorted(values, p);
}

double median(std::vector<double> values) {
    return quantile(std::move(values), 0.5);
}

}  // namespace app
