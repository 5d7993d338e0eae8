// app/common/command.cpp — error lines and exit codes (app/common/command.h).
#include "app/common/command.h"

#include <cstdio>

#include "app/common/text.h"

namespace app {

int exit_code(const engine::Error& error) {
    return error.kind == engine::Error::Kind::kInvalidInput ? 2 : 1;
}

int report_error(const engine::Error& error) {
    std::fprintf(stderr, "vkshade: error: %s\n", one_line(error.message).c_str());
    return exit_code(error);
}

int validation_exit_code(bool validation, const engine::ValidationCounts& counts) {
    if (!validation || counts.total() == 0) {
        return 0;
    }
    std::fprintf(stderr, "vkshade: error: the validation layer reported %u messages\n",
                 counts.total());
    return 1;
}

std::string command_line(int argc, const char* const* argv) {
    std::string text = "vkshade";
    for (int i = 0; i < argc; ++i) {
        text += std::string(" ") + argv[i];
    }
    return text;
}

}  // namespace app
