// placeholder: replaced by the viewer implementation
#include <cstdio>

#include "app/viewer_entry.h"

extern "C" int vkshade_run_viewer(const app::Options* /*options*/) {
    std::fprintf(stderr, "vkshade: error: the viewer is not implemented yet; use --frames N\n");
    return 1;
}
