#!/usr/bin/env bash
# Rebuilds analysis/results/validation from nothing: sweeps/validation.json as one campaign
# (resumable: the same command goes on where it stopped), its stick-slip point first, then the
# table and figure.
#   analysis/results/validation/rebuild.sh [CAMPAIGN_DIR [RANKS]]     run, then draw
#   analysis/results/validation/rebuild.sh --draw-only [CAMPAIGN_DIR]  draw what is stored
#   analysis/results/validation/rebuild.sh --stick-slip-point [CAMPAIGN_DIR [RANKS]]
#                                            run stages 1a and 1 only, then draw
# Stage 1 is the sweep cut to phi 0.7724, mu_d_pb 0.36 (40 of its 80 jobs, the same job ids), so
# that one point reaches a verdict before the whole sweep's 42 core-hours (by the estimate) are spent; stage 1a
# before it is that point's seeds 1 and 2 only (20 jobs), so that every setting has a first paired
# reading while the last two references (about 2.8 core-hours each) still wait. Each stage extends
# the same archive: a sweep may grow.
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
draw_only=false
whole_sweep=true
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
[[ ${1:-} == --stick-slip-point ]] && { whole_sweep=false; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
mkdir -p "$dir"
archive=$dir/validation.h5
if ! $draw_only; then
  python3 - "$top/sweeps/validation.json" "$dir" <<'PY'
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
description = sweep["description"]
sweep["description"] = "Stage 1 of the validation: its stick-slip point only. " + description
json.dump(sweep, open(sys.argv[2] + "/validation_stage1.json", "w"), indent=1)
sweep["seeds"] = [1, 2]
sweep["description"] = "Stage 1a of the validation: its stick-slip point, seeds 1 and 2. " + description
json.dump(sweep, open(sys.argv[2] + "/validation_stage1a.json", "w"), indent=1)
PY
  # A stage with nothing left to run is passed over: the archive may already hold a later one,
  # and a sweep that shrinks is refused.
  run_stage() {
    local plan
    plan=$("${STICKSLIP_BIN:-$top/build/stickslip}" campaign "$1" -o "$archive" --dry-run)
    grep -q ' to run$' <<<"$plan" || return 0
    "$top/cluster/run-campaign" "$1" "$archive" "$ranks"
  }
  run_stage "$dir/validation_stage1a.json"
  run_stage "$dir/validation_stage1.json"
  ! $whole_sweep || run_stage "$top/sweeps/validation.json"
fi
# The archive's slim copy (analysis/slim: no time series, which the table does not read) is
# committed, so the table can be redrawn when the campaign folder is gone; it is drawn from
# that copy only when the archive is missing.
results=$top/analysis/results/validation
slim=$results/archives/validation.h5
if [[ -f $archive ]]; then
  mkdir -p "$results/archives"
  "$top/analysis/slim" "$archive" -o "$slim" > /dev/null
elif [[ -f $slim ]]; then
  echo "rebuild: no $archive: drawn from its slim copy $slim" >&2
  archive=$slim
else
  echo "rebuild: no $archive yet" >&2
  exit 1
fi
"$top/analysis/validation" "$archive" -o "$results"
