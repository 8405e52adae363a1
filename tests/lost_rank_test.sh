#!/usr/bin/env bash
# A lost rank (README, "A lost rank"): one rank of an mpirun campaign is SIGKILLed mid-job, with
# every rank running a job and saving checkpoints. Open MPI then ends the whole job: mpirun
# must exit non-zero with a message naming the lost rank, leave no rank running, and every run
# file stored before must be intact; the same command then resumes, and the archive equals an
# uninterrupted campaign's bit for bit. Once for a worker (rank 2), once for the master (rank 0).
#
#   tests/lost_rank_test.sh BUILD/stickslip
#
# Prints how long Open MPI took from the kill to mpirun's exit (not asserted: a hang fails after
# 120 s). KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
source "$here/session_kill.sh"
fault_test_setup "$1" lost_rank
sid=""
at_exit() { [[ -n $sid ]] && kill_session "$sid" > /dev/null; }

# 12 jobs of about 2.5 s with save points every 1000 steps. Their lengths differ, so a moment
# with a run stored and every rank mid-job can be short; with four waves there are several.
small_cell_sweep "$root/sweep.json" lost-rank '"steps": 30000, "save_interval": 1000' \
  '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' '[1, 2, 3, 4, 5, 6]'
"${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$root/ref.h5" > "$root/ref.log" 2>&1 \
  || { tail "$root/ref.log"; echo "FAIL: the reference campaign failed"; exit 1; }
# Jobs mid-way: a checkpoint and no run file yet (a save keeps the checkpoint's name throughout).
jobs_mid_way() {
  ls "$1" 2>/dev/null | sed -nE 's/^([0-9a-f]{16})\.checkpoint\.h5$/\1/p' |
    while read -r id; do [[ -e $1/$id.h5 ]] || echo "$id"; done | wc -l
}

for victim in 2 0; do
  dir=$root/rank$victim
  mkdir -p "$dir"
  log=$dir/campaign.log
  setsid "${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$dir/a.h5" --checkpoint-seconds 0.2 > "$log" 2>&1 &
  sid=$!
  # Mid-job on every rank, with runs stored before: a run file, and three jobs with a checkpoint.
  ready() { (($(jobs_mid_way "$dir/a.h5.runs") >= 3 && $(stored "$dir/a.h5.runs") >= 1)); }
  # Judged once: asked again after the loop, a job ending in between made it say "never".
  seen=0
  for _ in $(seq 1200); do
    ready && { seen=1; break; }
    kill -0 $sid 2>/dev/null || break
    sleep 0.05
  done
  ((seen)) || { fail "rank $victim: never a stored run with every rank mid-job"; continue; }
  target=$(rank_pid $sid $victim) || { fail "rank $victim: no process of that rank found"; continue; }
  stored_before=$(stored "$dir/a.h5.runs")
  t0=$(date +%s.%N)
  kill -KILL "$target"
  rc=0
  timeout 120 tail --pid=$sid -s 0.05 -f /dev/null || fail "rank $victim: mpirun had not ended 120 s after the kill"
  wait $sid || rc=$?
  t1=$(date +%s.%N)
  for _ in $(seq 40); do  # a rank's checker process ends as its socket closes
    left=$(session_pids $sid)
    [[ -z $left ]] && break
    sleep 0.05
  done
  [[ -z $left ]] || { fail "rank $victim: processes left running after mpirun exited: $left"; kill_session $sid > /dev/null; }
  sid=""
  printf -- "--- rank %s SIGKILLed (pid %s, %s run file(s) stored): mpirun exited %s after %.1f s\n" \
    "$victim" "$target" "$stored_before" "$rc" "$(echo "$t1 - $t0" | bc)"
  grep -vE ' progress \[|^ *$|^-+$' "$log" | tail -n +3 | sed 's/^/    /'
  ((rc != 0)) || fail "rank $victim: mpirun exited 0 after a rank was lost"
  grep -qE "process rank $victim with PID [0-9]+ on node .* exited on signal 9" "$log" \
    || fail "rank $victim: no message naming the lost rank $victim"
  check_stored_runs "$dir/a.h5.runs" "$root/ref.h5" "rank $victim"
  "${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$dir/a.h5" > "$dir/resume.log" 2>&1 \
    || fail "rank $victim: the resume failed: $(tail -3 "$dir/resume.log")"
  echo "    resumed: $(grep -oE '[0-9]+ stored, [0-9]+ to run' "$dir/resume.log"), $(grep -c 'resuming from the checkpoint' "$dir/resume.log") job(s) from a checkpoint"
  "${compare[@]}" --campaign "$root/ref.h5" "$dir/a.h5" || fail "rank $victim: the resumed archive differs from the reference"
done

fault_test_end "PASS: a lost worker and a lost master each ended the mpirun job naming the rank; both resumed to the reference"
