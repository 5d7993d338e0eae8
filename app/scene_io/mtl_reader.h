// app/scene_io/mtl_reader.h — the OBJ loader's MTL side: tinyobjloader's hook for `mtllib`
// statements, which reads each library through an MtlSource and checks it with parse_mtl.
#pragma once

#include <tiny_obj_loader.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/scene_io/mtl_file.h"
#include "app/scene_io/obj_loader.h"
#include "engine/core/error.h"
#include "engine/scene/mesh_parts.h"

namespace app {

/// tinyobjloader's hook for `mtllib`: reads the library through an MtlSource and checks it with
/// parse_mtl (tinyobjloader's own MTL reader reads a bad number as 0). tinyobjloader assigns each
/// face the index of its `usemtl` name in `matMap` (-1 before any usemtl or for an unknown name);
/// the materials themselves are kept here, in the same order.
class MtlReader : public tinyobj::MaterialReader {
  public:
    MtlReader(const MtlSource& source, ObjMaterialsUsed& used) : source_(source), used_(used) {}

    bool operator()(const std::string& mtllib, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn,
                    std::string* err) override;

    const std::optional<engine::Error>& error() const { return error_; }
    const std::vector<engine::PartMaterial>& materials() const { return materials_; }

  private:
    const MtlSource& source_;
    ObjMaterialsUsed& used_;
    std::vector<engine::PartMaterial> materials_;
    std::optional<engine::Error> error_;
};

}  // namespace app
