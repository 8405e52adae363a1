#!/usr/bin/env bash
# A full disk, for real (README, "When a campaign meets a fault"): tiny tmpfs mounts fill up while
# a campaign writes a run file, a checkpoint or the archive. Each time the campaign must stop
# with exit code 4 and a message naming the path and saying "no space left", without a crash or
# a core dump, with every stored run file intact and no temporary file left; once the mount is
# made larger, the same command resumes and the archive equals an uninterrupted campaign's.
# A read-only archive folder is refused before any work, and nothing in it changes.
#
#   tests/full_disk_test.sh BUILD/stickslip
#
# Needs root and permission to mount (a container may refuse it): it tries, and exits 77
# (ctest: skipped) with the reason when it cannot. KEEP=1 keeps the temporary folder.
set -uo pipefail

here=$(cd "$(dirname "$0")" && pwd)
source "$here/fault_test_helpers.sh"
fault_test_setup "$1" full_disk
mounts=()  # innermost last
at_exit() { local i; for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount "${mounts[i]}" 2>/dev/null; done; }

# mount_tmpfs DIR SIZE: a tmpfs of SIZE (mount's units: 150k, 20m) on DIR, created if need be.
mount_tmpfs() {
  mkdir -p "$1" && mount -t tmpfs -o "size=$2" tmpfs "$1" && mounts+=("$1")
}
if [[ $(id -u) != 0 ]]; then
  echo "SKIP: the full-disk test mounts tmpfs file systems, which needs root (running as uid $(id -u))"
  exit 77
fi
if ! mount_tmpfs "$root/probe" 1m 2> "$root/probe.err"; then
  echo "SKIP: mounting a tmpfs is not allowed here (mount said: $(cat "$root/probe.err")); the full-disk test needs it"
  exit 77
fi

# 8 jobs of about a second; the long ones have save points every 1000 steps for checkpoints.
small_cell_sweep "$root/short.json" full-disk '"steps": 10000' '"mu_d_pb": [0.2, 0.3], "mu_s_pb": [0.5, 0.8]'
small_cell_sweep "$root/long.json" full-disk-checkpoints '"steps": 30000, "save_interval": 1000' \
  '"mu_d_pb": 0.2, "mu_s_pb": [0.5, 0.8]'
for sweep in short long; do
  "$bin" campaign "$root/$sweep.json" -o "$root/ref-$sweep.h5" > "$root/ref-$sweep.log" 2>&1 \
    || { tail "$root/ref-$sweep.log"; echo "FAIL: the reference campaign of $sweep.json failed"; exit 1; }
done

# full_disk CASE SWEEP DIR PATTERN LAUNCH...: runs the campaign into DIR/a.h5, which must stop
# on a full disk with a message naming a path that matches PATTERN; checks what it left.
full_disk() {
  local name=$1 sweep=$2 dir=$3 pattern=$4 rc
  shift 4
  "$@" "$bin" campaign "$root/$sweep.json" -o "$dir/a.h5" --checkpoint-seconds 0.1 > "$root/$name.log" 2>&1
  rc=$?
  echo "--- $name: exit $rc"
  grep -vE ' progress \[|^ *$' "$root/$name.log" | head -8 | sed 's/^/    /'
  [[ $rc == 4 ]] || fail "$name: exit code $rc, expected 4 (a storage fault)"
  grep -qiE "cannot write $pattern: no space left" "$root/$name.log" \
    || fail "$name: no message naming $pattern and saying 'no space left'"
  grep -qiE "core dumped|Segmentation|terminate called|Signal: " "$root/$name.log" && fail "$name: a crash in the log"
  # The writer that met the full disk removes its temporary. A rank the stop killed in the middle
  # of a write of its own may leave one; the resume removes it (checked there).
  local failed others
  failed=$(grep -oiE "cannot write [^:]+: no space left" "$root/$name.log" | head -1 | sed -E 's/^cannot write //I; s/: no space left$//I')
  [[ -z $(find "$dir" -path "$failed.tmp.*") ]] || fail "$name: the failing writer left its temporary: $(find "$dir" -path "$failed.tmp.*")"
  others=$(find "$dir" -name '*.tmp.*')
  [[ -z $others ]] || echo "    left by a rank the stop killed mid-write (the resume removes them): $others"
  check_stored_runs "$dir/a.h5.runs" "$root/ref-$sweep.h5" "$name"
  echo "    $checked_runs run file(s) stored before the disk was full, each equal to the reference's"
}
# resume CASE SWEEP DIR: after space was freed, the same command completes the same archive.
resume() {
  local name=$1 sweep=$2 dir=$3
  "$bin" campaign "$root/$sweep.json" -o "$dir/a.h5" --checkpoint-seconds 0.1 > "$root/$name-resume.log" 2>&1 \
    || fail "$name: the resume after freeing space failed: $(tail -3 "$root/$name-resume.log")"
  "${compare[@]}" --campaign "$root/ref-$sweep.h5" "$dir/a.h5" || fail "$name: the resumed archive differs from the reference"
  [[ -z $(find "$dir" -name '*.tmp.*' -o -name '*.checkpoint.h5*') ]] || fail "$name: files left after completion"
}

# 1. Run files, under mpirun: the run folder is a tmpfs with room for 3 runs (about 40 KB each).
d=$root/runfile
mount_tmpfs "$d" 20m && mount_tmpfs "$d/a.h5.runs" 130k || exit 1
full_disk runfile short "$d" "$d/a.h5.runs/[0-9a-f]{16}\.h5" "${mpirun[@]}"
mount -o remount,size=20m "$d/a.h5.runs" && resume runfile short "$d"

# 2. A checkpoint, on rank 0's own thread: the run folder (100 KB) fills up as a job's
#    checkpoints grow (the current one, the one before, and the new one being written).
d=$root/checkpoint
mount_tmpfs "$d" 20m && mount_tmpfs "$d/a.h5.runs" 100k || exit 1
full_disk checkpoint long "$d" "$d/a.h5.runs/[0-9a-f]{16}\.checkpoint\.h5"
saved=$(find "$d/a.h5.runs" -name '*.checkpoint.h5' | wc -l)
mount -o remount,size=20m "$d/a.h5.runs" && resume checkpoint long "$d"
if ((saved)); then
  grep -q "resuming from the checkpoint" "$root/checkpoint-resume.log" || fail "checkpoint: the resume did not use the $saved checkpoint(s) left"
fi
echo "    $saved checkpoint(s) left by the full disk; the resume went on from them"

# 3. The archive, written by the master: its folder is a tmpfs of 150 KB, the run folder apart.
d=$root/archive
mount_tmpfs "$d" 150k && mount_tmpfs "$d/a.h5.runs" 20m || exit 1
full_disk archive short "$d" "$d/a.h5"
mount -o remount,size=20m "$d" && resume archive short "$d"

# 4. A read-only folder: a finished campaign's, and an empty one. Refused before any work.
d=$root/readonly
mount_tmpfs "$d" 20m || exit 1
cp -a "$root/ref-short.h5" "$d/a.h5" && cp -a "$root/ref-short.h5.runs" "$d/a.h5.runs" && mkdir "$d/empty"
small_cell_sweep "$root/extended.json" full-disk '"steps": 10000' '"mu_d_pb": [0.2, 0.3], "mu_s_pb": [0.5, 0.8]' \
  '[1, 2, 3]'  # 4 more jobs to run
before=$(cd "$d" && find . -printf '%p %s %T@\n' | sort && find . -type f -exec md5sum {} + | sort -k2)
mount -o remount,ro "$d"
for target in a.h5 empty/a.h5; do
  "$bin" campaign "$root/extended.json" -o "$d/$target" > "$root/readonly.log" 2>&1
  rc=$?
  echo "--- read-only, $target: exit $rc"; sed 's/^/    /' "$root/readonly.log"
  ((rc != 0 && rc < 128)) || fail "read-only $target: exit code $rc, expected a refusal below 128"
  grep -qi "read-only file system" "$root/readonly.log" || fail "read-only $target: the message does not say read-only"
  grep -q " to run on " "$root/readonly.log" && fail "read-only $target: work started"
done
mount -o remount,rw "$d"
after=$(cd "$d" && find . -printf '%p %s %T@\n' | sort && find . -type f -exec md5sum {} + | sort -k2)
[[ $after == "$before" ]] || fail "read-only: files changed: $(diff <(echo "$before") <(echo "$after") | head -5)"

fault_test_end "PASS: a full disk while writing a run file, a checkpoint and the archive stopped each campaign with exit 4 and resumed to the reference; a read-only folder was refused untouched"
