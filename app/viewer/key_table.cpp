// app/viewer/key_table.cpp — the viewer's keys and mouse actions (app/viewer/key_table.h).
#include "app/viewer/key_table.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <array>

namespace viewer {
namespace {

constexpr std::array kKeys = {
    KeyBinding{GLFW_KEY_F1, "F1", KeyAction::kToggleHelp, "Show or hide this help."},
    KeyBinding{GLFW_KEY_R, "R", KeyAction::kResetCamera, "Reset the camera."},
    KeyBinding{GLFW_KEY_F, "F", KeyAction::kFrameModel,
               "Frame the model: the camera fits the model's bounds."},
    KeyBinding{GLFW_KEY_G, "G", KeyAction::kGouraud, "Gouraud shading (per vertex)."},
    KeyBinding{GLFW_KEY_P, "P", KeyAction::kPhong, "Phong shading (per fragment)."},
    KeyBinding{GLFW_KEY_C, "C", KeyAction::kCycleView,
               "Cycle single / split / difference / pair view."},
    KeyBinding{GLFW_KEY_SPACE, "Space", KeyAction::kToggleMotion,
               "Start the light's motion, or stop it where it is."},
    KeyBinding{GLFW_KEY_TAB, "Tab", KeyAction::kTogglePanel, "Collapse or restore the panel."},
    KeyBinding{GLFW_KEY_I, "I", KeyAction::kToggleProbe,
               "Probe mode: a left click explains the pixel (values, N, L, V, R arrows)."},
    KeyBinding{GLFW_KEY_F12, "F12", KeyAction::kScreenshot,
               "Save a PNG of the view and the parameters as JSON."},
    KeyBinding{GLFW_KEY_ESCAPE, "Esc", KeyAction::kCloseOrQuit,
               "Close what is open (help, probe mode, colour picker, mesh list); else quit."},
};

constexpr std::array kMouse = {
    MouseBinding{"Left drag", "Orbit the camera (on the split line: move the line)."},
    MouseBinding{"Right drag", "Pan."},
    MouseBinding{"Scroll", "Zoom."},
    MouseBinding{"Left click (probe mode, I)",
                 "Probe the pixel: the values of vkshade probe, N, L, V, R drawn as arrows."},
    MouseBinding{"Drop a file",
                 "An .obj file becomes the mesh; a .json file is loaded as a scene."},
};

}  // namespace

std::span<const KeyBinding> key_bindings() {
    return kKeys;
}

std::span<const MouseBinding> mouse_bindings() {
    return kMouse;
}

std::optional<KeyAction> key_action(int key) {
    for (const KeyBinding& binding : kKeys) {
        if (binding.key == key) {
            return binding.action;
        }
    }
    return std::nullopt;
}

}  // namespace viewer
