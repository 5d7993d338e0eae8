// tests/support/mistake_scenes.h — for each classic mistake (--mistake), a small scene in which it
// shows, as command-line flags: the GPU tests render them, the compare tests diagnose them.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace vkshade_test {

struct MistakeScene {
    const char* mistake;             ///< the --mistake name
    std::vector<std::string> flags;  ///< the scene, without --mistake
};

/// gtest prints a parameter with this (the test's name says the rest).
inline void PrintTo(const MistakeScene& scene, std::ostream* os) {
    *os << scene.mistake;
}

/// A sphere lit from the side (so its unlit side is in view), seen from above and to the right (so
/// the view matrix is a real rotation), at 80x60.
inline std::vector<std::string> side_lit_sphere(const std::string& rings = "12",
                                                const std::string& segments = "24",
                                                const std::string& light = "1.5,1.2,0.3") {
    return {
        "--mesh",      "sphere", "--sphere-rings", rings,          "--sphere-segments", segments,
        "--light-pos", light,    "--no-lamp",      "--camera-pos", "0.6,0.9,2.8",       "--size",
        "80x60"};
}

inline std::vector<MistakeScene> mistake_scenes() {
    auto with = [](std::vector<std::string> flags, const std::vector<std::string>& more) {
        flags.insert(flags.end(), more.begin(), more.end());
        return flags;
    };
    const std::vector<std::string> sphere = side_lit_sphere();
    return {
        // Only a non-uniform scale bends normals away from the model matrix's (T·R·S: the cube's
        // faces stay axis-aligned under any scale, so a curved mesh is needed).
        {"model-matrix-normals", with(sphere, {"--scale", "1.6,0.6,1"})},
        // Coarse: the interpolated normal is shortest midway between far-apart vertex normals.
        {"no-renormalize", side_lit_sphere("6", "8")},
        {"unclamped-diffuse", sphere},
        // Lit from behind and a broad lobe, so the ungated specular shows on the unlit side.
        {"specular-behind", with(side_lit_sphere("12", "24", "-0.4,0.3,-2"), {"--shininess", "4"})},
        // A broad lobe: the turned-around reflection then lights the visible side too (with a
        // narrow one the highlight just vanishes, which "specular term missing" explains first).
        {"reflect-sign", with(sphere, {"--shininess", "4"})},
        // Coarse and a broad lobe: the vertices' highlight, interpolated, is not the fragments'
        // (a narrow lobe between the vertices vanishes: "specular term missing" again).
        {"gouraud-specular-only-vertices", with(side_lit_sphere("8", "12"), {"--shininess", "8"})},
        {"gamma-twice", sphere},
        {"view-space-mix", sphere},
    };
}

}  // namespace vkshade_test
