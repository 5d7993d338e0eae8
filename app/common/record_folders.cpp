// app/common/record_folders.cpp — see record_folders.h.
#include "app/common/record_folders.h"

#include <algorithm>

namespace app {

namespace fs = std::filesystem;

engine::Result<std::vector<fs::path>> record_files(const fs::path& dir, const RecordKind& kind) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    // A folder behind one this process may not enter (a 0700 parent) is not "missing".
    if (ec && status.type() == fs::file_type::none) {
        return engine::invalid_input(kind.error_prefix + "cannot reach the folder " + dir.string() +
                                     " (" + ec.message() + ")");
    }
    if (!fs::exists(status)) {
        return engine::invalid_input(kind.error_prefix + dir.string() + ": no such folder");
    }
    if (!fs::is_directory(status)) {
        return engine::invalid_input(kind.error_prefix + dir.string() + " is not a folder");
    }
    std::vector<fs::path> records;
    fs::directory_iterator it(dir, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
        if (kind.is_record(it->path().filename().string())) {
            records.push_back(it->path());
        }
    }
    if (ec) {
        return engine::invalid_input(kind.error_prefix + "cannot read the folder " + dir.string() +
                                     " (" + ec.message() + ")");
    }
    if (records.empty()) {
        return engine::invalid_input(kind.error_prefix + dir.string() + kind.none_found);
    }
    std::ranges::sort(records);
    return records;
}

}  // namespace app
