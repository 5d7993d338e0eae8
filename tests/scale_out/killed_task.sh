#!/bin/bash
# tests/scale_out/killed_task.sh — sourced by the scheduler tests: one task of a capture killed
# outright mid-way (SIGKILL: the OOM killer, a lost node, a scheduler's KillWait), without racing
# the task's end.
#
# slow_first_try WRAPPER VKSHADE FAULT_LAYER_HOME MARK VAR VALUE writes WRAPPER, a vkshade to
# give the scheduler: the first task that runs with $VAR = VALUE writes its pid to MARK and
# renders through the fault layer's slow device (a 300 ms sleep before each vkQueueSubmit); every
# other task, and that one's rerun, is the plain VKSHADE. kill_when_written FILE MARK then waits
# for FILE (the task's first frame) and SIGKILLs the task.
#
# The margin: a frame's file appears once the next frame is submitted, so after a task's first
# frame of FRAMES it still has FRAMES - 2 slow submits, each 300 ms, before it can end. The tests
# give each task 10 frames: the kill has 2.4 s to land, and a loaded machine running a sanitizer
# build does not starve the polling shell that long.

slow_first_try() {
  local wrapper=$1 vkshade=$2 home=$3 mark=$4 var=$5 value=$6
  cat >"$wrapper" <<WRAPPER
#!/bin/bash
if [ "\${$var:-}" = "$value" ] && [ ! -e "$mark" ]; then
  echo \$\$ >"$mark"
  export VKSHADE_FAULT_LAYER=1 XDG_DATA_HOME="$home" VKSHADE_FAULT_SUBMIT_DELAY_MS=300
fi
exec "$vkshade" "\$@"
WRAPPER
  chmod +x "$wrapper"
}

# kill_when_written FILE MARK: SIGKILLs the pid in MARK once FILE exists (60 s at most);
# fails when either never appears or the task had already ended.
kill_when_written() {
  local file=$1 mark=$2
  local deadline=$((SECONDS + 60))
  until [ -e "$file" ] && [ -s "$mark" ]; do
    [ $SECONDS -lt $deadline ] || fail "$file did not appear in 60 s"
    sleep 0.05
  done
  kill -KILL "$(cat "$mark")" || fail "the task of $mark had ended before its kill"
}

# expect_partial RECORD: the killed task's record says it is unfinished.
expect_partial() {
  /usr/bin/python3 -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["partial"] is not True)' \
    "$1" || fail "$1 is not marked partial after the kill: the kill landed after the task's end"
}
