// app/viewer/panel_changes.cpp — the panel's change test: ImGui's draw data against the kept copy.
#include "app/viewer/panel_changes.h"

#include <cassert>
#include <cstring>

namespace viewer {

namespace {

// Feeds `sink(bytes, size)` what decides the draw data's pixels: the display's position, size and
// framebuffer scale (the backend maps vertices and clip rectangles to pixels with them), every
// vertex and index, and each command's fields (field by field: ImDrawCmd has padding, whose bytes
// mean nothing).
template <typename Sink>
void walk(const ImDrawData& data, Sink&& sink) {
    sink(&data.DisplayPos, sizeof(data.DisplayPos));
    sink(&data.DisplaySize, sizeof(data.DisplaySize));
    sink(&data.FramebufferScale, sizeof(data.FramebufferScale));
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        sink(list.VtxBuffer.Data, size_t(list.VtxBuffer.Size) * sizeof(ImDrawVert));
        sink(list.IdxBuffer.Data, size_t(list.IdxBuffer.Size) * sizeof(ImDrawIdx));
        for (const ImDrawCmd& cmd : list.CmdBuffer) {
            sink(&cmd.ClipRect, sizeof(cmd.ClipRect));
            sink(&cmd.TextureId, sizeof(cmd.TextureId));
            sink(&cmd.VtxOffset, sizeof(cmd.VtxOffset));
            sink(&cmd.IdxOffset, sizeof(cmd.IdxOffset));
            sink(&cmd.ElemCount, sizeof(cmd.ElemCount));
        }
    }
}

}  // namespace

void PanelChanges::serialise(const ImDrawData& data, std::vector<char>& out) {
    out.clear();
    walk(data, [&](const void* bytes, size_t size) {
        if (size > 0) {
            const char* b = static_cast<const char*>(bytes);
            out.insert(out.end(), b, b + size);
        }
    });
}

bool PanelChanges::matches(const ImDrawData& data, const std::vector<char>& kept) {
    size_t at = 0;
    bool same = true;
    walk(data, [&](const void* bytes, size_t size) {
        if (!same || size == 0) {
            return;
        }
        same = at + size <= kept.size() && std::memcmp(kept.data() + at, bytes, size) == 0;
        at += size;
    });
    return same && at == kept.size();
}

PanelChanges::Plan PanelChanges::plan(const ImDrawData& data, VkExtent2D column) {
    planned_ = nullptr;
    if (column.width == 0) {
        return Plan::kDirect;
    }
    planned_ = &data;
    planned_column_ = column;
    // The kept panel's draw data passed the test below when it was kept: the same bytes in the
    // same column pass it again.
    if (valid_ && column_.width == column.width && column_.height == column.height &&
        matches(data, cached_)) {
        return Plan::kReuse;
    }
    // What ImGui draws, not its clip rectangles (a window's first command clips to the whole
    // display): a visible vertex right of the column means a popup or tooltip over the view.
    // (Anti-aliased edges end in a transparent fringe half a pixel out; it shows nothing.)
    const float limit_x = float(column.width) / data.FramebufferScale.x;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        for (const ImDrawVert& v : data.CmdLists[n]->VtxBuffer) {
            if (v.pos.x > limit_x && (v.col & IM_COL32_A_MASK) != 0) {
                planned_ = nullptr;
                return Plan::kDirect;
            }
        }
    }
    return Plan::kRefresh;
}

void PanelChanges::note_drawn() {
    assert(planned_ != nullptr && "note_drawn without a plan() that kept the panel");
    serialise(*planned_, cached_);
    column_ = planned_column_;
    valid_ = true;
    ++refreshes_;
}

}  // namespace viewer
