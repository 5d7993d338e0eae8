// app/viewer/shm_present.h — presentation through X11 MIT-SHM for a CPU device, where Mesa's
// Vulkan WSI would send every frame through the X socket.
//
// Mesa's WSI (22.3) gives a software device (lavapipe) shared-memory presentation only on an X
// server with DRI3. Elsewhere (Xvfb, Xvnc, most virtual and remote-desktop servers) each present
// is a PutImage request carrying the whole window (2.6 MB at 1099×600): the viewer writes it into
// the socket in a dozen blocking pieces, the server reads it into a freshly mapped buffer, copies
// it and unmaps it, and on a busy machine every one of those hand-overs waits for a time slice. A
// plain OpenGL program on llvmpipe uses MIT-SHM on the same server (XShmPutImage). ShmPresenter
// does the same for the viewer: its images are linear images whose memory is a SysV shared-memory
// segment imported into Vulkan (VK_EXT_external_memory_host), so lavapipe renders straight into
// memory the server reads. What the image needs of the device and the window (the import
// function, the pointer alignment, the visual) is looked up once, by create(); resize() only makes
// segments. present() only notes the frame: the next acquire() (or show_presented(), before the
// viewer sleeps) waits for its fence (as Mesa's WSI does for a software device), then XShmPutImage
// and XSync: once the server has answered, the copy into the window is done and the image may be
// drawn again. So the viewer builds and records frame N+1 while the device draws frame N.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "app/viewer/presenter.h"
#include "engine/core/context.h"
#include "engine/core/error.h"
#include "engine/core/handle.h"
#include "engine/core/vk_function.h"

struct GLFWwindow;

namespace viewer {

/// The device extension ShmPresenter needs (ContextOptions::optional_device_extensions).
inline constexpr const char* kShmDeviceExtension = VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME;

/// Why MIT-SHM presentation cannot or should not be used for `window` on this device, or ""
/// when it can. `auto_choice`: also refuse where it would not help (a GPU, or a server with DRI3,
/// where Mesa's WSI presents without copying through the socket already).
std::string shm_present_problem(const engine::Context& context, GLFWwindow* window,
                                bool auto_choice);

class ShmPresenter final : public Presenter {
  public:
    /// One: acquire() returns once the server has copied the frame before, so the next frame can
    /// draw into it again (a second image would only add its memory to the viewer's).
    static constexpr uint32_t kImageCount = 1;
    static constexpr VkFormat kFormat = VK_FORMAT_B8G8R8A8_UNORM;  ///< the 24-bit visual's bytes

    /// A presenter into `window`: looks up the device's import function and pointer alignment and
    /// the window's visual; resize() makes the images. Call only where
    /// shm_present_problem(..., false) is "".
    static engine::Result<ShmPresenter> create(const engine::Context& context, GLFWwindow* window);

    ShmPresenter() = default;
    ShmPresenter(ShmPresenter&& other) noexcept;
    ShmPresenter& operator=(ShmPresenter&& other) noexcept;
    ~ShmPresenter() override;

    const char* name() const override { return "mit-shm"; }
    VkFormat format() const override { return kFormat; }
    /// The X server reads the image's memory once the frame's fence has signalled.
    VkImageLayout present_layout() const override { return VK_IMAGE_LAYOUT_GENERAL; }
    bool can_copy_into_image() const override { return true; }
    /// Yes: only the viewer writes the image; the X server copies from it.
    bool keeps_pixels() const override { return true; }

    bool has_images() const override { return images_[0].ximage != nullptr; }
    /// kImageCount images of `extent` (COLOR_ATTACHMENT and TRANSFER_DST, layout UNDEFINED), each
    /// in a shared-memory segment attached to the X server.
    engine::Result<bool> resize(VkExtent2D extent) override;
    VkExtent2D extent() const override { return extent_; }
    uint32_t min_image_count() const override { return kImageCount; }
    uint32_t image_count() const override { return kImageCount; }
    VkImage image(uint32_t i) const override { return images_[i].image.get(); }
    VkImageView view(uint32_t i) const override { return images_[i].view.get(); }

    /// The image to draw into, once the frame presented before it is in the window (so the
    /// image is free). No semaphore: the submission waits for nothing.
    engine::Result<engine::SwapchainStatus> acquire(VkSemaphore, uint32_t& index) override;
    SubmitSemaphores semaphores(uint32_t, VkSemaphore) const override { return {}; }
    /// Makes the pass's or the copy's writes available to the host, which the X server reads.
    void record_end_of_frame(VkCommandBuffer cmd) const override;
    /// Notes image `index` and `rendered`, the fence of the submission that draws it, for the next
    /// acquire() or show_presented().
    engine::Result<engine::SwapchainStatus> present(uint32_t index, VkFence rendered) override;
    /// Waits (bounded) for the presented frame's fence, copies its image into the window and
    /// waits for the server to have done so.
    engine::Result<void> show_presented() override;

  private:
    struct Segment {
        engine::ImageHandle image;
        engine::MemoryHandle memory;
        engine::ImageViewHandle view;
        int shmid = -1;
        void* address = nullptr;  // shmat's mapping, freed by shmdt
        void* xinfo = nullptr;    // XShmSegmentInfo (on the heap: the XImage points at it)
        void* ximage = nullptr;   // XImage over the segment, rows of row_pixels
        bool attached = false;    // XShmAttach succeeded: detach before the memory goes
        uint32_t row_pixels = 0;  // row pitch in pixels (the driver's, >= extent.width)
        VkDeviceSize bytes = 0;   // the segment's size
    };
    engine::Result<void> create_image(Segment& s) const;  // image, segment, import, view
    engine::Result<void> map_segment(Segment& s, VkDeviceSize needed) const;
    engine::Result<void> import_segment(Segment& s, const VkMemoryRequirements& needs) const;
    engine::Result<void> attach(Segment& s) const;  // the XImage over it, XShmAttach
    void release_images();
    void release();

    using HostPointerProperties =
        engine::VkFunction<PFN_vkGetMemoryHostPointerPropertiesEXT>;  // resolved by create()

    const engine::Context* context_ = nullptr;
    void* display_ = nullptr;   // GLFW's Display*
    unsigned long window_ = 0;  // the X window
    void* gc_ = nullptr;        // a GC for the window
    void* visual_ = nullptr;    // the window's Visual*
    std::optional<HostPointerProperties> host_pointer_properties_;
    VkDeviceSize host_pointer_alignment_ = 1;  // of an imported pointer and size
    VkExtent2D extent_{0, 0};
    std::array<Segment, kImageCount> images_;
    uint32_t next_ = kImageCount - 1;
    uint32_t presented_ = 0;  // the image present() noted, while presented_fence_ is set
    VkFence presented_fence_ = VK_NULL_HANDLE;  // the fence of the submission that draws it
};

}  // namespace viewer
