# What the fault tests (full_disk, lost_rank, live_readers, soak) share; sourced, not run.
#
#   source "$here/fault_test_helpers.sh"
#   fault_test_setup BIN NAME    # $root: a new /tmp/NAME.XXXXXX; $bin: a copy of BIN in it
#   at_exit() { ... }            # optional: more to undo at exit, before $root goes
#   small_cell_sweep FILE NAME '"steps": 30000, ...' '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' [SEEDS]
#   stored DIR                   # how many run files a campaign's .runs folder DIR holds
#   check_stored_runs DIR REF WHO  # each run file in DIR equals REF's run; sets $checked_runs
#   fail "what went wrong"       # counted; the test goes on
#   fault_test_end "PASS: ..."   # exit 1 if anything failed

python=/usr/bin/python3
compare=("$python" "$(dirname "${BASH_SOURCE[0]}")/compare_archives.py")
mpirun=(mpirun -np 3 --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)
failures=0

at_exit() { :; }
fault_test_setup() {
  root=$(mktemp -d "/tmp/$2.XXXXXX")
  # A copy of the binary under test: a rebuild while the test runs must not swap it midway.
  cp "$1" "$root/stickslip" || exit 1
  bin=$root/stickslip
  trap 'at_exit; if [[ ${KEEP:-0} == 1 ]]; then echo "kept $root"; else rm -rf "$root"; fi' EXIT
}

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

stored() { ls "$1" 2>/dev/null | grep -cE '^[0-9a-f]{16}\.h5$'; }

check_stored_runs() {
  local f
  checked_runs=0
  for f in "$1"/*.h5; do
    [[ $f == *.checkpoint.h5 || ! -e $f ]] && continue
    checked_runs=$((checked_runs + 1))
    "${compare[@]}" --single "$f" "$2" > /dev/null || fail "$3: stored run $f damaged or not the reference's"
  done
}

fault_test_end() {
  if ((failures)); then
    echo "FAIL: $failures problem(s)"
    exit 1
  fi
  echo "$1"
}

# small_cell_sweep FILE NAME DEFAULTS GRID [SEEDS]: a sweep on the test cell (164 grains at phi
# 0.7; a job of 10000 steps at 10/5 iterations takes about a second), with DEFAULTS added to the
# defaults and GRID as its one grid; seeds [1, 2] unless SEEDS says otherwise.
small_cell_sweep() {
  cat > "$1" <<JSON
{"name": "$2", "seeds": ${5:-[1, 2]},
 "defaults": {"phi": 0.7, "velocity_iterations": 10, "position_iterations": 5, $3,
   "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
            "outer": {"radius": 10.0, "count": 80, "side": 0.683}, "intruder_orbit_radius": 7.0}},
 "grids": [{$4}],
 "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5}}
JSON
}
