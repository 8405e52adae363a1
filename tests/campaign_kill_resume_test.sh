#!/usr/bin/env bash
# Resume without loss (README, "Campaigns": nothing lost, nothing twice): an mpirun campaign
# SIGKILLed again and again at random moments, then run to completion, gives the same archive as
# a campaign never interrupted.
#
#   tests/campaign_kill_resume_test.sh BUILD/stickslip
#
# 1. A reference archive from one uninterrupted `mpirun -np 3 ... campaign` of a 60-job sweep.
# 2. 12 trials: start the campaign on a second archive in a session of its own (setsid), sleep a
#    random 0.2-3 s, SIGKILL every process of that session at once (mpirun and its ranks, which
#    Open MPI puts in process groups of their own), go on.
# 3. 6 kills aimed at the archive write: start, wait for a new run file to appear, sleep a random
#    0.05-0.5 s (the master is then adding that run to the archive), SIGKILL; twice more, kill
#    0-20 ms after the archive file itself changes.
# 4. Run to completion; the archive must equal the reference (compare_archives.py --campaign),
#    h5dump -H must read it, every job must be stored exactly once. When the jobs run out before
#    the kills do (a fast machine), that round is finished and checked so, and a new one starts.
# 5. 6 kills of a campaign of long jobs that checkpoint every 0.2 s, each a random 0-1 s after a
#    checkpoint file changed; then to completion, equal to its own uninterrupted reference.
# The random sleeps come from $RANDOM seeded with KILL_SEED (printed; set it to repeat a run).
# Takes about a minute and a half on 2 cores. KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
compare=("$python" "$here/compare_archives.py")
seed=${KILL_SEED:-$(($(date +%s%N) / 1000 % 32768))}
RANDOM=$seed
echo "random seed $seed (KILL_SEED=$seed $0 $* repeats these sleeps)"

root=$(mktemp -d /tmp/campaign_kill.XXXXXX)
# A copy of the binary under test: a rebuild while the test runs must not swap it midway.
cp "$1" "$root/stickslip" || exit 1
bin=$root/stickslip
pid=""  # the campaign running now, if any
source "$here/session_kill.sh"
# kill_campaign SID [PIDS]: kill_session, and forget the campaign if it was the one running.
kill_campaign() {
  kill_session "$@"
  [[ $1 == "$pid" ]] && pid=""
  return 0
}
cleanup() {
  [[ -n $pid ]] && kill_campaign "$pid" > /dev/null
  if [[ ${KEEP:-0} == 1 ]]; then echo "kept $root"; else rm -rf "$root"; fi
}
trap cleanup EXIT

mpirun=(mpirun -np 3 --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)

problems=()
problem() {
  echo "PROBLEM: $*"
  problems+=("$*")
}

# 3 x 2 points x 10 seeds = 60 jobs of a quarter of a second of one core.
cat > "$root/sweep.json" <<'JSON'
{
  "name": "kill-resume",
  "description": "campaign_kill_resume_test.sh: small cell, short jobs",
  "seeds": 10,
  "defaults": {
    "phi": 0.7, "steps": 3000, "velocity_iterations": 10, "position_iterations": 5,
    "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
             "outer": {"radius": 10.0, "count": 80, "side": 0.683},
             "intruder_orbit_radius": 7.0}
  },
  "grids": [{"mu_d_pb": [0.1, 0.2, 0.3], "mu_s_pb": [0.5, 0.8]}],
  "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5}
}
JSON
sweep=$root/sweep.json
work=$root/work
mkdir -p "$root/ref" "$work"

dry_ids=$root/dry.ids ref_archive=$root/ref/a.h5 campaign_args=()
"$bin" campaign "$sweep" -o "$root/dry.h5" --dry-run | grep -oE '^[0-9a-f]{16}\b' | sort > "$dry_ids"
n_jobs=$(wc -l < "$dry_ids")
echo "sweep: $n_jobs jobs"

t0=$SECONDS
if ! "${mpirun[@]}" "$bin" campaign "$sweep" -o "$root/ref/a.h5" > "$root/ref.log" 2>&1; then
  tail -20 "$root/ref.log"
  echo "FAIL: the reference campaign failed"
  exit 1
fi
echo "reference campaign: $((SECONDS - t0)) s"

stored_count() { ls "$work/a.h5.runs" 2>/dev/null | grep -cE '^[0-9a-f]{16}\.h5$'; }
alive() {
  local state
  state=$(ps -o stat= -p "$1" 2>/dev/null) && [[ $state != Z* ]]
}
random_sleep() {  # random_sleep MIN_MS MAX_MS; prints the seconds slept
  local ms=$(($1 + RANDOM % ($2 - $1 + 1)))
  local s
  s=$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))
  sleep "$s"
  echo "$s"
}
start_campaign() {
  last_start=$1
  echo "=== $1" >> "$root/trials.log"
  setsid "${mpirun[@]}" "$bin" campaign "$sweep" -o "$work/a.h5" "${campaign_args[@]}" >> "$root/trials.log" 2>&1 &
  pid=$!
}
# A campaign that ended before its kill: it must have succeeded (all stored).
ended_by_itself() {
  local rc=0
  wait "$pid" || rc=$?
  pid=""
  if [[ $rc != 0 ]]; then
    problem "$1: the campaign exited $rc on its own; its output:"
    awk -v m="=== $last_start" '$0 == m {on = 1} on' "$root/trials.log" | grep -v ' progress \[' | tail -40 | sed 's/^/    /'
  fi
}

# Runs the campaign of this round to completion and checks it against the reference: the same
# runs, bit for bit; h5dump reads it; every job stored exactly once. Then a new round starts
# from nothing, so that on a fast machine no kill is spent on a finished campaign.
round=1
finish_round() {
  local t0=$SECONDS log=$root/final-$round.log status leftover
  echo "round $round: $(h5dump -H "$work/a.h5" > /dev/null 2>&1 && echo 'archive readable' || echo 'archive not readable (to be rebuilt)')" \
       "after the last kill, $(ls "$work/a.h5.runs" 2>/dev/null | grep -cvE '^([0-9a-f]{16}\.h5|sweep\.json)$') other file(s) in the run folder"
  if ! timeout 180 "${mpirun[@]}" "$bin" campaign "$sweep" -o "$work/a.h5" > "$log" 2>&1; then
    tail -30 "$log"
    problem "round $round: the campaign to completion failed"
  fi
  echo "round $round: run to completion in $((SECONDS - t0)) s: $(grep -E 'to run on|archive' "$log" | head -3 | tr '\n' ' ')"
  if [[ -f $work/a.h5 ]]; then
    "${compare[@]}" --campaign "$ref_archive" "$work/a.h5" || problem "round $round: the resumed archive differs from the reference"
    h5dump -H "$work/a.h5" > /dev/null 2>&1 || problem "round $round: h5dump -H cannot open the resumed archive"
    "$python" -c 'import sys, h5py; print("\n".join(sorted(h5py.File(sys.argv[1], "r")["runs"])))' "$work/a.h5" \
      > "$root/archive.ids" || problem "round $round: h5py cannot read the resumed archive"
    diff "$dry_ids" "$root/archive.ids" > /dev/null || problem "round $round: archive run ids differ from the sweep's jobs"
    status=$("$bin" status "$work/a.h5")
    grep -qE "jobs $n_jobs: done $n_jobs +failed 0 +unstable 0 +pending 0" <<< "$status" \
      || problem "round $round: status: $(head -2 <<< "$status")"
  else
    problem "round $round: no archive after the campaign to completion"
  fi
  ls "$work/a.h5.runs" | grep -E '^[0-9a-f]{16}\.h5$' | sed 's/\.h5$//' | sort > "$root/stored.ids"
  diff "$dry_ids" "$root/stored.ids" > /dev/null || problem "round $round: run files are not exactly the sweep's jobs, once each"
  leftover=$(ls "$work/a.h5.runs" | grep -vE '^([0-9a-f]{16}\.h5|sweep\.json)$')
  [[ -z $leftover ]] || echo "NOTE: round $round: files left in the run folder after completion: $(echo $leftover)"
  [[ ${KEEP:-0} == 1 ]] && mv "$work" "$root/round-$round" || rm -rf "$work"
  mkdir -p "$work"
  round=$((round + 1))
}

# Did the last kill leave the archive unreadable (a kill inside an archive write)?
damaged=0
check_archive() {
  note=""
  if [[ -e $work/a.h5 ]] && ! h5dump -H "$work/a.h5" > /dev/null 2>&1; then
    damaged=$((damaged + 1)) note=" (archive left unreadable)"
  fi
}

kills=0 mid=0 archive_kills=0
t0=$SECONDS
for trial in $(seq 12); do
  ((round > 1 || trial > 1)) && (($(stored_count) >= n_jobs)) && finish_round
  before=$(stored_count)
  start_campaign "round $round, trial $trial"
  slept=$(random_sleep 200 3000)
  if alive "$pid"; then
    kill_campaign "$pid"
    check_archive
    kills=$((kills + 1))
    if (($(stored_count) < n_jobs)); then mid=$((mid + 1)) where="mid-campaign"; else where="after the last job"; fi
  else
    where="not killed: the campaign had ended" note=""
    ended_by_itself "trial $trial"
  fi
  echo "trial $trial: slept ${slept} s, $where; run files $before -> $(stored_count)$note"
done
# Kills aimed at the archive write. Kills 1-4: a random 0.05-0.5 s after a new run file appears
# (the master then adds it to the archive). Kills 5-6: a random 0-20 ms after the archive
# itself changes on disk, i.e. while the master is writing it.
archive_stamp() { stat -c '%.9Y %s' "$work/a.h5" 2>/dev/null; }
for trial in $(seq 6); do
  # Kills 5-6 wait for a run file and then for the archive to change again: keep 3 jobs to go.
  (($(stored_count) >= n_jobs - 3)) && finish_round
  before=$(stored_count)
  # The campaign rewrites the archive as it starts (check or rebuild): watch only after that.
  start_campaign "round $round, archive kill $trial"
  appeared=0
  for _ in $(seq 3000); do  # up to 30 s for the next run file
    (($(stored_count) > before)) && appeared=1 && break
    alive "$pid" || break
    sleep 0.01
  done
  ranks=()
  if ((appeared && trial > 4)); then
    read -ra ranks <<< "$(session_pids "$pid" | tr '\n' ' ')"
    appeared=0 stamp=$(archive_stamp)
    for _ in $(seq 6000); do  # up to 30 s for the archive to change after a later run file
      [[ $(archive_stamp) != "$stamp" ]] && appeared=1 && break
      alive "$pid" || break
      sleep 0.005
    done
  fi
  if ((!appeared)); then
    if alive "$pid"; then
      kill_campaign "$pid"
      kills=$((kills + 1))
      problem "archive kill $trial: the run file or archive change it waits for never came"
    else  # the jobs ran out first (a fast machine, or the runs of this round nearly done)
      ended_by_itself "archive kill $trial"
      echo "archive kill $trial: the campaign ended before the write it waits for"
    fi
    continue
  fi
  if ((trial <= 4)); then slept=$(random_sleep 50 500) trigger="a run file appeared"
  else slept=$(random_sleep 0 20) trigger="the archive changed"; fi
  if alive "$pid"; then
    kill_campaign "$pid" "${ranks[@]}"
    check_archive
    kills=$((kills + 1)) archive_kills=$((archive_kills + 1))
    (($(stored_count) < n_jobs)) && mid=$((mid + 1))
    echo "archive kill $trial: ${slept} s after $trigger; run files $before -> $(stored_count)$note"
  else
    ended_by_itself "archive kill $trial"
    echo "archive kill $trial: the campaign ended within ${slept} s after $trigger"
  fi
done
echo "kills: $kills SIGKILLs in $((SECONDS - t0)) s, $mid of them mid-campaign, $archive_kills aimed at the archive write;" \
     "$damaged left the archive unreadable"
((kills >= 10)) || problem "only $kills kills landed (at least 10 wanted)"
((archive_kills >= 2)) || problem "only $archive_kills kills aimed at the archive write (at least 2 wanted)"
finish_round

# Phase 2: long jobs with save points every 1000 steps and a checkpoint every 0.2 s of wall
# time; each SIGKILL lands a random 0-1 s after a checkpoint file changed, so some land while
# one is written. Resumed jobs must go on from their checkpoints and end bit for bit like the
# uninterrupted reference (which never writes a checkpoint: the default is every 600 s).
cat > "$root/long.json" <<'JSON'
{
  "name": "kill-resume-checkpoints",
  "seeds": 3,
  "defaults": {
    "phi": 0.7, "steps": 30000, "save_interval": 1000, "velocity_iterations": 10, "position_iterations": 5,
    "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
             "outer": {"radius": 10.0, "count": 80, "side": 0.683},
             "intruder_orbit_radius": 7.0}
  },
  "grids": [{"mu_d_pb": 0.3, "mu_s_pb": [0.5, 0.8]}],
  "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5}
}
JSON
sweep=$root/long.json dry_ids=$root/long.ids ref_archive=$root/ref-long/a.h5 campaign_args=(--checkpoint-seconds 0.2)
"$bin" campaign "$sweep" -o "$root/dry.h5" --dry-run | grep -oE '^[0-9a-f]{16}\b' | sort > "$dry_ids"
n_jobs=$(wc -l < "$dry_ids")
mkdir -p "$root/ref-long"
t0=$SECONDS
"${mpirun[@]}" "$bin" campaign "$sweep" -o "$ref_archive" > "$root/ref-long.log" 2>&1 \
  || { tail -20 "$root/ref-long.log"; echo "FAIL: the checkpoint reference campaign failed"; exit 1; }
echo "checkpoint phase: $n_jobs jobs of 30000 steps; reference campaign: $((SECONDS - t0)) s"
checkpoint_stamp() { ls -l --time-style=+%s.%N "$work/a.h5.runs" 2>/dev/null | grep checkpoint | md5sum; }
: > "$root/trials.log"
checkpoint_kills=0
t0=$SECONDS
for trial in $(seq 6); do
  (($(stored_count) >= n_jobs - 1)) && finish_round
  before=$(stored_count)
  start_campaign "round $round, checkpoint kill $trial"
  stamp=$(checkpoint_stamp) changed=0
  for _ in $(seq 1200); do  # up to 60 s for a checkpoint to be written
    [[ $(checkpoint_stamp) != "$stamp" ]] && changed=1 && break
    alive "$pid" || break
    sleep 0.05
  done
  slept=$(random_sleep 0 1000)
  if ((changed)) && alive "$pid"; then
    kill_campaign "$pid"
    kills=$((kills + 1)) checkpoint_kills=$((checkpoint_kills + 1)) mid=$((mid + 1))
    echo "checkpoint kill $trial: ${slept} s after a checkpoint changed; run files $before -> $(stored_count)," \
         "checkpoint files $(ls "$work/a.h5.runs" | grep -c checkpoint)"
  elif alive "$pid"; then
    kill_campaign "$pid"
    problem "checkpoint kill $trial: no checkpoint was written"
  else
    ended_by_itself "checkpoint kill $trial"
    echo "checkpoint kill $trial: the campaign ended first"
  fi
done
resumed=$(grep -c "resuming from the checkpoint" "$root/trials.log")
unused=$(grep -c "checkpoint not used" "$root/trials.log")
echo "checkpoint kills: $checkpoint_kills in $((SECONDS - t0)) s; $resumed job start(s) resumed from a checkpoint," \
     "$unused checkpoint(s) reported damaged and skipped"
((resumed >= 1)) || problem "no job resumed from a checkpoint after the checkpoint kills"
grep "checkpoint not used" "$root/trials.log" | sort | uniq -c | head -5
finish_round
if grep -q "resuming from the checkpoint" "$root/final-$((round - 1)).log"; then resumed=$((resumed + 1)); fi
echo "total: $kills SIGKILLs, $mid mid-campaign, $archive_kills aimed at the archive write, $checkpoint_kills after a checkpoint write"

if ((${#problems[@]})); then
  echo "FAIL: ${#problems[@]} problem(s): ${problems[*]}"
  [[ ${KEEP:-0} == 1 ]] || echo "(KEEP=1 KILL_SEED=$seed keeps the folder to look at)"
  exit 1
fi
echo "PASS: $kills kills ($mid mid-campaign, $archive_kills at the archive write, $damaged left it unreadable," \
     "$checkpoint_kills after a checkpoint write) over $((round - 1)) round(s), each archive equal to its reference"
