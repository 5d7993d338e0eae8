// app/common/stop_signal.h — Ctrl-C (SIGINT), SIGTERM and SIGHUP (a closed terminal, a
// scheduler's hang-up) as a request to stop a capture or a merge cleanly; SIGXFSZ ignored.
//
// A capture of thousands of frames must not leave a truncated file or lose the frames it finished:
// while a StopOnSignals is alive, the first SIGINT, SIGTERM or SIGHUP only records the signal;
// the capture loop polls stop_signal(), lets the frames in flight finish, writes capture.json
// marked partial and main exits with 128 + the signal (130, 143, 129), as a shell reports a
// process killed by it. The handler resets itself (SA_RESETHAND), so a second Ctrl-C kills the
// process at once. SIGXFSZ is ignored meanwhile, so a write past `ulimit -f` fails with EFBIG and
// is reported with the file's name.
//
// Before anything polls (the first stop_signal() call), a signal ends the process at once, as the
// default action does: the steps before the capture loop (reading a 1 GB model, tessellating a
// 2^26-triangle teapot, allocating the images) check nothing for seconds and have written nothing
// that must be finished, so stopping within a second there means stopping now (issue 13.2).
#pragma once

namespace app {

/// Installs the SIGINT/SIGTERM/SIGHUP handlers and ignores SIGXFSZ for its lifetime, and restores
/// the previous dispositions after.
class StopOnSignals {
  public:
    StopOnSignals();
    ~StopOnSignals();
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;
};

/// The signal that asked the process to stop (SIGINT, SIGTERM, SIGHUP), or 0 while none has
/// arrived. The first call arms the clean stop: call it only from a loop that polls it.
int stop_signal();

/// "SIGINT", "SIGTERM", "SIGHUP" or "a signal", for messages.
const char* stop_signal_name(int signal_number);

}  // namespace app
