#!/usr/bin/env bash
# A checkpoint outlives its campaign folder: copied alone into a new folder (no archive, no
# sweep.json, no other run), the same sweep resumes the job from it, and the run ends bit for
# bit like one never stopped. studies/validation/rebuild.sh keeps long runs'
# checkpoints in the repository this way, for a campaign folder that goes with its machine.
#
#   tests/checkpoint_moves_test.sh BUILD/stickslip
#
# KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
fault_test_setup "$1" checkpoint_moves

# One job of about 8 s, a save point every 1000 steps, a checkpoint every 0.2 s (below).
small_cell_sweep "$root/sweep.json" checkpoint-moves '"steps": 80000, "save_interval": 1000' \
  '"mu_d_pb": 0.3, "mu_s_pb": 0.8' '[1]'
"$bin" campaign "$root/sweep.json" -o "$root/ref.h5" > "$root/ref.log" 2>&1 || { tail "$root/ref.log"; exit 1; }
job=$(ls "$root/ref.h5.runs" | grep -oE '^[0-9a-f]{16}' | head -1)

# The first folder: stopped (SIGUSR1: save at the next save point, exit 3) once a checkpoint is in.
mkdir "$root/first"
"$bin" campaign "$root/sweep.json" -o "$root/first/a.h5" --checkpoint-seconds 0.2 > "$root/first.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  [[ -e $root/first/a.h5.runs/$job.checkpoint.h5 ]] && break
  sleep 0.02
done
sleep 2  # a few checkpoints on: a stop well inside the run
kill -USR1 "$pid"
wait "$pid"
rc=$?
((rc == 3)) || fail "the stopped campaign exited $rc, not 3"
[[ -e $root/first/a.h5.runs/$job.h5 ]] && fail "the job finished before it was stopped: nothing to move"
[[ -e $root/first/a.h5.runs/$job.checkpoint.h5 ]] || fail "no checkpoint after the stop"

# The second folder holds nothing but that checkpoint.
mkdir -p "$root/second/a.h5.runs"
cp "$root/first/a.h5.runs/$job.checkpoint.h5" "$root/second/a.h5.runs/"
"$bin" campaign "$root/sweep.json" -o "$root/second/a.h5" > "$root/second.log" 2>&1 \
  || { tail "$root/second.log"; fail "the campaign in the new folder failed"; }
step=$(grep -oE "job $job: resuming from the checkpoint at step [0-9]+" "$root/second.log" | grep -oE '[0-9]+$')
[[ -n $step && $step -gt 0 ]] || fail "the new folder's campaign did not resume from the checkpoint"
"${compare[@]}" "$root/second/a.h5" "$root/ref.h5" > /dev/null \
  || fail "the resumed run differs from the uninterrupted one"

# A kept state (campaign --keep-states) is one the run passed through: going on from it with
# `run --from` under the same job ends bit for bit like the campaign's own run.
"$bin" campaign "$root/sweep.json" -o "$root/kept.h5" --keep-states 40 > "$root/kept.log" 2>&1 \
  || { tail "$root/kept.log"; fail "the campaign keeping states failed"; }
kept=$(cd "$root/kept.h5.runs" && ls | grep -E "^$job\.state-[0-9]+\.h5$" | tr '\n' ' ')
[[ $kept == "$job.state-40000.h5 " ]] || fail "kept states: '$kept', not the one at step 40000"
"${compare[@]}" "$root/kept.h5" "$root/ref.h5" > /dev/null || fail "keeping states changed the run"
"$python" -c "import h5py, sys; print(h5py.File(sys.argv[1])['runs/$job'].attrs['job_json'])" \
  "$root/ref.h5" > "$root/job.json"
"$bin" run "$root/job.json" -o "$root/continued.h5" --from "$root/kept.h5.runs/$job.state-40000.h5" \
  > "$root/continued.log" 2>&1 || { tail "$root/continued.log"; fail "run --from the kept state failed"; }
# A kept state is read window by window like a run file: its series to step 40000 of 80000.
"$bin" windows "$root/kept.h5.runs/$job.state-40000.h5" --window 0.01 --csv > "$root/windows.csv" 2> "$root/windows.err" \
  || { cat "$root/windows.err"; fail "windows could not read the kept state"; }
grep -q "^$job.state-40000.h5:$job to step 40000," "$root/windows.csv" || fail "windows gave no row of the kept state"
# `run` analyses with the defaults; the sweep's analysis, as the campaign's run has it:
"$bin" analyze "$root/continued.h5" --skip-revolutions 0 --min-stick-duration 0.5 > /dev/null 2>&1 \
  || fail "the continued run could not be re-analysed"
"${compare[@]}" --single "$root/continued.h5" "$root/ref.h5" --ignore-attr from_state --ignore-attr steps_done \
  --ignore-attr builds || fail "the run from the kept state differs from the campaign's"
fault_test_end "PASS: a checkpoint at step $step of 80000, moved alone to a new folder, resumed there and ended equal to the uninterrupted run; the state kept at step 40000 went on to the same run"
