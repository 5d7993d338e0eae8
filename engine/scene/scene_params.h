// engine/scene/scene_params.h — SceneParams, the one plain value that describes a frame.
//
// Defaults are the seed's scene (DESIGN.md). The flags, the scene file and the GUI all edit this
// value; the engine renders whatever it holds, so the viewer, `--frames` and the tests agree.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

#include "engine/core/error.h"
#include "engine/scene/mistake.h"
#include "engine/scene/terms.h"

namespace engine {

/// The shading frequency: where the reflection model is evaluated. kPhong: per fragment with the
/// interpolated normal; kGouraud: per vertex, colours interpolated; kFlat: once per triangle, at
/// its first (provoking) vertex with that vertex's normal, one colour over the whole triangle.
enum class Shading { kPhong, kGouraud, kFlat };

/// The reflection model (`--lighting`): how much light a point reflects toward the eye.
enum class LightingModel {
    kPhong,       ///< specular ks · max(v·r, 0)^n, r = reflect(−l, n)
    kBlinnPhong,  ///< specular ks · max(n·h, 0)^n, h = normalize(l + v)
};

/// What colours the highlight (`--specular-tint`).
enum class SpecularTint {
    kObject,  ///< the seed's: the specular term times the object colour, as the others are
    kLight,   ///< the specular term in the light's colour alone (a white light, a white highlight)
};
enum class MeshKind { kCube, kSphere, kTorus, kPlane, kObj, kTeapot };

/// Where an OBJ model's vertex normals come from (`--normals`).
enum class NormalsMode {
    /// The file's normals when every face corner has one; else its smoothing groups (`s`) when it
    /// has any; else smooth with the crease angle (the default).
    kFile,
    kSmooth,  ///< averaged face normals around each welded vertex, up to the crease angle
    kFlat,    ///< one normal per triangle
};

/// Which model axis points up in an OBJ file (`--up`): Z-up models are turned so +Z becomes +Y.
enum class UpAxis { kY, kZ };

/// Whether an OBJ model's MTL materials are drawn (`--materials`).
enum class MaterialsMode {
    kFile,  ///< each `usemtl` group in its material's Kd, Ks and Ns where the material gives them
    kNone,  ///< the whole model in the scene's object colour and material
};

/// How an OBJ model's materials are drawn (scene keys "mtl.*"; engine/scene/mesh_parts.h).
struct MtlUse {
    MaterialsMode mode = MaterialsMode::kFile;
    /// The scene's value replaces that value of every material: an explicit --object-color,
    /// --specular or --shininess sets these (a flag the user typed wins over the file); a scene
    /// file says so with the keys themselves, as `--save-scene` writes them.
    bool scene_color = false;
    bool scene_specular = false;
    bool scene_shininess = false;

    bool operator==(const MtlUse&) const = default;
};

/// Light and surface strengths of the lighting model (DESIGN.md).
struct Material {
    double ambient = 0.1;     ///< ka, >= 0
    double diffuse = 1.0;     ///< kd, >= 0
    double specular = 0.5;    ///< ks, >= 0
    double shininess = 32.0;  ///< >= 0; 0 is a flat lobe

    bool operator==(const Material&) const = default;
};

struct MeshParams {
    MeshKind kind = MeshKind::kCube;
    std::string obj_path;       ///< used when kind == kObj
    int sphere_rings = 32;      ///< latitude bands, >= 2
    int sphere_segments = 64;   ///< longitude slices, >= 3
    int torus_rings = 48;       ///< slices around the main axis, >= 3
    int torus_segments = 24;    ///< slices around the tube, >= 3
    double torus_major = 0.35;  ///< distance from the centre to the tube's centre
    double torus_minor = 0.15;  ///< tube radius
    int teapot_segments = 8;    ///< quads per side of each of the teapot's 32 Bézier patches, >= 1
    NormalsMode normals = NormalsMode::kFile;  ///< OBJ normals (`--normals`)
    /// OBJ smooth normals: faces meeting at more than this angle keep a hard edge; 180 smooths all
    /// (the pure average the procedural meshes use).
    double crease_angle_deg = 60.0;
    UpAxis up = UpAxis::kY;  ///< OBJ: the model's up axis, turned to +Y before the fit (`--up`)
    bool fit = true;         ///< OBJ: centre the model and scale its largest side to 1 (`--no-fit`)

    bool operator==(const MeshParams&) const = default;
};

/// The object's transform: model = T · R · S (as glm::translate/rotate/scale compose).
struct Transform {
    glm::dvec3 translate{0.0, 0.0, 0.0};
    double rotate_deg = 0.0;
    glm::dvec3 rotate_axis{0.0, 1.0, 0.0};
    glm::dvec3 scale{1.0, 1.0, 1.0};

    bool operator==(const Transform&) const = default;
};

struct Light {
    glm::dvec3 position{1.2, 1.0, 2.0};
    glm::dvec3 color{1.0, 1.0, 1.0};
    bool moving = false;     ///< the seed's bonus: x = 1 + 2 sin t, y = 1, z = 2 sin(t/2)
    double speed = 1.0;      ///< multiplies t in the motion formula
    bool draw_lamp = true;   ///< the unlit lamp cube at the light position
    double lamp_size = 0.2;  ///< side of the lamp cube

    bool operator==(const Light&) const = default;
};

struct Camera {
    glm::dvec3 eye{0.0, 0.0, 3.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fov_deg = 45.0;  ///< vertical field of view, in (0, 180)
    double near_plane = 0.1;
    double far_plane = 100.0;

    bool operator==(const Camera&) const = default;
};

/// Image sides beyond this are refused by validate(); the device's own limit is checked by the
/// engine when it creates a target.
inline constexpr uint32_t kMaxImageSide = 16384;

/// Which normals the normals overlay draws (`--show-normals`): none, one line per vertex along its
/// normal, or one per triangle from its centroid along the face normal.
enum class NormalsOverlay { kNone, kVertex, kFace };

/// Lines drawn over the shaded object (docs/overlays.md); none by default, and then nothing of
/// them is created (engine/rendering/overlay_renderer.h).
struct Overlays {
    bool wireframe = false;  ///< every triangle edge (`--wireframe`)
    NormalsOverlay normals = NormalsOverlay::kNone;

    bool any() const { return wireframe || normals != NormalsOverlay::kNone; }
    bool operator==(const Overlays&) const = default;
};

struct SceneParams {
    Shading shading = Shading::kPhong;
    LightingModel lighting = LightingModel::kPhong;
    SpecularTint specular_tint = SpecularTint::kObject;
    MeshParams mesh;
    Transform transform;
    Material material;
    /// The lighting terms drawn (`--terms`); default all three.
    Terms terms;
    glm::dvec3 object_color{1.0, 0.5, 0.31};
    Light light;
    Camera camera;
    glm::dvec3 clear_color{0.1, 0.1, 0.1};
    uint32_t width = 800;
    uint32_t height = 600;
    bool srgb = false;  ///< gamma-correct output instead of writing linear values to UNORM
    /// Back faces drawn too, lit with the flipped normal (`--two-sided`); default: culled.
    bool two_sided = false;
    MtlUse mtl;         ///< an OBJ model's MTL materials (`--materials`)
    double fps = 60.0;  ///< capture time step: t = frame / fps
    /// One classic student mistake drawn on purpose (`--mistake`), or none.
    Mistake mistake = Mistake::kNone;
    Overlays overlays;  ///< wireframe and normals lines over the object

    /// Equal values render equal frames (the renderer validates a value once, not every frame).
    bool operator==(const SceneParams&) const = default;
};

/// The accepted ranges of validate(). A value passes them only if everything computed from it for
/// the GPU stays finite in float, alone and with every other parameter at its own extreme: the
/// shader multiplies a strength by two colours (3 · 1e6 · 1e6 · 1e6 = 3e18), squares
/// camera-relative positions in length() (|scale · coordinate| + 2 · coordinate <= 2e18, squared
/// 4e36), and projects them with up to 1 / tan(fov / 2) · aspect = 2e10 (clip 4e28); FLT_MAX is
/// 3.4e38. tests/gpu/test_float_extremes.cpp checks it.
/// What is not bounded is carried safely instead: any finite shininess (clamped to FLT_MAX, which
/// has the same lobe), any rotation axis and camera up (only their direction is used), and the
/// normal matrix (scale-free, rescaled before the cast).
namespace limits {
inline constexpr double kMaxStrength = 1e6;  ///< ambient, diffuse, specular
inline constexpr double kMaxColor = 1e6;     ///< each colour component (light, object, clear)
inline constexpr double kMaxCoordinate =
    1e9;                                  ///< |positions|, near, far, lamp size, mesh coordinates
inline constexpr double kMaxScale = 1e9;  ///< |each scale component|
inline constexpr double kMaxTorusRadius = 1e6;  ///< each torus radius
inline constexpr double kMinFovDeg = 1e-4;      ///< the field of view, below 180
inline constexpr double kMaxLightSpeed = 1e9;   ///< |light speed|
inline constexpr double kMinFps = 1e-3;         ///< so t = frame / fps stays finite
inline constexpr uint32_t kMaxImageSide = 16384;
/// Generated meshes above this per-axis count would need more than 2^24 vertices for no gain.
inline constexpr int kMaxTessellation = 4096;
/// 32 patches · n² quads · 2 = 2^26 triangles at 1024, the OBJ loader's cap too; 4096 asked for
/// 2^30 triangles (25 GB), which ended in std::bad_alloc.
inline constexpr int kMaxTeapotSegments = 1024;
}  // namespace limits

/// Checks every value before it can reach the GPU: NaN, infinities, values outside limits::,
/// zero sizes, bad tessellation, degenerate camera. The error carries the Param, the rule with its
/// bounds and the bound crossed (Error::limit); its message uses the engine's names
/// ("shininess: must be a finite number >= 0, got nan").
Result<void> validate(const SceneParams& params);

/// A number for a message, shortest round-trip form with the exponent as people write it ("0.1",
/// "1e6", "1e-300").
std::string format_number(double value);

/// The light position at capture time t (seconds); the fixed position when the light is not moving.
glm::dvec3 light_position_at(const Light& light, double t);

const char* to_string(Shading shading);
const char* to_string(LightingModel model);
const char* to_string(SpecularTint tint);
const char* to_string(MeshKind kind);
const char* to_string(NormalsMode mode);
const char* to_string(UpAxis up);
const char* to_string(MaterialsMode mode);

}  // namespace engine
