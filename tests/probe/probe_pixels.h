// tests/probe/probe_pixels.h — the scenes the probe tests look at and the pixels they pick: on the
// object, away from the 1-pixel band at silhouettes and edges where two correct rasterisers may
// disagree on coverage (the reference's mask), spread over its patches.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/reference/reference_renderer.h"

namespace vkshade_test {

/// A scene of the probe tests: a name and its flags (without --shading).
struct ProbeScene {
    std::string name;
    std::vector<std::string> flags;
};

/// Three faces of the cube with the lamp in view; the sphere, whose normals vary over each face.
inline const std::vector<ProbeScene> kProbeScenes = {
    {"cube", {"--camera-pos", "1.5,1.8,2.6", "--light-pos", "0.6,0.5,1.5", "--size", "160x120"}},
    {"sphere", {"--mesh", "sphere", "--camera-pos", "0.8,0.6,2.6", "--size", "160x120"}}};

/// Up to `count` pixels of the object outside the mask, the first of each patch in a scan with a
/// stride, then more of any patch.
inline std::vector<std::pair<uint32_t, uint32_t>> object_pixels(const engine::ReferenceImage& ref,
                                                                size_t count) {
    const uint32_t w = ref.color.width, h = ref.color.height;
    std::vector<std::pair<uint32_t, uint32_t>> out;
    std::vector<int32_t> patches;
    for (int pass = 0; pass < 2 && out.size() < count; ++pass) {
        for (uint32_t y = 3; y < h && out.size() < count; y += 7) {
            for (uint32_t x = 5; x < w && out.size() < count; x += 11) {
                const size_t i = size_t{y} * w + x;
                const int32_t patch = ref.patch[i];
                if (patch < 0 || ref.mask[i] != 0) {
                    continue;
                }
                const bool seen = std::find(patches.begin(), patches.end(), patch) != patches.end();
                if (pass == 0 && seen) {
                    continue;
                }
                if (std::find(out.begin(), out.end(), std::pair{x, y}) != out.end()) {
                    continue;
                }
                patches.push_back(patch);
                out.emplace_back(x, y);
            }
        }
    }
    return out;
}

/// The first unmasked pixel whose patch is `patch` (kLampPatch, kBackgroundPatch), or (w, h).
inline std::pair<uint32_t, uint32_t> pixel_of_patch(const engine::ReferenceImage& ref,
                                                    int32_t patch) {
    const uint32_t w = ref.color.width, h = ref.color.height;
    for (uint32_t y = 0; y < h; ++y) {
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t{y} * w + x;
            if (ref.patch[i] == patch && ref.mask[i] == 0) {
                return {x, y};
            }
        }
    }
    return {w, h};
}

}  // namespace vkshade_test
