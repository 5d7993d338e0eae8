// app/viewer/overlay.h — Dear ImGui: its context, the GLFW and Vulkan backends, the font texture.
//
// Debian's ImGui 1.86 Vulkan backend draws into a VkRenderPass given at init: the window's pass,
// after the scene. ImGui keeps global state, so there is one Overlay per process; it shuts the
// backends down in reverse order of their start. The font and the style are scaled by the
// monitor's content scale (GLFW's), so the panel reads the same on a high-density screen.
#pragma once

#include <imgui.h>
#include <vulkan/vulkan.h>

#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"

struct GLFWwindow;

namespace viewer {

class Overlay {
  public:
    /// Starts ImGui for `window` (installing its GLFW callbacks after ours, which it chains) and
    /// for `render_pass`, and uploads the font texture.
    static engine::Result<Overlay> create(const engine::Context& context, GLFWwindow* window,
                                          VkRenderPass render_pass, uint32_t min_image_count,
                                          uint32_t image_count, float ui_scale);
    Overlay() = default;
    Overlay(Overlay&& other) noexcept;
    Overlay& operator=(Overlay&&) = delete;
    Overlay(const Overlay&) = delete;
    ~Overlay();

    /// Starts an ImGui frame (ImGui::NewFrame and the backends').
    void new_frame();
    /// Records the finished ImGui frame (after ImGui::Render) inside the current render pass.
    void record(VkCommandBuffer cmd) const;
    /// Whether ImGui wants the mouse / keyboard (then the viewer ignores them).
    bool wants_mouse() const;
    bool wants_keyboard() const;
    /// Whether a popup (a colour picker, the mesh list, a tooltip is not one) is open.
    bool popup_open() const;
    /// Closes every open popup at the next new_frame (Esc closes what is open before it quits).
    void close_popups() { close_popups_ = true; }

  private:
    bool glfw_started_ = false;
    bool vulkan_started_ = false;
    bool close_popups_ = false;
    ImVec2 last_display_{0.0f, 0.0f};  // the last window size GLFW reported sanely
    ImVec2 last_scale_{1.0f, 1.0f};
    engine::DescriptorPoolHandle pool_;  // destroyed after the backend that allocated from it
};

}  // namespace viewer
