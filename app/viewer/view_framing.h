// app/viewer/view_framing.h — where the viewer's camera goes for a mesh: the first view of each
// built-in mesh, and "frame the model" (the camera fits the model's bounds).
//
// Plain functions of engine values (no ImGui, no Vulkan), so the unit tests check them directly.
#pragma once

#include "engine/rendering/renderer.h"
#include "engine/scene/scene_params.h"

namespace viewer {

/// How far above the start camera the torus and the plane are first seen from: both lie in the
/// XZ plane, so the seed's eye on the Z axis sees them edge-on.
inline constexpr double kFlatMeshPitchDeg = 35.0;

/// The camera a mesh chosen from the panel's list is first seen with: `start` (the command
/// line's camera) for the cube, sphere, teapot and OBJ models; for the torus and the plane,
/// `start` turned kFlatMeshPitchDeg up about its target (same distance, same target).
engine::Camera first_view(engine::MeshKind kind, const engine::Camera& start);

/// `camera` moved along its view direction so that the world box of `bounds` under `transform`
/// fills the view (its bounding sphere touches the narrower of the vertical and the horizontal
/// field of view, for a view `aspect` = width / height), looking at the box's centre. The far
/// plane grows when the model would reach past it.
engine::Camera frame_bounds(const engine::Camera& camera, const engine::MeshBounds& bounds,
                            const engine::Transform& transform, double aspect);

}  // namespace viewer
