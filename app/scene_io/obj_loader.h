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
#include <string>
#include <string_view>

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

/// "file", "smoothing groups", "smooth with angle 60" or "flat", and where the file's normals
/// covered only some corners, " (the file's normals covered 3 of 9 corners)".
std::string describe(const ObjNormalsUsed& used);

/// Loads params.obj_path: polygons triangulated (quads along their shorter diagonal, n-gons by ear
/// clipping), normals per params.normals (for kFile: the file's when every corner has one, else
/// its smoothing groups when it has `s` statements, else smooth: welded vertices with averaged
/// face normals, hard edges above params.crease_angle_deg), turned Z-up to Y-up when params.up
/// is kZ, and unless !params.fit, centred on its bounding box with the largest side scaled to 1
/// (the cube's side). Errors are kInvalidInput: "FILE: cannot open ...", "FILE:LINE: ..." (a
/// malformed statement, an index out of range, a NaN or infinite coordinate, a NUL or other control
/// byte).
engine::Result<engine::Mesh> load_obj_mesh(const engine::MeshParams& params);

/// load_obj_mesh that also tells what the file holds that is not drawn (when `ignored` is given).
/// A name of its own: load_obj_mesh is passed around as a MeshLoader.
engine::Result<engine::Mesh> load_obj_model(const engine::MeshParams& params, ObjIgnored* ignored,
                                            ObjNormalsUsed* normals_used = nullptr);

/// load_obj_mesh for text already in memory; `name` stands for the file in messages.
engine::Result<engine::Mesh> parse_obj_mesh(std::string_view text, const std::string& name,
                                            const engine::MeshParams& params,
                                            ObjIgnored* ignored = nullptr,
                                            ObjNormalsUsed* normals_used = nullptr);

/// The renderer's MeshLoader for a scene. When `mesh` is an OBJ it is loaded now, so a bad file
/// is refused before a capture writes anything, and handed to the renderer on its first request;
/// later requests (a changed mesh) load from disk. With `verbose`, the statements the file holds
/// that are not drawn are counted there in one line (describe_ignored), and the normals used are
/// said in another ("vkshade: m.obj: normals: smooth with angle 60"); `normals_used` receives them.
engine::Result<engine::MeshLoader> make_mesh_loader(const engine::MeshParams& mesh,
                                                    std::FILE* verbose = nullptr,
                                                    ObjNormalsUsed* normals_used = nullptr);

}  // namespace app
