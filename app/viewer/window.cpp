// app/viewer/window.cpp — GLFW start-up, the window, its callbacks and the Vulkan surface.
#define GLFW_INCLUDE_VULKAN
#include "app/viewer/window.h"

#include <GLFW/glfw3.h>
#include <X11/Xlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

// GLFW's native X11 access, declared here because glfw3native.h also pulls in Xrandr's headers,
// which the viewer does not otherwise need (the function is part of libglfw's X11 build).
extern "C" ::Window glfwGetX11Window(GLFWwindow* window);
extern "C" Display* glfwGetX11Display(void);

namespace viewer {

namespace {

// GLFW reports failures through a callback; the last description becomes part of our one-line
// error instead of GLFW printing its own.
std::string& last_glfw_error() {
    static std::string error;
    return error;
}

void on_glfw_error(int /*code*/, const char* description) {
    last_glfw_error() = description != nullptr ? description : "unknown GLFW error";
}

// The X error handler is process-wide (Xlib's), so its state is too: one viewer window.
::Window g_x11_window = 0;
bool g_x11_window_gone = false;
XErrorHandler g_x11_default_handler = nullptr;

int on_x11_error(Display* display, XErrorEvent* error) {
    if (g_x11_window != 0 && error->resourceid == g_x11_window &&
        (error->error_code == BadWindow || error->error_code == BadDrawable)) {
        g_x11_window_gone = true;  // destroyed from outside: the loop ends as on a close
        return 0;
    }
    return g_x11_default_handler != nullptr ? g_x11_default_handler(display, error) : 0;
}

// GLFW 3.3 puts Xlib's default handler back after its own calls (XSetErrorHandler(NULL)), so ours
// is installed again before each round of event processing; it costs no round trip.
void install_window_error_handler() {
    XErrorHandler previous = XSetErrorHandler(on_x11_error);
    if (previous != on_x11_error) {
        g_x11_default_handler = previous;
    }
}

// Beyond these the panel is unreadably small or larger than any window.
float usable_scale(float scale) {
    return std::isfinite(scale) ? std::clamp(scale, 0.5f, 4.0f) : 1.0f;
}

}  // namespace

void install_x11_error_handler() {
    install_window_error_handler();
}

engine::Result<GlfwSession> GlfwSession::create() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "no display (DISPLAY is not set); use --frames N to render headless");
    }
    glfwSetErrorCallback(on_glfw_error);
    if (glfwInit() != GLFW_TRUE) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "cannot open the display (" + last_glfw_error() +
                                "); use --frames N to render headless");
    }
    GlfwSession session;
    session.active_ = true;
    if (glfwVulkanSupported() != GLFW_TRUE) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "GLFW found no Vulkan loader for windows (" + last_glfw_error() +
                                "); use --frames N to render headless");
    }
    return session;
}

GlfwSession::GlfwSession(GlfwSession&& other) noexcept
    : active_(std::exchange(other.active_, false)) {}

GlfwSession::~GlfwSession() {
    if (active_) {
        glfwTerminate();
    }
}

std::vector<std::string> GlfwSession::required_instance_extensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    std::vector<std::string> out;
    for (uint32_t i = 0; i < count; ++i) {
        out.emplace_back(names[i]);
    }
    return out;
}

float GlfwSession::content_scale() {
    float x = 1.0f, y = 1.0f;
    if (GLFWmonitor* monitor = glfwGetPrimaryMonitor(); monitor != nullptr) {
        glfwGetMonitorContentScale(monitor, &x, &y);
    }
    return usable_scale(x);
}

struct Window::State {
    InputEvents events;
    double last_x = 0.0, last_y = 0.0;
    bool have_cursor = false;
};

engine::Result<Window> Window::create(int width, int height, const std::string& title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    GLFWwindow* handle = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (handle == nullptr) {
        return engine::fail(engine::Error::Kind::kNoDevice,
                            "cannot create a window (" + last_glfw_error() +
                                "); use --frames N to render headless");
    }
    Window w;
    w.window_ = handle;
    g_x11_window = glfwGetX11Window(handle);
    g_x11_window_gone = false;
    install_window_error_handler();
    w.state_ = new State();
    w.title_ = title;
    glfwSetWindowUserPointer(handle, w.state_);
    glfwSetKeyCallback(handle, on_key);
    glfwSetMouseButtonCallback(handle, on_button);
    glfwSetCursorPosCallback(handle, on_cursor);
    glfwSetScrollCallback(handle, on_scroll);
    glfwSetDropCallback(handle, on_drop);
    glfwSetFramebufferSizeCallback(handle, on_any);
    glfwSetWindowRefreshCallback(handle, on_refresh);
    glfwSetWindowIconifyCallback(handle, on_iconify);
    return w;
}

Window::Window(Window&& other) noexcept
    : window_(std::exchange(other.window_, nullptr)),
      state_(std::exchange(other.state_, nullptr)),
      title_(std::move(other.title_)) {}

Window::~Window() {
    if (window_ != nullptr) {
        // On a window already gone the destroy's requests fail: take their errors now, while the
        // handler that knows the window is installed.
        install_window_error_handler();
        glfwDestroyWindow(window_);
        if (Display* display = glfwGetX11Display(); display != nullptr) {
            XSync(display, False);
        }
        g_x11_window = 0;
    }
    delete state_;
}

engine::Result<VkSurfaceKHR> Window::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    if (VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
        r != VK_SUCCESS) {
        return engine::vk_fail("glfwCreateWindowSurface", r);
    }
    return surface;
}

VkExtent2D Window::framebuffer_extent() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<uint32_t>(std::max(w, 0)), static_cast<uint32_t>(std::max(h, 0))};
}

bool Window::iconified() const {
    return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE;
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::request_close() const {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::set_title(const char* title) {
    if (title_ != title) {
        title_ = title;
        glfwSetWindowTitle(window_, title);
    }
}

float Window::content_scale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    return usable_scale(x);
}

void Window::cursor(double& x, double& y) const {
    glfwGetCursorPos(window_, &x, &y);
}

bool Window::button_down(int button) const {
    return glfwGetMouseButton(window_, button) == GLFW_PRESS;
}

bool Window::gone() const {
    return g_x11_window_gone;
}

bool Window::gone_after_sync() const {
    install_window_error_handler();
    if (Display* display = glfwGetX11Display(); display != nullptr) {
        XSync(display, False);
        // A request about the window, so a window destroyed without any pending error reports it.
        XWindowAttributes attributes;
        XGetWindowAttributes(display, glfwGetX11Window(window_), &attributes);
    }
    return g_x11_window_gone;
}

void Window::process_events(bool block) const {
    install_window_error_handler();
    if (block) {
        glfwWaitEvents();
    } else {
        glfwPollEvents();
    }
}

InputEvents Window::take_events() {
    return std::exchange(state_->events, InputEvents{});
}

void Window::on_key(GLFWwindow* w, int key, int /*scancode*/, int action, int /*mods*/) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    s->events.any = true;
    if (action == GLFW_PRESS) {
        s->events.keys_pressed.push_back(key);
    }
}

void Window::on_button(GLFWwindow* w, int button, int action, int /*mods*/) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    s->events.any = true;
    if (action == GLFW_PRESS && button >= 0 && button < 3) {
        s->events.pressed[button] = true;
        glfwGetCursorPos(w, &s->events.press_x, &s->events.press_y);
        s->last_x = s->events.press_x;
        s->last_y = s->events.press_y;
        s->have_cursor = true;
    }
}

void Window::on_cursor(GLFWwindow* w, double x, double y) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    s->events.any = true;
    if (s->have_cursor) {
        for (int b = 0; b < 3; ++b) {
            if (glfwGetMouseButton(w, b) == GLFW_PRESS) {
                s->events.drag_dx[b] += x - s->last_x;
                s->events.drag_dy[b] += y - s->last_y;
            }
        }
    }
    s->last_x = x;
    s->last_y = y;
    s->have_cursor = true;
}

void Window::on_scroll(GLFWwindow* w, double /*dx*/, double dy) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    s->events.any = true;
    s->events.scroll += dy;
}

void Window::on_drop(GLFWwindow* w, int count, const char** paths) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    s->events.any = true;
    for (int i = 0; i < count; ++i) {
        s->events.dropped_paths.emplace_back(paths[i]);
    }
}

void Window::on_any(GLFWwindow* w, int /*a*/, int /*b*/) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->events.any = true;
}

void Window::on_refresh(GLFWwindow* w) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->events.any = true;
}

void Window::on_iconify(GLFWwindow* w, int /*iconified*/) {
    static_cast<State*>(glfwGetWindowUserPointer(w))->events.any = true;
}

}  // namespace viewer
