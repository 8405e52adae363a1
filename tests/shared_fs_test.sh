#!/usr/bin/env bash
# What a cluster's shared file system needs (README, "Several hosts"), as far as one machine can
# show it. The shared folder is a tmpfs of its own, seen through two mounts: the first, and a
# bind mount of it elsewhere, as two hosts see one NFS or Lustre folder at two paths.
#   1. A campaign through the first mount, with HDF5's file locking off
#      (HDF5_USE_FILE_LOCKING=FALSE, the remedy where it fails): a second campaign on the same
#      archive through the other mount is refused (the campaign's own lock is on the file, not
#      its path), `stickslip status` through it says the campaign is running, and the archive
#      read through it at the end equals a campaign's with locking on.
#   2. A file system that cannot lock (an LD_PRELOAD shim: flock fails with ENOSYS as on Lustre
#      without -o flock, or with ENOLCK as on NFS without its lock service): what HDF5 does
#      under each HDF5_USE_FILE_LOCKING (printed), and the campaign refuses at once, naming the
#      error, with nothing written but its lock file.
#   3. The same with HDF5_USE_FILE_LOCKING=FALSE: the campaign says it goes on without its lock,
#      and ends equal to the reference.
#
#   tests/shared_fs_test.sh BUILD/stickslip BUILD/tests/libflock_unsupported.so
#
# Needs root and permission to mount: it tries, and exits 77 saying why where it cannot.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
fault_test_setup "$1" shared_fs
shim=${2:?usage: shared_fs_test.sh BIN FLOCK_SHIM.so}
# One host: Open MPI's traffic on loopback and shared memory only.
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo
errno_text() { /usr/bin/python3 -c "import errno, os, sys; print(os.strerror(getattr(errno, sys.argv[1])))" "$1"; }
mounts=()  # innermost last
at_exit() { local i; for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount "${mounts[i]}" 2>/dev/null; done; }
mkdir -p "$root/shared" "$root/view"
if ! mount -t tmpfs -o size=64m tmpfs "$root/shared" 2> "$root/mount.err"; then
  echo "SKIP: mounting a file system is not allowed here (mount said: $(cat "$root/mount.err")); this test needs two mounts of one folder"
  exit 77
fi
mounts+=("$root/shared")
mount --bind "$root/shared" "$root/view" && mounts+=("$root/view") || { fail "no bind mount of a mounted tmpfs"; fault_test_end ""; }

# 6 jobs of about 2 s alone; the campaign under test lasts long enough to be looked at.
small_cell_sweep "$root/sweep.json" shared-fs '"steps": 20000, "save_interval": 1000' \
  '"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.8' '[1, 2, 3]'
"${mpirun[@]}" "$bin" campaign "$root/sweep.json" -o "$root/ref.h5" > "$root/ref.log" 2>&1 \
  || { tail "$root/ref.log"; fail "the reference campaign failed"; fault_test_end ""; }

echo "== 1. through mount 1 with HDF5_USE_FILE_LOCKING=FALSE; a second campaign and status through mount 2"
HDF5_USE_FILE_LOCKING=FALSE "${mpirun[@]}" -x HDF5_USE_FILE_LOCKING "$bin" campaign "$root/sweep.json" \
  -o "$root/shared/a.h5" > "$root/first.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  (($(stored "$root/view/a.h5.runs") >= 1)) && break
  sleep 0.05
done
kill -0 $pid 2>/dev/null || fail "the campaign ended before it could be looked at through mount 2"
rc=0
"$bin" campaign "$root/sweep.json" -o "$root/view/a.h5" > "$root/second.log" 2>&1 || rc=$?
echo "    a second campaign through mount 2: exit $rc: $(grep -o 'another campaign.*' "$root/second.log")"
((rc == 1)) && grep -q "another campaign is running on this archive" "$root/second.log" \
  || fail "a second campaign through the other mount was not refused: $(tail -2 "$root/second.log")"
# With HDF5's locking off the reader may open the archive mid-write and fail (seen once in a
# loaded full suite, its output empty); a read again a moment later is what a user does.
for try in 1 2 3; do
  "$bin" status "$root/view/a.h5" > "$root/status.log" 2>&1
  grep -qE '^(running|not running)' "$root/status.log" && break
  echo "    status through mount 2, try $try, said: $(tail -2 "$root/status.log")"
  sleep 0.5
done
echo "    status through mount 2: $(grep -E '^(running|not running)' "$root/status.log")"
grep -q "^running (a campaign holds its lock)" "$root/status.log" \
  || fail "status through the other mount does not see the campaign running: $(tail -3 "$root/status.log")"
wait $pid || fail "the campaign with HDF5's locking off failed: $(tail -3 "$root/first.log")"
"${compare[@]}" --campaign "$root/ref.h5" "$root/view/a.h5" || fail "the archive read through mount 2 differs from the reference"

# HDF5's answer is printed, not asserted beyond what the shim must do (TRUE fails, FALSE works):
# what an unset HDF5_USE_FILE_LOCKING means is how HDF5 was built (Debian's 1.10.8: best-effort).
for err in ENOSYS ENOLCK; do
  echo "== 2. a file system without locks: flock fails with $err (LD_PRELOAD $(basename "$shim"))"
  for locking in unset TRUE FALSE BEST_EFFORT; do
    rc=0
    env $([[ $locking != unset ]] && echo HDF5_USE_FILE_LOCKING=$locking) FLOCK_ERRNO=$err LD_PRELOAD=$shim \
      h5dump -H "$root/ref.h5" > /dev/null 2>&1 || rc=$?
    echo "    h5dump -H with HDF5_USE_FILE_LOCKING $locking: $( ((rc == 0)) && echo reads || echo "cannot open (exit $rc)")"
    [[ $locking == TRUE ]] && ((rc == 0)) && fail "HDF5 read a file with flock failing: is HDF5 still locking with flock?"
    [[ $locking == FALSE ]] && ((rc != 0)) && fail "HDF5 with locking off could not read a file where flock fails"
  done
  d=$root/shared/$err
  mkdir -p "$d"
  rc=0
  FLOCK_ERRNO=$err LD_PRELOAD=$shim "$bin" campaign "$root/sweep.json" -o "$d/a.h5" > "$d/log" 2>&1 || rc=$?
  echo "    campaign: exit $rc: $(grep -o 'cannot lock.*' "$d/log" | cut -c1-150)..."
  ((rc == 1)) && grep -q "cannot lock $d/a.h5.lock: $(errno_text $err)" "$d/log" \
    || fail "$err: no refusal naming the lock's error: $(tail -2 "$d/log")"
  left=$(ls "$d" | grep -vxE 'a\.h5\.lock|log')
  [[ -z $left ]] || fail "$err: the refused campaign wrote: $left"
done
echo "== 3. flock failing with ENOSYS, HDF5_USE_FILE_LOCKING=FALSE: the campaign goes on unlocked"
d=$root/shared/unlocked
mkdir -p "$d"
HDF5_USE_FILE_LOCKING=FALSE LD_PRELOAD=$shim "${mpirun[@]}" -x HDF5_USE_FILE_LOCKING -x LD_PRELOAD \
  "$bin" campaign "$root/sweep.json" -o "$d/a.h5" > "$d/log" 2>&1 || fail "the unlocked campaign failed: $(tail -3 "$d/log")"
grep -o 'cannot lock.*' "$d/log" | sed 's/^/    /'
grep -q "going on without the lock (HDF5_USE_FILE_LOCKING=FALSE)" "$d/log" || fail "no warning that the campaign runs unlocked"
"${compare[@]}" --campaign "$root/ref.h5" "$d/a.h5" || fail "the unlocked campaign's archive differs from the reference"

fault_test_end "PASS: one lock through two mounts; the archive whole through the other mount with HDF5's locking off; where flock fails, a refusal that names the error, or with HDF5_USE_FILE_LOCKING=FALSE a campaign unlocked and equal to the reference"
