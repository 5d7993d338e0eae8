// app/cli/flag_setters.h — the flag table's value setters (app/cli/flag_setters.cpp) and the
// helpers the table shares with them. Internal to app/cli: app/cli/flag_table.h is the interface.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "app/cli/flag_table.h"
#include "engine/core/error.h"
#include "engine/view/view_settings.h"

namespace app {

/// A bound for --help, as the engine's messages write it ("1e6").
std::string num(double value);

/// A float as its shortest text ("0.1", not 0.1f's double "0.10000000149011612").
std::string show_float(float value);

constexpr long long kIntMin = std::numeric_limits<int>::min();
constexpr long long kIntMax = std::numeric_limits<int>::max();
constexpr long long kUint32Max = std::numeric_limits<uint32_t>::max();

/// Runs `use` on the parsed value, or passes the parse error on (std::expected::and_then is C++23
/// library support that GCC 12 lacks).
template <typename T, typename Use>
engine::Result<void> store(const engine::Result<T>& parsed, Use use) {
    if (!parsed) {
        return std::unexpected(parsed.error());
    }
    use(*parsed);
    return {};
}

// --- setters: each converts one flag's text into Options, or says what is wrong with it ---

engine::Result<void> set_frames(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_quit_after(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_gpu_time_every(const std::string& flag, const std::string& text,
                                        Options& o);
engine::Result<void> set_shard(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_gpu(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_out(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_format(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_view(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_video(const std::string& flag, const std::string& text, Options& o);
/// A float in [min, max] (kept a float: ViewSettings holds floats, so every accepted value is
/// finite as one).
Setter fraction_in(float engine::view::ViewSettings::*field, double min, double max,
                   bool min_allowed);
engine::Result<void> set_vsync(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_shortcuts(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_present(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_mesh(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_torus_radii(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_rotate(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_scale(const std::string& flag, const std::string& text, Options& o);
engine::Result<void> set_size(const std::string& flag, const std::string& text, Options& o);

}  // namespace app
