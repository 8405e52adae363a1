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
# 4. the screens' tables in results/ (the windows tables name their own command).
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
# The window-by-window tables (results/*_windows.md) are read from checkpoints and kept states
# while their campaigns run, so each names the `stickslip windows` command that made it and is
# redrawn by hand; an archive holds a run only once it is done.
# The screens' ranking tables, each in the noise floors of its own point.
declare -A point=([screen_phi0648_half]="phi 0.648, mu_d_pb 0.36, mu_s_pb 1"
                  [screen_mu_d005_half]="phi 0.7724, mu_d_pb 0.05, mu_s_pb 1"
                  [screen_phi07724_half]="phi 0.7724, mu_d_pb 0.36, mu_s_pb 1")
declare -A cost=([screen_phi0648_half]="--cost $here/results/cost_phi0648.md")
for s in "${!point[@]}"; do
  [[ -s $dir/$s.csv ]] && cp "$dir/$s.csv" "$here/results/$s.csv"
  [[ -s $here/results/$s.csv ]] || continue
  command="studies/model/screen_table.py studies/model/results/$s.csv --point \"${point[$s]}\" ${cost[$s]:-}"
  { /usr/bin/python3 -c 'import json, sys; print("# " + sys.argv[2] + "\n\n" + json.load(open(sys.argv[1]))["description"])' \
      "$here/sweeps/$s.json" "$s"
    echo
    echo "Made by \`${command//$here/studies/model}\` (rebuild.sh --tables), from the CSV of \`stickslip windows\` over"
    echo "the continuations and the reference (screen.py). \"d\" is the paired deviation from the model as built"
    echo "over the same window, its 90% interval in noise floors (t with n - 1 degrees of freedom: 6.31 for 2 packings)."
    echo
    "$here/screen_table.py" "$here/results/$s.csv" --point "${point[$s]}" ${cost[$s]:-}
  } > "$here/results/$s.md"
done
# Claim 8's creep ratio per candidate, once both screens have their tables.
if [[ -s $here/results/screen_phi0648_half.csv && -s $here/results/screen_phi07724_half.csv ]]; then
  { echo "# Claim 8's creep ratio per candidate"
    echo
    echo "Made by \`studies/model/creep_ratio.py studies/model/results/screen_phi0648_half.csv studies/model/results/screen_phi07724_half.csv\`"
    echo "(rebuild.sh --tables). The paper has the frictional creep independent of phi: a ratio of 1."
    echo
    "$here/creep_ratio.py" "$here/results/screen_phi0648_half.csv" "$here/results/screen_phi07724_half.csv"
  } > "$here/results/creep_ratio.md"
fi
echo "rebuild: tables in $here/results"
