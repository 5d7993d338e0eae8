// app/capture/run_host.h — where and when a capture runs, for its record, and how many CPUs it
// may use.
//
// On a cluster a record must say which task wrote it: the host, the scheduler's job and task ids
// (only the variables that are set), the start time and the threads it used. The CPUs a process
// may use are those of its affinity mask (taskset, Slurm's --cpus-per-task, a container's
// cpuset), capped by a cgroup v2 CPU quota (cpu.max), not the machine's core count: two encoder
// threads on one allowed CPU only oversubscribe it.
#pragma once

#include <nlohmann/json.hpp>

namespace app {

/// The CPUs this process may run on: sched_getaffinity's count, capped by the cgroup's cpu.max
/// quota (rounded up), at least 1.
unsigned usable_cpus();

/// capture.json's "run": {"host", "pid", "started_at" (UTC, ISO 8601, the first call's time),
/// "usable_cpus", "scheduler": {SLURM_JOB_ID, SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID,
/// SLURM_PROCID, SLURMD_NODENAME, JOB_COMPLETION_INDEX, PARALLEL_SEQ, ... those set}}.
nlohmann::json run_json();

}  // namespace app
