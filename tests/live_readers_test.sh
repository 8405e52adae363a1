#!/usr/bin/env bash
# Readers while a campaign runs (README, "Reading a running campaign"): `stickslip status`, h5py
# through stickslip_plots.read, and analysis/figures all work on the archive of a running mpirun
# campaign, and status shows the running jobs with their checkpoints' progress; a reader that
# holds the archive open (an h5py session) never stops the campaign: its runs wait and go in
# once the reader lets go, or, when it holds on to the end, the archive is written whole under a
# new name while the reader keeps reading the old one. Each campaign ends equal to the reference.
#
#   tests/live_readers_test.sh BUILD/stickslip
#
# KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
fault_test_setup "$1" live_readers
pids=()  # background processes of this script, killed at the end if still there
at_exit() { local p; for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done; }
export PYTHONPATH=$here/../analysis
export STICKSLIP_BINARY=$bin  # the readers check files whole with it

# 6 jobs of about 2 s, with save points every 1000 steps (checkpoints every 0.3 s below).
small_cell_sweep "$root/sweep.json" live-readers '"steps": 30000, "save_interval": 1000' \
  '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' '[1, 2, 3]'
"$bin" campaign "$root/sweep.json" -o "$root/ref.h5" > "$root/ref.log" 2>&1 || { tail "$root/ref.log"; exit 1; }
alive() { kill -0 "$1" 2>/dev/null; }

# A reader that holds the archive open until FILE exists: h5py as a user's session would.
hold_archive() {  # hold_archive ARCHIVE RELEASE_FILE READY_FILE
  "$python" - "$@" <<'PY' &
import os, sys, time
sys.path.insert(0, os.environ["PYTHONPATH"])
from stickslip_plots.read.archive import open_file
archive, release, ready = sys.argv[1:4]
with open_file(archive) as h5:
    runs = len(h5["runs"])
    open(ready, "w").write(f"{runs}\n")
    while not os.path.exists(release):
        time.sleep(0.05)
    assert len(h5["runs"]) == runs, "the archive changed under a reader"
PY
  pids+=($!)
}
wait_for_file() { for _ in $(seq 600); do [[ -e $1 ]] && return 0; sleep 0.05; done; return 1; }

# 1. An mpirun campaign, read all the while; one h5py reader holds it until the master sets a
#    stored run aside for it.
a=$root/a.h5
"${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$a" --checkpoint-seconds 0.3 \
  > "$root/a.log" 2>&1 &
campaign=$!
pids+=($campaign)
until grep -q " to run on " "$root/a.log" 2>/dev/null || ! alive $campaign; do sleep 0.05; done
hold_archive "$a" "$root/release-1" "$root/held-1"
wait_for_file "$root/held-1" || fail "the holding reader could not open the archive"
statuses=0 running_seen=0 progress_seen=0 reads=0 figures=0 released=0
while alive $campaign; do
  # Let go once the master has given up waiting for the reader (2 s) and set a stored run aside.
  if ((!released)) && grep -q "held open by another program" "$root/a.log"; then
    touch "$root/release-1"; released=1
  fi
  if "$bin" status "$a" > "$root/status.out" 2> "$root/status.err"; then
    statuses=$((statuses + 1))
    grep -q "^running" "$root/status.out" && running_seen=$((running_seen + 1))
    grep -qE "^  [0-9a-f]{16}  step [0-9]+ of 30000 " "$root/status.out" && progress_seen=$((progress_seen + 1)) \
      && cp "$root/status.out" "$root/status-with-progress.out"
  elif alive $campaign; then
    fail "status failed on the running campaign: $(cat "$root/status.err")"
  fi
  if "$python" -c 'import sys
from stickslip_plots.read.archive import open_file
from stickslip_plots.read.runs import read_runs
with open_file(sys.argv[1]) as h5: print(len(read_runs(h5)))' "$a" > /dev/null 2> "$root/read.err"; then
    reads=$((reads + 1))
  else
    fail "h5py (stickslip_plots.read) failed on the running campaign: $(tail -2 "$root/read.err")"
  fi
  if ((figures < 2)); then
    if "$here/../analysis/figures" "$a" -o "$root/figures" > /dev/null 2> "$root/figures.err"; then
      figures=$((figures + 1))
    else
      fail "analysis/figures failed on the running campaign: $(tail -2 "$root/figures.err")"
    fi
  fi
done
((released)) || touch "$root/release-1"
wait $campaign || fail "the campaign read all the while exited $?: $(grep -v progress "$root/a.log" | tail -5)"
echo "campaign 1: $statuses status, $reads h5py reads and $figures figure runs while it ran;" \
     "status said running $running_seen times and showed a job's progress $progress_seen times"
grep -m1 -A3 "^running" "$root/status-with-progress.out" 2>/dev/null | sed 's/^/    /'
((running_seen > 0)) || fail "status never said the campaign was running"
((progress_seen > 0)) || fail "status never showed a running job's checkpoint progress"
grep -q "held open by another program" "$root/a.log" || fail "the runs stored while a reader held the archive did not wait"
"${compare[@]}" --campaign "$root/ref.h5" "$a" || fail "campaign 1 differs from the reference"
"$bin" status "$a" | grep -q "^not running; unfinished jobs with a checkpoint: 0$" || fail "status after the end: $("$bin" status "$a" | tail -1)"

# 2. A reader holds the archive from the first stored run to past the end.
b=$root/b.h5
"$bin" campaign "$root/sweep.json" -o "$b" > "$root/b.log" 2>&1 &
campaign=$!
pids+=($campaign)
until [[ -e $b ]] && grep -q " to run on " "$root/b.log" 2>/dev/null || ! alive $campaign; do sleep 0.05; done
hold_archive "$b" "$root/release-2" "$root/held-2"
holder=${pids[-1]}
wait_for_file "$root/held-2" || fail "the second holding reader could not open the archive"
[[ $(cat "$root/held-2") == 0 ]] || echo "NOTE: the reader opened the archive with $(cat "$root/held-2") run(s) in it"
wait $campaign || fail "the campaign under a reader holding on exited $?: $(grep -v progress "$root/b.log" | tail -5)"
touch "$root/release-2"
wait "$holder" || fail "the reader that held on saw the archive change under it"
grep -v ' progress \[' "$root/b.log" | sed 's/^/    /'
grep -q "written whole under a new name" "$root/b.log" || fail "the archive was not written anew for a reader holding on"
"${compare[@]}" --campaign "$root/ref.h5" "$b" || fail "campaign 2 differs from the reference"

fault_test_end "PASS: status, h5py and figures read the running campaign; readers holding the archive never stopped it"
