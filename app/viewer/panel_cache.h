// app/viewer/panel_cache.h — the panel's pixels, kept between frames while ImGui draws the same.
//
// On lavapipe, rasterising the panel (about 300×600 blended, textured pixels and a thousand glyph
// quads) costs more than the lit scene beside it. The panel changes only on input and when its
// numbers refresh (4 times a second), so it is drawn only when ImGui's draw data changes. A
// PanelKeeper records each frame's window pass and decides where the panel's pixels come from;
// make_panel_keeper() chooses one of three, once, from what the presenter's images allow:
// - the window image itself, where it keeps its pixels between frames (MIT-SHM's one image,
//   Presenter::keeps_pixels): a frame that changes nothing in the panel clears and draws only the
//   view;
// - an image of its own, copied into the window image next to the 3D view (a swapchain);
// - none: ImGui draws into every frame (images that may not be copied into, or `--shortcuts off`:
//   the kept panel is one of the throughput shortcuts).
// Whenever ImGui draws outside the panel's column (a popup, a tooltip, the mesh list), a keeper
// steps aside and ImGui draws straight into the window pass with the view.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

#include "app/viewer/frame_loop.h"
#include "app/viewer/panel_changes.h"
#include "engine/core/context.h"
#include "engine/core/error.h"

namespace viewer {

/// What a frame draws besides the panel's background: the 3D view (recorded inside the window
/// pass, over view()) and ImGui's finished frame (recorded inside a pass ImGui's pipeline fits).
/// The viewer implements it for each frame on its stack: nothing is allocated per frame.
class FrameDraws {
  public:
    virtual VkRect2D view() const = 0;
    virtual void scene() const = 0;
    virtual void imgui(VkCommandBuffer cmd) const = 0;

  protected:
    FrameDraws() = default;
    FrameDraws(const FrameDraws&) = default;
    FrameDraws& operator=(const FrameDraws&) = default;
    ~FrameDraws() = default;
};

class PanelKeeper {
  public:
    PanelKeeper() = default;
    PanelKeeper(const PanelKeeper&) = delete;
    PanelKeeper& operator=(const PanelKeeper&) = delete;
    virtual ~PanelKeeper() = default;

    /// Records `frame`'s window pass: the view (`draws`) and the panel's column [0, `column`),
    /// from the kept pixels where ImGui draws the same panel as they show.
    virtual engine::Result<void> record(FrameLoop& loop, const Frame& frame, VkExtent2D column,
                                        const float (&clear)[3], const FrameDraws& draws) = 0;
    /// Forgets the kept pixels (a frame not drawn: minimised, or a new swapchain).
    virtual void invalidate() {}
    /// How many times the kept pixels were drawn anew (`--verbose`).
    virtual uint64_t refreshes() const { return 0; }
};

/// The keeper for `loop`'s images (the panel in the window image where they keep their pixels,
/// in an image of its own where they may be copied into, else none); none with `keep` false.
engine::Result<std::unique_ptr<PanelKeeper>> make_panel_keeper(const engine::Context& context,
                                                               const FrameLoop& loop, bool keep);

/// The window pass over the whole image: the panel's background, the view, ImGui (what a frame
/// draws without kept pixels).
void record_whole_window(const FrameLoop& loop, const Frame& frame, VkExtent2D column,
                         const float (&clear)[3], const FrameDraws& draws);

}  // namespace viewer
