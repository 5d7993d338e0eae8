// app/capture/input_identity.h — a capture's mesh and material files identified by content:
// capture.json's "inputs", and how a capture, --resume and merge compare them.
//
// Each file the scene reads (the OBJ, each MTL library it names) is recorded with the SHA-256 of
// the bytes the loader read, its size and its path relative to the scene file's folder or the
// capture folder where it lies under one (else absolute). Records with "inputs" are compared by
// the files' roles and contents in the order they were read, never by their paths: one OBJ staged
// at two scratch paths is the same capture, a different OBJ at the same path is not.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/options.h"
#include "app/scene_io/obj_loader.h"

namespace app {

/// capture.json's "inputs" for the files `read` (in the order read), paths made relative for
/// `options` (its --scene file's folder, else its --out folder, where the file lies under it).
nlohmann::json inputs_json(const std::vector<ObjFileRead>& read, const Options& options);

/// The scene `record` (a capture.json or a shard record) was rendered from, as captures are
/// compared: without mesh.obj_path when the record identifies its files by content.
nlohmann::json identity_scene(const nlohmann::json& record);

/// "" when the inputs `ours` and `theirs` (two records' "inputs") are the same files by content;
/// else one phrase naming the first file that differs: "the OBJ file meshes/bunny.obj has other
/// content (sha256 3f2a9c01e4b7…, not 77d0b2c3aa41…)" (ours first), "1 MTL file, not 2".
std::string inputs_difference(const nlohmann::json& ours, const nlohmann::json& theirs);

}  // namespace app
