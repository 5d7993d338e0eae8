// engine/image/difference_analysis.cpp — per-pixel differences, their regions (a flood fill over
// 8-neighbours) and the window shifts (running column sums, so memory is one row per channel).
#include "engine/image/difference_analysis.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdlib>

namespace engine {
namespace {

/// Per pixel: the largest channel |difference| (-1 where masked).
std::vector<int16_t> pixel_differences(const ImageRgba8& a, const ImageRgba8& b,
                                       const std::vector<uint8_t>& mask, DifferenceAnalysis& out) {
    const size_t n = size_t{a.width} * a.height;
    std::vector<int16_t> d(n, -1);
    uint64_t sum_abs = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!mask.empty() && mask[i] != 0) {
            ++out.masked;
            continue;
        }
        int worst = 0;
        for (size_t c = 0; c < 3; ++c) {
            const int diff = std::abs(int{a.bytes[i * 4 + c]} - int{b.bytes[i * 4 + c]});
            sum_abs += static_cast<uint64_t>(diff);
            worst = std::max(worst, diff);
        }
        d[i] = static_cast<int16_t>(worst);
        ++out.compared;
        if (worst > out.max_abs || out.worst_x < 0) {
            out.max_abs = worst;
            out.worst_x = static_cast<int>(i % a.width);
            out.worst_y = static_cast<int>(i / a.width);
        }
    }
    if (out.compared > 0) {
        out.mean_abs = static_cast<double>(sum_abs) / (3.0 * static_cast<double>(out.compared));
    }
    return d;
}

/// Nearest-rank percentiles from a histogram of the 256 possible differences.
void percentiles(const std::vector<int16_t>& d, DifferenceAnalysis& out) {
    std::array<uint64_t, 256> histogram{};
    for (const int16_t v : d) {
        if (v >= 0) {
            ++histogram[static_cast<size_t>(v)];
        }
    }
    const auto at = [&](double q) {
        const auto rank = static_cast<uint64_t>(std::ceil(q * static_cast<double>(out.compared)));
        uint64_t seen = 0;
        for (size_t v = 0; v < histogram.size(); ++v) {
            seen += histogram[v];
            if (seen >= std::max<uint64_t>(rank, 1)) {
                return static_cast<int>(v);
            }
        }
        return 0;
    };
    if (out.compared > 0) {
        out.p95 = at(0.95);
        out.p99 = at(0.99);
        out.p999 = at(0.999);
    }
}

/// Labels the 8-connected regions of pixels over the tolerance; keeps the largest.
void regions(std::vector<int16_t> d, uint32_t width, uint32_t height, double tolerance,
             DifferenceAnalysis& out) {
    const auto over = [&](size_t i) { return d[i] >= 0 && d[i] > tolerance; };
    std::vector<size_t> stack;
    for (size_t start = 0; start < d.size(); ++start) {
        if (!over(start)) {
            continue;
        }
        ++out.over_tolerance;
        DifferenceRegion r;
        r.min_x = r.max_x = static_cast<int>(start % width);
        r.min_y = r.max_y = static_cast<int>(start / width);
        stack.assign(1, start);
        r.peak = d[start];
        d[start] = -1;  // visited
        while (!stack.empty()) {
            const size_t i = stack.back();
            stack.pop_back();
            ++r.pixels;
            const auto x = static_cast<int>(i % width), y = static_cast<int>(i / width);
            r.min_x = std::min(r.min_x, x);
            r.max_x = std::max(r.max_x, x);
            r.min_y = std::min(r.min_y, y);
            r.max_y = std::max(r.max_y, y);
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= static_cast<int>(width) ||
                        ny >= static_cast<int>(height)) {
                        continue;
                    }
                    const size_t j = size_t(ny) * width + size_t(nx);
                    if (over(j)) {
                        out.over_tolerance += 1;
                        r.peak = std::max<int>(r.peak, d[j]);
                        d[j] = -1;
                        stack.push_back(j);
                    }
                }
            }
        }
        ++out.regions;
        if (r.pixels > out.largest_region.pixels) {
            out.largest_region = r;
        }
    }
}

/// The window with the largest |mean signed difference| of any channel: column sums over the
/// window's height are kept for the current row band and slid across.
void window_shifts(const ImageRgba8& a, const ImageRgba8& b, const std::vector<uint8_t>& mask,
                   int window, DifferenceAnalysis& out) {
    const auto w = static_cast<int>(a.width), h = static_cast<int>(a.height);
    const int sx = std::min(window, w), sy = std::min(window, h);
    const auto side_pixels = static_cast<int64_t>(sx) * sy;
    out.largest_shift.side = std::min(sx, sy);
    // Column sums of the signed difference per channel, and of the compared pixels.
    std::vector<std::array<int64_t, 4>> column(static_cast<size_t>(w), {0, 0, 0, 0});
    const auto add_row = [&](int y, int sign) {
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            if (!mask.empty() && mask[i] != 0) {
                continue;
            }
            for (size_t c = 0; c < 3; ++c) {
                column[size_t(x)][c] += sign * (int{a.bytes[i * 4 + c]} - int{b.bytes[i * 4 + c]});
            }
            column[size_t(x)][3] += sign;
        }
    };
    for (int y = 0; y < h; ++y) {
        add_row(y, 1);
        if (y >= sy) {
            add_row(y - sy, -1);
        }
        if (y < sy - 1) {
            continue;
        }
        std::array<int64_t, 4> sum{0, 0, 0, 0};
        for (int x = 0; x < w; ++x) {
            for (size_t c = 0; c < 4; ++c) {
                sum[c] += column[size_t(x)][c] - (x >= sx ? column[size_t(x - sx)][c] : 0);
            }
            if (x < sx - 1 || 2 * sum[3] < side_pixels) {
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const double mean =
                    static_cast<double>(sum[size_t(c)]) / static_cast<double>(sum[3]);
                if (std::abs(mean) > std::abs(out.largest_shift.mean)) {
                    out.largest_shift.mean = mean;
                    out.largest_shift.channel = c;
                    out.largest_shift.x = x - sx + 1;
                    out.largest_shift.y = y - sy + 1;
                }
            }
        }
    }
}

}  // namespace

DifferenceAnalysis analyse_difference(const ImageRgba8& actual, const ImageRgba8& expected,
                                      const std::vector<uint8_t>& mask, double tolerance,
                                      int window) {
    assert(actual.width == expected.width && actual.height == expected.height &&
           "analyse_difference: the images must have the same size");
    assert((mask.empty() || mask.size() == size_t{expected.width} * expected.height) &&
           "analyse_difference: the mask must have one byte per pixel");
    assert(window > 0 && "analyse_difference: the window must have a side");
    DifferenceAnalysis out;
    std::vector<int16_t> d = pixel_differences(actual, expected, mask, out);
    percentiles(d, out);
    regions(std::move(d), expected.width, expected.height, tolerance, out);
    window_shifts(actual, expected, mask, window, out);
    return out;
}

}  // namespace engine
