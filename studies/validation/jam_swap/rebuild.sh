#!/usr/bin/env bash
# Do the cheaper solvers hold a stick the reference's would not, or let go of one it holds? Two
# states of the validation's campaign runs at a save point, each continued for 300 time units
# under other velocity iterations (`stickslip run JOB --from STATE`):
#  - the default's seed 4 at t = 1200, jammed from t = 1020 to its end: under 5 (must repeat the
#    campaign's run bit for bit), 10 and 100 (the reference's) iterations;
#  - the reference's seed 3 at t = 600, in a stick it leaves at t = 690: under 5 and 10.
# Then the study that decides between them: the default's 4 runs at the save points t = 500 and
# 1000 (chosen by time alone), each continued under 100 iterations: which lets go first.
#   studies/validation/jam_swap/rebuild.sh [CAMPAIGN_DIR]
# About 40 core-minutes for the two swaps (40 more to make the reference's state if it is not
# kept in runs/), and 3.6 core-hours for the study: two lanes, each a swap and half the study.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../../.." && pwd)
bin=${STICKSLIP_BIN:-$top/build/stickslip}
campaigns=${1:-$top/../campaigns}
dir=$campaigns/jam_swap
# The campaign runs it starts from, copied here (and committed) from each run the campaign has
# stored, before anything runs: the campaign folder has been lost with the machine, and these
# five take 3.7 core-hours to run again. JAM_SWAP_RESULTS names another folder for runs/ and
# the table.
# The five were re-analysed (`stickslip analyze RUN -o NEW --skip-revolutions 0.5`, their
# settings) when C++ came to store the releases jam_swap.py reads: every dataset they held is unchanged.
results=${JAM_SWAP_RESULTS:-$here}
runs=$results/runs
mkdir -p "$runs"
defaults=(7cae88103c1f2b1e 325c90dbe66ce3cf 8a91e255a8d8ee90 8b1ff6b82a162a59)   # the default, seeds 1-4
reference_s3=a82a000264e2937c
for id in "${defaults[@]}" $reference_s3; do
  [[ -f $runs/$id.h5 ]] || cp -p "$campaigns/validation.h5.runs/$id.h5" "$runs/" 2> /dev/null || missing+=" $id"
done
[[ -z ${missing:-} ]] || { echo "jam_swap: the validation campaign has not stored run(s)$missing yet (stage 1)" >&2; exit 1; }
mkdir -p "$dir"
# swap NAME RUN_ID TIME ITERATIONS...: the run's job, its state at TIME, a continuation per count.
swap() {
  local name=$1 id=$2 time=$3; shift 3
  /usr/bin/python3 - "$runs/$id.h5" "$dir/$name" "$time" "$@" <<'PY'
import json, sys, h5py
f = h5py.File(sys.argv[1], "r")
job = json.loads(next(iter(f["runs"].values())).attrs["job_json"])
json.dump(job, open(f"{sys.argv[2]}.json", "w"), indent=1)
steps = round(float(sys.argv[3]) / job["dt"]) + 300_000   # 300 time units on
for vi in sys.argv[4:]:
    json.dump(dict(job, velocity_iterations=int(vi), steps=steps), open(f"{sys.argv[2]}_vi{vi}.json", "w"), indent=1)
PY
  # A state kept in runs/ is the campaign's checkpoint at that save point: the state --make-state
  # saves there, as resuming is bit for bit (reference_s3_t600_state.h5, 40 core-minutes); or
  # one --make-state made, whose 5-iteration continuation repeated its run bit for bit
  # (default_s4_t1200_state.h5, 10 core-minutes).
  local state=$dir/${name}_state.h5
  [[ -f $runs/${name}_state.h5 ]] && state=$runs/${name}_state.h5
  [[ -f $state ]] || "$bin" bench --make-state "$state" --job "$dir/$name.json" --make-state-time "$time"
  for vi in "$@"; do
    [[ -f $dir/${name}_vi$vi.h5 ]] || "$bin" run "$dir/${name}_vi$vi.json" -o "$dir/${name}_vi$vi.h5" --from "$state" > /dev/null
  done
}
study=()
for t in 500 1000; do
  for id in "${defaults[@]}"; do study+=("$runs/$id.h5:$dir/study_${id:0:6}_t${t}_vi100.h5"); done
done
# study_lane SEED_INDEX...: those seeds' states at t = 500 and 1000 under 100 iterations.
study_lane() { for i in "$@"; do for t in 500 1000; do swap "study_${defaults[i]:0:6}_t$t" "${defaults[i]}" "$t" 100; done; done; }
( swap default_s4_t1200 8b1ff6b82a162a59 1200 5 100 10; study_lane 0 1 ) &
first=$!
( swap reference_s3_t600 $reference_s3 600 5 10; study_lane 2 3 ) &
second=$!
wait "$first"
wait "$second"
{
  echo "# Jams and sticks, continued under other solvers"
  echo
  echo "Made by \`studies/validation/jam_swap/rebuild.sh ../campaigns\`. Over the 300 time units after the state: the fraction of samples below the stick threshold, how far the intruder advanced, the largest spring force, and when it first advanced more than 0.05 rad (released)."
  echo
  /usr/bin/python3 "$here/jam_swap.py" swap "The default's jam (seed 4), from t = 1200" "$runs/8b1ff6b82a162a59.h5" \
    "$dir"/default_s4_t1200_vi{5,10,100}.h5
  /usr/bin/python3 "$here/jam_swap.py" swap "The reference's stick (seed 3), from t = 600" "$runs/$reference_s3.h5" \
    "$dir"/reference_s3_t600_vi{5,10}.h5
  /usr/bin/python3 "$here/jam_swap.py" study "The default's runs at t = 500 and 1000, continued under 100 iterations" \
    "${study[@]}"
} > "$dir/jam_swap.md"
mv "$dir/jam_swap.md" "$results/jam_swap.md"   # whole, or the one before stays
echo "$results/jam_swap.md"
