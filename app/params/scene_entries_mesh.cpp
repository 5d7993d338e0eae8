// app/params/scene_entries_mesh.cpp — the scene parameter table's entries of the output image and
// the mesh (app/params/scene_param_entries.h). The ranges in the help texts are the engine's
// constants (engine/scene/scene_params.h limits::), which engine::validate checks.
#include <string>

#include "app/params/scene_param_entries.h"

namespace app::entries {
namespace {

using P = engine::Param;
using W = PanelControl::Widget;
using engine::Camera;
using engine::Light;
using engine::Material;
using engine::MeshParams;
using engine::MtlUse;
using engine::Transform;
using S = engine::SceneParams;
namespace L = engine::limits;

/// A bound as the engine's messages write it ("1e6").
std::string num(double value) {
    return engine::format_number(value);
}

}  // namespace

std::vector<SceneParam> output_params() {
    return {
        // --size WxH sets both (app/cli/flag_table.cpp).
        {.param = P::kWidth,
         .field = field<&S::width>(),
         .group = "Output",
         .flag = "--size",
         .value_name = "WxH",
         .help = "image size in pixels",
         .custom_flag = true,
         .key = "width"},
        {.param = P::kHeight, .field = field<&S::height>(), .key = "height"},
        {.param = P::kClearColor,
         .field = field<&S::clear_color>(),
         .group = "Output",
         .flag = "--clear-color",
         .value_name = "R,G,B",
         .help = "background colour, each 0.." + num(L::kMaxColor),
         .key = "clear_color"},
        {.param = P::kFps,
         .field = field<&S::fps>(),
         .group = "Output",
         .flag = "--fps",
         .value_name = "F",
         .help = "capture time step: frame k is at t = k / F; F >= " + num(L::kMinFps),
         .key = "fps"},
        {.param = P::kSrgb,
         .field = field<&S::srgb>(),
         .group = "Output",
         .flag = "--srgb",
         .help = "gamma-correct output instead of linear values in UNORM",
         .key = "srgb",
         .panel = {W::kCheckbox, "sRGB output", "srgb"}},
    };
}

std::vector<SceneParam> mesh_params() {
    constexpr auto m = &S::mesh;
    return {
        {.param = P::kShading,
         .field = choice<&S::shading>("shading"),
         .group = "Mesh",
         .flag = "--shading",
         .help = "lighting per fragment (phong) or per vertex (gouraud)",
         .key = "shading"},
        // --mesh also takes FILE.obj, which sets the OBJ path (app/cli/flag_table.cpp).
        {.param = P::kMeshKind,
         .field = choice<m, &MeshParams::kind>("mesh"),
         .group = "Mesh",
         .flag = "--mesh",
         .value_name = "cube|sphere|torus|plane|teapot|FILE.obj",
         .help = "the lit object",
         .custom_flag = true,
         .key = "mesh.kind"},
        // Read relative to the scene file's folder, written absolute
        // (app/scene_io/scene_schema.cpp).
        {.param = P::kObjPath, .field = std::monostate{}, .key = "mesh.obj_path"},
        {.param = P::kSphereRings,
         .field = field<m, &MeshParams::sphere_rings>(),
         .group = "Mesh",
         .flag = "--sphere-rings",
         .value_name = "N",
         .help = "sphere latitude bands, 2..4096",
         .key = "mesh.sphere_rings",
         .panel = {W::kSlider, "rings", "", 2, 128}},
        {.param = P::kSphereSegments,
         .field = field<m, &MeshParams::sphere_segments>(),
         .group = "Mesh",
         .flag = "--sphere-segments",
         .value_name = "N",
         .help = "sphere longitude slices, 3..4096",
         .key = "mesh.sphere_segments",
         .panel = {W::kSlider, "segments", "", 3, 256}},
        {.param = P::kTorusRings,
         .field = field<m, &MeshParams::torus_rings>(),
         .group = "Mesh",
         .flag = "--torus-rings",
         .value_name = "N",
         .help = "torus slices around its axis, 3..4096",
         .key = "mesh.torus_rings",
         .panel = {W::kSlider, "rings", "", 3, 256}},
        {.param = P::kTorusSegments,
         .field = field<m, &MeshParams::torus_segments>(),
         .group = "Mesh",
         .flag = "--torus-segments",
         .value_name = "N",
         .help = "torus slices around the tube, 3..4096",
         .key = "mesh.torus_segments",
         .panel = {W::kSlider, "segments", "", 3, 128}},
        // --torus-radii MAJOR,MINOR sets both (app/cli/flag_table.cpp).
        {.param = P::kTorusMajor,
         .field = field<m, &MeshParams::torus_major>(),
         .group = "Mesh",
         .flag = "--torus-radii",
         .value_name = "MAJOR,MINOR",
         .help = "torus centre-to-tube distance and tube radius, each in (0, " +
                 num(L::kMaxTorusRadius) + "]",
         .custom_flag = true,
         .key = "mesh.torus_major"},
        {.param = P::kTorusMinor,
         .field = field<m, &MeshParams::torus_minor>(),
         .key = "mesh.torus_minor"},
        {.param = P::kTeapotSegments,
         .field = field<m, &MeshParams::teapot_segments>(),
         .group = "Mesh",
         .flag = "--teapot-segments",
         .value_name = "N",
         .help = "quads per side of each teapot patch, 1.." + std::to_string(L::kMaxTeapotSegments),
         .key = "mesh.teapot_segments",
         .panel = {W::kSlider, "segments", "", 1, 64}},
        {.param = P::kNormals,
         .field = choice<m, &MeshParams::normals>("normals"),
         .group = "Mesh",
         .flag = "--normals",
         .help = "OBJ normals: file = the file's normals when every corner has one, else its "
                 "smoothing groups (s) when it has any, else smooth; smooth; flat",
         .key = "mesh.normals"},
        {.param = P::kCreaseAngle,
         .field = field<m, &MeshParams::crease_angle_deg>(),
         .group = "Mesh",
         .flag = "--crease-angle",
         .value_name = "DEG",
         .help = "OBJ smooth normals: faces meeting above this angle keep a hard edge; 180 "
                 "smooths all (the plain average)",
         .key = "mesh.crease_angle_deg",
         .panel = {W::kSlider, "crease angle", "obj_crease", 0.0, 180.0, "%.1f deg"}},
        {.param = P::kUpAxis,
         .field = choice<m, &MeshParams::up>("up axis"),
         .group = "Mesh",
         .flag = "--up",
         .help = "OBJ: the model's up axis; z turns a Z-up model so +Z is up on screen (before "
                 "the fit)",
         .key = "mesh.up"},
        {.param = P::kMaterials,
         .field = choice<&S::mtl, &MtlUse::mode>("materials"),
         .group = "Mesh",
         .flag = "--materials",
         .help = "OBJ: file = each usemtl group in its MTL colour (Kd; Ks, Ns where given) unless "
                 "an explicit object colour, specular or shininess flag replaces it (the flag "
                 "wins); none = the whole model in the object colour",
         .key = "mtl.materials"},
        {.param = P::kTwoSided,
         .field = field<&S::two_sided>(),
         .group = "Mesh",
         .flag = "--two-sided",
         .help = "draw back faces too, lit with the flipped normal (default: back faces culled)",
         .key = "two_sided",
         .panel = {W::kCheckbox, "two-sided lighting", "two_sided"}},
        {.param = P::kFit,
         .field = field<m, &MeshParams::fit>(),
         .group = "Mesh",
         .flag = "--no-fit",
         .help = "keep an OBJ model's own position and size (default: centred, largest side 1)",
         .switch_clears = true,
         .key = "mesh.fit"},
    };
}

}  // namespace app::entries
