#!/usr/bin/env bash
# The model study (issue 36), from nothing or resumed: the same command goes on where it stopped.
#   studies/model/rebuild.sh [CAMPAIGN_DIR]        run what is missing, then the tables
#   studies/model/rebuild.sh --tables [CAMPAIGN_DIR]  only the tables, from what is stored
# 1. steady_state_phi0648, steady_state_mu_d005, steady_state_phi07724: 10 revolutions at the
#    failing points and at the dense end of claim 8 on two ranks each (the master runs jobs too),
#    niced, keeping every 500 time units' state;
# 2. scene_phi0648, author_conventions_phi0648: the candidates that change the scene, their own
#    runs;
# 3. the screens: each run-only candidate from the packings' kept states (screen.py): half a
#    revolution at each point, then 2 revolutions at phi 0.648;
# 4. the tables in results/: the steady state window by window (stickslip windows), the screen.
# STICKSLIP_BIN picks the binary (default build/stickslip).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
tables_only=false
[[ ${1:-} == --tables ]] && { tables_only=true; shift; }
dir=${1:-$top/../campaigns/model}
bin=${STICKSLIP_BIN:-$top/build/stickslip}
mkdir -p "$dir" "$here/results"
export OMPI_MCA_rmaps_base_oversubscribe=1
if ! $tables_only; then
  for s in steady_state_phi0648 steady_state_mu_d005 steady_state_phi07724 scene_phi0648 author_conventions_phi0648; do
    STICKSLIP_BIN=$bin nice -n 19 "$top/cluster/run-campaign" "$here/sweeps/$s.json" "$dir/$s.h5" 2 --keep-states 500
  done
  for s in screen_phi0648_half screen_mu_d005_half screen_phi07724_half screen_phi0648; do
    STICKSLIP_BIN=$bin "$here/screen.py" "$here/sweeps/$s.json" "$dir" --lanes 2 > "$dir/$s.csv"
  done
fi
for s in steady_state_phi0648 steady_state_mu_d005 steady_state_phi07724 scene_phi0648 author_conventions_phi0648; do
  [[ -f $dir/$s.h5 ]] && "$bin" windows "$dir/$s.h5" --window 0.5 > "$here/results/${s}_windows.md"
done
echo "rebuild: tables in $here/results"
