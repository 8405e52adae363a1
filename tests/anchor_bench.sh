#!/usr/bin/env bash
# Not a test: stickslip's cost per simulated time unit on a driven pack of the paper's cell beside
# the soft-sphere DEM peer (LAMMPS, ../shared/anchors/lammps: the same 1097 grains, driven),
# measured alternately in one session so that the machine's load falls on both alike. Prints each
# round, the medians and their ratio. Both run on one core.
#
#   tests/anchor_bench.sh BUILD/stickslip STATE.h5 [ROUNDS]   # STATE: `stickslip bench --make-state`
#   ONLY="implicit dt 0.01 vi 5" tests/anchor_bench.sh ...     # another method of `bench --state`
#
# ANCHOR names the anchor's folder; its settled packing is made once (about a minute) in WORK
# (default /tmp/stickslip_anchor) and kept there. Needs Debian's lammps (`lmp`).
set -euo pipefail

bin=$(realpath "$1") state=$(realpath "$2") rounds=${3:-3}
here=$(cd "$(dirname "$0")" && pwd)
anchor=${ANCHOR:-$here/../../shared/anchors/lammps}
work=${WORK:-/tmp/stickslip_anchor}
only=${ONLY:-default}
command -v lmp > /dev/null || { echo "anchor_bench: no lmp; apt-get install lammps"; exit 1; }
[[ -f $anchor/in.annulus ]] || { echo "anchor_bench: no $anchor/in.annulus; set ANCHOR"; exit 1; }
mkdir -p "$work"
cp "$anchor/in.annulus" "$anchor/gen_init.py" "$work/"
cd "$work"
if [[ ! -f settled.restart ]]; then
  echo "the anchor's settled packing, made once..."
  /usr/bin/python3 gen_init.py
  lmp -in in.annulus -var mode prep -log prep.log -screen none
fi

# stickslip: 3 time units from the state, the method's "ms/time unit" column (ONLY names one
# method, by its name or its label in brackets: "default" is "paper vi 5 (default)").
stickslip_ms() {
  "$bin" bench --state "$state" --only "$only" --steps 3000 | awk 'NR == 3 {print $(NF - 3)}'
}
# LAMMPS: the timed production run of 20000 steps at its dt (the last "Loop time").
nprod=20000 lammps_dt=0.0011
lammps_ms() {
  lmp -in in.annulus -var mode prod -var drive 1 -var nprod $nprod -log prod.log -screen none
  awk -v n=$nprod -v dt=$lammps_dt '/^Loop time of/ {t = $4} END {printf "%.1f\n", 1000 * t / (n * dt)}' prod.log
}

echo "ms of one core per simulated time unit: stickslip ($only) from $(basename "$state"), LAMMPS driven"
ours=() theirs=()
for round in $(seq "$rounds"); do
  ours+=("$(stickslip_ms)")
  theirs+=("$(lammps_ms)")
  printf 'round %d: stickslip %8s   LAMMPS %8s\n' "$round" "${ours[-1]}" "${theirs[-1]}"
done
/usr/bin/python3 - "${ours[*]}" "${theirs[*]}" <<'PY'
import statistics, sys
ours, theirs = ([float(x) for x in arg.split()] for arg in sys.argv[1:])
a, b = statistics.median(ours), statistics.median(theirs)
print(f"median: stickslip {a:.1f}, LAMMPS {b:.1f}; stickslip / LAMMPS = {a / b:.2f}")
PY
