// app/viewer/overlay.h — Dear ImGui: its context, the GLFW and Vulkan backends, the font texture.
//
// Debian's ImGui 1.86 Vulkan backend draws into a VkRenderPass given at init: the window's pass,
// after the composite. ImGui keeps global state, so there is one Overlay per process; it shuts the
// backends down in reverse order of their start.
#pragma once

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
                                          uint32_t image_count);
    Overlay() = default;
    Overlay(Overlay&& other) noexcept;
    Overlay& operator=(Overlay&&) = delete;
    Overlay(const Overlay&) = delete;
    ~Overlay();

    /// Starts an ImGui frame (ImGui::NewFrame and the backends').
    void new_frame() const;
    /// Records the finished ImGui frame (after ImGui::Render) inside the current render pass.
    void record(VkCommandBuffer cmd) const;
    /// Whether ImGui wants the mouse / keyboard (then the viewer ignores them).
    bool wants_mouse() const;
    bool wants_keyboard() const;

  private:
    bool glfw_started_ = false;
    bool vulkan_started_ = false;
    engine::DescriptorPoolHandle pool_;  // destroyed after the backend that allocated from it
};

}  // namespace viewer
