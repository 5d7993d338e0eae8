// tests/unit/test_panel_changes.cpp — the kept panel's change test (app/viewer/panel_changes.h):
// ImGui's draw data that would draw other pixels is never taken for the kept panel, the same draw
// data is, and anything drawn outside the panel's column sends ImGui straight into the frame.
#include <gtest/gtest.h>

#include <initializer_list>
#include <ostream>

#include <imgui.h>

#include "app/viewer/panel_changes.h"

namespace viewer {
// Failures name the plan ("kReuse"), not its bytes.
void PrintTo(PanelChanges::Plan plan, std::ostream* os) {
    static constexpr const char* kNames[] = {"kDirect", "kReuse", "kRefresh"};
    *os << kNames[static_cast<int>(plan)];
}
}  // namespace viewer

namespace {

using Plan = viewer::PanelChanges::Plan;

constexpr VkExtent2D kColumn{300, 600};

/// One draw list of two triangles (a quad at x 10..110) and one command, as ImGui's draw data.
struct Panel {
    ImDrawList list{nullptr};
    ImDrawList* lists[1] = {&list};
    ImDrawData data;

    Panel() {
        const ImU32 white = IM_COL32(255, 255, 255, 255);
        for (const ImVec2 p : {ImVec2(10, 10), ImVec2(110, 10), ImVec2(110, 40), ImVec2(10, 40)}) {
            list.VtxBuffer.push_back(ImDrawVert{p, ImVec2(0, 0), white});
        }
        for (const ImDrawIdx i : std::initializer_list<ImDrawIdx>{0, 1, 2, 0, 2, 3}) {
            list.IdxBuffer.push_back(i);
        }
        ImDrawCmd cmd;
        cmd.ClipRect = ImVec4(0, 0, 300, 600);
        cmd.ElemCount = 6;
        list.CmdBuffer.push_back(cmd);
        data.Valid = true;
        data.CmdLists = lists;
        data.CmdListsCount = 1;
        data.TotalVtxCount = list.VtxBuffer.Size;
        data.TotalIdxCount = list.IdxBuffer.Size;
        data.DisplaySize = ImVec2(1100, 600);
        data.FramebufferScale = ImVec2(1, 1);
    }
};

/// `changes` planned and, where it says so, drawn and kept, as a panel keeper does.
Plan frame(viewer::PanelChanges& changes, const ImDrawData& data, VkExtent2D column = kColumn) {
    const Plan plan = changes.plan(data, column);
    if (plan == Plan::kRefresh) {
        changes.note_drawn();
    }
    return plan;
}

TEST(PanelChanges, TheSameDrawDataIsTheKeptPanelAndAnyChangeDrawsItAgain) {
    Panel panel;
    viewer::PanelChanges changes;
    EXPECT_EQ(frame(changes, panel.data), Plan::kRefresh) << "nothing kept yet";
    EXPECT_EQ(frame(changes, panel.data), Plan::kReuse);
    EXPECT_EQ(frame(changes, panel.data), Plan::kReuse);
    EXPECT_EQ(changes.refreshes(), 1u);

    // Each of these draws other pixels: each is drawn, then kept.
    const auto changed = [&](const char* what, auto change) {
        SCOPED_TRACE(what);
        change();
        EXPECT_EQ(frame(changes, panel.data), Plan::kRefresh);
        EXPECT_EQ(frame(changes, panel.data), Plan::kReuse);
    };
    changed("a vertex's colour", [&] { panel.list.VtxBuffer[2].col = IM_COL32(255, 0, 0, 255); });
    changed("a vertex's place", [&] { panel.list.VtxBuffer[1].pos.x = 120; });
    changed("an index", [&] { panel.list.IdxBuffer[5] = 1; });
    changed("a clip rectangle", [&] { panel.list.CmdBuffer[0].ClipRect.w = 300; });
    changed("a command's count", [&] { panel.list.CmdBuffer[0].ElemCount = 3; });
    changed("a texture", [&] { panel.list.CmdBuffer[0].TextureId = ImTextureID(&panel); });
    changed("the display's size", [&] { panel.data.DisplaySize.y = 700; });
    changed("the display's position", [&] { panel.data.DisplayPos.x = 5; });
    changed("a vertex more", [&] {
        panel.list.VtxBuffer.push_back(ImDrawVert{ImVec2(0, 0), ImVec2(0, 0), 0});
    });
    EXPECT_EQ(frame(changes, panel.data, VkExtent2D{320, 600}), Plan::kRefresh) << "a wider column";
    EXPECT_EQ(frame(changes, panel.data, VkExtent2D{320, 600}), Plan::kReuse);
    changes.forget();
    EXPECT_EQ(frame(changes, panel.data, VkExtent2D{320, 600}), Plan::kRefresh) << "forgotten";
}

TEST(PanelChanges, WhatIsDrawnRightOfTheColumnGoesStraightIntoTheFrame) {
    Panel panel;
    viewer::PanelChanges changes;
    ASSERT_EQ(frame(changes, panel.data), Plan::kRefresh);
    // A popup reaching over the view (x 350), then closed again.
    const ImDrawVert inside = panel.list.VtxBuffer[1];
    panel.list.VtxBuffer[1].pos.x = 350;
    EXPECT_EQ(frame(changes, panel.data), Plan::kDirect);
    // Its transparent fringe alone draws nothing there.
    panel.list.VtxBuffer[1].col = IM_COL32(255, 255, 255, 0);
    EXPECT_EQ(frame(changes, panel.data), Plan::kRefresh);
    panel.list.VtxBuffer[1] = inside;
    EXPECT_EQ(frame(changes, panel.data), Plan::kRefresh) << "the panel as it was, kept anew";
    EXPECT_EQ(frame(changes, panel.data), Plan::kReuse);
    // At a framebuffer scale of 2 the quad's right edge (x 110) is pixel 220: inside 300
    // columns, not inside 200.
    constexpr VkExtent2D narrow{200, 600};
    EXPECT_EQ(frame(changes, panel.data, narrow), Plan::kRefresh);
    EXPECT_EQ(frame(changes, panel.data, narrow), Plan::kReuse);
    panel.data.FramebufferScale = ImVec2(2, 2);
    EXPECT_EQ(frame(changes, panel.data, narrow), Plan::kDirect)
        << "the same vertices at twice the scale reach over the view";
    EXPECT_EQ(frame(changes, panel.data), Plan::kRefresh);
    EXPECT_EQ(frame(changes, panel.data, VkExtent2D{0, 600}), Plan::kDirect) << "no column";
}

}  // namespace
