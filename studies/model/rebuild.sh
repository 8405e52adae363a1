#!/usr/bin/env bash
# The model study (issue 36), from nothing or resumed: the same command goes on where it stopped.
#   studies/model/rebuild.sh [CAMPAIGN_DIR]        run what is missing, then the tables
#   studies/model/rebuild.sh --tables [CAMPAIGN_DIR]  only the tables, from what is stored
# 1. steady_state_phi0648, steady_state_mu_d005: 10 revolutions at the two failing points on two
#    ranks each (the master runs jobs too), niced, keeping every 500 time units' state;
# 2. scene_phi0648: the candidates that change the scene, their own 5 revolutions;
# 3. the screen: each run-only candidate from the phi 0.648 packings' kept state (screen.py);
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
  for s in steady_state_phi0648 steady_state_mu_d005 scene_phi0648; do
    STICKSLIP_BIN=$bin nice -n 19 "$top/cluster/run-campaign" "$here/sweeps/$s.json" "$dir/$s.h5" 2 --keep-states 500
  done
  STICKSLIP_BIN=$bin "$here/screen.py" "$here/sweeps/screen_phi0648.json" "$dir" --lanes 2 > "$here/results/screen_phi0648.csv"
fi
for s in steady_state_phi0648 steady_state_mu_d005 scene_phi0648; do
  [[ -f $dir/$s.h5 ]] && "$bin" windows "$dir/$s.h5" --window 0.5 > "$here/results/${s}_windows.md"
done
echo "rebuild: tables in $here/results"
