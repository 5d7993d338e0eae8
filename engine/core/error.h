// engine/core/error.h — the error type every fallible engine call returns.
//
// Nothing in the engine aborts or exits: a step that can fail returns Result<T>, holding either the
// value or an Error that names the call that failed, the VkResult (when Vulkan failed) and a
// sentence for the user. Only main() decides to exit.
#pragma once

#include <vulkan/vulkan.h>

#include <expected>
#include <optional>
#include <string>
#include <utility>

#include "engine/core/param.h"

namespace engine {

/// What went wrong, for the user: `message` is one sentence naming the input or the operation.
struct Error {
    enum class Kind {
        kInvalidInput,  ///< a bad flag, parameter, file or value: exit code 2
        kNoDevice,      ///< no usable Vulkan device or driver: exit code 1
        kVulkan,        ///< a Vulkan call failed at run time: exit code 1
        kIo,            ///< a file could not be read or written: exit code 1
    };
    Kind kind = Kind::kVulkan;
    std::string message;
    VkResult vk_result = VK_SUCCESS;  ///< VK_SUCCESS unless a Vulkan call failed
    /// For an error about one input: which one, and `detail`, the message without the input's
    /// name ("must be a finite number in [0, 1e6], got 1e300"), so that a front end can name the
    /// input its own way: message is param_name(param) + ": " + detail.
    Param param = Param::kNone;
    std::string detail;
    /// The accepted bound the value crossed (the largest or the smallest), when the rule is one.
    std::optional<double> limit;
};

template <typename T>
using Result = std::expected<T, Error>;

/// Shorthand for returning an error from a function that returns Result<T>.
inline std::unexpected<Error> fail(Error::Kind kind, std::string message,
                                   VkResult vk_result = VK_SUCCESS) {
    Error error;
    error.kind = kind;
    error.message = std::move(message);
    error.vk_result = vk_result;
    return std::unexpected(std::move(error));
}

/// A kInvalidInput error with `message`: bad input (a flag, a file, a value), worded for the user.
inline std::unexpected<Error> invalid_input(std::string message) {
    return fail(Error::Kind::kInvalidInput, std::move(message));
}

/// A kInvalidInput error about `param`: "shininess: must be ...".
std::unexpected<Error> fail_input(Param param, std::string detail,
                                  std::optional<double> limit = std::nullopt);

/// An error for a failed Vulkan call: "vkCreateDevice failed: VK_ERROR_OUT_OF_HOST_MEMORY".
std::unexpected<Error> vk_fail(const char* call, VkResult result);

/// The enum name of a VkResult ("VK_ERROR_DEVICE_LOST").
const char* vk_result_name(VkResult result);

/// A size for a message: "4096.0 MiB" (or "12.5 KiB" below a mebibyte).
std::string mebibytes(uint64_t bytes);

/// True for VK_ERROR_OUT_OF_HOST_MEMORY and VK_ERROR_OUT_OF_DEVICE_MEMORY.
bool is_out_of_memory(const Error& error);

}  // namespace engine
