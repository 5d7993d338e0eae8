// engine/scene/mesh_parts.cpp — material parts of a mesh (engine/scene/mesh_parts.h).
#include "engine/scene/mesh_parts.h"

#include <algorithm>
#include <cassert>
#include <numeric>
#include <unordered_map>

namespace engine {

Surface surface_for(const SceneParams& params, const PartMaterial* material) {
    Surface s{params.object_color, params.material};
    if (material == nullptr || params.mtl.mode == MaterialsMode::kNone) {
        return s;
    }
    if (material->color && !params.mtl.scene_color) {
        s.color = *material->color;
    }
    if (material->specular && !params.mtl.scene_specular) {
        s.material.specular = *material->specular;
    }
    if (material->shininess && !params.mtl.scene_shininess) {
        s.material.shininess = *material->shininess;
    }
    return s;
}

std::vector<DrawnPart> drawn_parts(const SceneParams& params, const Mesh& mesh) {
    return drawn_parts(params, mesh.parts, mesh.triangle_count());
}

std::vector<DrawnPart> drawn_parts(const SceneParams& params, const std::vector<MeshPart>& parts,
                                   size_t triangle_count) {
    const auto triangles = static_cast<uint32_t>(triangle_count);
    if (parts.size() <= 1 || params.mtl.mode == MaterialsMode::kNone) {
        const bool named =
            parts.size() == 1 && parts[0].has_material && params.mtl.mode == MaterialsMode::kFile;
        const PartMaterial* only = named ? &parts[0].material : nullptr;
        return {
            DrawnPart{named ? only->name : std::string(), 0, triangles, surface_for(params, only)}};
    }
    std::vector<DrawnPart> drawn;
    drawn.reserve(parts.size());
    for (const MeshPart& part : parts) {
        const PartMaterial* material = part.has_material ? &part.material : nullptr;
        drawn.push_back(DrawnPart{material != nullptr ? material->name : std::string(),
                                  part.first_triangle, part.triangle_count,
                                  surface_for(params, material)});
    }
    return drawn;
}

void group_triangles_by_material(Mesh& mesh, std::span<const int32_t> material_of,
                                 const std::vector<PartMaterial>& materials) {
    const size_t triangles = mesh.triangle_count();
    assert(material_of.size() == triangles && "one material per triangle");
    const auto count = static_cast<int32_t>(materials.size());
    // -1 (no material) sorts first.
    const auto key = [&](size_t tri) {
        const int32_t m = material_of[tri];
        return m >= 0 && m < count ? m : -1;
    };
    std::vector<uint32_t> order(triangles);
    std::iota(order.begin(), order.end(), 0u);
    std::ranges::stable_sort(order, [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
    mesh.parts.clear();
    for (size_t i = 0; i < triangles; ++i) {
        const int32_t m = key(order[i]);
        if (i == 0 || m != key(order[i - 1])) {
            MeshPart part;
            part.first_triangle = static_cast<uint32_t>(i);
            part.has_material = m >= 0;
            if (m >= 0) {
                part.material = materials[size_t(m)];
            }
            mesh.parts.push_back(std::move(part));
        }
        ++mesh.parts.back().triangle_count;
    }
    if (mesh.parts.size() <= 1) {
        return;  // one part: the triangles keep their order, the mesh draws as it did without
    }
    std::vector<uint32_t> indices(mesh.indices.size());
    std::vector<uint32_t> patches(triangles);
    // (part, old patch) -> new patch id: a patch that spans two materials becomes two.
    std::unordered_map<uint64_t, uint32_t> patch_of;
    size_t part = 0;
    for (size_t i = 0; i < triangles; ++i) {
        while (i >= size_t(mesh.parts[part].first_triangle) + mesh.parts[part].triangle_count) {
            ++part;
        }
        const uint32_t tri = order[i];
        std::copy_n(mesh.indices.begin() + 3 * std::ptrdiff_t(tri), 3,
                    indices.begin() + 3 * std::ptrdiff_t(i));
        const uint64_t pair = (uint64_t(part) << 32) | mesh.patch_ids[tri];
        const auto [it, inserted] =
            patch_of.try_emplace(pair, static_cast<uint32_t>(patch_of.size()));
        patches[i] = it->second;
    }
    mesh.indices = std::move(indices);
    mesh.patch_ids = std::move(patches);
}

}  // namespace engine
