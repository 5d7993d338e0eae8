// placeholder: replaced by the bench implementation
#include <cstdio>

#include "app/commands.h"

namespace app {
int run_bench_command(int, const char* const*) {
    std::fprintf(stderr, "vkshade: error: bench is not implemented yet\n");
    return 1;
}
}  // namespace app
