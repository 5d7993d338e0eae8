// app/cli/flag_table.cpp — the flag table: every flag, its help, its default, and the setter that
// converts its text into Options (app/cli/flag_table.h).
#include "app/cli/flag_table.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <limits>
#include <string_view>
#include <type_traits>
#include <utility>

#include "app/cli/scene_command.h"
#include "app/common/json_text.h"
#include "app/common/text.h"

namespace app {
namespace {

using engine::Error;
using engine::Result;
using P = engine::Param;
namespace L = engine::limits;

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

constexpr long long kIntMin = std::numeric_limits<int>::min();
constexpr long long kIntMax = std::numeric_limits<int>::max();
constexpr long long kUint32Max = std::numeric_limits<uint32_t>::max();

/// Runs `use` on the parsed value, or passes the parse error on (std::expected::and_then is C++23
/// library support that GCC 12 lacks).
template <typename T, typename Use>
Result<void> store(const Result<T>& parsed, Use use) {
    if (!parsed) {
        return std::unexpected(parsed.error());
    }
    use(*parsed);
    return {};
}

// --- setters: a scene field reached by a member-pointer path, or a function for special shapes ---

template <typename T>
Result<T> parse_as(const std::string& flag, const std::string& text) {
    if constexpr (std::is_same_v<T, double>) {
        return parse_number<double>(flag, text);
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
        return parse_vec3(flag, text);
    } else {
        static_assert(std::is_same_v<T, int>);
        // Only the representable range here: the meaningful bounds live in engine::validate,
        // which reports them for the scene file and the GUI too.
        const auto value = parse_integer(flag, text, kIntMin, kIntMax);
        return value ? Result<int>(static_cast<int>(*value)) : std::unexpected(value.error());
    }
}

/// A flag that writes one SceneParams field, e.g. scene_flag(..., &SceneParams::light,
/// &Light::color); its --help default is read from a default SceneParams, so it cannot drift.
template <typename... Path>
ValueFlag scene_flag(const char* name, const char* value_name, std::string help,
                     engine::Param param, Path... path) {
    const engine::SceneParams defaults;
    using T = std::remove_cvref_t<decltype((defaults.*....*path))>;
    Setter apply = [path...](const std::string& flag, const std::string& text, Options& o) {
        return store(parse_as<T>(flag, text),
                     [&](const T& value) { (o.scene.*....*path) = value; });
    };
    return {name,   value_name, std::move(help), show((defaults.*....*path)), std::move(apply),
            {param}};
}

Result<void> set_frames(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 1, kIntMax),
                 [&](long long n) { o.frames = static_cast<int>(n); });
}

Result<void> set_quit_after(const std::string& flag, const std::string& text, Options& o) {
    return store(parse_integer(flag, text, 1, kIntMax),
                 [&](long long n) { o.quit_after = static_cast<int>(n); });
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
    using engine::view::ViewMode;
    const std::string name = lower(text);
    if (name == "single") {
        o.view.mode = ViewMode::kSingle;
    } else if (name == "split") {
        o.view.mode = ViewMode::kSplit;
    } else if (name == "diff" || name == "difference") {
        o.view.mode = ViewMode::kDifference;
    } else {
        return engine::invalid_input(flag + ": unknown view '" + text +
                                     "' (expected single, split or diff)");
    }
    return {};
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

Result<void> set_shading(const std::string& flag, const std::string& text, Options& o) {
    const std::string name = lower(text);
    if (name == "phong") {
        o.scene.shading = engine::Shading::kPhong;
    } else if (name == "gouraud") {
        o.scene.shading = engine::Shading::kGouraud;
    } else {
        return engine::invalid_input(flag + ": unknown shading '" + text +
                                     "' (expected phong or gouraud)");
    }
    return {};
}

Result<void> set_mesh(const std::string& flag, const std::string& text, Options& o) {
    using engine::MeshKind;
    const std::string name = lower(text);
    constexpr std::pair<std::string_view, MeshKind> kBuiltIn[] = {{"cube", MeshKind::kCube},
                                                                  {"sphere", MeshKind::kSphere},
                                                                  {"torus", MeshKind::kTorus},
                                                                  {"plane", MeshKind::kPlane},
                                                                  {"teapot", MeshKind::kTeapot}};
    for (const auto& [builtin_name, kind] : kBuiltIn) {
        if (name == builtin_name) {
            o.scene.mesh.kind = kind;
            return {};
        }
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
    return engine::invalid_input(flag + ": unknown mesh '" + text +
                                 "' (expected cube, sphere, torus, plane, teapot or a .obj file)");
}

Result<void> set_normals(const std::string& flag, const std::string& text, Options& o) {
    using engine::NormalsMode;
    const std::string name = lower(text);
    for (const NormalsMode mode : {NormalsMode::kFile, NormalsMode::kSmooth, NormalsMode::kFlat}) {
        if (name == engine::to_string(mode)) {
            o.scene.mesh.normals = mode;
            return {};
        }
    }
    return engine::invalid_input(flag + ": unknown normals '" + text +
                                 "' (expected file, smooth or flat)");
}

Result<void> set_up(const std::string& flag, const std::string& text, Options& o) {
    using engine::UpAxis;
    const std::string name = lower(text);
    for (const UpAxis up : {UpAxis::kY, UpAxis::kZ}) {
        if (name == engine::to_string(up)) {
            o.scene.mesh.up = up;
            return {};
        }
    }
    return engine::invalid_input(flag + ": unknown up axis '" + text + "' (expected y or z)");
}

Result<void> set_materials(const std::string& flag, const std::string& text, Options& o) {
    using engine::MaterialsMode;
    const std::string name = lower(text);
    for (const MaterialsMode mode : {MaterialsMode::kFile, MaterialsMode::kNone}) {
        if (name == engine::to_string(mode)) {
            o.scene.mtl.mode = mode;
            return {};
        }
    }
    return engine::invalid_input(flag + ": unknown materials '" + text +
                                 "' (expected file or none)");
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

// --- the flag table, in the groups --help shows ---

using engine::Camera;
using engine::Light;
using engine::Material;
using engine::MeshParams;
using engine::SceneParams;
using engine::Transform;

FlagGroup output_flags() {
    const Options d;
    return {
        "Output",
        {{"--frames", "N", "render N frames headless into --out and exit", "", set_frames},
         {"--out", "DIR", "folder for the frames and the timing JSON", d.out_dir.string(), set_out},
         {"--size",
          "WxH",
          "image size in pixels",
          std::to_string(d.scene.width) + "x" + std::to_string(d.scene.height),
          set_size,
          {P::kWidth, P::kHeight, P::kImageSize}},
         scene_flag("--clear-color", "R,G,B", "background colour, each 0.." + num(L::kMaxColor),
                    P::kClearColor, &SceneParams::clear_color),
         scene_flag("--fps", "F",
                    "capture time step: frame k is at t = k / F; F >= " + num(L::kMinFps), P::kFps,
                    &SceneParams::fps),
         {"--format", "png|ppm|none",
          "image format of captured frames; none renders without reading back or writing images "
          "(only capture.json: timing and dry runs)",
          "png", set_format},
         {"--shard", "I/N",
          "render block I (from 0) of N of the --frames; I, N may be auto (Slurm, Kubernetes, "
          "GNU parallel)",
          "", set_shard},
         {"--view", "single|split|diff",
          "what each frame shows, as the viewer's views: one shading, Phong | Gouraud split at a "
          "line, or |Phong - Gouraud| as a heat map with its scale",
          engine::view::to_string(d.view.mode), set_view},
         {"--split", "F",
          "split view: Phong left of this fraction of the width, Gouraud right of it, 0..1",
          show_float(d.view.split),
          fraction_in(&engine::view::ViewSettings::split, 0.0, 1.0, true)},
         {"--diff-scale", "D",
          "diff view: the |Phong - Gouraud| drawn white, in linear colour (0.1 = 25.5/255), in "
          "[1e-6, 1e6]",
          show_float(d.view.diff_scale),
          fraction_in(&engine::view::ViewSettings::diff_scale, 1e-6, 1e6, true)},
         {"--video", "FILE",
          "also pipe the frames into ffmpeg (on PATH) at --fps: .mp4 (H.264, yuv420p), .webm "
          "(VP9) or .gif (its own palette)",
          "", set_video},
         {"--vsync", "on|off", "viewer: FIFO presentation (on) or MAILBOX/IMMEDIATE (off)", "on",
          set_vsync},
         {"--quit-after", "N",
          "viewer: draw N frames back to back, print a one-line summary (frame-to-frame ms, "
          "frames/s) and quit",
          "", set_quit_after},
         {"--gpu", "N", "use device N of --list-gpus", "the best device", set_gpu, {P::kGpu}}}};
}

FlagGroup mesh_flags() {
    const SceneParams d;
    const std::string radii = show(d.mesh.torus_major) + "," + show(d.mesh.torus_minor);
    return {"Mesh",
            {{"--shading",
              "phong|gouraud",
              "lighting per fragment (phong) or per vertex (gouraud)",
              engine::to_string(d.shading),
              set_shading,
              {P::kShading}},
             {"--mesh",
              "cube|sphere|torus|plane|teapot|FILE.obj",
              "the lit object",
              engine::to_string(d.mesh.kind),
              set_mesh,
              {P::kMeshKind, P::kObjPath}},
             scene_flag("--sphere-rings", "N", "sphere latitude bands, 2..4096", P::kSphereRings,
                        &SceneParams::mesh, &MeshParams::sphere_rings),
             scene_flag("--sphere-segments", "N", "sphere longitude slices, 3..4096",
                        P::kSphereSegments, &SceneParams::mesh, &MeshParams::sphere_segments),
             scene_flag("--torus-rings", "N", "torus slices around its axis, 3..4096",
                        P::kTorusRings, &SceneParams::mesh, &MeshParams::torus_rings),
             scene_flag("--torus-segments", "N", "torus slices around the tube, 3..4096",
                        P::kTorusSegments, &SceneParams::mesh, &MeshParams::torus_segments),
             {"--torus-radii",
              "MAJOR,MINOR",
              "torus centre-to-tube distance and tube radius, each in (0, " +
                  num(L::kMaxTorusRadius) + "]",
              radii,
              set_torus_radii,
              {P::kTorusMajor, P::kTorusMinor}},
             scene_flag(
                 "--teapot-segments", "N",
                 "quads per side of each teapot patch, 1.." + std::to_string(L::kMaxTeapotSegments),
                 P::kTeapotSegments, &SceneParams::mesh, &MeshParams::teapot_segments),
             {"--normals",
              "file|smooth|flat",
              "OBJ normals: file = the file's normals when every corner has one, else its "
              "smoothing groups (s) when it has any, else smooth; smooth; flat",
              engine::to_string(d.mesh.normals),
              set_normals,
              {P::kNormals}},
             scene_flag("--crease-angle", "DEG",
                        "OBJ smooth normals: faces meeting above this angle keep a hard edge; 180 "
                        "smooths all (the plain average)",
                        P::kCreaseAngle, &SceneParams::mesh, &MeshParams::crease_angle_deg),
             {"--up",
              "y|z",
              "OBJ: the model's up axis; z turns a Z-up model so +Z is up on screen (before the "
              "fit)",
              engine::to_string(d.mesh.up),
              set_up,
              {P::kUpAxis}},
             {"--materials",
              "file|none",
              "OBJ: file = each usemtl group in its MTL colour (Kd; Ks, Ns where given) unless an "
              "explicit object colour, specular or shininess flag replaces it (the flag wins); "
              "none = the whole model in the object colour",
              engine::to_string(d.mtl.mode),
              set_materials,
              {P::kMaterials}}}};
}

FlagGroup material_flags() {
    return {"Material",
            {scene_flag("--ambient", "K", "ambient strength ka, 0.." + num(L::kMaxStrength),
                        P::kAmbient, &SceneParams::material, &Material::ambient),
             scene_flag("--diffuse", "K", "diffuse strength kd, 0.." + num(L::kMaxStrength),
                        P::kDiffuse, &SceneParams::material, &Material::diffuse),
             scene_flag("--specular", "K", "specular strength ks, 0.." + num(L::kMaxStrength),
                        P::kSpecular, &SceneParams::material, &Material::specular),
             scene_flag("--shininess", "N", "specular exponent, >= 0 (0 is a flat lobe)",
                        P::kShininess, &SceneParams::material, &Material::shininess),
             scene_flag("--object-color", "R,G,B", "object colour, each 0.." + num(L::kMaxColor),
                        P::kObjectColor, &SceneParams::object_color)}};
}

FlagGroup light_flags() {
    return {"Light",
            {scene_flag("--light-pos", "X,Y,Z",
                        "light position, each |X| <= " + num(L::kMaxCoordinate) +
                            " (unused with --move-light)",
                        P::kLightPos, &SceneParams::light, &Light::position),
             scene_flag("--light-color", "R,G,B",
                        "light colour, each 0.." + num(L::kMaxColor) + " (above 1 is HDR)",
                        P::kLightColor, &SceneParams::light, &Light::color),
             scene_flag("--light-speed", "S",
                        "multiplies t in the --move-light orbit, |S| <= " + num(L::kMaxLightSpeed),
                        P::kLightSpeed, &SceneParams::light, &Light::speed),
             scene_flag(
                 "--lamp-size", "S",
                 "side of the lamp cube drawn at the light, in (0, " + num(L::kMaxCoordinate) + "]",
                 P::kLampSize, &SceneParams::light, &Light::lamp_size)}};
}

FlagGroup camera_flags() {
    const Transform t;
    return {
        "Camera and transform",
        {scene_flag("--camera-pos", "X,Y,Z", "eye position, each |X| <= " + num(L::kMaxCoordinate),
                    P::kCameraPos, &SceneParams::camera, &Camera::eye),
         scene_flag("--camera-target", "X,Y,Z",
                    "point looked at, each |X| <= " + num(L::kMaxCoordinate), P::kCameraTarget,
                    &SceneParams::camera, &Camera::target),
         scene_flag("--camera-up", "X,Y,Z", "up direction", P::kCameraUp, &SceneParams::camera,
                    &Camera::up),
         scene_flag("--fov", "DEG", "vertical field of view, in [" + num(L::kMinFovDeg) + ", 180)",
                    P::kFov, &SceneParams::camera, &Camera::fov_deg),
         scene_flag("--near", "D", "near plane distance, in (0, " + num(L::kMaxCoordinate) + "]",
                    P::kNear, &SceneParams::camera, &Camera::near_plane),
         scene_flag("--far", "D", "far plane distance, in (--near, " + num(L::kMaxCoordinate) + "]",
                    P::kFar, &SceneParams::camera, &Camera::far_plane),
         scene_flag("--translate", "X,Y,Z",
                    "object translation T (model = T*R*S), each |X| <= " + num(L::kMaxCoordinate),
                    P::kTranslate, &SceneParams::transform, &Transform::translate),
         {"--rotate",
          "DEG:X,Y,Z",
          "object rotation R: DEG degrees about axis X,Y,Z",
          show(t.rotate_deg) + ":" + show(t.rotate_axis),
          set_rotate,
          {P::kRotateAngle, P::kRotateAxis}},
         {"--scale",
          "X,Y,Z|S",
          "object scale S, each |S| <= " + num(L::kMaxScale) + "; zero and negative allowed",
          show(t.scale),
          set_scale,
          {P::kScale}}}};
}

}  // namespace

const char* switch_of(engine::Param param) {
    switch (param) {
        case P::kLightMoving:
            return "--move-light";
        case P::kDrawLamp:
            return "--no-lamp";
        case P::kSrgb:
            return "--srgb";
        case P::kFit:
            return "--no-fit";
        case P::kTwoSided:
            return "--two-sided";
        case P::kValidation:
            return "--validation";
        default:
            return nullptr;
    }
}

/// On/off flags write straight into Options: they carry no text to convert.
void add_switches(CLI::App& cli, Options& o, bool& list_gpus) {
    cli.add_flag("--move-light", o.scene.light.moving,
                 "orbit the light: x = 1 + 2 sin(t), y = 1, z = 2 sin(t/2)")
        ->group("Light");
    cli.add_flag_callback(
           "--no-lamp", [&o] { o.scene.light.draw_lamp = false; }, "do not draw the lamp cube")
        ->group("Light");
    cli.add_flag("--srgb", o.scene.srgb, "gamma-correct output instead of linear values in UNORM")
        ->group("Output");
    cli.add_flag("--two-sided", o.scene.two_sided,
                 "draw back faces too, lit with the flipped normal (default: back faces culled)")
        ->group("Mesh");
    cli.add_flag_callback(
           "--no-fit", [&o] { o.scene.mesh.fit = false; },
           "keep an OBJ model's own position and size (default: centred, largest side 1)")
        ->group("Mesh");
    cli.add_option("--scene", o.scene_file,
                   "read a scene file (or a capture.json) first; the other flags override it")
        ->type_name("FILE.json")
        ->group("Scene file");
    cli.add_option("--save-scene", o.save_scene,
                   "write the effective scene as JSON (after a capture; without --frames, write "
                   "and exit)")
        ->type_name("FILE.json")
        ->group("Scene file");
    cli.add_flag("--list-gpus", list_gpus, "list Vulkan devices and exit")->group("Output");
    cli.add_flag("--validation", o.validation, "enable the Vulkan validation layers")
        ->group("Output");
    cli.add_flag("--quiet", o.quiet, "no progress line during capture")->group("Output");
    cli.add_flag("--resume", o.resume,
                 "continue the capture in --out from its first missing frame (same flags)")
        ->group("Output");
    cli.add_flag("--verbose", o.verbose, "list the pipelines and resources the engine created")
        ->group("Output");
}

Result<void> check_shard_option(const Options& options) {
    if (!options.shard) {
        return {};
    }
    if (options.mode != Mode::kCapture) {
        return engine::invalid_input(
            "--shard: needs --frames N (it renders a block of a capture's frames)");
    }
    return check_shard_fits(*options.shard, options.frames,
                            "--frames " + std::to_string(options.frames));
}

Result<void> check_video_option(const Options& options) {
    if (options.video.empty()) {
        return {};
    }
    if (options.mode != Mode::kCapture) {
        return engine::invalid_input("--video: needs --frames N (it encodes a capture's frames)");
    }
    if (options.shard) {
        return engine::invalid_input(
            "--video: not with --shard (a shard has only its block of the frames)");
    }
    if (options.resume) {
        return engine::invalid_input(
            "--video: not with --resume (ffmpeg cannot append to a video)");
    }
    return {};
}

void reapply_scene_switches(const CLI::App& cli, engine::SceneParams& scene) {
    if (cli.count("--move-light") > 0) {
        scene.light.moving = true;
    }
    if (cli.count("--no-lamp") > 0) {
        scene.light.draw_lamp = false;
    }
    if (cli.count("--srgb") > 0) {
        scene.srgb = true;
    }
    if (cli.count("--no-fit") > 0) {
        scene.mesh.fit = false;
    }
    if (cli.count("--two-sided") > 0) {
        scene.two_sided = true;
    }
}

bool is_scene_flag(const std::string& name, const std::string& group) {
    static constexpr std::string_view kSceneGroups[] = {"Mesh", "Material", "Light",
                                                        "Camera and transform", "Scene file"};
    static constexpr std::string_view kSceneFlags[] = {"--size", "--clear-color", "--fps",
                                                       "--srgb", "--gpu",         "--validation"};
    if (name == "--save-scene") {
        return false;
    }
    return std::ranges::find(kSceneGroups, group) != std::end(kSceneGroups) ||
           std::ranges::find(kSceneFlags, name) != std::end(kSceneFlags);
}

std::vector<FlagGroup> value_flag_groups() {
    return {output_flags(), mesh_flags(), material_flags(), light_flags(), camera_flags()};
}

}  // namespace app
