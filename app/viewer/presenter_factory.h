// app/viewer/presenter_factory.h — the one place that knows both presenters: which one a viewer
// gets.
#pragma once

#include <memory>

#include "app/viewer/presenter.h"
#include "app/viewer/surface.h"
#include "engine/core/context.h"
#include "engine/core/error.h"

struct GLFWwindow;

namespace viewer {

/// The presenter for `window`: MIT-SHM images where `shm_window` is not null (shm_window() chose
/// it), else a swapchain of `surface` (FIFO with `vsync`). Images are made by the first resize().
engine::Result<std::unique_ptr<Presenter>> make_presenter(const engine::Context& context,
                                                          Surface surface, bool vsync,
                                                          GLFWwindow* shm_window);

}  // namespace viewer
