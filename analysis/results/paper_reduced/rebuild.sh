#!/usr/bin/env bash
# Rebuilds analysis/results/paper_reduced from nothing: the paper's reduced sweeps as campaigns
# (resumable: the same command goes on where it stopped), then each one's figures and point
# table, in simulation units and in the experiment's.
#   analysis/results/paper_reduced/rebuild.sh [CAMPAIGN_DIR [RANKS]]     run, then draw
#   analysis/results/paper_reduced/rebuild.sh --draw-only [CAMPAIGN_DIR]  draw what is stored
# (not while a campaign runs on an archive: its re-analysis waits for the session's end)
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
sweeps=(phi_frictional_reduced mu_d_reduced phi_frictionless_reduced mu_s_reduced phi_frictionless_mu_s0)
mkdir -p "$dir"
if ! $draw_only; then
  for s in "${sweeps[@]}"; do
    "$top/cluster/run-campaign" "$top/sweeps/$s.json" "$dir/$s.h5" "$ranks"
  done
fi
# The sweeps keep the default force PDF range, 0-400 m g; at phi 0.7824 93% of the force samples
# lie above it (up to 1883 m g). The figures are drawn from a re-analysis to 0-2000 m g in bins
# of 5 m g (`stickslip analyze -o`, the sweep's other settings kept), not from the archive itself.
bin=${STICKSLIP_BIN:-$top/build/stickslip}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for s in "${sweeps[@]}"; do
  [[ -f $dir/$s.h5 ]] || { echo "rebuild: no $dir/$s.h5 yet" >&2; continue; }
  out=$top/analysis/results/paper_reduced/$s
  drawn=$scratch/$s.h5
  "$bin" analyze "$dir/$s.h5" -o "$drawn" --force-max 2000 --force-bins 400 > /dev/null 2> "$scratch/log" \
    || { cat "$scratch/log" >&2; exit 1; }
  "$top/analysis/figures" "$drawn" -o "$out" > /dev/null
  "$top/analysis/figures" "$drawn" -o "$out/lab_units" --lab-units > /dev/null
  echo "rebuild: $out"
done
