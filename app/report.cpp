// placeholder: replaced by the report implementation
#include <cstdio>

#include "app/commands.h"

namespace app {
int run_report_command(int, const char* const*) {
    std::fprintf(stderr, "vkshade: error: report is not implemented yet\n");
    return 1;
}
}  // namespace app
