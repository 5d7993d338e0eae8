// app/viewer/orbit_camera.h — the viewer's camera: orbit around a target, zoom, pan, reset.
//
// The camera is held as target + distance + yaw + pitch, so dragging can never roll or flip it.
// It starts from the scene's engine::Camera and writes eye and target back into SceneParams, so
// the default camera (eye 0,0,3 looking at the origin) round-trips exactly and an untouched
// viewer draws the same image as `--frames`.
#pragma once

#include <glm/vec3.hpp>

#include "engine/scene/scene_params.h"

namespace viewer {

class OrbitCamera {
  public:
    explicit OrbitCamera(const engine::Camera& start);

    /// Rotates by a mouse drag of (dx, dy) pixels: 0.3° per pixel, pitch clamped to ±89°.
    void orbit(double dx, double dy);
    /// Moves towards the target for positive wheel steps (×0.9 per step).
    void zoom(double steps);
    /// Moves target and eye together so the point under the cursor follows a drag of (dx, dy)
    /// pixels in a viewport `viewport_height` pixels tall.
    void pan(double dx, double dy, double viewport_height, double fov_deg);
    /// Back to the camera it started from.
    void reset() { *this = OrbitCamera(start_); }
    /// Makes `camera` the new start (reset to defaults).
    void restart(const engine::Camera& camera) { *this = OrbitCamera(camera); }
    /// Moves to `camera`'s eye and target (typed into the panel); reset() still returns to the
    /// start.
    void move_to(const engine::Camera& camera) {
        const engine::Camera start = start_;
        *this = OrbitCamera(camera);
        start_ = start;
    }

    /// `camera` with this orbit's eye and target.
    engine::Camera apply(engine::Camera camera) const;

  private:
    glm::dvec3 forward() const;  // from the eye towards the target, unit length

    engine::Camera start_;
    glm::dvec3 target_;
    double distance_ = 1.0;
    double yaw_ = 0.0;    // radians about +Y; 0 looks down −Z
    double pitch_ = 0.0;  // radians; positive looks down from above
};

}  // namespace viewer
