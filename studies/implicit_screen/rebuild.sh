#!/usr/bin/env bash
# Rebuilds studies/implicit_screen: its sweep as a campaign (resumable: the same command goes on
# where it stopped; about 1.2 h on 2 cores), then its table and figure against the default method.
#   studies/implicit_screen/rebuild.sh [CAMPAIGN_DIR [RANKS]]       run, then draw
#   studies/implicit_screen/rebuild.sh --draw-only [CAMPAIGN_DIR]   draw what is stored
# STICKSLIP_BIN picks the binary (default build/stickslip).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
archive=$dir/implicit_screen.h5
mkdir -p "$dir"
$draw_only || "$top/cluster/run-campaign" "$here/sweeps/implicit_screen.json" "$archive" "$ranks"
[[ -f $archive ]] || { echo "rebuild: no $archive: the table stays as committed" >&2; exit 1; }
"$top/analysis/validation" "$archive" -o "$here" \
  --reference '{"velocity_iterations": 5, "dt": 0.001, "basal_friction": "paper"}'
