#!/usr/bin/env bash
# Rebuilds analysis/results/validation from nothing: sweeps/validation.json as one campaign
# (resumable: the same command goes on where it stopped), its stick-slip point first, then the
# table and figure.
#   analysis/results/validation/rebuild.sh [CAMPAIGN_DIR [RANKS]]     run, then draw
#   analysis/results/validation/rebuild.sh --draw-only [CAMPAIGN_DIR]  draw what is stored
# Stage 1 is the sweep cut to phi 0.7724, mu_d_pb 0.36 (40 of its 120 jobs, the same job ids), so
# that one point reaches a verdict before the whole sweep's 45 core-hours are spent; stage 2 then
# extends the same archive to the whole sweep.
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
mkdir -p "$dir"
archive=$dir/validation.h5
if ! $draw_only; then
  stage1=$dir/validation_stage1.json
  python3 - "$top/sweeps/validation.json" "$stage1" <<'PY'
import json, sys
sweep = json.load(open(sys.argv[1]))
grids = []
for g in sweep["grids"]:
    if g["phi"] != 0.7724:
        continue
    g = dict(g, mu_d_pb=0.36)
    if g not in grids:
        grids.append(g)
sweep["grids"] = grids
sweep["description"] = "Stage 1 of the validation: its stick-slip point only. " + sweep["description"]
json.dump(sweep, open(sys.argv[2], "w"), indent=1)
PY
  "$top/cluster/run-campaign" "$stage1" "$archive" "$ranks"
  "$top/cluster/run-campaign" "$top/sweeps/validation.json" "$archive" "$ranks"
fi
[[ -f $archive ]] || { echo "rebuild: no $archive yet" >&2; exit 1; }
"$top/analysis/validation" "$archive" -o "$top/analysis/results/validation"
