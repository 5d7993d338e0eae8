// app/capture/record_reserve.h — room on disk kept for a capture's final record.
//
// A capture stopped by a full disk must still write a record that lists the frames it wrote, but
// by then the disk has no room for it: the record written at the start (partial, listing only
// the frames of an earlier run) would stay. So, after that first record, a reserve file of the
// final record's size is allocated beside it (posix_fallocate), and removed just before the final
// record is written, giving its room back. The reserve is named like a temporary
// ("capture.json.tmp-PID.reserve"), so a killed run's is removed by --resume as its other
// temporaries are. Where the disk has no room for the reserve, the capture goes on without one.
#pragma once

#include <cstdint>
#include <filesystem>

namespace app {

class RecordReserve {
  public:
    /// Allocates `bytes` in a reserve file beside `record`; an empty reserve when that fails.
    static RecordReserve make(const std::filesystem::path& record, uint64_t bytes);
    RecordReserve(RecordReserve&& other) noexcept;
    RecordReserve& operator=(RecordReserve&&) = delete;
    ~RecordReserve();

    /// Removes the reserve file, giving its room to the record written next.
    void release();
    /// Whether a reserve is held.
    bool held() const { return !path_.empty(); }
    /// The bytes to reserve for a final record of `frames` frame records beside `start_record`,
    /// the record written at the start (its size is the base; the summary and each frame's
    /// record are added).
    static uint64_t bytes_for(const std::filesystem::path& start_record, uint64_t frames);

  private:
    explicit RecordReserve(std::filesystem::path path) : path_(std::move(path)) {}
    std::filesystem::path path_;
};

}  // namespace app
