// app/compare/compare_options.cpp — compare's flags, added to the scene flags of the flag table.
#include "app/compare/compare_options.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "app/cli/scene_command.h"
#include "app/common/text.h"

namespace app {
namespace {

using engine::Result;

/// A setter for a number in [min, max] (max may be infinite), stored through `target` (a double
/// or a std::optional<double>).
template <typename Target>
Setter number_in(Target* target, double min, double max, bool min_allowed) {
    return [=](const std::string& flag, const std::string& text, Options&) -> Result<void> {
        auto value = parse_number<double>(flag, text);
        if (!value) {
            return std::unexpected(value.error());
        }
        const bool above_min = min_allowed ? *value >= min : *value > min;
        if (!above_min || *value > max) {
            const std::string range = std::string(min_allowed ? ">= " : "> ") + show(min) +
                                      (std::isfinite(max) ? " and <= " + show(max) : std::string());
            return engine::invalid_input(flag + ": must be " + range + ", got " + text);
        }
        *target = *value;
        return {};
    };
}

/// A default as help shows it: the raster rule's, and the other rules' where they differ.
std::string per_rule(double Thresholds::*field) {
    const auto text = [](double v) { return std::isinf(v) ? std::string("off") : show(v); };
    const Thresholds raster = thresholds_for(Rule::kRaster, {});
    std::string out = text(raster.*field);
    for (const Rule r : {Rule::kStrict, Rule::kPerceptual}) {
        const double v = thresholds_for(r, {}).*field;
        if (v != raster.*field) {
            out += std::string(", ") + to_string(r) + " " + text(v);
        }
    }
    return out;
}

std::vector<FlagGroup> compare_flags(CompareOptions& o) {
    const CompareOptions d;
    ThresholdFlags& g = o.given;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Setter set_out = [&o](const std::string& flag, const std::string& text,
                          Options&) -> Result<void> {
        if (text.empty()) {
            return engine::invalid_input(flag + ": the output folder must not be empty");
        }
        o.out_dir = text;
        return {};
    };
    Setter set_rule = [&o](const std::string& flag, const std::string& text,
                           Options&) -> Result<void> {
        const auto rule = parse_rule(text);
        if (!rule) {
            return engine::invalid_input(flag + ": must be strict, raster or perceptual, got '" +
                                         text + "'");
        }
        o.thresholds.rule = *rule;
        return {};
    };
    return {{"Compare (8-bit levels: 1 = 1/255)",
             {{"--rule", "RULE", "strict, raster or perceptual (README: what each accepts)",
               "raster", set_rule},
              {"--max-mean", "L", "pass only if the mean |difference| (pixels x RGB) is <= L",
               per_rule(&Thresholds::max_mean), number_in(&g.max_mean, 0.0, kInf, true)},
              {"--tolerance", "L", "a pixel is over when its largest channel |difference| > L",
               per_rule(&Thresholds::tolerance), number_in(&g.tolerance, 0.0, kInf, true)},
              {"--min-within", "P", "pass only if >= P percent of the pixels are not over",
               per_rule(&Thresholds::min_within), number_in(&g.min_within, 0.0, 100.0, true)},
              {"--max-abs", "L", "pass only if no pixel's largest channel |difference| is > L",
               per_rule(&Thresholds::max_abs), number_in(&g.max_abs, 0.0, kInf, true)},
              {"--max-region", "N",
               "pass only if no connected region of pixels over the tolerance has > N pixels",
               per_rule(&Thresholds::max_region), number_in(&g.max_region, 0.0, kInf, true)},
              {"--max-shift", "L",
               "pass only if no 16x16 window's mean signed difference is beyond +-L",
               per_rule(&Thresholds::max_shift), number_in(&g.max_shift, 0.0, kInf, true)},
              {"--min-ssim", "S", "pass only if no pixel's local SSIM (of luma) is < S",
               per_rule(&Thresholds::min_ssim), number_in(&g.min_ssim, -1.0, 1.0, true)},
              {"--diff-scale", "L", "difference.png: the |difference| drawn white",
               show(d.diff_scale), number_in(&o.diff_scale, 0.0, kInf, false)},
              frame_flag(o.frame, "compare with"),
              {"--out", "DIR",
               "write expected.png, difference.png and compare.json into DIR (default: none)", "",
               set_out}}}};
}

}  // namespace

Result<CompareOptions> parse_compare_options(int argc, const char* const* argv) {
    // The setters write through this pointer: it must not move while the parser runs.
    auto o = std::make_unique<CompareOptions>();
    SceneCommand command;
    command.name = "vkshade compare";
    command.description =
        "vkshade compare: check IMAGE against vkshade's rendering of the scene the flags describe.";
    command.footer =
        "IMAGE is compared with the scene rendered at its size (or at --size, which IMAGE must "
        "then\n"
        "have), in 8-bit levels, leaving out a 1-pixel band at silhouettes and edges. Any PNG\n"
        "colour type and depth: 16-bit samples are rounded to 8 bits, grey is R = G = B, palettes\n"
        "are looked up; it must be opaque.\n"
        "Exit codes: 0 match, 3 mismatch, 2 bad input (flags, scene, IMAGE), 1 no device, Vulkan\n"
        "or I/O failure.";
    command.own_flags = compare_flags(*o);
    CompareOptions* target = o.get();
    command.add_own = [target](CLI::App& cli) {
        cli.add_flag("--diagnose", target->diagnose,
                     "on a mismatch, render the common parameter slips (a term missing, a "
                     "strength or shininess x2 or x0.5, the other shading, white light or "
                     "object, no lamp) and name the one closest to IMAGE");
        cli.add_option("IMAGE", target->image, "the PNG to check")
            ->type_name("IMAGE.png")
            ->required();
        // The table's --size describes a capture; here the image decides the size.
        cli.get_option("--size")
            ->description("the size IMAGE must have (a different size is a mismatch)")
            ->default_str("IMAGE's size");
    };
    auto base = parse_scene_command(argc, argv, command);
    if (!base) {
        return std::unexpected(base.error());
    }
    o->base = std::move(*base);
    o->thresholds = thresholds_for(o->thresholds.rule, o->given);
    if (o->base.mode != Mode::kHelp && o->image.empty()) {
        return engine::invalid_input("IMAGE: the file name is empty (see vkshade compare --help)");
    }
    return std::move(*o);
}

}  // namespace app
