// app/viewer/presenter_factory.cpp — the choice between the two presenters.
#include "app/viewer/presenter_factory.h"

#include <utility>

#include "app/viewer/presenter_swapchain.h"
#include "app/viewer/shm_present.h"

namespace viewer {

engine::Result<std::unique_ptr<Presenter>> make_presenter(const engine::Context& context,
                                                          Surface surface, bool vsync,
                                                          GLFWwindow* shm_window) {
    if (shm_window != nullptr) {
        auto shm = ShmPresenter::create(context, shm_window);
        if (!shm) {
            return std::unexpected(shm.error());
        }
        return std::make_unique<ShmPresenter>(std::move(*shm));
    }
    auto chain = SwapchainPresenter::create(context, std::move(surface), vsync);
    if (!chain) {
        return std::unexpected(chain.error());
    }
    return std::make_unique<SwapchainPresenter>(std::move(*chain));
}

}  // namespace viewer
