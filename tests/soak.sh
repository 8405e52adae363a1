#!/usr/bin/env bash
# The long soak (README, "Soak"): one mpirun campaign killed at random moments, KILLS times, as a
# machine failure would kill it (every process at once: mpirun, each rank and its checker), and
# restarted each time; run to completion, it must equal bit for bit a campaign never killed.
#
#   tests/soak.sh BUILD/stickslip [KILLS]      (KILLS: 50 by default)
#
# The sweep is the demo's small cell (426 grains at phi 0.7724): 24 jobs of KILLS x 400 steps,
# with save points every 1000 steps and a checkpoint every 0.5 s, so kills land while jobs run, while
# checkpoints, run files and the archive are written, and at start-up. Each kill comes a random
# 0.2-4 s after a start, or a random 0-0.3 s after a run file or checkpoint appears or the
# archive changes (the $RANDOM sleeps are seeded with SOAK_SEED, printed). Should the campaign
# finish before the kills are spent, it is checked and a new round starts from nothing. Prints
# the kills, the rounds, the time and the comparison. ctest runs a short form (soak_short, 8
# kills); the long form is run by hand. KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
source "$here/session_kill.sh"
kills_wanted=${2:-50}
seed=${SOAK_SEED:-$(($(date +%s%N) / 1000 % 32768))}
RANDOM=$seed
echo "soak: $kills_wanted kills, random seed $seed (SOAK_SEED=$seed repeats the sleeps)"
fault_test_setup "$1" soak
sid=""
at_exit() { [[ -n $sid ]] && kill_session "$sid" > /dev/null; }

# Long enough that the kills come before the end (a kill and restart lets the ranks make about
# 8000 steps of progress here), short enough that jobs finish and are stored between kills.
steps=$((kills_wanted < 8 ? 3200 : kills_wanted * 400))
cat > "$root/sweep.json" <<JSON
{"name": "soak", "seeds": 8,
 "defaults": {"mu_d_pb": 0.36, "mu_s_pb": 1.0, "steps": $steps, "save_interval": 1000,
   "velocity_iterations": 10, "position_iterations": 10,
   "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
            "outer": {"radius": 14.0, "count": 112, "side": 0.683}, "intruder_orbit_radius": 9.0}},
 "grids": [{"phi": [0.6998, 0.7414, 0.7724]}],
 "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5, "force_max": 400.0}}
JSON
t0=$SECONDS
"${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$root/ref.h5" > "$root/ref.log" 2>&1 \
  || { tail "$root/ref.log"; echo "FAIL: the uninterrupted campaign failed"; exit 1; }
echo "uninterrupted campaign: $((SECONDS - t0)) s"
n_jobs=$(grep -oE '[0-9]+ jobs, ' "$root/ref.log" | head -1 | grep -oE '^[0-9]+')

work=$root/work
# What changes on disk when the campaign writes something: names, sizes and times.
disk_stamp() { ls -l --time-style=+%s.%N "$work" "$work/a.h5.runs" 2>/dev/null | md5sum; }
kills=0 rounds=0 ended=0 resumed=0
finish_round() {
  rounds=$((rounds + 1))
  "${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$work/a.h5" > "$root/final.log" 2>&1 \
    || fail "round $rounds: the campaign to completion failed: $(tail -3 "$root/final.log")"
  resumed=$((resumed + $(grep -c "resuming from the checkpoint" "$root/final.log")))
  "${compare[@]}" --campaign "$root/ref.h5" "$work/a.h5" \
    || fail "round $rounds: the archive differs from the uninterrupted campaign's"
  h5dump -H "$work/a.h5" > /dev/null 2>&1 || fail "round $rounds: h5dump cannot read the archive"
  leftover=$(find "$work" -name '*.tmp.*' -o -name '*.checkpoint.h5*')
  [[ -z $leftover ]] || fail "round $rounds: files left: $leftover"
  echo "round $rounds: $round_kills kills, then to completion: equal to the uninterrupted campaign"
  rm -rf "$work"
}

t0=$SECONDS
round_kills=0
mkdir -p "$work"
while ((kills < kills_wanted)); do
  if (($(stored "$work/a.h5.runs") >= n_jobs)); then finish_round; mkdir -p "$work"; round_kills=0; fi
  echo "=== kill $((kills + 1))" >> "$root/trials.log"
  setsid "${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$work/a.h5" --checkpoint-seconds 0.5 \
    >> "$root/trials.log" 2>&1 &
  sid=$!
  if ((RANDOM % 3)); then
    ms=$((200 + RANDOM % 3800)) trigger="after the start"
  else  # soon after the campaign writes something
    stamp=$(disk_stamp)
    for _ in $(seq 400); do [[ $(disk_stamp) != "$stamp" ]] && break; kill -0 $sid 2>/dev/null || break; sleep 0.01; done
    ms=$((RANDOM % 300)) trigger="after a write"
  fi
  sleep "$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))"
  if kill -0 $sid 2>/dev/null; then
    kill_session $sid || fail "processes survived a kill"
    kills=$((kills + 1)) round_kills=$((round_kills + 1))
    printf 'kill %d: %d ms %s, %d of %d runs stored\n' $kills $ms "$trigger" "$(stored "$work/a.h5.runs")" "$n_jobs"
  else
    wait $sid || fail "a campaign ended by itself with exit $?: $(grep -v progress "$root/trials.log" | tail -5)"
    ended=$((ended + 1))
  fi
  sid=""
done
resumed=$(grep -c "resuming from the checkpoint" "$root/trials.log")
unused=$(grep -c "checkpoint not used" "$root/trials.log")
finish_round
echo "soak: $kills kills in $((SECONDS - t0)) s over $rounds round(s) ($ended start(s) ended by themselves);" \
     "$resumed job start(s) resumed from a checkpoint, $unused checkpoint(s) found damaged and not used"
((failures)) && echo "(SOAK_SEED=$seed repeats this soak's sleeps)"
fault_test_end "PASS: every round equal, run by run and bit for bit, to the uninterrupted campaign"
