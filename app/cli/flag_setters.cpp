// app/cli/flag_setters.cpp — the setters of the flags that are not one scene field: each converts
// one flag's text into Options with app/common/text.h, or returns the one-line kInvalidInput error
// that names the flag. A one-field scene flag's setter follows from the field's type
// (app/cli/flag_table.cpp).
#include "app/cli/flag_setters.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <string_view>
#include <utility>
#include <vector>

#include "app/common/json_text.h"
#include "app/common/text.h"
#include "app/params/scene_param_table.h"
#include "engine/scene/enum_names.h"

namespace app {

using engine::Result;

/// A bound for --help, as the engine's messages write it ("1e6").
std::string num(double value) {
    return engine::format_number(value);
}

/// A float as its shortest text ("0.1", not 0.1f's double "0.10000000149011612").
std::string show_float(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
    return std::string(text, end);
}

Result<void> set_frames(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 1, kIntMax),
                 [&](long long n) { o.frames = static_cast<int>(n); });
}

Result<void> set_quit_after(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 1, kIntMax),
                 [&](long long n) { o.quit_after = static_cast<int>(n); });
}

Result<void> set_gpu_time_every(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 1, kIntMax),
                 [&](long long n) { o.gpu_time_every = static_cast<int>(n); });
}

Result<void> set_shard(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_shard(flag, text, process_environment()),
                 [&](const Shard& shard) { o.shard = shard; });
}

Result<void> set_gpu(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 0, kUint32Max),
                 [&](long long n) { o.gpu_index = static_cast<uint32_t>(n); });
}

Result<void> set_out(const std::string& flag, const std::string& text, Options& o) {
    if (text.empty()) {
        return engine::invalid_input(flag + ": the output folder must not be empty");
    }
    o.out_dir = text;
    return {};
}

Result<void> set_format(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    if (name == "png") {
        o.format = ImageFormat::kPng;
    } else if (name == "ppm") {
        o.format = ImageFormat::kPpm;
    } else if (name == "none") {
        o.format = ImageFormat::kNone;
    } else {
        return engine::invalid_input(flag + ": unknown format '" + text +
                                     "' (expected png, ppm or none)");
    }
    return {};
}

Result<void> set_view(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    std::vector<const char*> flags;
    for (const engine::view::ViewModeName& v : engine::view::kViewModeNames) {
        if (name == v.flag || name == v.name) {
            o.view.mode = v.mode;
            return {};
        }
        flags.push_back(v.flag);
    }
    return engine::invalid_input(flag + ": unknown view '" + text + "' (expected " +
                                 expected_names(flags) + ")");
}

Result<void> set_video(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    const bool known = std::ranges::any_of(
        std::array<std::string_view, 3>{".mp4", ".webm", ".gif"},
        [&](std::string_view ext) { return name.size() > ext.size() && name.ends_with(ext); });
    if (!known) {
        return engine::invalid_input(
            flag + ": '" + utf8_or_escaped(text) +
            "' must end in .mp4, .webm or .gif (the extension picks the format)");
    }
    if (!is_utf8(text)) {
        return engine::invalid_input(flag + ": the path '" + utf8_or_escaped(text) +
                                     "' is not valid UTF-8, so capture.json could not record it");
    }
    o.video = text;
    return {};
}

/// A float in [min, max] (kept a float: ViewSettings holds floats, so every accepted value is
/// finite as one).
Setter fraction_in(float engine::view::ViewSettings::*field, double min, double max,
                   bool min_allowed) {
    return [=](const std::string& flag, const std::string& text, Options& o) -> Result<void> {
        const auto value = parse_number<double>(flag, text);
        if (!value) {
            return std::unexpected(value.error());
        }
        if ((min_allowed ? *value < min : *value <= min) || *value > max) {
            return engine::invalid_input(flag + ": must be in " + (min_allowed ? "[" : "(") +
                                         num(min) + ", " + num(max) + "], got " + text);
        }
        o.view.*field = static_cast<float>(*value);
        return {};
    };
}

Result<void> set_vsync(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    if (name == "on") {
        o.vsync = true;
    } else if (name == "off") {
        o.vsync = false;
    } else {
        return engine::invalid_input(flag + ": expected on or off, got '" + text + "'");
    }
    return {};
}

Result<void> set_shortcuts(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    if (name != "on" && name != "off") {
        return engine::invalid_input(flag + ": expected on or off, got '" + text + "'");
    }
    o.shortcuts = name == "on";
    return {};
}

Result<void> set_present(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    if (name == "auto") {
        o.present = PresentChoice::kAuto;
    } else if (name == "swapchain") {
        o.present = PresentChoice::kSwapchain;
    } else if (name == "shm") {
        o.present = PresentChoice::kShm;
    } else {
        return engine::invalid_input(flag + ": expected auto, swapchain or shm, got '" + text +
                                     "'");
    }
    return {};
}

Result<void> set_mesh(const std::string& flag, const std::string& text, Options& o) {
    using engine::MeshKind;
    const std::string name = lower(text);
    std::string builtin;  // "cube, sphere, ..., teapot": every kind but an OBJ file
    for (const auto& [kind, kind_name] : engine::enum_names<MeshKind>()) {
        if (kind == MeshKind::kObj) {
            continue;
        }
        if (name == kind_name) {
            o.scene.mesh.kind = kind;
            return {};
        }
        builtin += (builtin.empty() ? "" : ", ") + std::string(kind_name);
    }
    if (name.size() > 4 && name.ends_with(".obj")) {
        // The path is stored in capture.json and --save-scene files, which are UTF-8: a path that
        // is not could only be written altered, and the replay would open another file.
        if (!is_utf8(text)) {
            return engine::invalid_input(
                flag + ": the path '" + utf8_or_escaped(text) +
                "' is not valid UTF-8, so capture.json could not record it; rename "
                "the file");
        }
        o.scene.mesh.kind = MeshKind::kObj;
        o.scene.mesh.obj_path = text;
        return {};
    }
    return engine::invalid_input(flag + ": unknown mesh '" + text + "' (expected " + builtin +
                                 " or a .obj file)");
}

Result<void> set_torus_radii(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_list(flag, text, 2, "MAJOR,MINOR"), [&](const std::vector<double>& r) {
        o.scene.mesh.torus_major = r[0];
        o.scene.mesh.torus_minor = r[1];
    });
}

Result<void> set_rotate(const std::string& flag, const std::string& text, Options& o) {
    const size_t colon = text.find(':');
    if (colon == std::string::npos) {
        return engine::invalid_input(flag + ": expected DEG:X,Y,Z, got '" + text + "'");
    }
    const auto angle = parse_number<double>(flag, std::string_view(text).substr(0, colon));
    if (!angle) {
        return std::unexpected(angle.error());
    }
    const auto axis = parse_vec3(flag, text.substr(colon + 1));
    if (!axis) {
        return std::unexpected(axis.error());
    }
    o.scene.transform.rotate_deg = *angle;
    o.scene.transform.rotate_axis = *axis;
    return {};
}

Result<void> set_scale(const std::string& flag, const std::string& text, Options& o) {
    const bool uniform = text.find(',') == std::string::npos;  // "S" means S,S,S
    return store(parse_list(flag, text, uniform ? 1 : 3, "X,Y,Z or a single S"),
                 [&](const std::vector<double>& s) {
                     o.scene.transform.scale =
                         uniform ? glm::dvec3(s[0]) : glm::dvec3(s[0], s[1], s[2]);
                 });
}

Result<void> set_size(const std::string& flag, const std::string& text, Options& o) {
    const std::string lowered = lower(text);
    const auto parts = split(lowered, 'x');
    if (parts.size() != 2) {
        return engine::invalid_input(flag + ": expected WxH (e.g. 800x600), got '" + text + "'");
    }
    // Zero passes here so engine::validate reports the size rule in one place.
    const auto width = parse_integer(flag, parts[0], 0, kUint32Max);
    if (!width) {
        return std::unexpected(width.error());
    }
    const auto height = parse_integer(flag, parts[1], 0, kUint32Max);
    if (!height) {
        return std::unexpected(height.error());
    }
    o.scene.width = static_cast<uint32_t>(*width);
    o.scene.height = static_cast<uint32_t>(*height);
    o.size_given = true;
    return {};
}

ValueFlag frame_flag(int& frame, const std::string& what) {
    Setter set = [&frame](const std::string& flag, const std::string& text,
                          Options&) -> engine::Result<void> {
        return store(parse_integer(flag, text, 0, kIntMax),
                     [&](long long k) { frame = static_cast<int>(k); });
    };
    return {"--frame", "K", "with --move-light: " + what + " frame K (t = K / fps)", show(frame),
            std::move(set)};
}

}  // namespace app
