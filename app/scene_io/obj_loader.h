// app/scene_io/obj_loader.h — Wavefront OBJ files as engine meshes (tinyobjloader), with strict
// checking.
//
// Every line is checked before tinyobjloader sees the text (app/scene_io/obj_lines.h), because
// tinyobjloader reads a bad number as 0 and skips bad faces silently: here a malformed line, a face
// index out of range, a NaN/infinite coordinate or a control byte is an error naming the file and
// the line.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "app/scene_io/obj_lines.h"
#include "engine/core/error.h"
#include "engine/rendering/renderer.h"
#include "engine/scene/mesh.h"
#include "engine/scene/scene_params.h"

namespace app {

/// The normals an OBJ model was drawn with (capture.json's "engine.obj_normals", --verbose).
struct ObjNormalsUsed {
    enum class Source {
        kFile,             ///< the file's own, at every corner
        kSmoothingGroups,  ///< averaged within each `s` group; `s off` / `s 0` faces flat
        kSmooth,           ///< averaged around welded vertices, hard edges above the angle
        kFlat,             ///< one normal per triangle
    };
    Source source = Source::kSmooth;
    double crease_angle_deg = 180.0;   ///< kSmooth's angle
    int64_t corners = 0;               ///< face corners, 3 per triangle
    int64_t corners_with_normals = 0;  ///< corners the file gave a non-zero normal
};

/// An MTL library's text and the name its messages use (the path it was read from).
struct MtlText {
    std::string name;
    std::string text;
};

/// Reads the MTL library an `mtllib` statement names. load_obj_model reads the file beside the
/// OBJ (mtl_files_beside); tests and the fuzzer hand text in memory.
using MtlSource = std::function<engine::Result<MtlText>(const std::string& mtllib)>;

/// `mtllib` names resolved relative to the folder of the OBJ file at `obj_path`.
MtlSource mtl_files_beside(const std::string& obj_path);

/// A file a model was read from, identified by the bytes read (capture.json's "inputs").
struct ObjFileRead {
    std::string role;    ///< "obj" or "mtl"
    std::string path;    ///< as opened
    uint64_t bytes = 0;  ///< the size read
    std::string sha256;  ///< of the bytes read (app/common/sha256.h), hashed in memory
};

/// The materials an OBJ model was read with (capture.json's "engine.obj_materials", stderr).
struct ObjMaterialsUsed {
    std::vector<std::string> libraries;  ///< the MTL files read, as named in messages
    /// One line each: an MTL file that could not be read (the model still draws: its faces in the
    /// object colour).
    std::vector<std::string> warnings;
    int64_t texture_statements = 0;       ///< map_Kd, bump, ...: counted, not drawn
    std::vector<engine::MeshPart> parts;  ///< the model's parts (filled by make_mesh_loader)
    size_t triangles = 0;                 ///< the model's triangles (filled by make_mesh_loader)
    /// The OBJ file and each MTL library read, in the order read (filled by load_obj_model).
    std::vector<ObjFileRead> files_read;
};

/// The lines stderr gets for `used`: "vkshade: warning: ..." per unreadable library, and one
/// "vkshade: note: ..." when textures were passed over.
std::vector<std::string> material_messages(const ObjMaterialsUsed& used);

/// "file", "smoothing groups", "smooth with angle 60" or "flat", and where the file's normals
/// covered only some corners, " (the file's normals covered 3 of 9 corners)".
std::string describe(const ObjNormalsUsed& used);

/// Loads params.obj_path: polygons triangulated (quads along their shorter diagonal, n-gons by ear
/// clipping), normals per params.normals (for kFile: the file's when every corner has one, else
/// its smoothing groups when it has `s` statements, else smooth: welded vertices with averaged
/// face normals, hard edges above params.crease_angle_deg), turned Z-up to Y-up when params.up
/// is kZ, and unless !params.fit, centred on its bounding box with the largest side scaled to 1
/// (the cube's side). With `mtllib` and `usemtl`, the triangles are grouped by material into
/// Mesh::parts (engine/scene/mesh_parts.h); libraries are read beside the OBJ, and one that cannot
/// be read is a warning on stderr, not an error. Errors are kInvalidInput: "FILE: cannot open
/// ...", "FILE:LINE: ..." (a malformed statement, an index out of range, a NaN or infinite
/// coordinate, a NUL or other control byte; in an MTL file, a bad Kd, Ks or Ns).
engine::Result<engine::Mesh> load_obj_mesh(const engine::MeshParams& params);

/// load_obj_mesh that also tells what the file holds that is not drawn (when `ignored` is given).
/// A name of its own: load_obj_mesh is passed around as a MeshLoader. With `materials_used`, the
/// material warnings go there instead of to stderr.
engine::Result<engine::Mesh> load_obj_model(const engine::MeshParams& params, ObjIgnored* ignored,
                                            ObjNormalsUsed* normals_used = nullptr,
                                            ObjMaterialsUsed* materials_used = nullptr);

/// load_obj_mesh for text already in memory; `name` stands for the file in messages. MTL
/// libraries come from `mtl` (none without one: `mtllib` then names nothing and every face is in
/// the scene's colour).
engine::Result<engine::Mesh> parse_obj_mesh(std::string_view text, const std::string& name,
                                            const engine::MeshParams& params,
                                            ObjIgnored* ignored = nullptr,
                                            ObjNormalsUsed* normals_used = nullptr,
                                            ObjMaterialsUsed* materials_used = nullptr,
                                            const MtlSource& mtl = {});

/// The OBJ file at `path` as capture.json's "inputs" names it (its size and SHA-256), read
/// within the loader's size limit but not parsed; errors as load_obj_mesh's "cannot open".
engine::Result<ObjFileRead> read_obj_identity(const std::string& path);

/// The renderer's MeshLoader for a scene. When `mesh` is an OBJ it is loaded now, so a bad file
/// is refused before a capture writes anything, and handed to the renderer on its first request;
/// later requests (a changed mesh) load from disk. With `verbose`, the statements the file holds
/// that are not drawn are counted there in one line (describe_ignored), and the normals used are
/// said in another ("vkshade: m.obj: normals: smooth with angle 60"); `normals_used` receives them.
/// The material warnings and the texture note go to stderr (material_messages);
/// `materials_used` receives the libraries, the warnings and the model's parts.
engine::Result<engine::MeshLoader> make_mesh_loader(const engine::MeshParams& mesh,
                                                    std::FILE* verbose = nullptr,
                                                    ObjNormalsUsed* normals_used = nullptr,
                                                    ObjMaterialsUsed* materials_used = nullptr);

}  // namespace app
