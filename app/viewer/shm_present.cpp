// app/viewer/shm_present.cpp — MIT-SHM images imported into Vulkan, XShmPutImage per present.
#include "app/viewer/shm_present.h"

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <utility>

#include "app/viewer/window.h"
#include "engine/core/commands.h"
#include "engine/core/gpu_image.h"
#include "engine/core/vk_function.h"

// GLFW's native X11 access (see window.cpp for why glfw3native.h is not included).
extern "C" ::Window glfwGetX11Window(GLFWwindow* window);
extern "C" Display* glfwGetX11Display(void);

namespace viewer {

namespace {

constexpr VkExternalMemoryHandleTypeFlagBits kHostAllocation =
    VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;
constexpr VkImageUsageFlags kUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

Display* display_of(void* d) {
    return static_cast<Display*>(d);
}

// The errors of one request, caught instead of ending the process in Xlib's default handler
// (XShmAttach fails with BadAccess when the server cannot see this machine's memory).
int g_caught_x11_errors = 0;
int count_x11_error(Display*, XErrorEvent*) {
    ++g_caught_x11_errors;
    return 0;
}

// Whether the device can import host memory into a linear B8G8R8A8 image it renders into.
bool device_can_render_into_host_memory(const engine::Context& context) {
    VkPhysicalDeviceExternalImageFormatInfo external{};
    external.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_IMAGE_FORMAT_INFO;
    external.handleType = kHostAllocation;
    VkPhysicalDeviceImageFormatInfo2 info{};
    info.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_IMAGE_FORMAT_INFO_2;
    info.pNext = &external;
    info.format = ShmPresenter::kFormat;
    info.type = VK_IMAGE_TYPE_2D;
    info.tiling = VK_IMAGE_TILING_LINEAR;
    info.usage = kUsage;
    VkExternalImageFormatProperties external_props{};
    external_props.sType = VK_STRUCTURE_TYPE_EXTERNAL_IMAGE_FORMAT_PROPERTIES;
    VkImageFormatProperties2 props{};
    props.sType = VK_STRUCTURE_TYPE_IMAGE_FORMAT_PROPERTIES_2;
    props.pNext = &external_props;
    if (vkGetPhysicalDeviceImageFormatProperties2(context.physical_device(), &info, &props) !=
        VK_SUCCESS) {
        return false;
    }
    const VkExternalMemoryProperties& memory = external_props.externalMemoryProperties;
    return (memory.externalMemoryFeatures & VK_EXTERNAL_MEMORY_FEATURE_IMPORTABLE_BIT) != 0 &&
           (memory.compatibleHandleTypes & kHostAllocation) != 0;
}

// Whether the window's pixels are 32-bit little-endian xRGB, the bytes of B8G8R8A8.
bool window_is_bgrx(Display* display, ::Window window) {
    XWindowAttributes attributes{};
    if (XGetWindowAttributes(display, window, &attributes) == 0 || attributes.visual == nullptr) {
        return false;
    }
    const Visual* v = attributes.visual;
    if (attributes.depth != 24 || v->c_class != TrueColor || v->red_mask != 0xff0000 ||
        v->green_mask != 0x00ff00 || v->blue_mask != 0x0000ff ||
        ImageByteOrder(display) != LSBFirst) {
        return false;
    }
    int count = 0;
    XPixmapFormatValues* formats = XListPixmapFormats(display, &count);
    bool bgrx = false;
    for (int i = 0; i < count; ++i) {
        if (formats[i].depth == 24) {
            bgrx = formats[i].bits_per_pixel == 32;
        }
    }
    XFree(formats);
    return bgrx;
}

}  // namespace

std::string shm_present_problem(const engine::Context& context, GLFWwindow* window,
                                bool auto_choice) {
    if (auto_choice && context.device_info().type != VK_PHYSICAL_DEVICE_TYPE_CPU) {
        return "the device is not a CPU device (its own presentation copies nothing through X)";
    }
    Display* display = glfwGetX11Display();
    if (display == nullptr) {
        return "the window is not an X11 window";
    }
    int opcode = 0, event = 0, error = 0;
    if (auto_choice && XQueryExtension(display, "DRI3", &opcode, &event, &error) == True) {
        return "the X server has DRI3 (Mesa's WSI presents through shared memory there)";
    }
    int major = 0, minor = 0;
    Bool pixmaps = False;
    if (XShmQueryVersion(display, &major, &minor, &pixmaps) != True) {
        return "the X server has no MIT-SHM extension";
    }
    if (!context.device_extension_enabled(kShmDeviceExtension)) {
        return std::string("the device has no ") + kShmDeviceExtension;
    }
    if (!device_can_render_into_host_memory(context)) {
        return "the device cannot render into imported host memory (linear B8G8R8A8 colour)";
    }
    if (!window_is_bgrx(display, glfwGetX11Window(window))) {
        return "the window's visual is not 24-bit TrueColor xRGB in 32 bits, little-endian";
    }
    return "";
}

engine::Result<ShmPresenter> ShmPresenter::create(const engine::Context& context,
                                                  GLFWwindow* window) {
    ShmPresenter p;
    p.context_ = &context;
    Display* display = glfwGetX11Display();
    p.display_ = display;
    p.window_ = glfwGetX11Window(window);
    p.gc_ = XCreateGC(display, static_cast<::Window>(p.window_), 0, nullptr);
    XWindowAttributes attributes{};
    if (XGetWindowAttributes(display, static_cast<::Window>(p.window_), &attributes) == 0) {
        return engine::fail(engine::Error::Kind::kVulkan, "XGetWindowAttributes failed");
    }
    p.visual_ = attributes.visual;
    p.host_pointer_properties_ =
        HostPointerProperties::load_device(context.device(), "vkGetMemoryHostPointerPropertiesEXT");
    if (!*p.host_pointer_properties_) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "vkGetMemoryHostPointerPropertiesEXT is not available");
    }
    VkPhysicalDeviceExternalMemoryHostPropertiesEXT host{};
    host.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_MEMORY_HOST_PROPERTIES_EXT;
    VkPhysicalDeviceProperties2 props{};
    props.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    props.pNext = &host;
    vkGetPhysicalDeviceProperties2(context.physical_device(), &props);
    // An imported pointer and size must both be multiples of the alignment (shmat's mapping is
    // page-aligned, and so is the alignment on every implementation seen).
    p.host_pointer_alignment_ = std::max<VkDeviceSize>(host.minImportedHostPointerAlignment, 1);
    return p;
}

engine::Result<bool> ShmPresenter::resize(VkExtent2D extent) {
    release_images();
    extent_ = extent;
    for (Segment& s : images_) {
        if (auto made = create_image(s); !made) {
            return std::unexpected(made.error());
        }
        if (auto attached = attach(s); !attached) {
            return std::unexpected(attached.error());
        }
    }
    return true;
}

engine::Result<void> ShmPresenter::create_image(Segment& s) const {
    const VkDevice device = context_->device();
    VkExternalMemoryImageCreateInfo external{};
    external.sType = VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_IMAGE_CREATE_INFO;
    external.handleTypes = kHostAllocation;
    // Linear: the server reads the rows as they lie.
    VkImageCreateInfo info =
        engine::image_2d_info(kFormat, extent_, kUsage, VK_IMAGE_TILING_LINEAR);
    info.pNext = &external;
    VkImage image = VK_NULL_HANDLE;
    if (VkResult r = vkCreateImage(device, &info, nullptr, &image); r != VK_SUCCESS) {
        return engine::vk_fail("vkCreateImage (shared-memory window image)", r);
    }
    s.image = engine::ImageHandle(device, image);
    VkMemoryRequirements needs{};
    vkGetImageMemoryRequirements(device, image, &needs);
    if (auto segment = map_segment(s, needs.size); !segment) {
        return segment;
    }
    if (auto imported = import_segment(s, needs); !imported) {
        return imported;
    }
    if (VkResult r = vkBindImageMemory(device, image, s.memory.get(), 0); r != VK_SUCCESS) {
        return engine::vk_fail("vkBindImageMemory (shared-memory window image)", r);
    }
    auto view = engine::create_image_view(device, image, kFormat, VK_IMAGE_ASPECT_COLOR_BIT,
                                          "vkCreateImageView (shared-memory window image)");
    if (!view) {
        return std::unexpected(view.error());
    }
    s.view = std::move(*view);
    return {};
}

engine::Result<void> ShmPresenter::import_segment(Segment& s,
                                                  const VkMemoryRequirements& needs) const {
    const VkDevice device = context_->device();
    VkMemoryHostPointerPropertiesEXT pointer{};
    pointer.sType = VK_STRUCTURE_TYPE_MEMORY_HOST_POINTER_PROPERTIES_EXT;
    if (VkResult r = (*host_pointer_properties_)(device, kHostAllocation, s.address, &pointer);
        r != VK_SUCCESS) {
        return engine::vk_fail("vkGetMemoryHostPointerPropertiesEXT", r);
    }
    auto type = context_->find_memory_type(needs.memoryTypeBits & pointer.memoryTypeBits,
                                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                                           VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!type) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "no memory type can hold an image in imported host memory");
    }
    VkImportMemoryHostPointerInfoEXT import{};
    import.sType = VK_STRUCTURE_TYPE_IMPORT_MEMORY_HOST_POINTER_INFO_EXT;
    import.handleType = kHostAllocation;
    import.pHostPointer = s.address;
    VkMemoryAllocateInfo allocate{};
    allocate.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    allocate.pNext = &import;
    allocate.allocationSize = s.bytes;
    allocate.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateMemory(device, &allocate, nullptr, &memory); r != VK_SUCCESS) {
        return engine::vk_fail("vkAllocateMemory (import of a shared-memory segment)", r);
    }
    s.memory = engine::MemoryHandle(device, memory);
    return {};
}

engine::Result<void> ShmPresenter::map_segment(Segment& s, VkDeviceSize needed) const {
    const VkDeviceSize align = host_pointer_alignment_;
    s.bytes = (needed + align - 1) / align * align;
    s.shmid = shmget(IPC_PRIVATE, static_cast<size_t>(s.bytes), IPC_CREAT | 0600);
    if (s.shmid < 0) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "shmget of " + std::to_string(s.bytes) + " bytes failed");
    }
    s.address = shmat(s.shmid, nullptr, 0);
    if (s.address == reinterpret_cast<void*>(-1)) {
        s.address = nullptr;
        return engine::fail(engine::Error::Kind::kVulkan, "shmat failed");
    }
    return {};
}

engine::Result<void> ShmPresenter::attach(Segment& s) const {
    Display* display = display_of(display_);
    VkImageSubresource whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0};
    VkSubresourceLayout layout{};
    vkGetImageSubresourceLayout(context_->device(), s.image.get(), &whole, &layout);
    if (layout.offset != 0 || layout.rowPitch % 4 != 0) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "the linear image's rows are not whole pixels from offset 0");
    }
    s.row_pixels = static_cast<uint32_t>(layout.rowPitch / 4);
    auto* info = new XShmSegmentInfo{};
    s.xinfo = info;
    info->shmid = s.shmid;
    info->shmaddr = static_cast<char*>(s.address);
    info->readOnly = True;  // the server only reads
    // As wide as a row of the Vulkan image, so its bytes_per_line is the image's row pitch.
    XImage* ximage = XShmCreateImage(display, static_cast<Visual*>(visual_), 24, ZPixmap,
                                     info->shmaddr, info, s.row_pixels, extent_.height);
    if (ximage != nullptr) {
        s.ximage = ximage;  // release() destroys it
    }
    if (ximage == nullptr || ximage->bits_per_pixel != 32 ||
        ximage->bytes_per_line != static_cast<int>(layout.rowPitch)) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "XShmCreateImage made no image matching the Vulkan image's rows");
    }
    XErrorHandler previous = XSetErrorHandler(count_x11_error);
    g_caught_x11_errors = 0;
    const Status attached = XShmAttach(display, info);
    XSync(display, False);
    XSetErrorHandler(previous);
    if (attached == 0 || g_caught_x11_errors > 0) {
        return engine::fail(engine::Error::Kind::kVulkan,
                            "the X server could not attach the shared-memory segment "
                            "(XShmAttach; a server on another machine cannot)");
    }
    s.attached = true;
    // Marked for removal now, the segment goes with the last detach even if this process dies.
    shmctl(s.shmid, IPC_RMID, nullptr);
    return {};
}

void ShmPresenter::record_end_of_frame(VkCommandBuffer cmd) const {
    VkMemoryBarrier host{};
    host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    host.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(
        cmd, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &host, 0, nullptr, 0, nullptr);
}

engine::Result<engine::SwapchainStatus> ShmPresenter::acquire(VkSemaphore, uint32_t& index) {
    if (auto shown = show_presented(); !shown) {
        return std::unexpected(shown.error());
    }
    next_ = (next_ + 1) % kImageCount;
    index = next_;
    return engine::SwapchainStatus::kOk;
}

engine::Result<engine::SwapchainStatus> ShmPresenter::present(uint32_t index, VkFence rendered) {
    presented_ = index;
    presented_fence_ = rendered;
    return engine::SwapchainStatus::kOk;
}

engine::Result<void> ShmPresenter::show_presented() {
    const VkFence rendered = std::exchange(presented_fence_, VK_NULL_HANDLE);
    if (rendered == VK_NULL_HANDLE) {
        return {};
    }
    if (auto waited = engine::wait_for_fences(context_->device(), {&rendered, 1}); !waited) {
        return waited;
    }
    Display* display = display_of(display_);
    Segment& s = images_[presented_];
    // After GLFW's calls Xlib's default handler may be back: a window destroyed from outside
    // must end the loop as a close does (window.h), not the process.
    install_x11_error_handler();
    XShmPutImage(display, static_cast<::Window>(window_), static_cast<GC>(gc_),
                 static_cast<XImage*>(s.ximage), 0, 0, 0, 0, extent_.width, extent_.height, False);
    // Once the server answers, it has copied the image: the next frame may draw into it.
    XSync(display, False);
    return {};
}

void ShmPresenter::release_images() {
    presented_fence_ = VK_NULL_HANDLE;  // its image goes (the caller waited for its frame)
    Display* display = display_of(display_);
    bool any = false;
    for (Segment& s : images_) {
        any = any || s.image || s.shmid >= 0;
        if (s.attached && display != nullptr) {
            XShmDetach(display, static_cast<XShmSegmentInfo*>(s.xinfo));
            s.attached = false;
        }
        if (s.ximage != nullptr) {
            auto* ximage = static_cast<XImage*>(s.ximage);
            ximage->data = nullptr;  // shmdt below frees the pixels
            XDestroyImage(ximage);
            s.ximage = nullptr;
        }
        delete static_cast<XShmSegmentInfo*>(s.xinfo);
        s.xinfo = nullptr;
        s.view = engine::ImageViewHandle{};
        s.image = engine::ImageHandle{};
        s.memory = engine::MemoryHandle{};  // after the image it is bound to
        if (s.address != nullptr) {
            shmdt(s.address);
            s.address = nullptr;
        }
        if (s.shmid >= 0) {
            shmctl(s.shmid, IPC_RMID, nullptr);  // a segment never attached is removed here
            s.shmid = -1;
        }
        s = Segment{};
    }
    if (any && display != nullptr) {
        XSync(display, False);  // the detaches reach the server before the memory goes
    }
}

void ShmPresenter::release() {
    release_images();
    Display* display = display_of(display_);
    if (gc_ != nullptr && display != nullptr) {
        XFreeGC(display, static_cast<GC>(gc_));
        gc_ = nullptr;
    }
    if (display != nullptr) {
        XSync(display, False);  // the GC is gone before the window may be
    }
    display_ = nullptr;
}

ShmPresenter::ShmPresenter(ShmPresenter&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      display_(std::exchange(other.display_, nullptr)),
      window_(other.window_),
      gc_(std::exchange(other.gc_, nullptr)),
      visual_(other.visual_),
      host_pointer_properties_(other.host_pointer_properties_),
      host_pointer_alignment_(other.host_pointer_alignment_),
      extent_(other.extent_),
      images_(std::move(other.images_)),
      next_(other.next_),
      presented_(other.presented_),
      presented_fence_(std::exchange(other.presented_fence_, VK_NULL_HANDLE)) {
    for (Segment& s : other.images_) {
        s = Segment{};
    }
}

ShmPresenter& ShmPresenter::operator=(ShmPresenter&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        display_ = std::exchange(other.display_, nullptr);
        window_ = other.window_;
        gc_ = std::exchange(other.gc_, nullptr);
        visual_ = other.visual_;
        host_pointer_properties_ = other.host_pointer_properties_;
        host_pointer_alignment_ = other.host_pointer_alignment_;
        extent_ = other.extent_;
        images_ = std::move(other.images_);
        for (Segment& s : other.images_) {
            s = Segment{};
        }
        next_ = other.next_;
        presented_ = other.presented_;
        presented_fence_ = std::exchange(other.presented_fence_, VK_NULL_HANDLE);
    }
    return *this;
}

ShmPresenter::~ShmPresenter() {
    release();
}

}  // namespace viewer
