// app/compare/compare_output.h — what `vkshade compare` reports: the one line of figures, and
// with --out the expected image, the difference heat map and compare.json.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "app/compare/compare_check.h"
#include "app/compare/compare_diagnose.h"
#include "app/compare/compare_options.h"
#include "app/compare/compare_rule.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/image/image.h"
#include "engine/image/png.h"

namespace app {

/// Everything one comparison found, for the line and the files.
struct CompareRecord {
    const CompareOptions* options = nullptr;
    const engine::SceneParams* scene = nullptr;  ///< as rendered (the image's size)
    double t = 0.0;
    const engine::PngInfo* image = nullptr;
    Verdict verdict;
    std::string command;                   ///< the command line as typed
    const Diagnosis* diagnosis = nullptr;  ///< with --diagnose, on a mismatch
};

/// "vkshade compare: match | mean 0.012/255 <= 1/255 | 100.000% within 3/255 >= 99.5% | ...".
std::string summary_line(const CompareRecord& record);

/// compare.json: the verdict, the figures and thresholds (in 8-bit levels), the image, the scene,
/// the time, the device and the command.
nlohmann::json compare_json(const CompareRecord& record, const engine::DeviceInfo& device);

/// The heat map of |candidate − expected| (masked pixels blue) with its legend
/// (engine/image/heat_legend.h); sizes must match.
engine::ImageRgba8 difference_image(const engine::ImageRgba8& candidate,
                                    const engine::ImageRgba8& expected,
                                    const std::vector<uint8_t>& mask, const CompareOptions& o);

/// Creates `dir` and writes expected.png, difference.png (when the sizes match) and compare.json,
/// each through a temporary file and a rename. A folder that cannot be created is kInvalidInput
/// naming --out; a failed write is kIo.
engine::Result<void> write_compare_files(const std::filesystem::path& dir,
                                         const CompareRecord& record,
                                         const engine::DeviceInfo& device,
                                         const engine::ImageRgba8& candidate,
                                         const engine::ImageRgba8& expected,
                                         const std::vector<uint8_t>& mask);

}  // namespace app
