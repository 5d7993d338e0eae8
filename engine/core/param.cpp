// engine/core/param.cpp — the engine's own names of the inputs (engine/core/param.h).
#include "engine/core/param.h"

namespace engine {
namespace {

/// kParamNames is in the enum's order, so a name is found by its index.
consteval bool names_in_enum_order() {
    for (std::size_t i = 0; i < std::size(kParamNames); ++i) {
        if (static_cast<std::size_t>(kParamNames[i].param) != i) {
            return false;
        }
    }
    return true;
}
static_assert(names_in_enum_order(), "kParamNames: in the order of enum class Param");

}  // namespace

const char* param_name(Param param) {
    const auto index = static_cast<std::size_t>(param);
    return index < std::size(kParamNames) ? kParamNames[index].name : "input";
}

}  // namespace engine
