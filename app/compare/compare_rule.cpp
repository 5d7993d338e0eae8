// app/compare/compare_rule.cpp — the rules' thresholds and the verdict.
#include "app/compare/compare_rule.h"

#include <cmath>
#include <limits>
#include <utility>

namespace app {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Thresholds preset(Rule rule) {
    Thresholds t;
    t.rule = rule;
    switch (rule) {
        case Rule::kStrict:
            t.tolerance = 1.0;
            t.min_within = 100.0;
            t.max_abs = 1.0;
            t.max_region = 0.0;
            break;
        case Rule::kRaster:
            break;
        case Rule::kPerceptual:
            t.max_mean = kInf;
            t.tolerance = 2.0;  // still reported: the within figure and the regions
            t.min_within = -kInf;
            t.max_abs = kInf;
            t.max_region = kInf;
            t.max_shift = kInf;
            t.min_ssim = 0.98;
            break;
    }
    return t;
}

}  // namespace

const char* to_string(Rule rule) {
    switch (rule) {
        case Rule::kStrict:
            return "strict";
        case Rule::kRaster:
            return "raster";
        case Rule::kPerceptual:
            return "perceptual";
    }
    return "raster";
}

std::optional<Rule> parse_rule(const std::string& text) {
    for (const Rule r : {Rule::kStrict, Rule::kRaster, Rule::kPerceptual}) {
        if (text == to_string(r)) {
            return r;
        }
    }
    return std::nullopt;
}

Thresholds thresholds_for(Rule rule, const ThresholdFlags& f) {
    Thresholds t = preset(rule);
    t.max_mean = f.max_mean.value_or(t.max_mean);
    t.tolerance = f.tolerance.value_or(t.tolerance);
    t.min_within = f.min_within.value_or(t.min_within);
    t.max_abs = f.max_abs.value_or(t.max_abs);
    t.max_region = f.max_region.value_or(t.max_region);
    t.max_shift = f.max_shift.value_or(t.max_shift);
    t.min_ssim = f.min_ssim.value_or(t.min_ssim);
    return t;
}

std::vector<std::string> Verdict::failed() const {
    if (!same_size) {
        return {"size"};
    }
    std::vector<std::string> out;
    const std::pair<bool, const char*> checks[] = {{mean_ok, "mean"},     {max_ok, "max"},
                                                   {within_ok, "within"}, {region_ok, "region"},
                                                   {shift_ok, "shift"},   {ssim_ok, "ssim"}};
    for (const auto& [ok, name] : checks) {
        if (!ok) {
            out.emplace_back(name);
        }
    }
    return out;
}

Verdict judge(const engine::ImageRgba8& candidate, const engine::ImageRgba8& expected,
              const std::vector<uint8_t>& mask, const Thresholds& t) {
    Verdict v;
    v.same_size = candidate.width == expected.width && candidate.height == expected.height;
    if (!v.same_size) {
        return v;
    }
    v.diff = engine::analyse_difference(candidate, expected, mask, t.tolerance, kShiftWindow);
    v.ssim = engine::ssim(candidate, expected, mask);
    const uint64_t all = v.diff.compared + v.diff.masked;
    v.masked_fraction = all > 0 ? static_cast<double>(v.diff.masked) / double(all) : 0.0;
    const bool any = v.diff.compared > 0;
    if (any) {
        v.within_percent = 100.0 * static_cast<double>(v.diff.compared - v.diff.over_tolerance) /
                           static_cast<double>(v.diff.compared);
    }
    v.mean_ok = any && v.diff.mean_abs <= t.max_mean;
    v.within_ok = any && v.within_percent >= t.min_within;
    v.max_ok = v.diff.max_abs <= t.max_abs;
    v.region_ok = static_cast<double>(v.diff.largest_region.pixels) <= t.max_region;
    v.shift_ok = std::abs(v.diff.largest_shift.mean) <= t.max_shift;
    v.ssim_ok = any && v.ssim.min >= t.min_ssim;
    return v;
}

}  // namespace app
