// engine/rendering/shortcuts.cpp — the throughput shortcuts' decisions.
#include "engine/rendering/shortcuts.h"

#include <algorithm>
#include <cstring>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace engine {

bool single_coverage(const FrameDesc& frame) {
    // A convex polyhedron seen from outside shows each pixel one front face (the rasteriser's
    // fill rule splits shared edges); from inside, none. Clipping keeps it convex. Affine maps
    // keep it convex too, but float rounding of a badly scaled or distant one could dent it.
    if (frame.two_sided || !frame.convex) {
        return false;
    }
    const auto object =
        std::ranges::find_if(frame.draws, [](const FrameDraw& d) { return !d.lamp; });
    if (object == frame.draws.end()) {
        return false;
    }
    // Every object draw has the same model (describe_frame); its axes' lengths are |scale|.
    const glm::dmat3 axes(object->model);
    const glm::dvec3 s(glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2]));
    const double smallest = std::min({s.x, s.y, s.z});
    const double largest = std::max({s.x, s.y, s.z});
    if (!(smallest > 0.0) || largest > 1e3 * smallest) {
        return false;
    }
    return glm::length(frame.eye - glm::dvec3(object->model[3])) <= 1e3 * largest;
}

bool flat_inputs(const Shortcuts& shortcuts, Program program, size_t triangles) {
    return program == Program::kPhong && triangles <= shortcuts.flat_inputs_max_triangles;
}

bool depth_free(const Shortcuts& shortcuts, const FrameDesc& frame, bool lamp_in_view) {
    // The lamp and the object can overlap, and the overlays are depth tested against the object.
    return shortcuts.depth_free && !lamp_in_view && !frame.overlays.any() && single_coverage(frame);
}

bool may_be_kept(const RecordedPass& pass) {
    return !pass.depth && pass.object_pipeline != VK_NULL_HANDLE &&
           pass.lamp_pipeline == VK_NULL_HANDLE;
}

std::optional<CoveredFrame> covered_frame(const RecordedPass& pass, uint64_t params_version) {
    if (!may_be_kept(pass)) {
        return std::nullopt;
    }
    return CoveredFrame{pass, params_version};
}

bool same_coverage(const RecordedPass& a, const RecordedPass& b) {
    return a.framebuffer == b.framebuffer && a.x == b.x && a.y == b.y && a.width == b.width &&
           a.height == b.height && a.clear == b.clear && a.object_vertices == b.object_vertices &&
           a.object_indices == b.object_indices && a.object_index_count == b.object_index_count &&
           a.object_index_type == b.object_index_type &&
           a.object_draw_count == b.object_draw_count &&
           a.object_draws_version == b.object_draws_version &&
           std::memcmp(&a.object.model, &b.object.model, sizeof(a.object.model)) == 0;
}

bool keeps_colour(const Shortcuts& shortcuts, const RecordedPass& pass, uint64_t params_version,
                  const std::optional<CoveredFrame>& previous) {
    return shortcuts.keep_colour && may_be_kept(pass) && previous.has_value() &&
           previous->params_version == params_version && same_coverage(previous->pass, pass);
}

bool resubmits(const Shortcuts& shortcuts, const std::optional<RecordedPass>& recorded,
               const RecordedPass& pass) {
    return shortcuts.resubmit && recorded.has_value() && *recorded == pass;
}

}  // namespace engine
