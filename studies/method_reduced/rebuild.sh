#!/usr/bin/env bash
# Rebuilds studies/method_reduced: its sweep as a campaign (resumable: the same command goes on
# where it stopped; about 3 h on 2 cores), then the method chart, its table and the stability map.
#   studies/method_reduced/rebuild.sh [CAMPAIGN_DIR [RANKS]]       run, then draw
#   studies/method_reduced/rebuild.sh --draw-only [CAMPAIGN_DIR]   draw what is stored
# STICKSLIP_BIN picks the binary (default build/stickslip).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
archive=$dir/method_reduced.h5
mkdir -p "$dir"
$draw_only || "$top/cluster/run-campaign" "$here/sweeps/method_reduced.json" "$archive" "$ranks"
[[ -f $archive ]] || { echo "rebuild: no $archive: the chart stays as committed" >&2; exit 1; }
"$top/analysis/method_chart" "$archive" -o "$here"
