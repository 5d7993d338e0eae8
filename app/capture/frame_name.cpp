// app/capture/frame_name.cpp — frame file names (app/capture/frame_name.h).
#include "app/capture/frame_name.h"

#include <algorithm>
#include <cstdio>

namespace app {

int frame_name_digits(long long frames) {
    int digits = 1;
    for (long long last = std::max(frames - 1, 0LL); last >= 10; last /= 10) {
        ++digits;
    }
    return std::max(digits, kMinFrameDigits);
}

const char* format_extension(ImageFormat format) {
    switch (format) {
        case ImageFormat::kPng:
            return "png";
        case ImageFormat::kPpm:
            return "ppm";
        case ImageFormat::kNone:
            return "";
    }
    return "";
}

void format_frame_name(std::string& name, int frame, int digits, ImageFormat format) {
    // "frame_" + up to 10 digits of an int (or the padding) + "." + extension + NUL.
    char buffer[48];
    const int length = std::snprintf(buffer, sizeof(buffer), "frame_%0*d.%s", digits, frame,
                                     format_extension(format));
    name.assign(buffer, static_cast<size_t>(std::clamp(length, 0, int(sizeof(buffer)) - 1)));
}

std::string frame_file_name(int frame, int digits, ImageFormat format) {
    std::string name;
    format_frame_name(name, frame, digits, format);
    return name;
}

}  // namespace app
