#!/usr/bin/env bash
# Is the default's jam (validation seed 4: stuck 0.995 from t = 1020 to the end, 797 m g mean
# force) the packing's or the solver's? The default's run is saved at its save point t = 1200, in
# the jam, and goes on from there for 300 time units under 5 (the default: must repeat the
# campaign's run bit for bit), 10 and 100 (the reference's) velocity iterations.
#   analysis/results/validation/jam_swap/rebuild.sh [CAMPAIGN_DIR]   # ~40 core-minutes
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../../../.." && pwd)
bin=${STICKSLIP_BIN:-$top/build/stickslip}
dir=${1:-$top/../campaigns}/jam_swap
archive_runs=${1:-$top/../campaigns}/validation.h5.runs
mkdir -p "$dir"
job=8b1ff6b82a162a59   # the default, seed 4, in sweeps/validation.json
/usr/bin/python3 - "$archive_runs/$job.h5" "$dir" <<'PY'
import json, sys, h5py
f = h5py.File(sys.argv[1], "r")
job = json.loads(next(iter(f["runs"].values())).attrs["job_json"])
json.dump(job, open(sys.argv[2] + "/default_s4.json", "w"), indent=1)
for vi in (5, 10, 100):
    json.dump(dict(job, velocity_iterations=vi, steps=1_500_000), open(f"{sys.argv[2]}/from1200_vi{vi}.json", "w"), indent=1)
PY
state=$dir/state_default_s4_t1200.h5
[[ -f $state ]] || "$bin" bench --make-state "$state" --job "$dir/default_s4.json" --make-state-time 1200
for vi in 5 100 10; do
  [[ -f $dir/from1200_vi$vi.h5 ]] || "$bin" run "$dir/from1200_vi$vi.json" -o "$dir/from1200_vi$vi.h5" --from "$state" > /dev/null
done
/usr/bin/python3 "$here/jam_swap.py" "$archive_runs/$job.h5" "$dir"/from1200_vi{5,10,100}.h5 > "$here/jam_swap.md"
echo "$here/jam_swap.md"
