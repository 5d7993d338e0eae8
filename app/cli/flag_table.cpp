// app/cli/flag_table.cpp — the flag table: every value flag, its help and its default in the groups
// --help shows, with the setter (app/cli/flag_setters.cpp) that converts its text into Options
// (app/cli/flag_table.h). The on/off switches are in app/cli/flag_switches.cpp.
#include "app/cli/flag_table.h"

#include <algorithm>
#include <string_view>
#include <type_traits>
#include <utility>

#include "app/cli/flag_setters.h"
#include "app/cli/scene_command.h"
#include "app/common/text.h"

namespace app {
namespace {

using engine::Result;
using P = engine::Param;
namespace L = engine::limits;

// --- a scene field reached by a member-pointer path needs no setter of its own ---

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
         {"--gpu-time-every", "N",
          "GPU ms (timestamps around the render pass) in the first N frames and frames 0, N, "
          "2N, ... only: timestamps cost lavapipe ~0.1 ms a frame; 1 times every frame",
          std::to_string(d.gpu_time_every), set_gpu_time_every},
         {"--view", "single|split|diff|pair",
          "what each frame shows, as the viewer's views: one shading, Phong | Gouraud split at a "
          "line, |Phong - Gouraud| as a heat map with its scale, or whole Phong and Gouraud "
          "views side by side",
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
         {"--vsync", "on|off",
          "viewer: FIFO presentation (on) or MAILBOX/IMMEDIATE (off); on is refused with "
          "--present shm",
          "on (off with --present shm)", set_vsync},
         {"--present", "auto|swapchain|shm",
          "viewer: how frames reach the window; auto = X11 MIT-SHM for a CPU device on a server "
          "without DRI3 with --vsync off (no copy through the X socket), else the swapchain",
          "auto", set_present},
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

/// "none|model-matrix-normals|...": the value name lists the choices for --help and completion.
const char* mistake_choices() {
    static const std::string names = [] {
        std::string text;
        for (const engine::Mistake mistake : engine::kAllMistakes) {
            text += (text.empty() ? "" : "|") + std::string(engine::to_string(mistake));
        }
        return text;
    }();
    return names.c_str();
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
                        P::kObjectColor, &SceneParams::object_color),
             {"--mistake",
              mistake_choices(),
              "draw one classic student mistake on purpose (docs/compare.md shows each)",
              engine::to_string(engine::Mistake::kNone),
              set_mistake,
              {P::kMistake}}}};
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

Result<void> check_present_option(const Options& options) {
    if (options.present == PresentChoice::kShm && options.vsync.value_or(false)) {
        return engine::invalid_input(
            "--vsync: on needs --present swapchain or auto (MIT-SHM does not wait for the "
            "monitor)");
    }
    return {};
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
