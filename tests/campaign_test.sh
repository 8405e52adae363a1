#!/usr/bin/env bash
# stickslip campaign and status, end to end as a user runs them, on a tiny sweep (8 jobs of about
# a second): a single-process and an mpirun campaign give the same archive, which equals
# `stickslip run` of the same job; a rerun resumes without running anything; an extended sweep
# runs only its new jobs; a changed or a bad sweep is refused and touches nothing; a damaged or
# deleted archive is rebuilt from the run files; a second campaign on a busy archive is refused;
# --dry-run runs nothing; unstable jobs are recorded and --retry-failed reruns them; a stop
# signal saves checkpoints and the rerun resumes from them bit for bit; an archive without its
# run folder (or any other file at -o) is not silently replaced; an archive re-analysed into a
# new file equals a campaign run under those settings, and the archive is left as it was;
# compare_archives.py itself notices a one-bit change; --reuse copies in the identical done
# runs of another campaign analysed alike, and nothing else.
#
#   tests/campaign_test.sh BUILD/stickslip [TEST_NAME...]
#
# Each test is a bash function run in its own temporary folder under /tmp; the script prints
# "N passed, M failed" and exits non-zero when any failed. KEEP=1 keeps the folders.
set -uo pipefail

bin_under_test=$1
shift
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
compare=("$python" "$here/compare_archives.py")
root=$(mktemp -d /tmp/campaign_test.XXXXXX)
# A copy of the binary under test: a rebuild while the test runs must not swap it midway.
cp "$bin_under_test" "$root/stickslip" || exit 1
bin=$root/stickslip
export STICKSLIP_BINARY=$bin  # the Python readers check files whole with it
# Background campaigns are started with setsid: each is a session of its own, and every process
# left in one is killed at the end, by pid (its session id is its first pid).
sessions_file=$root/sessions
cleanup() {
  local sid pid
  if [[ -f $sessions_file ]]; then
    while read -r sid; do
      for pid in $(ps -eo pid=,sid= | awk -v s="$sid" '$2 == s {print $1}'); do kill -KILL "$pid" 2>/dev/null; done
    done < "$sessions_file"
  fi
  if [[ ${KEEP:-0} == 1 ]]; then echo "kept $root"; else rm -rf "$root"; fi
}
trap cleanup EXIT

mpirun=(mpirun -np 3 --oversubscribe)
[[ $(id -u) == 0 ]] && mpirun+=(--allow-run-as-root)

# --- helpers (used inside tests, which run under set -e in a subshell) ----------------------

fail() {
  echo "FAIL: $*"
  exit 1
}

# tiny_sweep FILE [MU_S_LIST] [SEEDS] [STEPS] [MU_D_LIST]: 2 x 2 points x 2 seeds = 8 jobs.
tiny_sweep() {
  local file=$1 mu_s=${2-"0.5, 0.8"} seeds=${3-"1, 2"} steps=${4-10000} mu_d=${5-"0.2, 0.3"}
  cat > "$file" <<JSON
{
  "name": "tiny",
  "description": "campaign_test.sh: a small cell, about a second a job",
  "seeds": [$seeds],
  "defaults": {
    "phi": 0.7, "steps": $steps, "velocity_iterations": 10, "position_iterations": 5,
    "snapshot_interval": 5000,
    "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
             "outer": {"radius": 10.0, "count": 80, "side": 0.683},
             "intruder_orbit_radius": 7.0}
  },
  "grids": [{"mu_d_pb": [$mu_d], "mu_s_pb": [$mu_s]}],
  "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5}
}
JSON
}

# campaign LOG ARGS...: stickslip campaign ARGS, stdout and stderr to LOG; returns its exit code
# (124 when it hung for 5 minutes).
campaign() {
  local log=$1
  shift
  timeout 300 "$bin" campaign "$@" > "$log" 2>&1
}
mpi_campaign() {
  local log=$1
  shift
  timeout 300 "${mpirun[@]}" "$bin" campaign "$@" > "$log" 2>&1
}

# The job ids a dry run of SWEEP lists (into a folder of its own, so nothing is stored).
dry_run_ids() {
  local scratch
  scratch=$(mktemp -d "$root/dry.XXXXXX")
  "$bin" campaign "$1" -o "$scratch/none.h5" --dry-run | grep -oE '^[0-9a-f]{16}\b' | sort
  rm -rf "$scratch"
}

archive_ids() {
  "$python" -c 'import sys, h5py; print("\n".join(sorted(h5py.File(sys.argv[1], "r")["runs"])))' "$1"
}

# The job ids with a run file in a store folder.
stored_ids() {
  (cd "$1" && ls | { grep -E '^[0-9a-f]{16}\.h5$' || true; } | sed 's/\.h5$//' | sort)
}

# Name, size, mtime (ns) and md5 of every file in a folder: equal listings mean untouched files.
fingerprint() {
  (cd "$1" && find . -type f -printf '%p %s %T@\n' | sort && find . -type f -exec md5sum {} + | sort -k2)
}

# Asserts ARCHIVE's runs equal REFERENCE's, with the /campaign group and root attributes.
assert_equal_archives() {
  "${compare[@]}" --campaign "$1" "$2" || fail "$2 differs from $1 (see DIFF lines above)"
}

# Asserts the log of a campaign says it ran N jobs ("..., N to run on R rank(s)").
assert_to_run() {
  local log=$1 n=$2
  grep -qE "[^0-9]$n to run on" "$log" || fail "expected '$n to run' in $log: $(grep 'to run' "$log")"
}

# The reference: a single-process campaign of the tiny sweep, made once and copied by the tests.
ref=$root/ref
make_reference() {
  mkdir -p "$ref"
  tiny_sweep "$ref/sweep.json"
  campaign "$ref/log" "$ref/sweep.json" -o "$ref/a.h5"
}
# A fresh copy of the reference campaign (archive, run files, sweep) into the current folder.
copy_reference() {
  cp -a "$ref/sweep.json" "$ref/a.h5" "$ref/a.h5.runs" .
}

# --- tests ----------------------------------------------------------------------------------

test_single_process_campaign() {
  [[ -f $ref/a.h5 ]] || fail "the reference campaign failed: $(tail -20 "$ref/log")"
  grep -q "complete" "$ref/log" || fail "no 'complete' line in the campaign log"
  dry_run_ids "$ref/sweep.json" > dry.ids
  [[ $(wc -l < dry.ids) == 8 ]] || fail "dry run lists $(wc -l < dry.ids) jobs, expected 8"
  archive_ids "$ref/a.h5" > archive.ids
  stored_ids "$ref/a.h5.runs" > stored.ids
  diff dry.ids archive.ids || fail "archive run ids differ from the dry run's"
  diff dry.ids stored.ids || fail "run files differ from the dry run's ids"
  "$bin" status "$ref/a.h5" > status.out || fail "status exited non-zero"
  cat status.out
  grep -qE "jobs 8: done 8 +failed 0 +unstable 0 +pending 0" status.out || fail "status does not say all 8 done"
  [[ $(grep -cE '^ *0\.7000 ' status.out) == 4 ]] || fail "status table does not have 4 points"
  h5dump -H "$ref/a.h5" > /dev/null || fail "h5dump -H cannot read the archive"
  # status reads the archive alone: a copy without its run folder is enough.
  cp "$ref/a.h5" alone.h5
  "$bin" status alone.h5 | grep -qE "done 8 " || fail "status of the archive alone"
  "$bin" status alone.h5 | grep -q "the table counts" && fail "status calls a current table stale"
  # A table written before the last run was stored (a running campaign rewrites it every 10
  # minutes) is said to count fewer runs.
  "$python" -c 'import sys, h5py; t = h5py.File(sys.argv[1], "r+")["campaign/table/n_done"]; t[0] -= 1' alone.h5
  "$bin" status alone.h5 | grep -q "the table counts 7 of the 8 stored runs" || fail "status of a stale table: $("$bin" status alone.h5)"
  # Points apart in what the table's columns do not show (a save interval) say so at the row's end.
  "$python" -c 'import json, sys, h5py
t = h5py.File(sys.argv[1], "r+")["campaign/table/point_json"]; p = json.loads(t[1]); p["save_interval"] = 0; t[1] = json.dumps(p)' alone.h5
  "$bin" status alone.h5 > status.out
  [[ $(grep -cE '^ *0\.7000 .*  save_interval=(0|100000)$' status.out) == 4 ]] || fail "status does not name the save interval: $(cat status.out)"
  grep -qE '^ *0\.7000 .*  save_interval=0$' status.out || fail "status does not name the changed save interval: $(cat status.out)"
  "$python" - "$ref/a.h5" <<'PY' || fail "archive layout"
import json, sys, h5py
f = h5py.File(sys.argv[1], "r")
for a in ("software", "version", "git_commit", "box2d_version", "format_version"):
    assert a in f.attrs, "root attribute " + a
assert f.attrs["software"] == "stickslip" and f.attrs["format_version"] == 1
c = f["campaign"]
assert "sweep_json" in c.attrs and "sweep_hash" in c.attrs, dict(c.attrs)
sweep = json.loads(c.attrs["sweep_json"])
assert sweep["name"] == "tiny", sweep
rows = {c["table"][k].shape[0] for k in c["table"] if not k.endswith("_edges")}
assert rows == {4}, rows  # one row per parameter point
# The planned jobs, each point's id, and the pooled PDFs: the mean of its runs' densities.
jobs = c["jobs"]
assert sorted(jobs["job_id"].asstr()[:]) == sorted(f["runs"]), list(jobs["job_id"].asstr()[:])
for job_id, text, point in zip(jobs["job_id"].asstr()[:], jobs["job_json"].asstr()[:], jobs["point_id"].asstr()[:]):
    assert f["runs"][job_id].attrs["job_json"] == text and f["runs"][job_id].attrs["point_id"] == point
t = c["table"]
assert t["velocity_pdf"].shape == (4, len(t["velocity_pdf_edges"]) - 1), t["velocity_pdf"].shape
for row, point in enumerate(t["point_id"].asstr()[:]):
    runs = [r for r in f["runs"].values() if r.attrs["point_id"] == point]
    assert len(runs) == 2, point
    for kind in ("velocity_pdf", "force_pdf"):
        densities = [r["analysis"][kind][:] for r in runs if r["analysis"][kind][:].any()]
        assert (t[kind][row] == sum(densities) / len(densities)).all() or \
            abs(t[kind][row] - sum(densities) / len(densities)).max() < 1e-12, (kind, point)
assert abs(f["constants/drive_omega"][()] - 0.00432) < 1e-15
for k in ("phi", "mu_d_pb", "mu_s_pb", "mean_force", "n_done", "n_seeds"):
    assert k in c["table"], "table column " + k
assert list(c["table/n_done"][:]) == [2, 2, 2, 2], c["table/n_done"][:]
for job_id, run in f["runs"].items():
    for a in ("status", "reason", "phi", "mu_d_pb", "mu_s_pb", "seed", "job_json", "host", "rank",
              "start_time", "end_time", "wall_seconds", "steps_per_second", "steps_done", "builds"):
        assert a in run.attrs, (job_id, a)
    assert run.attrs["status"] == "done", (job_id, run.attrs["status"], run.attrs["reason"])
    assert run.attrs["reason_code"] == "none", run.attrs["reason_code"]
    assert run.attrs["steps_done"] == 10000
    assert json.loads(run.attrs["job_json"])["seed"] == run.attrs["seed"]
    assert run["series/step"].shape == (101,), run["series/step"].shape
    assert run["snapshots/xy"].shape == (3, 164, 2), run["snapshots/xy"].shape
    for name, d in run["series"].items():
        assert isinstance(d.attrs["unit"], str), (job_id, name)
    assert "mean_force" in run["analysis"].attrs
print("archive layout ok")
PY
  # A campaign that succeeds prints no HDF5 error stacks (a user would take them for failures).
  if grep -q "HDF5-DIAG" "$ref/log"; then
    grep -A2 -m1 "HDF5-DIAG" "$ref/log"
    fail "$(grep -c HDF5-DIAG "$ref/log") HDF5-DIAG error stacks in a successful campaign's output"
  fi
}

test_mpi_campaign_equals_single_process_and_run() {
  tiny_sweep sweep.json
  mpi_campaign mpi.log sweep.json -o a.h5 || fail "mpirun campaign exited non-zero: $(tail -20 mpi.log)"
  assert_to_run mpi.log 8
  grep -q "on 3 rank(s)" mpi.log || fail "the campaign did not see 3 ranks: $(grep 'to run' mpi.log)"
  assert_equal_archives "$ref/a.h5" a.h5
  # More than one rank did the work.
  ranks=$("$python" -c 'import sys, h5py; print(len({int(r.attrs["rank"]) for r in h5py.File(sys.argv[1], "r")["runs"].values()}))' a.h5)
  [[ $ranks -ge 2 ]] || fail "all runs have the same rank attribute ($ranks distinct)"
  # One job of the archive, run by itself with `stickslip run`, gives the same run.
  "$python" -c '
import sys, h5py
runs = h5py.File(sys.argv[1], "r")["runs"]
print(runs[sorted(runs)[-1]].attrs["job_json"])' a.h5 > job.json
  "$bin" run job.json -o single.h5 > run.log 2>&1 || fail "stickslip run of the job_json attr: $(cat run.log)"
  # `run` analyses with the default settings; the sweep's analysis block is skip_revolutions 0,
  # min_stick_duration 0.5: recompute with those before comparing.
  "$bin" analyze single.h5 --skip-revolutions 0 --min-stick-duration 0.5 > analyze.log 2>&1 \
    || fail "stickslip analyze: $(cat analyze.log)"
  "${compare[@]}" --single single.h5 a.h5 || fail "stickslip run of one job differs from the campaign's run"
}

test_resume_runs_nothing() {
  copy_reference
  before=$(fingerprint a.h5.runs | grep -v sweep.json)
  campaign again.log sweep.json -o a.h5 || fail "second campaign exited non-zero: $(tail -20 again.log)"
  cat again.log
  assert_to_run again.log 0
  [[ $(fingerprint a.h5.runs | grep -v sweep.json) == "$before" ]] || fail "run files changed on a resume that had nothing to do"
  assert_equal_archives "$ref/a.h5" a.h5
  # Under mpirun too.
  mpi_campaign again-mpi.log sweep.json -o a.h5 || fail "mpirun resume exited non-zero: $(tail -20 again-mpi.log)"
  assert_to_run again-mpi.log 0
  [[ $(fingerprint a.h5.runs | grep -v sweep.json) == "$before" ]] || fail "run files changed on an mpirun resume"
  assert_equal_archives "$ref/a.h5" a.h5
}

test_extended_sweep_runs_only_new_jobs() {
  copy_reference
  before=$(fingerprint a.h5.runs | grep -v sweep.json)
  tiny_sweep sweep.json "0.5, 0.8" "1, 2, 3"   # one more seed: 4 new jobs
  dry_run_ids sweep.json > extended.ids
  [[ $(wc -l < extended.ids) == 12 ]] || fail "extended dry run lists $(wc -l < extended.ids) jobs"
  "$bin" campaign sweep.json -o a.h5 --dry-run > dry.out
  grep -q "12 jobs, 8 stored" dry.out || fail "dry run of the extension: $(tail -1 dry.out)"
  mpi_campaign ext.log sweep.json -o a.h5 || fail "extended campaign exited non-zero: $(tail -20 ext.log)"
  assert_to_run ext.log 4
  stored_ids a.h5.runs > stored.ids
  diff extended.ids stored.ids || fail "run files are not the extended sweep's jobs"
  comm -13 <(stored_ids "$ref/a.h5.runs") stored.ids > new.ids
  [[ $(wc -l < new.ids) == 4 ]] || fail "$(wc -l < new.ids) new run files, expected 4"
  # The old run files are untouched (same size, mtime and md5), whatever sweep.json became.
  after=$(fingerprint a.h5.runs | grep -v sweep.json | grep -vFf new.ids)
  [[ $after == "$before" ]] || fail "old run files changed: $(diff <(echo "$before") <(echo "$after"))"
  archive_ids a.h5 | diff extended.ids - || fail "archive ids are not the extended sweep's"
  "$bin" status a.h5 | grep -qE "jobs 12: done 12 " || fail "status after the extension: $("$bin" status a.h5)"
  # The old runs in the archive are still the reference's runs.
  # compare_archives needs equal id sets: copy the extended archive's old runs to a file.
  "$python" - "$ref/a.h5" a.h5 <<'PY' || fail "cannot copy the old runs out of the extended archive"
import sys, h5py
with h5py.File(sys.argv[1], "r") as r, h5py.File(sys.argv[2], "r") as e, h5py.File("old.h5", "w") as o:
    o.create_group("runs")
    for k in r["runs"]:
        e.copy(e["runs"][k], o["runs"], name=k)
PY
  "${compare[@]}" "$ref/a.h5" old.h5 || fail "old runs in the extended archive differ from the reference"
  # A new point of the grid (mu_s_pb 1.0) extends too: 2 mu_d_pb x 3 seeds = 6 new jobs.
  tiny_sweep sweep.json "0.5, 0.8, 1.0" "1, 2, 3"
  campaign ext2.log sweep.json -o a.h5 || fail "campaign with an extra point: $(tail -20 ext2.log)"
  assert_to_run ext2.log 6
  "$bin" status a.h5 | grep -qE "jobs 18: done 18 " || fail "status after the second extension"
}

test_changed_sweep_refused() {
  copy_reference
  a_md5=$(md5sum < a.h5)
  before=$(fingerprint a.h5.runs)
  # A value of an existing grid changed: mu_s_pb 0.8 -> 0.9.
  tiny_sweep changed.json "0.5, 0.9"
  if campaign changed.log changed.json -o a.h5; then fail "a changed sweep was accepted"; fi
  cat changed.log
  grep -q "mu_s_pb" changed.log || fail "the refusal does not name mu_s_pb"
  grep -q "0.8" changed.log || fail "the refusal does not show the old value 0.8"
  [[ $(md5sum < a.h5) == "$a_md5" ]] || fail "the archive changed"
  [[ $(fingerprint a.h5.runs) == "$before" ]] || fail "the run folder changed"
  # A method setting changed: steps 10000 -> 12000 (every job's id changes).
  tiny_sweep steps.json "0.5, 0.8" "1, 2" 12000
  if mpi_campaign steps.log steps.json -o a.h5; then fail "a sweep with other steps was accepted"; fi
  cat steps.log
  grep -q "steps" steps.log || fail "the refusal does not name steps"
  [[ $(md5sum < a.h5) == "$a_md5" ]] || fail "the archive changed (steps)"
  [[ $(fingerprint a.h5.runs) == "$before" ]] || fail "the run folder changed (steps)"
  # A seed removed is a change too, not a shrink to be silently accepted.
  tiny_sweep fewer.json "0.5, 0.8" "1"
  if campaign fewer.log fewer.json -o a.h5; then fail "a sweep without seed 2 was accepted"; fi
  [[ $(fingerprint a.h5.runs) == "$before" ]] || fail "the run folder changed (fewer seeds)"
  # The original sweep still resumes.
  campaign same.log sweep.json -o a.h5 || fail "the original sweep no longer resumes: $(tail -5 same.log)"
  assert_to_run same.log 0
  # The count it gives is of distinct jobs: 4 of the 8 (those with mu_s_pb 0.8) are affected.
  if grep -qE "[0-9]+ stored job" changed.log; then
    grep -qE "[^0-9]4 stored job" changed.log || fail "the refusal miscounts the affected jobs (4 have mu_s_pb 0.8): $(grep 'stored job' changed.log)"
  fi
}

# bad_sweep NAME KEYWORD: NAME.json is refused, naming KEYWORD, in a fresh folder (nothing is
# created) and on the reference copy (nothing changes), alone and under mpirun.
bad_sweep() {
  local name=$1 keyword=$2 a_md5 before
  if campaign "$name-fresh.log" "$name.json" -o fresh-$name.h5; then fail "$name: accepted"; fi
  echo "--- $name:"; cat "$name-fresh.log"
  grep -qiF -- "$keyword" "$name-fresh.log" || fail "$name: the message does not name '$keyword'"
  [[ ! -e fresh-$name.h5 ]] || fail "$name: an archive was created"
  [[ ! -e fresh-$name.h5.runs ]] || [[ -z $(ls fresh-$name.h5.runs) ]] || fail "$name: run files created"
  a_md5=$(md5sum < a.h5)
  before=$(fingerprint a.h5.runs)
  if campaign "$name.log" "$name.json" -o a.h5; then fail "$name: accepted on an existing archive"; fi
  if mpi_campaign "$name-mpi.log" "$name.json" -o a.h5; then fail "$name: accepted under mpirun"; fi
  grep -qiF -- "$keyword" "$name-mpi.log" || fail "$name under mpirun: the message does not name '$keyword'"
  [[ $(md5sum < a.h5) == "$a_md5" ]] || fail "$name: the archive changed"
  [[ $(fingerprint a.h5.runs) == "$before" ]] || fail "$name: the run folder changed"
}

test_bad_sweeps_refused() {
  copy_reference
  sed 's/"seeds"/"seeds_typo"/' sweep.json > unknown_key.json
  bad_sweep unknown_key seeds_typo
  sed 's/"velocity_iterations"/"velocity_iteration"/' sweep.json > unknown_job_key.json
  bad_sweep unknown_job_key velocity_iteration
  tiny_sweep mu_d_above_mu_s.json "0.5, 0.8" "1, 2" 10000 "0.2, 0.6"   # 0.6 > 0.5
  bad_sweep mu_d_above_mu_s mu_d_pb
  tiny_sweep empty_grid.json ""
  bad_sweep empty_grid mu_s_pb
  sed 's/"grids": \[.*\]/"grids": []/' sweep.json > no_grids.json
  bad_sweep no_grids grids
  head -c 200 sweep.json > malformed.json
  bad_sweep malformed JSON
  printf '{"name": "tiny", "seeds": [1,], "grids": [{"phi": 0.7}]}' > trailing_comma.json
  bad_sweep trailing_comma JSON
  if campaign missing.log no-such-sweep.json -o a.h5; then fail "a missing sweep file was accepted"; fi
  [[ -s missing.log ]] || fail "no message for a missing sweep file"
}

test_damaged_archive_rebuilt() {
  copy_reference
  before=$(fingerprint a.h5.runs)
  size=$(stat -c %s a.h5)
  local how
  for how in truncated garbage deleted empty; do
    case $how in
      truncated) truncate -s $((size / 2)) a.h5 ;;
      garbage) head -c "$size" /dev/urandom > a.h5 ;;
      deleted) rm a.h5 ;;
      empty) : > a.h5 ;;
    esac
    campaign "$how.log" sweep.json -o a.h5 || fail "$how archive: campaign exited non-zero: $(tail -20 "$how.log")"
    echo "--- $how:"; cat "$how.log"
    grep -qiE "rebuil|damag|missing" "$how.log" || fail "$how archive: no message about rebuilding it"
    assert_to_run "$how.log" 0
    [[ $(fingerprint a.h5.runs | grep -v sweep.json) == "$(echo "$before" | grep -v sweep.json)" ]] \
      || fail "$how archive: run files changed (jobs rerun?)"
    assert_equal_archives "$ref/a.h5" a.h5
    h5dump -H a.h5 > /dev/null || fail "$how archive: h5dump cannot read the rebuilt archive"
  done
  # An archive that is valid HDF5 but lacks a run, or holds one too many, is brought in step.
  "$python" -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r+"); del f["runs"][sorted(f["runs"])[0]]' a.h5
  campaign lacking.log sweep.json -o a.h5 || fail "archive lacking a run: $(tail -20 lacking.log)"
  assert_equal_archives "$ref/a.h5" a.h5
  "$python" -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r+"); f["runs"].create_group("00000000deadbeef").attrs["status"] = "done"' a.h5
  campaign extra.log sweep.json -o a.h5 || fail "archive with a stray run: $(tail -20 extra.log)"
  assert_equal_archives "$ref/a.h5" a.h5
}

# A block zeroed inside the archive's global heap (where HDF5 keeps its variable-length strings)
# makes HDF5 itself loop forever on reading a run's status: status and analyze must refuse it in
# bounded time (the whole-file check in the checker process), damage nothing, and the next
# campaign rebuilds it.
test_archive_that_stalls_hdf5_refused_by_status_analyze_and_figures() {
  copy_reference
  "$python" -c 'import sys
data = open(sys.argv[1], "rb").read()
heap = data.index(b"GCOL")
with open(sys.argv[1], "r+b") as f:
    f.seek(heap + 243); f.write(bytes(512))' a.h5
  damaged=$(sha256sum < a.h5)
  # The check's limit, 20 s, cut to 3: the stall is found the same way, without 80 s of waiting.
  export STICKSLIP_CHECK_SECONDS=3
  local rc=0
  timeout 50 "$bin" status a.h5 > status.out 2> status.err || rc=$?
  cat status.out status.err
  [[ $rc == 1 ]] || fail "status of an archive that stalls HDF5 exited $rc, not 1 (124: it hung)"
  grep -q "is damaged" status.err || fail "status does not say the archive is damaged"
  rc=0
  timeout 50 "$bin" analyze a.h5 -o out.h5 > analyze.out 2> analyze.err || rc=$?
  cat analyze.err
  [[ $rc == 1 ]] || fail "analyze of an archive that stalls HDF5 exited $rc, not 1 (124: it hung)"
  grep -q "is damaged" analyze.err || fail "analyze does not say the archive is damaged"
  [[ ! -e out.h5 ]] || fail "analyze left out.h5 behind"
  # The Python tools share one opening (read/archive.py): the figures stand for them all.
  rc=0
  timeout 50 "$here/../analysis/figures" a.h5 -o figs > figures.out 2> figures.err || rc=$?
  cat figures.err
  [[ $rc == 2 ]] || fail "figures of an archive that stalls HDF5 exited $rc, not 2 (124: it hung)"
  grep -q "is damaged" figures.err || fail "figures do not say the archive is damaged"
  [[ ! -e figs ]] || fail "figures made their folder for a damaged archive"
  [[ $(sha256sum < a.h5) == "$damaged" ]] || fail "status, analyze or figures changed the damaged archive"
  campaign rebuild.log sweep.json -o a.h5 || fail "campaign over the damaged archive: $(tail -20 rebuild.log)"
  assert_to_run rebuild.log 0
  assert_equal_archives "$ref/a.h5" a.h5
}

# A damaged run file comes back from the archive's copy of its run; without one, the job reruns.
test_damaged_run_file_recovered_or_rerun() {
  copy_reference
  victim=$(stored_ids a.h5.runs | head -1)
  truncate -s 1000 "a.h5.runs/$victim.h5"
  campaign recovered.log sweep.json -o a.h5 || fail "campaign with a damaged run file: $(tail -20 recovered.log)"
  cat recovered.log
  grep -q "recovered 1 runs from" recovered.log || fail "the damaged run was not taken from the archive"
  assert_to_run recovered.log 0
  assert_equal_archives "$ref/a.h5" a.h5
  "${compare[@]}" --single "a.h5.runs/$victim.h5" "$ref/a.h5" || fail "the recovered run differs from the reference"
  truncate -s 1000 "a.h5.runs/$victim.h5"
  rm a.h5
  campaign rerun.log sweep.json -o a.h5 || fail "campaign with a damaged run file and no archive: $(tail -20 rerun.log)"
  assert_to_run rerun.log 1
  assert_equal_archives "$ref/a.h5" a.h5
  "${compare[@]}" --single "a.h5.runs/$victim.h5" "$ref/a.h5" || fail "the rerun job differs from the reference"
}

# The archive is rebuilt from the run folder: runs only the archive holds go back into the folder
# first, whether the folder lost some run files or its sweep.json too (an import cut short by an
# older build, which wrote sweep.json last).
test_archive_runs_missing_from_the_folder_are_recovered_not_rerun() {
  copy_reference
  ids=($(stored_ids a.h5.runs))
  rm "a.h5.runs/${ids[0]}.h5" "a.h5.runs/${ids[3]}.h5"
  campaign part.log sweep.json -o a.h5 || fail "campaign over a part of its run folder: $(tail -20 part.log)"
  grep -q "recovered 2 runs from" part.log || fail "the 2 runs only the archive held were not recovered: $(cat part.log)"
  assert_to_run part.log 0
  assert_equal_archives "$ref/a.h5" a.h5
  rm a.h5.runs/sweep.json "a.h5.runs/${ids[1]}.h5"
  campaign nosweep.log sweep.json -o a.h5 || fail "campaign over run files without sweep.json: $(tail -20 nosweep.log)"
  grep -q "recovered 1 runs from" nosweep.log || fail "not recovered without sweep.json: $(cat nosweep.log)"
  assert_to_run nosweep.log 0
  assert_equal_archives "$ref/a.h5" a.h5
  [[ $(stored_ids a.h5.runs) == $(stored_ids "$ref/a.h5.runs") ]] || fail "the run folder is not whole again"
}

test_second_campaign_refused_while_one_runs() {
  # A slower sweep: 4 jobs of about 3 s, one process.
  tiny_sweep slow.json "0.5" "1, 2" 40000
  setsid "$bin" campaign slow.json -o a.h5 > first.log 2>&1 &
  first=$!
  echo $first >> "$sessions_file"
  # The lock is held once the lock file holds the holder's pid (written after flock succeeds).
  for _ in $(seq 200); do
    [[ -s a.h5.lock ]] && break
    kill -0 $first 2>/dev/null || break
    sleep 0.05
  done
  [[ -s a.h5.lock ]] || { kill -KILL -- -$first; fail "no lock file a.h5.lock: $(ls -a) $(cat first.log)"; }
  kill -0 $first 2>/dev/null || fail "the first campaign ended before the test could start a second"
  stored_before=$( (stored_ids a.h5.runs 2>/dev/null || true) | wc -l)
  if campaign second.log slow.json -o a.h5; then second_rc=0; else second_rc=$?; fi
  if mpi_campaign second-mpi.log slow.json -o a.h5; then mpi_rc=0; else mpi_rc=$?; fi
  still_running=0
  kill -0 $first 2>/dev/null && still_running=1
  echo "--- second:"; cat second.log; echo "--- second under mpirun:"; tail -5 second-mpi.log
  [[ $second_rc != 0 ]] || fail "a second campaign on a busy archive exited 0"
  grep -qi "lock\|another campaign" second.log || fail "the refusal does not mention the lock"
  [[ $mpi_rc != 0 ]] || fail "a second mpirun campaign on a busy archive exited 0"
  grep -qi "lock\|another campaign" second-mpi.log || fail "the mpirun refusal does not mention the lock"
  [[ $still_running == 1 ]] || echo "NOTE: the first campaign finished during the check (stored before: $stored_before)"
  if wait $first; then first_rc=0; else first_rc=$?; fi
  : > "$sessions_file"  # reaped: its pid may be reused
  [[ $first_rc == 0 ]] || fail "the first campaign failed: $(tail -20 first.log)"
  grep -q "complete" first.log || fail "the first campaign did not complete"
  "$bin" status a.h5 | grep -qE "jobs 4: done 4 " || fail "status after the first campaign: $("$bin" status a.h5)"
  # Once it ended, the lock is free again.
  campaign after.log slow.json -o a.h5 || fail "a campaign after the first ended: $(tail -5 after.log)"
  assert_to_run after.log 0
}

test_dry_run_runs_nothing() {
  tiny_sweep sweep.json
  "$bin" campaign sweep.json -o a.h5 --dry-run > dry.out 2> dry.err || fail "dry run exited non-zero: $(cat dry.err)"
  cat dry.out
  [[ $(grep -cE '^[0-9a-f]{16} ' dry.out) == 8 ]] || fail "dry run does not list 8 jobs"
  grep -q "8 jobs, 0 stored" dry.out || fail "dry run summary"
  grep -qE "about .+ to run" dry.out || fail "dry run gives no estimated cost"
  [[ ! -e a.h5 ]] || fail "the dry run created the archive"
  [[ ! -e a.h5.runs ]] || fail "the dry run created the run folder"
  [[ ! -e a.h5.lock ]] || echo "NOTE: the dry run created the lock file"
  mpirun_out=$("${mpirun[@]}" "$bin" campaign sweep.json -o a.h5 --dry-run 2>&1) || fail "mpirun dry run: $mpirun_out"
  [[ $(grep -cE '^[0-9a-f]{16} ' <<< "$mpirun_out") == 8 ]] || fail "mpirun dry run does not list 8 jobs once"
  [[ ! -e a.h5 && ! -e a.h5.runs ]] || fail "the mpirun dry run created the archive"
  # On a finished campaign it lists everything stored and leaves the archive as it was.
  copy_reference
  a_md5=$(md5sum < a.h5)
  before=$(fingerprint a.h5.runs)
  "$bin" campaign sweep.json -o a.h5 --dry-run > dry2.out || fail "dry run on the reference"
  grep -q "8 jobs, 8 stored" dry2.out || fail "dry run on the reference: $(tail -2 dry2.out)"
  grep -qE "^the 8 done runs stored here took [0-9.]+ times their estimate" dry2.out \
    || fail "the dry run does not set the done runs' time against their estimate: $(tail -1 dry2.out)"
  [[ $(grep -c ' stored$' dry2.out) == 8 ]] || fail "dry run does not mark 8 jobs stored"
  [[ $(md5sum < a.h5) == "$a_md5" && $(fingerprint a.h5.runs) == "$before" ]] || fail "the dry run touched the campaign"
}

test_reuse_takes_the_same_done_jobs_from_another_campaign_untouched() {
  before=$(fingerprint "$ref/a.h5.runs")
  tiny_sweep b.json "0.8, 1.0"               # mu_s_pb 0.8: 4 of its 8 jobs are the reference's
  comm -12 <(dry_run_ids "$ref/sweep.json") <(dry_run_ids b.json) > shared.ids
  [[ $(wc -l < shared.ids) == 4 ]] || fail "the sweeps share $(wc -l < shared.ids) jobs, expected 4"
  "$bin" campaign b.json -o b.h5 --reuse "$ref/a.h5" --dry-run > dry.out || fail "dry run with --reuse"
  grep -q "8 jobs, 0 stored, 4 to reuse" dry.out || fail "dry run with --reuse: $(tail -1 dry.out)"
  [[ ! -e b.h5.runs ]] || fail "the dry run created the run folder"
  mpi_campaign b.log b.json -o b.h5 --reuse "$ref/a.h5" || fail "campaign with --reuse: $(tail -20 b.log)"
  cat b.log
  grep -q "4 run(s) copied in" b.log || fail "no reuse line in the log"
  assert_to_run b.log 4
  while read -r id; do
    cmp "$ref/a.h5.runs/$id.h5" "b.h5.runs/$id.h5" || fail "run $id is not the reference's file"
  done < shared.ids
  "$bin" status b.h5 | grep -qE "jobs 8: done 8 " || fail "status after reuse: $("$bin" status b.h5)"
  archive_ids b.h5 | diff <(dry_run_ids b.json) - || fail "the archive's runs are not the sweep's jobs"
  [[ $(fingerprint "$ref/a.h5.runs") == "$before" ]] || fail "the source's run folder changed"
  # A campaign analysed otherwise takes nothing: a run file carries its analysis.
  tiny_sweep c.json "0.8, 1.0"
  sed -i 's/"min_stick_duration": 0.5/"min_stick_duration": 0.7/' c.json
  "$bin" campaign c.json -o c.h5 --reuse "$ref/a.h5" --dry-run > c.out 2> c.err || fail "dry run, other analysis"
  grep -q "8 jobs, 0 stored;" c.out || fail "runs analysed otherwise were reused: $(tail -1 c.out)"
  grep -q "analysed under other settings" c.err || fail "no note on the other analysis: $(cat c.err)"
  # A source that is no campaign is refused before any work.
  if campaign bad.log b.json -o d.h5 --reuse nowhere.h5; then fail "a missing --reuse source was accepted"; fi
  grep -q "no campaign there" bad.log || fail "the refusal does not say why: $(cat bad.log)"
  [[ ! -e d.h5 && ! -e d.h5.runs ]] || fail "the refused campaign created files"
}

test_reuse_takes_done_runs_from_a_slim_copy_when_the_run_folder_is_gone() {
  # The scratch folder lost, its slim copy committed: the campaign runs only what it lacks.
  "$bin" slim "$ref/a.h5" -o slim.h5 > /dev/null || fail "stickslip slim failed"
  slim_md5=$(md5sum < slim.h5)
  tiny_sweep b.json "0.8, 1.0"
  comm -12 <(dry_run_ids "$ref/sweep.json") <(dry_run_ids b.json) > shared.ids
  "$bin" campaign b.json -o b.h5 --reuse slim.h5 --dry-run > dry.out 2> dry.err || fail "dry run: $(cat dry.err)"
  grep -q "8 jobs, 0 stored, 4 to reuse" dry.out || fail "dry run with a slim --reuse: $(tail -1 dry.out)"
  grep -q "is a slim copy: its 4 run(s) come without their time series" dry.err || fail "no note: $(cat dry.err)"
  campaign b.log b.json -o b.h5 --reuse slim.h5 || fail "campaign with a slim --reuse: $(tail -20 b.log)"
  assert_to_run b.log 4
  [[ $(md5sum < slim.h5) == "$slim_md5" ]] || fail "the slim copy changed"
  "$bin" status b.h5 | grep -qE "jobs 8: done 8 " || fail "status: $("$bin" status b.h5)"
  # The reused runs carry the reference's analysis and the mark; their points' table rows are the
  # reference's (the table is built from the stored analysis, there being no series).
  "$python" - "$ref/a.h5" b.h5 shared.ids <<'PY' || fail "the reused runs or their table rows"
import sys, h5py, numpy as np
ref, b = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
shared = open(sys.argv[3]).read().split()
# A run analysed since the rises are stored (analysis/stick_rise_*) gets no second copy of them.
for job, run in h5py.File("slim.h5", "r")["runs"].items():
    assert "analysis/stick_rise_ratio" in run and "stick_rise" not in run, job
for job in shared:
    run = b["runs"][job]
    assert "series" not in run and run.attrs["series_dropped"] == "slim.h5", dict(run.attrs)
    for key, value in ref["runs"][job]["analysis"].attrs.items():
        assert np.array_equal(run["analysis"].attrs[key], value, equal_nan=True), (job, key)
    assert np.array_equal(run["analysis/force_pdf"][()], ref["runs"][job]["analysis/force_pdf"][()])
def rows(f):
    t = f["campaign/table"]
    points = [p.decode() if isinstance(p, bytes) else p for p in t["point_id"][()]]
    return {p: i for i, p in enumerate(points)}, t
(rr, rt), (br, bt) = rows(ref), rows(b)
both = set(rr) & set(br)
assert len(both) == 2, both
for name in ("mean_force", "stuck_fraction", "velocity_pdf", "force_pdf"):
    for p in both:
        assert np.allclose(rt[name][rr[p]], bt[name][br[p]], equal_nan=True), (name, p)
PY
  # A rerun finds every run file valid; the archive, removed, is rebuilt from them.
  campaign again.log b.json -o b.h5 --reuse slim.h5 || fail "rerun: $(tail -5 again.log)"
  assert_to_run again.log 0
  rm b.h5
  campaign rebuilt.log b.json -o b.h5 || fail "rebuild without the archive: $(tail -5 rebuilt.log)"
  assert_to_run rebuilt.log 0
  "$bin" status b.h5 | grep -qE "jobs 8: done 8 " || fail "status after the rebuild"
  # Re-analysis has no series to work on: refused before anything is written.
  if "$bin" analyze b.h5 -o c.h5 --min-stick-duration 0.7 > an.log 2>&1; then fail "a run without series was analysed"; fi
  grep -q "have no series to analyse again" an.log || fail "the refusal does not say why: $(cat an.log)"
  [[ ! -e c.h5 ]] || fail "the refused analysis wrote c.h5"
  # An archive copied without its run folder gives its runs whole, series included.
  cp "$ref/a.h5" lone.h5
  campaign lone.log b.json -o d.h5 --reuse lone.h5 || fail "campaign with an archive-file --reuse: $(tail -5 lone.log)"
  assert_to_run lone.log 4
  while read -r id; do
    "$python" -c 'import sys, h5py; r = h5py.File(sys.argv[1], "r")["runs"][sys.argv[2]]; assert "series" in r and "series_dropped" not in r.attrs' \
      d.h5.runs/$id.h5 "$id" || fail "run $id from the lone archive lacks its series"
  done < shared.ids
}

test_unstable_jobs_recorded_and_retried() {
  # One point whose overlap limit no run can meet: its jobs end "unstable" at the first check.
  tiny_sweep sweep.json "0.5" "1, 2" 3000 "0.2"
  sed -i 's/"grids": \[{/"grids": [{"max_overlap": [0.1, 0.0001], /' sweep.json
  campaign first.log sweep.json -o a.h5 || fail "a campaign with unstable jobs exited non-zero: $(tail -5 first.log)"
  grep -v ' progress \[' first.log
  "$bin" status a.h5 > status.out
  cat status.out
  grep -qE "jobs 4: done 2 +failed 0 +unstable 2 +pending 0" status.out || fail "status does not count 2 unstable"
  "$python" - a.h5 <<'PY' || fail "unstable runs in the archive"
import sys, h5py
runs = h5py.File(sys.argv[1], "r")["runs"]
unstable = [r for r in runs.values() if r.attrs["status"] == "unstable"]
assert len(unstable) == 2, [r.attrs["status"] for r in runs.values()]
for r in unstable:
    assert "overlap" in r.attrs["reason"], r.attrs["reason"]
    assert r.attrs["reason_code"] == "overlap", r.attrs["reason_code"]
    assert r.attrs["steps_done"] < 3000 and "series" in r and "analysis" in r
PY
  before=$(fingerprint a.h5.runs | grep -v sweep.json)
  campaign again.log sweep.json -o a.h5 || fail "resume of a campaign with unstable jobs"
  assert_to_run again.log 0
  [[ $(fingerprint a.h5.runs | grep -v sweep.json) == "$before" ]] || fail "a plain resume reran recorded jobs"
  campaign retry.log sweep.json -o a.h5 --retry-failed || fail "--retry-failed exited non-zero: $(tail -5 retry.log)"
  assert_to_run retry.log 2
  [[ $(ls a.h5.runs | grep -c 'retried') == 2 ]] || fail "--retry-failed did not keep the 2 old run files aside: $(ls a.h5.runs)"
  "$bin" status a.h5 | grep -qE "jobs 4: done 2 +failed 0 +unstable 2 +pending 0" || fail "status after --retry-failed"
}

test_mpirun_with_more_ranks_than_jobs() {
  tiny_sweep sweep.json "0.5" "1" 3000 "0.2"
  timeout 120 "${mpirun[@]}" "$bin" campaign sweep.json -o a.h5 > one.log 2>&1 || fail "1 job on 3 ranks: $(tail -5 one.log)"
  "$bin" status a.h5 | grep -qE "jobs 1: done 1 " || fail "status of the 1-job campaign"
}

# "Nothing completed is lost": the run folder is where results are durable, but the archive is
# what users copy around. An archive whose run folder is gone (copied alone, or the folder
# deleted) still holds finished runs: a campaign must not silently replace it with a rebuild
# from nothing. Either refuse (non-zero, archive byte-identical) or keep its runs (0 to run).
# The same for a file at -o that is no campaign's archive at all (here a `stickslip run` file).
test_archive_without_run_folder_not_discarded() {
  local problems=()
  cp "$ref/sweep.json" "$ref/a.h5" .
  a_md5=$(md5sum < a.h5)
  if campaign lone.log sweep.json -o a.h5; then
    grep -v ' progress \[' lone.log
    if ! grep -qE "[^0-9]0 to run on" lone.log; then
      [[ $(md5sum < a.h5) == "$a_md5" ]] || echo "the archive's 8 runs were replaced by a rebuild from an empty run folder"
      problems+=("an archive holding 8 finished runs, without its run folder, was rebuilt from nothing and all 8 jobs rerun")
    else
      "${compare[@]}" --campaign "$ref/a.h5" a.h5 || problems+=("the archive kept without its run folder differs")
    fi
  else
    grep -v ' progress \[' lone.log
    [[ $(md5sum < a.h5) == "$a_md5" ]] || problems+=("refused, but the archive changed")
  fi
  # Files at -o that are no campaign's archive: a `stickslip run` result, a text file.
  "$python" -c 'import sys, h5py
runs = h5py.File(sys.argv[1], "r")["runs"]
print(runs[sorted(runs)[0]].attrs["job_json"])' "$ref/a.h5" > job.json
  "$bin" run job.json -o mine.h5 > run.log 2>&1 || fail "stickslip run: $(cat run.log)"
  echo "a user's notes" > notes.txt
  # A slim copy, alone and beside a run folder: a rebuild would drop what only it may still hold.
  "$bin" slim "$ref/a.h5" -o slim.h5 > /dev/null || fail "stickslip slim failed"
  cp slim.h5 slim_beside_runs.h5 && cp -r "$ref/a.h5.runs" slim_beside_runs.h5.runs
  local f before
  for f in mine.h5 notes.txt slim.h5 slim_beside_runs.h5; do
    before=$(md5sum < "$f")
    if campaign "$f.log" sweep.json -o "$f"; then
      problems+=("a campaign replaced an existing file that is no campaign's archive ($f) with its archive")
    else
      echo "--- $f:"; cat "$f.log"
    fi
    [[ $(md5sum < "$f") == "$before" ]] || problems+=("$f was overwritten")
  done
  ((${#problems[@]} == 0)) || fail "$(printf '%s; ' "${problems[@]}")"
}

# The comparisons above are only as good as compare_archives.py: it must see a one-bit change.
test_compare_archives_detects_differences() {
  local change
  "${compare[@]}" --campaign "$ref/a.h5" "$ref/a.h5" > /dev/null || fail "an archive differs from itself"
  for change in series_bit snapshot_bit analysis_attr analysis_nan status job_json missing_run extra_run \
                series_dtype table_value; do
    cp "$ref/a.h5" "$change.h5"
    "$python" - "$change.h5" "$change" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r+")
change = sys.argv[2]
run = f["runs"][sorted(f["runs"])[3]]
def flip(d, i):
    v = d[()]
    v.reshape(-1).view(np.uint8)[i * v.itemsize] ^= 1
    d[...] = v
if change == "series_bit": flip(run["series/theta_intruder"], 50)
elif change == "snapshot_bit": flip(run["snapshots/xy"], 100)
elif change == "analysis_attr": run["analysis"].attrs["mean_force"] = np.nextafter(run["analysis"].attrs["mean_force"], 0)
elif change == "analysis_nan": run["analysis"].attrs["creep_velocity"] = np.nan if not np.isnan(run["analysis"].attrs["creep_velocity"]) else 0.0
elif change == "status": run.attrs["status"] = "unstable"
elif change == "job_json": run.attrs["job_json"] = run.attrs["job_json"].replace('"seed":', '"seed": ')
elif change == "missing_run": del f["runs"][run.name.split("/")[-1]]
elif change == "extra_run": f["runs"].copy(run, "ffffffffffffffff")
elif change == "series_dtype":
    v = run["series/contacts"][()]; del run["series/contacts"]; run["series"].create_dataset("contacts", data=v.astype(np.int64))
elif change == "table_value": flip(f["campaign/table/mean_force"], 1)
PY
    if "${compare[@]}" --campaign "$ref/a.h5" "$change.h5" > "$change.out"; then fail "compare_archives missed: $change"; fi
    echo "$change: $(head -1 "$change.out")"
  done
  # Metadata that differs between two executions is ignored.
  cp "$ref/a.h5" meta.h5
  "$python" -c 'import sys, h5py
f = h5py.File(sys.argv[1], "r+")
for r in f["runs"].values():
    r.attrs["host"] = "elsewhere"; r.attrs["wall_seconds"] = 1.0; r.attrs["start_time"] = "2000-01-01T00:00:00Z"' meta.h5
  "${compare[@]}" --campaign "$ref/a.h5" meta.h5 || fail "compare_archives does not ignore host/wall_seconds/start_time"
}

# wait_for GLOB PID: until a file matching GLOB exists (true) or PID has ended / 60 s (false).
wait_for() {
  local pattern=$1 pid=$2
  for _ in $(seq 1200); do
    compgen -G "$pattern" > /dev/null && return 0
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

# wait_for_line FILE TEXT PID: until FILE holds a line with TEXT (true) or PID has ended / 60 s.
wait_for_line() {
  local file=$1 text=$2 pid=$3
  for _ in $(seq 1200); do
    grep -qF -- "$text" "$file" 2>/dev/null && return 0
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

# SIGTERM (one process) or SIGUSR1 (to mpirun, which forwards it) stops a campaign at its jobs'
# next save points, with exit code 3; the same command then resumes the jobs from their
# checkpoints, and the archive equals one made without any stop.
test_reanalysed_archive_equals_a_campaign_under_those_settings() {
  mkdir c && (cd c && copy_reference)
  local run_file
  run_file=c/a.h5.runs/$(stored_ids c/a.h5.runs | head -1).h5
  fingerprint c > before.txt
  # An archive and a campaign's run file follow their sweep: never re-analysed in place.
  if "$bin" analyze c/a.h5 --skip-revolutions 0.2 > in_place.log 2>&1; then fail "analyze rewrote an archive in place"; fi
  grep -q "with -o OUT.h5" in_place.log || fail "no reason given: $(cat in_place.log)"
  if "$bin" analyze "$run_file" --skip-revolutions 0.2 > run_file.log 2>&1; then fail "analyze rewrote a campaign's run file"; fi
  "$bin" analyze c/a.h5 -o re.h5 --skip-revolutions 0.2 --min-stick-duration 1 --force-bins 9 \
    --velocity-frame-interval 0.3 > re.log 2>&1 || fail "analyze -o: $(cat re.log)"
  if "$bin" analyze c/a.h5 -o re.h5 > again.log 2>&1; then fail "analyze -o replaced an existing file"; fi
  fingerprint c > after.txt
  diff before.txt after.txt || fail "analyze changed the campaign's files"
  # Not while a campaign holds the archive's lock.
  "$python" -c 'import fcntl, time; f = open("c/a.h5.lock", "a"); fcntl.flock(f, fcntl.LOCK_EX)
open("held", "w"); time.sleep(30)' &
  local holder=$!
  for _ in $(seq 100); do [[ -e held ]] && break; sleep 0.05; done
  if "$bin" analyze c/a.h5 -o busy.h5 > busy.log 2>&1; then fail "analyze ran on a running campaign's archive"; fi
  kill $holder
  grep -q "a campaign is running" busy.log && [[ ! -e busy.h5 ]] || fail "busy archive: $(cat busy.log)"
  # Only the options given change: the rest keep the sweep's block (skip_revolutions 0,
  # min_stick_duration 0.5), not the defaults.
  "$bin" analyze c/a.h5 -o bins.h5 --force-bins 7 > bins.log 2>&1 || fail "analyze --force-bins: $(cat bins.log)"
  "$python" - bins.h5 <<'PY' || fail "the options not given did not keep the sweep's settings"
import json, sys, h5py
a = json.loads(h5py.File(sys.argv[1], "r")["campaign"].attrs["sweep_json"])["analysis"]
assert (a["force_bins"], a["skip_revolutions"], a["min_stick_duration"]) == (7, 0, 0.5), a
assert "velocity_frame_interval" not in a, a   # at its default: the sweep text older builds wrote
PY
  if "$bin" analyze c/a.h5 -o bad.h5 --force-bins 0 > bad.log 2>&1; then fail "analyze took 0 force bins"; fi
  [[ ! -e bad.h5 ]] || fail "a refused analysis wrote bad.h5"
  # A file without runs: said so, nothing written.
  "$python" -c 'import h5py; h5py.File("empty.h5", "w")'
  if "$bin" analyze empty.h5 -o out.h5 > empty.log 2>&1; then fail "analyze of a file without runs succeeded"; fi
  grep -q "holds no runs" empty.log && [[ ! -e out.h5 ]] || fail "no runs: $(cat empty.log)"
  # The sweep with re.h5's analysis block, run as a campaign, gives re.h5: runs, sweep text, table.
  "$python" - re.h5 > re.json <<'PY'
import json, sys, h5py
print(h5py.File(sys.argv[1], "r")["campaign"].attrs["sweep_json"])
PY
  grep -q '"force_bins":9' re.json && grep -q '"velocity_frame_interval":0.3' re.json \
    || fail "re.h5's sweep text does not carry the new settings: $(cat re.json)"
  campaign fresh.log re.json -o fresh.h5 || fail "the campaign under the new settings failed: $(tail -5 fresh.log)"
  assert_equal_archives fresh.h5 re.h5
}

test_stop_signal_saves_and_resumes() {
  tiny_sweep long.json "0.5" "1, 2, 3" 30000 "0.2"
  sed -i 's/"snapshot_interval": 5000,/"snapshot_interval": 5000, "save_interval": 2000,/' long.json
  mpi_campaign ref.log long.json -o ref.h5 || fail "the uninterrupted campaign: $(tail -5 ref.log)"
  local how rc
  for how in single mpirun launcher; do
    if [[ $how == single ]]; then
      setsid "$bin" campaign long.json -o $how.h5 --checkpoint-seconds 0.2 > $how-stop.log 2>&1 &
    elif [[ $how == mpirun ]]; then
      setsid "${mpirun[@]}" "$bin" campaign long.json -o $how.h5 --checkpoint-seconds 0.2 > $how-stop.log 2>&1 &
    else
      # The local launcher as a terminal starts it: a session of its own whose process group
      # a Ctrl-C signals whole, SIGINT not ignored (bash ignores it in what it puts in the
      # background, so python starts it). mpirun must not see that SIGINT: it would kill the
      # ranks a second later instead of letting them save.
      STICKSLIP_BIN=$bin "$python" -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.setsid()
open(sys.argv[1], "w").write(str(os.getpid()))
os.execv(sys.argv[2], sys.argv[2:])' launcher.pid "$here/../cluster/run-campaign" long.json $how.h5 1 \
        --checkpoint-seconds 0.2 > $how-stop.log 2>&1 &
    fi
    pid=$!
    echo $pid >> "$sessions_file"
    wait_for "$how.h5.runs/*.checkpoint.h5" $pid || fail "$how: no checkpoint file appeared: $(ls $how.h5.runs)"
    case $how in
      single) kill -TERM $pid ;;
      mpirun) kill -USR1 $pid ;;
      launcher)  # the whole process group, as a terminal's Ctrl-C; python became the launcher
        [[ $(< launcher.pid) == "$pid" ]] || fail "launcher: started as $(< launcher.pid), not $pid"
        kill -INT -- -$pid ;;
    esac
    if wait $pid; then rc=0; else rc=$?; fi
    : > "$sessions_file"
    echo "--- $how, stopped:"; grep -v ' progress \[' $how-stop.log | head -12
    [[ $rc == 3 ]] || fail "$how: a stop request gave exit code $rc, expected 3"
    grep -q "stopped on request" $how-stop.log || fail "$how: no 'stopped on request' message"
    ls $how.h5.runs/*.checkpoint.h5 > /dev/null || fail "$how: no checkpoint left to resume from"
    stored=$(stored_ids $how.h5.runs | wc -l)
    ((stored < 3)) || fail "$how: every job finished before the stop; nothing resumed"
    if [[ $how == single ]]; then
      campaign $how-resume.log long.json -o $how.h5 || fail "$how: resume: $(tail -5 $how-resume.log)"
    else
      mpi_campaign $how-resume.log long.json -o $how.h5 || fail "$how: resume: $(tail -5 $how-resume.log)"
    fi
    echo "--- $how, resumed:"; grep -v ' progress \[' $how-resume.log | head -8
    grep -q "resuming from the checkpoint" $how-resume.log || fail "$how: no job resumed from its checkpoint"
    assert_equal_archives ref.h5 $how.h5
    [[ -z $(ls $how.h5.runs | grep checkpoint) ]] || fail "$how: checkpoints left after completion: $(ls $how.h5.runs)"
  done
}

# A campaign resumed on fewer ranks runs its checkpointed jobs before new ones: seed 3's
# checkpoint, saved by a campaign of seed 3 alone (the same job), waits behind nothing.
test_checkpointed_jobs_run_first() {
  local sweep
  for sweep in long last; do
    tiny_sweep $sweep.json "0.5" "$([[ $sweep == long ]] && echo "1, 2, 3" || echo 3)" 30000 "0.2"
    sed -i 's/"snapshot_interval": 5000,/"snapshot_interval": 5000, "save_interval": 2000,/' $sweep.json
  done
  setsid "$bin" campaign last.json -o last.h5 --checkpoint-seconds 0.2 > last.log 2>&1 &
  pid=$!
  echo $pid >> "$sessions_file"
  wait_for "last.h5.runs/*.checkpoint.h5" $pid || fail "no checkpoint file appeared: $(cat last.log)"
  kill -TERM $pid
  local rc=0
  wait $pid || rc=$?
  : > "$sessions_file"
  [[ $rc == 3 ]] || fail "the stop gave exit code $rc, expected 3"
  checkpoint=$(ls last.h5.runs/*.checkpoint.h5)
  id=$(basename "$checkpoint" .checkpoint.h5)
  dry_run_ids long.json | grep -qx "$id" || fail "seed 3's job $id is not a job of the 3-seed sweep"
  mkdir a.h5.runs
  cp "$checkpoint" a.h5.runs/
  campaign a.log long.json -o a.h5 || fail "the campaign: $(tail -5 a.log)"
  grep -q "3 to run on 1 rank(s), 1 from a checkpoint first" a.log || fail "no word of it: $(grep 'to run' a.log)"
  first=$(grep -m1 ' progress \[' a.log)
  [[ $first == *" ${id:0:6} "* ]] || fail "the first job run is not the checkpointed ${id:0:6}: $first"
  grep -q "resuming from the checkpoint" a.log || fail "it did not resume from the checkpoint"
}

# The local launcher leaves its ranks free to run on any core: mpirun's default binding would put
# rank 0 of every campaign on core 0, so two campaigns side by side would share one core.
test_local_launcher_leaves_ranks_unbound() {
  tiny_sweep long.json "0.5" "1" 400000 "0.2"
  sed -i 's/"snapshot_interval": 5000,/"snapshot_interval": 5000, "save_interval": 2000,/' long.json
  # Under nice: the launcher's own session (setsid) must not escape it through its autogroup.
  STICKSLIP_BIN=$bin setsid nice -n 7 "$here/../cluster/run-campaign" long.json a.h5 1 > run.log 2>&1 &
  pid=$!
  echo $pid >> "$sessions_file"
  # Read once the rank has started its job, past MPI_Init: on a loaded machine mpirun took
  # minutes to get there (bound to one core meanwhile), so the wait is long.
  local i
  for i in $(seq 3000); do grep -q "running 1" run.log && break; sleep 0.1; done
  rank=$(pgrep -f -- "^$bin campaign long.json") || fail "no campaign rank running: $(cat run.log)"
  grep Cpus_allowed_list /proc/$rank/status
  [[ $(grep Cpus_allowed_list /proc/$rank/status) == "$(grep Cpus_allowed_list /proc/self/status)" ]] \
    || fail "the rank is bound to fewer cores than it may use"
  if [[ -r /proc/$rank/autogroup ]]; then
    local wanted=$(($(nice) + 7 > 19 ? 19 : $(nice) + 7))  # the suite may itself run under nice
    cat /proc/$rank/autogroup
    [[ $(cat /proc/$rank/autogroup) == *" nice $wanted" ]] \
      || fail "the rank's autogroup is not at the caller's nice $wanted: $(cat /proc/$rank/autogroup)"
  fi
  kill -TERM $pid
  wait $pid || true
}

# A second signal quits at once, even with the next save point far away, and damages nothing:
# every stored run file stays valid, and the resumed campaign equals the reference.
test_second_signal_quits_at_once() {
  copy_reference
  rm -rf a.h5 a.h5.runs
  # Save points far apart: after one signal, the jobs would run on for a long while.
  sed 's/"snapshot_interval": 5000,/"snapshot_interval": 5000, "save_interval": 1000000,/' sweep.json > slow.json
  sed -i 's/"steps": 10000/"steps": 400000/' slow.json
  setsid "$bin" campaign slow.json -o b.h5 > stop.log 2>&1 &
  pid=$!
  echo $pid >> "$sessions_file"
  # Its first progress line says a job is running (rank 0 has handed one to its own thread).
  wait_for_line stop.log " progress [" $pid || fail "the campaign did not start its jobs: $(cat stop.log)"
  kill -TERM $pid
  wait_for_line stop.log "stop requested" $pid || fail "no word of the stop request: $(cat stop.log)"
  kill -0 $pid 2>/dev/null || fail "one signal stopped the campaign at once; it should wait for a save point"
  local t0=$SECONDS rc
  kill -TERM $pid
  if wait $pid; then rc=0; else rc=$?; fi
  : > "$sessions_file"
  ((SECONDS - t0 <= 2)) || fail "the second signal took $((SECONDS - t0)) s to stop the campaign"
  [[ $rc == 143 ]] || fail "exit code $rc after two SIGTERMs, expected 143 (128 + SIGTERM)"
  for f in b.h5.runs/*.h5; do
    [[ -e $f ]] || continue
    h5dump -H "$f" > /dev/null 2>&1 || fail "$f is damaged after the second signal"
  done
  campaign resume.log slow.json -o b.h5 --dry-run > /dev/null || fail "a dry run after the stop failed"
}

# --- driver ---------------------------------------------------------------------------------

tests=(test_single_process_campaign test_mpi_campaign_equals_single_process_and_run
       test_resume_runs_nothing test_extended_sweep_runs_only_new_jobs test_changed_sweep_refused
       test_bad_sweeps_refused test_damaged_archive_rebuilt test_archive_that_stalls_hdf5_refused_by_status_analyze_and_figures
       test_damaged_run_file_recovered_or_rerun test_archive_runs_missing_from_the_folder_are_recovered_not_rerun
       test_second_campaign_refused_while_one_runs test_dry_run_runs_nothing
       test_reuse_takes_the_same_done_jobs_from_another_campaign_untouched
       test_reuse_takes_done_runs_from_a_slim_copy_when_the_run_folder_is_gone
       test_unstable_jobs_recorded_and_retried test_mpirun_with_more_ranks_than_jobs
       test_archive_without_run_folder_not_discarded test_compare_archives_detects_differences
       test_reanalysed_archive_equals_a_campaign_under_those_settings
       test_stop_signal_saves_and_resumes test_checkpointed_jobs_run_first test_second_signal_quits_at_once
       test_local_launcher_leaves_ranks_unbound)
(($#)) && tests=("$@")

start=$SECONDS
make_reference
echo "reference campaign: $((SECONDS - start)) s"
passed=0 failed=0 failures=()
for t in "${tests[@]}"; do
  dir=$root/$t
  mkdir -p "$dir"
  t0=$SECONDS
  (cd "$dir" || exit 1; set -e; "$t") > "$dir.out" 2>&1
  rc=$?
  if [[ $rc == 0 ]]; then
    passed=$((passed + 1))
    echo "PASS $t ($((SECONDS - t0)) s)"
  else
    failed=$((failed + 1))
    failures+=("$t")
    echo "FAIL $t ($((SECONDS - t0)) s); its output:"
    sed 's/^/    /' "$dir.out" | tail -60
  fi
done
echo "$passed passed, $failed failed ($((SECONDS - start)) s)${failures[*]:+: ${failures[*]}}"
[[ $failed == 0 ]]
