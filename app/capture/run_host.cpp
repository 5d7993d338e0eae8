// app/capture/run_host.cpp — host, scheduler ids, start time and usable CPUs (run_host.h).
#include "app/capture/run_host.h"

#include <sched.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

namespace app {
namespace {

/// The cgroup v2 CPU quota in CPUs, rounded up ("200000 100000" is 2); 0 when unlimited or
/// unknown.
unsigned cgroup_cpu_quota() {
    std::ifstream in("/sys/fs/cgroup/cpu.max");
    std::string quota;
    long long period = 0;
    if (!(in >> quota >> period) || quota == "max" || period <= 0) {
        return 0;
    }
    char* end = nullptr;
    const long long q = std::strtoll(quota.c_str(), &end, 10);
    if (end == quota.c_str() || q <= 0) {
        return 0;
    }
    return static_cast<unsigned>((q + period - 1) / period);
}

std::string utc_now() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace

unsigned usable_cpus() {
    unsigned cpus = std::thread::hardware_concurrency();
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0) {
        cpus = static_cast<unsigned>(CPU_COUNT(&set));
    }
    if (const unsigned quota = cgroup_cpu_quota(); quota > 0 && quota < cpus) {
        cpus = quota;
    }
    return cpus > 0 ? cpus : 1;
}

nlohmann::json run_json() {
    // Taken once, when the first record (the partial one, before the first frame) is written.
    static const std::string started_at = utc_now();
    constexpr std::array<const char*, 9> kVariables{
        "SLURM_JOB_ID",         "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID",
        "SLURM_PROCID",         "SLURMD_NODENAME",    "SLURM_CPUS_PER_TASK",
        "JOB_COMPLETION_INDEX", "PARALLEL_SEQ",       "PARALLEL_JOBSLOT"};
    nlohmann::json scheduler = nlohmann::json::object();
    for (const char* name : kVariables) {
        const char* value = std::getenv(name);
        if (value != nullptr && *value != '\0') {
            scheduler[name] = value;
        }
    }
    char host[256] = {};
    if (::gethostname(host, sizeof(host) - 1) != 0) {
        host[0] = '\0';
    }
    return {{"host", host},
            {"pid", ::getpid()},
            {"started_at", started_at},
            {"usable_cpus", usable_cpus()},
            {"scheduler", std::move(scheduler)}};
}

}  // namespace app
