#!/bin/bash
# tests/scale_out/slurm_test.sh VKSHADE WORK_DIR FAULT_LAYER_HOME — a real single-node Slurm,
# started here and stopped after: munged, slurmctld and slurmd from Debian's packages with a
# throw-away slurm.conf in WORK_DIR (this machine's hostname and CPUs, proctrack/linuxproc,
# task/none, free ports, its own munge socket and key). `sbatch --wait --array=0-3` runs
# render_shards.sbatch (the README's script: vkshade --shard auto/auto); array task 1 is SIGKILLed
# mid-way (killed_task.sh), so the array fails and merge refuses the shards; task 1 is rerun as
# the script's comment says (`sbatch --array=1 ... --shard 1/4`), vkshade merge puts the 4 shards
# together, and the result must equal a single run byte for byte.
#
# It fails loudly, and never skips: a missing package or a daemon that does not come up is a
# failure with the daemons' logs. Whatever happens, the daemons it started (and any job step they
# left) are stopped before it exits. It needs root, as CI has: slurmd starts jobs as their user.
set -euo pipefail
vkshade=$1
work=$2
fault_home=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=tests/scale_out/killed_task.sh
source "$here/killed_task.sh"
scene=(--frames 40 --size 64x48 --move-light) # 10 frames a shard (killed_task.sh)
daemons=()  # pids; each daemon leads its own process group (setsid)

show_logs() {
  for f in "$work"/log/*; do
    [ -f "$f" ] && { echo "--- $f" >&2; tail -n 30 "$f" >&2; }
  done
}
fail() {
  echo "slurm_test: FAIL: $*" >&2
  show_logs
  exit 1
}

# Stops what this script started: jobs first (bounded), then each daemon's process group, then
# any job step left behind, found by the throw-away slurm.conf its environment names.
stop_all() {
  set +e
  if [ ${#daemons[@]} -gt 0 ]; then
    timeout 5 scancel --quiet --full $(timeout 5 squeue -h -o %A 2>/dev/null) 2>/dev/null
    for pid in "${daemons[@]}"; do kill -TERM -- "-$pid" 2>/dev/null; done
    for _ in $(seq 50); do
      alive=0
      for pid in "${daemons[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
      [ $alive = 0 ] && break
      sleep 0.1
    done
    for pid in "${daemons[@]}"; do kill -KILL -- "-$pid" 2>/dev/null; done
    wait "${daemons[@]}" 2>/dev/null
    daemons=()
  fi
  export -n SLURM_CONF  # so that the commands below do not carry the mark they look for
  for env in /proc/[0-9]*/environ; do
    if grep -qzx "SLURM_CONF=$work/slurm.conf" "$env" 2>/dev/null; then
      pid=${env#/proc/}
      pid=${pid%/environ}
      [ "$pid" != $$ ] && kill -KILL "$pid" 2>/dev/null
    fi
  done
  set -e
}
trap stop_all EXIT

for tool in munged mungekey munge unmunge slurmctld slurmd sbatch sinfo squeue scancel scontrol; do
  command -v "$tool" >/dev/null ||
    fail "$tool is not installed (cmake/install-deps.sh installs munge, slurmctld, slurmd, slurm-client)"
done
[ "$(id -u)" = 0 ] || fail "needs root (slurmd starts each job as its user); CI runs as root"
# docs/scale-out.md shows this sbatch script as the one to use: it must be the file tested here.
/usr/bin/python3 -c 'import sys; sys.exit(open(sys.argv[1]).read() not in open(sys.argv[2]).read())' \
  "$here/render_shards.sbatch" "$here/../../docs/scale-out.md" ||
  fail "docs/scale-out.md does not show tests/scale_out/render_shards.sbatch as it is"

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log,out}
chmod 700 "$work/munge"
host=$(hostname -s)
node=$(slurmd -C | head -n 1) # "NodeName=<host> CPUs=2 ... RealMemory=..." as slurmd sees it
[[ $node == "NodeName=$host "* ]] || fail "slurmd -C describes '$node', not this host '$host'"
read -r ctld_port slurmd_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("", 0))
print(*[x.getsockname()[1] for x in s])')
cat >"$work/slurm.conf" <<CONF
# Throw-away single-node cluster of tests/scale_out/slurm_test.sh.
ClusterName=vkshadetest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SlurmdParameters=config_overrides
${node%% UpTime=*} State=UNKNOWN
PartitionName=vkshade Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

# munged with its own key and socket: it never meets a munged the machine may run.
mungekey --create --keyfile="$work/munge/munge.key" || fail "mungekey failed"
setsid munged --foreground --force --socket="$work/munge/munge.sock" \
  --key-file="$work/munge/munge.key" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" --log-file="$work/log/munged.log" \
  >"$work/log/munged.out" 2>&1 &
daemons+=($!)
wait_for() { # wait_for SECONDS WHAT COMMAND...: polls COMMAND until it succeeds
  local limit=$1 what=$2
  shift 2
  local deadline=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    for pid in "${daemons[@]}"; do
      kill -0 "$pid" 2>/dev/null || fail "a daemon exited while waiting for $what"
    done
    [ $SECONDS -lt $deadline ] || fail "$what did not come up in $limit s"
    sleep 0.2
  done
}
munge_ok() { munge -n -S "$work/munge/munge.sock" | unmunge -S "$work/munge/munge.sock"; }
wait_for 20 munged munge_ok
setsid slurmctld -D -i -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
daemons+=($!)
setsid slurmd -D -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
daemons+=($!)
ctld_up() { scontrol ping | grep -q "is UP"; }
wait_for 30 slurmctld ctld_up
node_idle() { [ "$(sinfo -h -n "$host" -o %T)" = idle ]; }
wait_for 30 "slurmd (node $host idle)" node_idle
echo "slurm_test: slurmctld and slurmd up on $host ($(sinfo -h -o '%c CPUs'))"

"$vkshade" "${scene[@]}" --quiet --out "$work/single" >/dev/null || fail "the single run failed"
slow_first_try "$work/vkshade" "$vkshade" "$fault_home" "$work/killed.pid" SLURM_ARRAY_TASK_ID 1
start=$SECONDS
VKSHADE=$work/vkshade timeout 120 sbatch --wait --array=0-3 --output="$work/log/task-%a.txt" \
  --chdir="$work" "$here/render_shards.sbatch" "$work/out" "${scene[@]}" >"$work/log/sbatch.txt" 2>&1 &
sbatch_pid=$!
kill_when_written "$work/out/shard-1/frame_0010.png" "$work/killed.pid" # task 1's first frame
if wait "$sbatch_pid"; then
  fail "sbatch --wait exited 0 although array task 1 was killed"
fi
echo "slurm_test: the array of 4 tasks, task 1 killed, finished in $((SECONDS - start)) s"
expect_partial "$work/out/shard-1/shard-1-of-4.json"
if "$vkshade" merge --out "$work/merged" "$work"/out/shard-* 2>"$work/log/merge_refused.txt"; then
  fail "vkshade merge accepted the shards although task 1 was killed mid-way"
fi
[ ! -e "$work/merged" ] || fail "the refused merge wrote $work/merged"
# The rerun of one task, as render_shards.sbatch's comment says: its shard given explicitly.
VKSHADE=$vkshade timeout 120 sbatch --wait --array=1 --output="$work/log/rerun-%a.txt" \
  --chdir="$work" "$here/render_shards.sbatch" "$work/out" "${scene[@]}" --shard 1/4 ||
  fail "the rerun of task 1 (sbatch --wait --array=1 ... --shard 1/4) failed"
for i in 0 1 2 3; do
  [ -f "$work/out/shard-$i/shard-$i-of-4.json" ] || fail "array task $i wrote no shard-$i-of-4.json"
done
"$vkshade" merge --out "$work/merged" "$work"/out/shard-* || fail "vkshade merge failed"
/usr/bin/python3 "$here/same_capture.py" "$work/single" "$work/merged" ||
  fail "the merged capture differs from the single run"
stop_all
echo "slurm_test: PASS: a Slurm job array of 4 shards, task 1 killed and rerun, equals the single run"
