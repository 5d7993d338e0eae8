// app/viewer/panel_changes.h — whether ImGui's draw data is the panel that kept pixels show: the
// change test the panel keepers (app/viewer/panel_cache.h) share.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include <imgui.h>

namespace viewer {

/// Whether ImGui's draw data is the one kept pixels show: what a keeper compares each frame.
class PanelChanges {
  public:
    enum class Plan {
        kDirect,   ///< ImGui draws into the window pass (something lies outside the column)
        kReuse,    ///< the kept pixels are this frame's panel
        kRefresh,  ///< draw the panel and keep it (then note_drawn)
    };
    /// What this frame does with ImGui's finished `draw_data`, whose panel is the column
    /// [0, `column`) × [0, `column.height`) of framebuffer pixels.
    Plan plan(const ImDrawData& draw_data, VkExtent2D column);
    /// The kept pixels now show what plan() was given (valid until ImGui's next frame).
    void note_drawn();
    /// The kept pixels show nothing now.
    void forget() { valid_ = false; }
    uint64_t refreshes() const { return refreshes_; }

  private:
    static void serialise(const ImDrawData& draw_data, std::vector<char>& out);
    /// Whether `draw_data` serialises to `kept`, compared in place (no second copy).
    static bool matches(const ImDrawData& draw_data, const std::vector<char>& kept);

    bool valid_ = false;
    uint64_t refreshes_ = 0;
    // The draw data the kept pixels show (vertices, indices and commands, byte for byte), and
    // this frame's, which becomes it once a refresh is recorded.
    std::vector<char> cached_;
    const ImDrawData* planned_ = nullptr;
    VkExtent2D planned_column_{0, 0};
    VkExtent2D column_{0, 0};  // the column the kept pixels cover
};

}  // namespace viewer
