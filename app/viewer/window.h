// app/viewer/window.h — the GLFW window, its Vulkan surface, and the input it collected.
//
// GlfwSession owns glfwInit/glfwTerminate; Window owns one GLFWwindow. GLFW callbacks only record
// what happened into an InputEvents value that the frame loop drains once per frame, so input
// handling stays in ordinary code (orbit camera, keys) rather than in callbacks.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "engine/core/error.h"

struct GLFWwindow;

namespace viewer {

/// Installs the X error handler that turns errors about the viewer's window (destroyed from
/// outside) into Window::gone(). GLFW 3.3 puts Xlib's default handler back after its own calls,
/// so code that makes X requests of its own after GLFW's calls installs it first.
void install_x11_error_handler();

/// glfwInit on creation, glfwTerminate on destruction. Fails with kNoDevice when there is no
/// display: the message names the reason and suggests --frames.
class GlfwSession {
  public:
    static engine::Result<GlfwSession> create();
    GlfwSession() = default;
    GlfwSession(GlfwSession&& other) noexcept;
    GlfwSession& operator=(GlfwSession&&) = delete;
    GlfwSession(const GlfwSession&) = delete;
    ~GlfwSession();

    /// The instance extensions GLFW needs for a surface (VK_KHR_surface + the platform's).
    static std::vector<std::string> required_instance_extensions();
    /// The primary monitor's content scale (1 at 96 dpi), before any window exists.
    static float content_scale();

  private:
    bool active_ = false;
};

/// Input since the last drain: keys pressed, mouse drags per button, scroll, dropped files.
struct InputEvents {
    std::vector<int> keys_pressed;  ///< GLFW_KEY_* values, in order
    double drag_dx[3] = {0.0, 0.0, 0.0};
    double drag_dy[3] = {0.0, 0.0, 0.0};      ///< cursor motion while button i was held
    bool pressed[3] = {false, false, false};  ///< button i went down since the last drain
    double press_x = 0.0, press_y = 0.0;      ///< cursor at the last press
    double scroll = 0.0;                      ///< vertical wheel steps
    std::vector<std::string> dropped_paths;
    bool any = false;  ///< something happened (a redraw is needed)
};

class Window {
  public:
    /// A resizable window of `width`×`height` with no OpenGL context (GLFW_NO_API).
    static engine::Result<Window> create(int width, int height, const std::string& title);
    Window() = default;
    Window(Window&& other) noexcept;
    Window& operator=(Window&&) = delete;
    Window(const Window&) = delete;
    ~Window();

    GLFWwindow* get() const { return window_; }
    engine::Result<VkSurfaceKHR> create_surface(VkInstance instance) const;

    /// The framebuffer size in pixels; 0×0 while minimised on some platforms.
    VkExtent2D framebuffer_extent() const;
    bool iconified() const;
    bool should_close() const;
    /// Whether the window was destroyed from outside (another X client, `xdotool windowclose`):
    /// the X server then answers every request about it with an error, which the viewer takes
    /// as a close rather than Xlib's default (print and exit 1).
    bool gone() const;
    /// gone() after a round trip to the X server, so an error it has not delivered yet counts:
    /// for a surface that was just reported lost.
    bool gone_after_sync() const;
    void request_close() const;
    /// Sets the title when it differs from the current one (X11 round trip otherwise).
    void set_title(const char* title);
    /// The monitor's content scale (1 at 96 dpi; Xft.dpi / 96 on X11).
    float content_scale() const;
    /// The cursor position in framebuffer pixels.
    void cursor(double& x, double& y) const;
    bool button_down(int button) const;

    /// Waits for events (no CPU while nothing happens) or, when `block` is false, only polls.
    void process_events(bool block) const;
    /// Returns and clears what the callbacks collected.
    InputEvents take_events();

  private:
    static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void on_button(GLFWwindow* w, int button, int action, int mods);
    static void on_cursor(GLFWwindow* w, double x, double y);
    static void on_scroll(GLFWwindow* w, double dx, double dy);
    static void on_drop(GLFWwindow* w, int count, const char** paths);
    static void on_any(GLFWwindow* w, int, int);
    static void on_refresh(GLFWwindow* w);
    static void on_iconify(GLFWwindow* w, int iconified);

    GLFWwindow* window_ = nullptr;
    // Heap-allocated so GLFW's user pointer stays valid when the Window moves.
    struct State;
    State* state_ = nullptr;
    std::string title_;
};

}  // namespace viewer
