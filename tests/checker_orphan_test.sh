#!/usr/bin/env bash
# The whole-file checker child never outlives its parent (campaign/h5/h5_check_process.cpp):
# a parent killed while its checker reads a file HDF5 spins on must not leave that child spinning
# as an orphan (the mutation test's timeouts left four at 100% CPU for an hour). The file is an
# archive of the mutation test's with one zeroed block (seed 42155, case 25): HDF5 reads it for
# as long as it is let.
#   tests/checker_orphan_test.sh BUILD/stickslip
set -euo pipefail
bin=$1
spins=$(cd "$(dirname "$0")" && pwd)/data/hdf5_spins.h5
STICKSLIP_CHECK_SECONDS=600 "$bin" check "$spins" > /dev/null 2>&1 &
parent=$!
checker=
for _ in $(seq 100); do
  checker=$(pgrep -P "$parent" -f stickslip-hdf5-checker || true)
  [[ -n $checker ]] && break
  sleep 0.1
done
[[ -n $checker ]] || { kill -9 "$parent"; echo "FAIL: no checker child of stickslip check"; exit 1; }
sleep 2  # inside HDF5 by now: the file takes it far longer than this
kill -0 "$checker" || { echo "FAIL: the checker ended on its own: the file no longer keeps HDF5 busy"; exit 1; }
kill -9 "$parent"
wait "$parent" 2> /dev/null || true
# It checks for its parent every second; 10 s allow a loaded machine.
for _ in $(seq 100); do
  kill -0 "$checker" 2> /dev/null || { echo "PASS: the checker left within seconds of its parent's death"; exit 0; }
  sleep 0.1
done
kill -9 "$checker"
echo "FAIL: the checker (pid $checker) outlived its killed parent by 10 s"
exit 1
