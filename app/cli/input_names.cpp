// app/cli/input_names.cpp — flag and scene-key names for engine errors (app/cli/input_names.h).
#include "app/cli/input_names.h"

#include <algorithm>

#include "app/cli/flag_table.h"
#include "app/scene_io/scene_file.h"

namespace app {
namespace {

using engine::Param;

/// The value flag that sets `param`, or nullptr.
const ValueFlag* value_flag_of(const std::vector<FlagGroup>& groups, Param param) {
    for (const FlagGroup& group : groups) {
        for (const ValueFlag& flag : group.flags) {
            if (std::ranges::find(flag.params, param) != flag.params.end()) {
                return &flag;
            }
        }
    }
    return nullptr;
}

bool from_scene_file(const InputSources& sources, Param param) {
    const auto set = [&](Param p) {
        return std::ranges::find(sources.from_scene_file, p) != sources.from_scene_file.end();
    };
    // The image size is the width and the height together.
    return !sources.scene_file.empty() &&
           (set(param) ||
            (param == Param::kImageSize && (set(Param::kWidth) || set(Param::kHeight))));
}

}  // namespace

std::string flag_of(Param param) {
    // Whether a value replaces the OBJ materials' is set by that value's own flag (options.cpp).
    switch (param) {
        case Param::kMtlSceneColor:
            return flag_of(Param::kObjectColor);
        case Param::kMtlSceneSpecular:
            return flag_of(Param::kSpecular);
        case Param::kMtlSceneShininess:
            return flag_of(Param::kShininess);
        default:
            break;
    }
    static const std::vector<FlagGroup> groups = value_flag_groups();
    if (const ValueFlag* flag = value_flag_of(groups, param)) {
        return flag->name;
    }
    const char* name = switch_of(param);
    return name != nullptr ? name : "";
}

engine::Error for_command_line(engine::Error error, const InputSources& sources) {
    if (error.kind != engine::Error::Kind::kInvalidInput || error.param == Param::kNone) {
        return error;
    }
    if (from_scene_file(sources, error.param)) {
        error.message = scene_file_message(sources.scene_file.string(), error);
        return error;
    }
    static const std::vector<FlagGroup> groups = value_flag_groups();
    const ValueFlag* flag = value_flag_of(groups, error.param);
    const std::string name = flag_of(error.param);
    if (name.empty()) {
        return error;  // the engine's own wording
    }
    // "--size: width must be ...": a flag that sets several parameters says which one a rule is
    // about ("--size: 16384x16384 needs ..." already does).
    const bool shared =
        flag != nullptr && flag->params.size() > 1 && error.detail.starts_with("must");
    error.message = name + ": " +
                    (shared ? std::string(engine::param_name(error.param)) + " " : "") +
                    error.detail;
    return error;
}

}  // namespace app
