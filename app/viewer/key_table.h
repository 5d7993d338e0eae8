// app/viewer/key_table.h — every key and mouse action of the viewer, in one table: the input
// handler (viewer_input.cpp) looks each key up here, and the help window (F1, the panel's "?")
// lists these rows, so the help cannot miss a key or name one that does nothing.
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace viewer {

/// What a key does (viewer_input.cpp's handle_key carries each out).
enum class KeyAction {
    kCloseOrQuit,
    kTogglePanel,
    kGouraud,
    kPhong,
    kToggleMotion,
    kResetCamera,
    kCycleView,
    kFrameModel,
    kScreenshot,
    kToggleProbe,
    kToggleHelp,
};

/// A key: its GLFW key code, the name the help shows, the action and what it does.
struct KeyBinding {
    int key;
    std::string_view name;  ///< "F1", "Space"
    KeyAction action;
    std::string_view what;  ///< one line for the help window
};

/// A mouse action (or a dropped file), described for the help window.
struct MouseBinding {
    std::string_view input;  ///< "Left drag"
    std::string_view what;
};

/// Every key the viewer handles, in the order the help lists them.
std::span<const KeyBinding> key_bindings();

/// Every mouse action the viewer handles (viewer_input.cpp's handle_mouse, file drops).
std::span<const MouseBinding> mouse_bindings();

/// The action of GLFW key `key`, or nullopt for a key the viewer does not bind.
std::optional<KeyAction> key_action(int key);

}  // namespace viewer
