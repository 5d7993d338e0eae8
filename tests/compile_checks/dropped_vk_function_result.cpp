// tests/compile_checks/dropped_vk_function_result.cpp — compiled by nodiscard_check.cmake, once as
// it is (must compile) and once with DROP_RESULT defined (must fail): a VkResult returned through
// a function pointer is as hard to drop as a linked function's (engine/core/vk_function.h).
#include "engine/core/vk_function.h"

int main() {
    const auto enumerate = engine::VkFunction<PFN_vkEnumerateInstanceVersion>::load(
        VK_NULL_HANDLE, "vkEnumerateInstanceVersion");
    uint32_t version = 0;
#ifdef DROP_RESULT
    enumerate(&version);
#else
    const VkResult result = enumerate(&version);
    (void)result;
#endif
    return 0;
}
