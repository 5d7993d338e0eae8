// app/scene_io/mtl_reader.cpp — MTL libraries for the OBJ loader: read beside the model, checked,
// and the warnings and notes a load prints.
#include "app/scene_io/mtl_reader.h"

#include <filesystem>
#include <utility>

#include "app/common/sha256.h"
#include "app/scene_io/input_file.h"

namespace app {

namespace {

// MTL files hold a few lines per material: 64 MiB is far beyond any real library.
constexpr size_t kMaxMtlBytes = size_t{1} << 26;

}  // namespace

bool MtlReader::operator()(const std::string& mtllib, std::vector<tinyobj::material_t>* materials,
                           std::map<std::string, int>* names, std::string* /*warn*/,
                           std::string* /*err*/) {
    if (error_) {
        return false;  // the first bad library stops the load; later ones are not read
    }
    auto text = source_(mtllib);
    if (!text) {
        // Not an error: the model is still drawn, in the object colour (one warning line).
        used_.warnings.push_back(text.error().message +
                                 "; the faces that use its materials are drawn in the "
                                 "object colour");
        return false;
    }
    auto library = parse_mtl(text->text, text->name);
    if (!library) {
        error_ = library.error();
        return false;
    }
    used_.libraries.push_back(text->name);
    used_.files_read.push_back(
        ObjFileRead{"mtl", text->name, text->text.size(), sha256_hex(text->text)});
    used_.texture_statements += library->texture_statements;
    for (const MtlMaterial& m : library->materials) {
        if (names->contains(m.name)) {
            continue;  // defined by an earlier library: the first definition is drawn
        }
        (*names)[m.name] = static_cast<int>(materials_.size());
        materials_.push_back(engine::PartMaterial{m.name, m.diffuse, m.specular, m.shininess});
        materials->emplace_back();  // tinyobjloader's list only keeps the indices aligned
    }
    return true;
}

MtlSource mtl_files_beside(const std::string& obj_path) {
    const std::filesystem::path folder = std::filesystem::path(obj_path).parent_path();
    return [folder](const std::string& mtllib) -> engine::Result<MtlText> {
        // An absolute name stays absolute: operator/ replaces the folder with it.
        const std::filesystem::path path = folder / mtllib;
        auto text = read_input_file(path, kMaxMtlBytes, "MTL file");
        if (!text) {
            return std::unexpected(text.error());
        }
        return MtlText{path.string(), std::move(*text)};
    };
}

std::vector<std::string> material_messages(const ObjMaterialsUsed& used) {
    std::vector<std::string> lines;
    for (const std::string& warning : used.warnings) {
        lines.push_back("vkshade: warning: " + warning);
    }
    if (used.texture_statements > 0) {
        lines.push_back("vkshade: note: " + std::to_string(used.texture_statements) +
                        " texture statement(s) (map_Kd, bump, ...) in the MTL files are not "
                        "drawn: vkshade draws the materials' colours (Kd, Ks, Ns)");
    }
    return lines;
}

}  // namespace app
