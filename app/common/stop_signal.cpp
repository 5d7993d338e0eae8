// app/common/stop_signal.cpp — the async-signal-safe handler behind StopOnSignals.
#include "app/common/stop_signal.h"

#include <atomic>
#include <csignal>

namespace app {
namespace {

// A lock-free atomic is what a signal handler may write (a plain int is not guaranteed to be).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);
// Set by the first stop_signal() call: from then on a loop polls the flag and stops cleanly.
std::atomic<bool> g_polled{false};
static_assert(std::atomic<bool>::is_always_lock_free);

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};
struct sigaction g_previous_hup {};
struct sigaction g_previous_xfsz {};

extern "C" void record_stop_signal(int signal_number) {
    if (!g_polled.load()) {
        // Nothing polls yet (parsing, loading a model, building a mesh, allocating): nothing has
        // been written that a clean stop would need to finish, so the signal ends the process now,
        // as it would without a handler. SA_RESETHAND has restored the default action; the raised
        // signal is delivered as this handler returns. raise() is async-signal-safe.
        raise(signal_number);
        return;
    }
    int expected = 0;
    g_stop_signal.compare_exchange_strong(expected, signal_number);
}

void install(int signal_number, struct sigaction& previous) {
    struct sigaction action {};
    action.sa_handler = record_stop_signal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: the second Ctrl-C gets the default action (the user insists). SA_RESTART:
    // blocking calls in the driver and in file writes resume instead of failing with EINTR.
    action.sa_flags = static_cast<int>(SA_RESETHAND | SA_RESTART);  // int in POSIX, bits unsigned
    sigaction(signal_number, &action, &previous);
}

}  // namespace

StopOnSignals::StopOnSignals() {
    g_stop_signal.store(0);
    g_polled.store(false);
    install(SIGINT, g_previous_int);
    install(SIGTERM, g_previous_term);
    install(SIGHUP, g_previous_hup);
    // A write past RLIMIT_FSIZE (ulimit -f, a scheduler's file-size limit) then fails with EFBIG,
    // reported with the file's name like a full disk, instead of killing the process mid-write.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGXFSZ, &ignore, &g_previous_xfsz);
}

StopOnSignals::~StopOnSignals() {
    sigaction(SIGINT, &g_previous_int, nullptr);
    sigaction(SIGTERM, &g_previous_term, nullptr);
    sigaction(SIGHUP, &g_previous_hup, nullptr);
    sigaction(SIGXFSZ, &g_previous_xfsz, nullptr);
}

int stop_signal() {
    g_polled.store(true);
    return g_stop_signal.load();
}

const char* stop_signal_name(int signal_number) {
    switch (signal_number) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
        default:
            return "a signal";
    }
}

}  // namespace app
