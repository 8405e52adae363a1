#!/usr/bin/env bash
# Rebuilds studies/paper_reduced from nothing: the paper's reduced sweeps as campaigns
# (resumable: the same command goes on where it stopped), then each one's figures and point
# table, in simulation units and in the experiment's.
#   studies/paper_reduced/rebuild.sh [CAMPAIGN_DIR [RANKS]]     run, then draw
#   studies/paper_reduced/rebuild.sh --draw-only [CAMPAIGN_DIR]  draw what is stored
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
draw_only=false
[[ ${1:-} == --draw-only ]] && { draw_only=true; shift; }
dir=${1:-$top/../campaigns}
ranks=${2:-$(nproc)}
# mu_d first: its 8 points all run 2.5 revolutions (one session's work on 2 cores) and span both
# bases at phi 0.7724, which three later sweeps reuse; seeds 2 and 3 at mu_d_pb 0.02 and 0.05
# (added 2026-12-20, for claim 13) run first when it resumes.
sweeps=(mu_d_reduced phi_frictional_reduced phi_frictionless_reduced mu_s_reduced phi_frictionless_mu_s0)
results=$top/studies/paper_reduced
# Each sweep's slim copy (stickslip slim: the archive without its time series) is committed
# here, so the claims can be rebuilt when the campaign folder is gone.
slim=$results/archives
mkdir -p "$dir" "$slim"
if ! $draw_only; then
  # The sweeps share points (phi 0.7724 at mu_d_pb 0.36 and at 0, mu_s_pb 1.0: three sweeps each):
  # each campaign takes the runs the earlier ones already did (--reuse) instead of running them again.
  done_before=()
  for s in "${sweeps[@]}"; do
    # Done means every job of the sweep as it is now (it may have grown since its slim copy).
    if [[ ! -e $dir/$s.h5.runs ]] && "${STICKSLIP_BIN:-$top/build/stickslip}" campaign "$results/sweeps/$s.json" \
         -o "$dir/$s.h5" --dry-run | grep -oE '^[0-9a-f]{16} ' \
         | "${STICKSLIP_BIN:-$top/build/stickslip}" slim --all-done "$slim/$s.h5" --jobs - 2> /dev/null; then
      echo "rebuild: $s: every job is done in $slim/$s.h5 and $dir holds none of it: not run again" \
           "(remove that slim copy to run it)"
      continue
    fi
    # Its slim copy last: the done runs only it still holds (the campaign folder lost) are not run
    # again; they come without their series (stickslip campaign --reuse).
    from_slim=()
    [[ -f $slim/$s.h5 ]] && from_slim=(--reuse "$slim/$s.h5")
    "$top/cluster/run-campaign" "$results/sweeps/$s.json" "$dir/$s.h5" "$ranks" "${done_before[@]}" "${from_slim[@]}"
    done_before+=(--reuse "$dir/$s.h5")
  done
fi
# The sweeps' analysis spans the force PDF over 0-2000 m g (at phi 0.7824 93% of the samples lie
# above the default 400), so the figures are drawn from the archives as they are.
for s in "${sweeps[@]}"; do
  [[ -f $dir/$s.h5 ]] || { echo "rebuild: no $dir/$s.h5: figures as committed" >&2; continue; }
  out=$results/$s
  "$top/analysis/figures" "$dir/$s.h5" -o "$out" > /dev/null
  "$top/analysis/figures" "$dir/$s.h5" -o "$out/lab_units" --lab-units > /dev/null
  "${STICKSLIP_BIN:-$top/build/stickslip}" slim "$dir/$s.h5" -o "$slim/$s.h5" > /dev/null
  # Each run's windows (C++, stickslip windows): half revolution by half revolution, then the
  # analysed window (from revolution 1, the sweeps' skip_revolutions, to the end); its columns
  # "below threshold" and "near drive" are the shares this table is read for.
  { "${STICKSLIP_BIN:-$top/build/stickslip}" windows "$dir/$s.h5" --window 0.5
    echo
    "${STICKSLIP_BIN:-$top/build/stickslip}" windows "$dir/$s.h5" --from 1 --window 10
  } > "$out/stuck_by_half_revolution.md"
  /usr/bin/python3 "$results/slip_ringdown.py" "$dir/$s.h5" > "$out/slip_ringdown.md"
  echo "rebuild: $out"
done
# The claims, from every archive there is, else its committed slim copy; a one-seed point's
# error bar includes the packing-to-packing spread the validation's reference shows.
archives=()
for s in "${sweeps[@]}"; do
  if [[ -f $dir/$s.h5 ]]; then archives+=("$dir/$s.h5")
  elif [[ -f $slim/$s.h5 ]]; then archives+=("$slim/$s.h5")
  fi
done
# Without the validation's archive (lost with the campaign folder on 2026-12-20), the spread it
# gave, as committed.
validation=(--spread "$top/studies/validation/packing_spread.json")
[[ -f $dir/validation.h5 ]] && validation=(--validation "$dir/validation.h5")
if ((${#archives[@]})); then
  "$results/measure_claims" "${archives[@]}" -o "$results" "${validation[@]}"
fi
