// engine/image/ssim.cpp — SSIM with a separable Gaussian blur of the five moments.
#include "engine/image/ssim.h"

#include <array>
#include <cassert>
#include <cmath>

namespace engine {
namespace {

constexpr int kRadius = 5;  // 11 taps
constexpr double kSigma = 1.5;
constexpr double kC1 = (0.01 * 255.0) * (0.01 * 255.0);
constexpr double kC2 = (0.03 * 255.0) * (0.03 * 255.0);

std::array<float, 2 * kRadius + 1> gaussian() {
    std::array<float, 2 * kRadius + 1> k{};
    double sum = 0.0;
    for (int i = -kRadius; i <= kRadius; ++i) {
        sum += std::exp(-0.5 * i * i / (kSigma * kSigma));
    }
    for (int i = -kRadius; i <= kRadius; ++i) {
        k[size_t(i + kRadius)] =
            static_cast<float>(std::exp(-0.5 * i * i / (kSigma * kSigma)) / sum);
    }
    return k;
}

/// Separable blur with the edge pixels repeated.
std::vector<float> blur(const std::vector<float>& in, int w, int h) {
    static const auto k = gaussian();
    std::vector<float> tmp(in.size()), out(in.size());
    const auto at = [](int v, int n) { return v < 0 ? 0 : (v >= n ? n - 1 : v); };
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float s = 0.0f;
            for (int i = -kRadius; i <= kRadius; ++i) {
                s += k[size_t(i + kRadius)] * in[size_t(y) * size_t(w) + size_t(at(x + i, w))];
            }
            tmp[size_t(y) * size_t(w) + size_t(x)] = s;
        }
    }
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float s = 0.0f;
            for (int i = -kRadius; i <= kRadius; ++i) {
                s += k[size_t(i + kRadius)] * tmp[size_t(at(y + i, h)) * size_t(w) + size_t(x)];
            }
            out[size_t(y) * size_t(w) + size_t(x)] = s;
        }
    }
    return out;
}

/// Luma in levels, less 128: centred values keep the float moments' cancellation small.
float luma(const ImageRgba8& image, size_t i) {
    return 0.299f * static_cast<float>(image.bytes[i * 4]) +
           0.587f * static_cast<float>(image.bytes[i * 4 + 1]) +
           0.114f * static_cast<float>(image.bytes[i * 4 + 2]) - 128.0f;
}

}  // namespace

SsimStats ssim(const ImageRgba8& actual, const ImageRgba8& expected,
               const std::vector<uint8_t>& mask) {
    assert(actual.width == expected.width && actual.height == expected.height &&
           "ssim: the images must have the same size");
    const auto w = static_cast<int>(expected.width), h = static_cast<int>(expected.height);
    const size_t n = size_t{expected.width} * expected.height;
    std::vector<float> x(n), y(n), xx(n), yy(n), xy(n);
    for (size_t i = 0; i < n; ++i) {
        const bool masked = !mask.empty() && mask[i] != 0;
        y[i] = luma(expected, i);
        x[i] = masked ? y[i] : luma(actual, i);
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    x = blur(x, w, h);
    y = blur(y, w, h);
    xx = blur(xx, w, h);
    yy = blur(yy, w, h);
    xy = blur(xy, w, h);
    SsimStats out;
    double sum = 0.0;
    uint64_t count = 0;
    for (size_t i = 0; i < n; ++i) {
        if (!mask.empty() && mask[i] != 0) {
            continue;
        }
        const auto mx = static_cast<double>(x[i]), my = static_cast<double>(y[i]);
        // Not clamped at 0: for equal images the variances and the covariance round alike, so
        // the ratio is exactly 1.
        const double vx = static_cast<double>(xx[i]) - mx * mx;
        const double vy = static_cast<double>(yy[i]) - my * my;
        const double cxy = static_cast<double>(xy[i]) - mx * my;
        const double lx = mx + 128.0, ly = my + 128.0;  // the means in levels again
        const double s = ((2.0 * lx * ly + kC1) * (2.0 * cxy + kC2)) /
                         ((lx * lx + ly * ly + kC1) * (vx + vy + kC2));
        sum += s;
        ++count;
        if (s < out.min || out.min_x < 0) {
            out.min = s;
            out.min_x = static_cast<int>(i % expected.width);
            out.min_y = static_cast<int>(i / expected.width);
        }
    }
    out.mean = count > 0 ? sum / static_cast<double>(count) : 1.0;
    return out;
}

}  // namespace engine
