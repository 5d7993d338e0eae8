// app/viewer/viewer_input.cpp — the viewer's keys and mouse: shortcuts, the orbit camera, the split
// line, dropped files. What ImGui takes (a text field, a click on the panel) never reaches them.
// Keys are looked up in app/viewer/key_table.h, the table the help window (F1) lists.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "app/viewer/key_table.h"
#include "app/viewer/viewer_app.h"

namespace viewer {

void Viewer::toggle_motion(double t) {
    engine::Light& light = panel_.draft.light;
    if (light.moving) {
        // Stopping leaves the light where it is, instead of jumping back to its fixed position.
        light.position = engine::light_position_at(scene_.applied().light, t);
    }
    light.moving = !light.moving;
}

void Viewer::handle_key(int key) {
    // Only the keys of the table do anything: the help window lists exactly these.
    const std::optional<KeyAction> action = key_action(key);
    if (!action) {
        return;
    }
    switch (*action) {
        case KeyAction::kCloseOrQuit:
            // What is open closes first; only Esc with nothing open quits.
            if (panel_.help_open) {
                panel_.help_open = false;
            } else if (probe_.active()) {
                probe_.toggle();
            } else if (overlay_->popup_open()) {
                overlay_->close_popups();
            } else {
                window_.request_close();
            }
            break;
        case KeyAction::kTogglePanel:
            panel_.collapsed = !panel_.collapsed;
            break;
        case KeyAction::kGouraud:
            panel_.draft.shading = engine::Shading::kGouraud;
            break;
        case KeyAction::kPhong:
            panel_.draft.shading = engine::Shading::kPhong;
            break;
        case KeyAction::kToggleMotion:
            toggle_motion(t_);
            break;
        case KeyAction::kResetCamera:
            orbit_.reset();
            break;
        case KeyAction::kCycleView:
            // single, split, diff, pair, single again.
            panel_.view.mode = static_cast<ViewMode>((static_cast<int>(panel_.view.mode) + 1) % 5);
            break;
        case KeyAction::kFrameModel:
            panel_.frame_model_requested = true;
            break;
        case KeyAction::kScreenshot:
            panel_.screenshot_requested = true;
            break;
        case KeyAction::kToggleProbe:
            probe_.toggle();
            break;
        case KeyAction::kToggleHelp:
            panel_.help_open = !panel_.help_open;
            break;
    }
}

void Viewer::handle_mouse(const InputEvents& ev) {
    const bool mouse_free = !overlay_->wants_mouse();
    const double split_px =
        double(region_.offset.x) + double(panel_.view.split) * double(region_.extent.width);
    if (ev.pressed[GLFW_MOUSE_BUTTON_LEFT] && mouse_free && panel_.view.mode == ViewMode::kSplit &&
        std::abs(ev.press_x - split_px) < 8.0 * double(ui_scale_)) {
        dragging_split_ = true;
    }
    if (!window_.button_down(GLFW_MOUSE_BUTTON_LEFT)) {
        dragging_split_ = false;
    }
    if (probe_.active() && mouse_free) {
        // Probe mode: a left click explains the pixel instead of orbiting.
        const double px = ev.press_x - double(region_.offset.x);
        const double py = ev.press_y - double(region_.offset.y);
        if (ev.pressed[GLFW_MOUSE_BUTTON_LEFT] && px >= 0.0 && py >= 0.0 &&
            px < double(region_.extent.width) && py < double(region_.extent.height)) {
            probe_.probe(context_, scene_.applied(), t_, uint32_t(px), uint32_t(py));
        }
        orbit_.pan(ev.drag_dx[GLFW_MOUSE_BUTTON_RIGHT], ev.drag_dy[GLFW_MOUSE_BUTTON_RIGHT],
                   double(region_.extent.height), scene_.applied().camera.fov_deg);
        orbit_.zoom(ev.scroll);
    } else if (dragging_split_) {
        double x = 0.0, y = 0.0;
        window_.cursor(x, y);
        const double width = std::max(double(region_.extent.width), 1.0);
        panel_.view.split = std::clamp(float((x - double(region_.offset.x)) / width), 0.0f, 1.0f);
    } else if (mouse_free) {
        orbit_.orbit(ev.drag_dx[GLFW_MOUSE_BUTTON_LEFT], ev.drag_dy[GLFW_MOUSE_BUTTON_LEFT]);
        orbit_.pan(ev.drag_dx[GLFW_MOUSE_BUTTON_RIGHT], ev.drag_dy[GLFW_MOUSE_BUTTON_RIGHT],
                   double(region_.extent.height), scene_.applied().camera.fov_deg);
        orbit_.zoom(ev.scroll);
    }
}

void Viewer::handle_input(const InputEvents& ev) {
    for (int key : ev.keys_pressed) {
        // A text field takes every key, Esc included (ImGui ends the edit with it).
        if (!overlay_->wants_keyboard()) {
            handle_key(key);
        }
    }
    handle_mouse(ev);
    files_.drop(ev.dropped_paths, panel_, orbit_, scene_.applied());
}

}  // namespace viewer
