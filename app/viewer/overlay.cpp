// app/viewer/overlay.cpp — ImGui start-up, per-frame calls and shutdown.
#include "app/viewer/overlay.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>
#include <imgui_internal.h>  // ClosePopupToLevel: 1.86 has no public call that closes them all

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "engine/core/pipeline_layout.h"

namespace viewer {

namespace {

// Which backend entry point is running, for the message below.
const char* g_backend_call = "ImGui_ImplVulkan_Init";

// The backend reports Vulkan failures through this hook and cannot return them: ImGui 1.86 goes on
// with the null handle it got (a vkCreateBuffer that failed is bound and mapped next), which
// crashes in the driver. So a failure ends the viewer here, with one line and exit code 1; no
// destructor runs, as none could safely touch the half-built objects. Nothing is lost: the viewer
// writes screenshots and scenes through a temporary file and a rename.
void check_vk_result(VkResult r) {
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) {
        std::fprintf(stderr, "vkshade: error: %s (ImGui's Vulkan backend) failed: %s\n",
                     g_backend_call, engine::vk_result_name(r));
        std::fflush(stderr);
        std::_Exit(1);
    }
}

void scale_ui(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    ImGui::StyleColorsDark();
    // Popups (the mesh list, the colour picker, tooltips) opaque: the dark style's 0.94 alpha let
    // the widgets behind them show through.
    ImGui::GetStyle().Colors[ImGuiCol_PopupBg].w = 1.0f;
    ImGui::GetStyle().ScaleAllSizes(scale);
    // The built-in bitmap font rendered at the scaled size rather than stretched afterwards.
    ImFontConfig font;
    font.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&font);
}

}  // namespace

engine::Result<Overlay> Overlay::create(const engine::Context& context, GLFWwindow* window,
                                        VkRenderPass render_pass, uint32_t min_image_count,
                                        uint32_t image_count, float ui_scale) {
    Overlay o;
    // The font texture is the only descriptor the 1.86 backend allocates.
    const std::array<VkDescriptorPoolSize, 1> sizes{
        VkDescriptorPoolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4}};
    auto pool = engine::create_descriptor_pool(context.device(), sizes, 4,
                                               VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                               "vkCreateDescriptorPool (ImGui)");
    if (!pool) {
        return std::unexpected(pool.error());
    }
    o.pool_ = std::move(*pool);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the user's folder
    scale_ui(ui_scale);
    if (!ImGui_ImplGlfw_InitForVulkan(window, true)) {
        return engine::fail(engine::Error::Kind::kVulkan, "ImGui's GLFW backend failed to start");
    }
    o.glfw_started_ = true;

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physical_device();
    info.Device = context.device();
    info.QueueFamily = context.queue_family();
    info.Queue = context.queue();
    info.DescriptorPool = o.pool_.get();
    info.Subpass = 0;
    info.MinImageCount = std::max(min_image_count, 2u);
    info.ImageCount = std::max(image_count, info.MinImageCount);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_vk_result;
    if (!ImGui_ImplVulkan_Init(&info, render_pass)) {
        return engine::fail(engine::Error::Kind::kVulkan, "ImGui's Vulkan backend failed to start");
    }
    o.vulkan_started_ = true;
    g_backend_call = "ImGui_ImplVulkan_CreateFontsTexture";
    auto fonts = context.submit_and_wait(
        [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    if (!fonts) {
        return std::unexpected(fonts.error());
    }
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    // The atlas's pixels are in the font image now; ImGui keeps its glyph tables without them.
    io.Fonts->ClearTexData();
    return o;
}

Overlay::Overlay(Overlay&& other) noexcept
    : glfw_started_(std::exchange(other.glfw_started_, false)),
      vulkan_started_(std::exchange(other.vulkan_started_, false)),
      close_popups_(other.close_popups_),
      last_display_(other.last_display_),
      last_scale_(other.last_scale_),
      pool_(std::move(other.pool_)) {}

Overlay::~Overlay() {
    if (vulkan_started_) {
        ImGui_ImplVulkan_Shutdown();
    }
    if (glfw_started_) {
        ImGui_ImplGlfw_Shutdown();
    }
    if (vulkan_started_ || glfw_started_) {
        ImGui::DestroyContext();
    }
}

void Overlay::new_frame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    // A window destroyed from outside makes GLFW return sizes it never read from the server;
    // ImGui asserts on them. The viewer stops at its next check (Window::gone); until then the
    // last good size stands.
    ImGuiIO& io = ImGui::GetIO();
    const auto usable = [](float v) { return std::isfinite(v) && v >= 0.0f && v <= 65536.0f; };
    if (usable(io.DisplaySize.x) && usable(io.DisplaySize.y) &&
        usable(io.DisplayFramebufferScale.x) && usable(io.DisplayFramebufferScale.y)) {
        last_display_ = io.DisplaySize;
        last_scale_ = io.DisplayFramebufferScale;
    } else {
        io.DisplaySize = last_display_;
        io.DisplayFramebufferScale = last_scale_;
    }
    ImGui::NewFrame();
    if (std::exchange(close_popups_, false) && popup_open()) {
        ImGui::ClosePopupToLevel(0, /*restore_focus_to_window_under_popup=*/true);
    }
}

void Overlay::record(VkCommandBuffer cmd) const {
    g_backend_call = "ImGui_ImplVulkan_RenderDrawData";
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

bool Overlay::wants_mouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}

bool Overlay::wants_keyboard() const {
    return ImGui::GetIO().WantTextInput;
}

bool Overlay::popup_open() const {
    return ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
}

}  // namespace viewer
