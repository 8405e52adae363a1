#!/usr/bin/env bash
# stickslip run, end to end as a user runs it: a good job writes a file h5py reads with the
# archive's names; a bad job exits non-zero and writes nothing; an existing file is not replaced.
set -euo pipefail
bin="$1"
src=$(cd "$(dirname "$0")/.." && pwd)
export STICKSLIP_BINARY=$bin  # the Python readers check files whole with it
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

cat > "$dir/job.json" <<JOB
{"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 5, "steps": 600, "snapshot_interval": 300}
JOB
"$bin" run "$dir/job.json" -o "$dir/run.h5"
/usr/bin/python3 - "$dir/run.h5" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
for a in ("software", "version", "git_commit", "box2d_version", "format_version"):
    assert a in f.attrs, a
assert f.attrs["box2d_version"].startswith("2.4"), f.attrs["box2d_version"]
(job_id,) = list(f["runs"])
run = f["runs"][job_id]
for a in ("phi", "mu_d_pb", "mu_s_pb", "seed", "dt", "velocity_iterations", "position_iterations",
          "restitution_threshold", "sleeping", "intruder_hold", "record_interval", "status", "reason",
          "host", "start_time", "end_time", "wall_seconds", "steps_per_second", "job_json", "reason_code",
          "point_id", "builds"):
    assert a in run.attrs, a
assert run.attrs["builds"] == f.attrs["git_commit"], (run.attrs["builds"], f.attrs["git_commit"])
assert run.attrs["status"] == "done", run.attrs["status"]
assert run.attrs["reason_code"] == "none" and len(run.attrs["point_id"]) == 16, dict(run.attrs)
c = f["constants"]
assert abs(c["drive_omega"][()] - 0.00432) < 1e-12 and c["lab_force_unit"].attrs["unit"] == "N", dict(c)
assert run.attrs["phi"] == 0.7724 and run.attrs["seed"] == 5
names = ["step", "time", "theta_drive", "theta_intruder", "omega_intruder", "spring_force",
         "max_overlap", "contacts", "kinetic_energy", "intruder_radius"]
for n in names:
    d = run["series"][n]
    assert d.shape == (7,), (n, d.shape)
    assert isinstance(d.attrs["unit"], str), n
assert list(run["series/step"][:]) == [0, 100, 200, 300, 400, 500, 600]
assert run["snapshots/xy"].shape == (3, 1097, 2)
for a in ("n_sticks", "mean_force", "force_se", "force_p10", "force_p90", "creep_velocity",
          "waiting_time", "stuck_fraction"):
    assert a in run["analysis"].attrs, a
print("run file ok:", job_id)
PY

# analyze recomputes the stored analysis with other settings, in place, without rerunning.
"$bin" analyze "$dir/run.h5" --skip-revolutions 0 --min-stick-duration 0.5 --force-bins 7 > "$dir/analyze.out"
/usr/bin/python3 - "$dir/run.h5" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
(run,) = f["runs"].values()
a = run["analysis"]
assert a.attrs["skip_revolutions"] == 0.0 and a.attrs["min_stick_duration"] == 0.5, dict(a.attrs)
assert a["force_pdf"].shape == (7,) and a["force_pdf_edges"].shape == (8,)
assert a.attrs["analysed_samples"] == 7, a.attrs["analysed_samples"]
assert run["series/step"].shape == (7,)   # the series were not touched
print("analyze ok")
PY
# The camera velocity: frames every 0.2 over t = 0..0.6 are 4 frames, 3 velocities; the setting
# is stored with the analysis while it is set, and 0 (the recorded omega) leaves no trace.
# Frames finer than the 0.1 between samples are refused, naming the key, with nothing written.
"$bin" analyze "$dir/run.h5" --skip-revolutions 0 --velocity-frame-interval 0.2 --velocity-bins 5 > /dev/null
/usr/bin/python3 - "$dir/run.h5" <<'PY'
import sys, h5py
(run,) = h5py.File(sys.argv[1], "r")["runs"].values()
a = run["analysis"]
assert a.attrs["velocity_frame_interval"] == 0.2, dict(a.attrs)
assert a.attrs["min_stick_duration"] == 11.08, "options not given keep the defaults"
assert a["velocity_pdf"].shape == (5,) and a.attrs["analysed_samples"] == 7, dict(a.attrs)
PY
before=$(md5sum < "$dir/run.h5")
if "$bin" analyze "$dir/run.h5" --skip-revolutions 0 --velocity-frame-interval 0.05 2>"$dir/err"; then
  echo "FAIL: frames finer than the recorded samples were taken"; exit 1
fi
grep -q "analysis.velocity_frame_interval: 0.05 is shorter than run .*recorded interval, 0.1;" "$dir/err" || { cat "$dir/err"; exit 1; }
if "$bin" analyze "$dir/run.h5" --velocity-frame-interval -1 2>"$dir/err"; then echo "FAIL: took -1"; exit 1; fi
grep -q "velocity_frame_interval must be finite and >= 0" "$dir/err" || { cat "$dir/err"; exit 1; }
[[ $(md5sum < "$dir/run.h5") == "$before" ]] || { echo "FAIL: a refused analysis changed the file"; exit 1; }
"$bin" analyze "$dir/run.h5" --skip-revolutions 0 --velocity-frame-interval 0 > /dev/null
/usr/bin/python3 -c 'import sys, h5py; (r,) = h5py.File(sys.argv[1], "r")["runs"].values()
assert "velocity_frame_interval" not in r["analysis"].attrs' "$dir/run.h5"
echo "analyze --velocity-frame-interval ok"

# windows: the run's 600 steps are one window; its 3 snapshots give the track's grain fraction,
# the same as the analysis module's for the stored snapshots (computed here by hand).
"$bin" windows "$dir/run.h5" --csv > "$dir/windows.csv"
/usr/bin/python3 - "$dir/run.h5" "$dir/windows.csv" <<'PY'
import csv, sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
(run,) = f["runs"].values()
(row,) = list(csv.DictReader(open(sys.argv[2])))
assert int(row["samples"]) == 7 and float(row["revolution_begin"]) == 0.0, row
xy = run["snapshots/xy"][:].astype(float)
r = np.hypot(xy[..., 0], xy[..., 1])
radius = run["snapshots/radius"][:]
# Rough check: grains whose centre lies in the track, as a share of the track's area, brackets it.
lo, hi = 15.8 - 0.625, 15.8 + 0.625
inside = ((r > lo) & (r < hi)) * np.pi * radius ** 2
rough = inside.sum(axis=1).mean() / (np.pi * (hi ** 2 - lo ** 2))
assert abs(float(row["track_fraction"]) - rough) < 0.25 and 0.3 < float(row["track_fraction"]) < 1.0, (row, rough)
print("windows ok:", row["track_fraction"], "rough", round(rough, 4))
PY
if "$bin" windows "$dir/run.h5" --window 0 2>"$dir/err"; then echo "accepted a zero window"; exit 1; fi
# Camera frames shorter than the recorded interval (0.1) are refused by name; 0.3 runs.
if "$bin" windows "$dir/run.h5" --velocity-frame-interval 0.05 2>"$dir/err"; then echo "accepted frames of 0.05"; exit 1; fi
grep -q "velocity_frame_interval" "$dir/err"
"$bin" windows "$dir/run.h5" --velocity-frame-interval 0.3 --csv | grep -q "^run.h5:"

# The figure command draws this real file: non-empty PNGs.
"$src/analysis/figures" "$dir/run.h5" -o "$dir/figures" > "$dir/figures.out"
png=$(head -1 "$dir/figures.out")
[[ -s $png ]] || { echo "FAIL: the figures command wrote no file: '$png'"; exit 1; }
head -c 8 "$png" | grep -q PNG || { echo "FAIL: $png is not a PNG"; exit 1; }

# A file that exists is never replaced without --overwrite, and is left as it was.
before=$(md5sum < "$dir/run.h5")
if "$bin" run "$dir/job.json" -o "$dir/run.h5" 2>"$dir/err"; then echo "overwrote without --overwrite"; exit 1; fi
grep -q "exists" "$dir/err"
[[ $(md5sum < "$dir/run.h5") == "$before" ]]

# A bad job: clear message naming the key, non-zero exit, nothing written.
echo '{"phi": 0.7724, "mu_d_pb": 0.5, "mu_s_pb": 0.4, "seed": 1, "steps": 10}' > "$dir/bad.json"
if "$bin" run "$dir/bad.json" -o "$dir/bad.h5" 2>"$dir/err"; then echo "accepted a bad job"; exit 1; fi
grep -q "mu_d_pb" "$dir/err"
[[ ! -e $dir/bad.h5 ]] || { echo "FAIL: a bad job wrote $dir/bad.h5"; exit 1; }
if ls "$dir" | grep -q tmp; then echo "FAIL: a temporary file was left behind: $(ls "$dir")"; exit 1; fi
# bench --only names one method, by its name or its bracketed label; an unknown one is refused,
# with the names, before any state is read.
"$bin" bench --make-state "$dir/state.h5" --make-state-time 0.2 > /dev/null
rows() { "$bin" bench --state "$dir/state.h5" --only "$1" --steps 20 --chunk 10 | tail -n +3; }
[[ $(rows "paper vi 10" | wc -l) == 1 && $(rows "paper vi 10") == "paper vi 10 "* ]] || { echo "FAIL: --only 'paper vi 10'"; exit 1; }
[[ $(rows default | wc -l) == 1 && $(rows default) == *"(default)"* ]] || { echo "FAIL: --only default"; exit 1; }
if "$bin" bench --state "$dir/state.h5" --only "vi 1" 2>"$dir/err"; then echo "FAIL: --only took a part of a name"; exit 1; fi
grep -q 'no method named "vi 1"' "$dir/err" && grep -q "paper vi 100 (reference)" "$dir/err"
# run --from: a job's state at a save point (bench --make-state --job) goes on exactly as the
# run from the start did; under another method it is marked as such; another packing or dt is
# refused before any work, with nothing written.
cat > "$dir/saving.json" <<JOB
{"phi": 0.7724, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 5, "steps": 600, "save_interval": 200}
JOB
"$bin" run "$dir/saving.json" -o "$dir/whole.h5" > /dev/null
"$bin" bench --make-state "$dir/at400.h5" --job "$dir/saving.json" --make-state-time 0.3 | grep -q "after 0.4 time units"
"$bin" run "$dir/saving.json" -o "$dir/goes_on.h5" --from "$dir/at400.h5" > /dev/null
sed 's/"seed": 5/"seed": 5, "velocity_iterations": 100/' "$dir/saving.json" > "$dir/vi100.json"
"$bin" run "$dir/vi100.json" -o "$dir/vi100.h5" --from "$dir/at400.h5" > /dev/null
/usr/bin/python3 - "$dir/whole.h5" "$dir/goes_on.h5" "$dir/vi100.h5" <<'PY'
import sys, h5py, numpy as np
whole, goes_on, vi100 = ((f, next(iter(f["runs"].values()))) for f in (h5py.File(p, "r") for p in sys.argv[1:]))
for name in ("step", "spring_force", "omega_intruder", "theta_intruder", "contacts", "kinetic_energy"):
    assert np.array_equal(whole[1]["series"][name][:], goes_on[1]["series"][name][:]), name
assert "from_state" not in whole[1].attrs
assert goes_on[1].attrs["builds"] == whole[0].attrs["git_commit"]   # one build computed both parts
assert goes_on[1].attrs["from_state"].endswith("at step 400"), goes_on[1].attrs["from_state"]
assert whole[1].attrs["steps_done"] == 600 and goes_on[1].attrs["steps_done"] == 200   # its own steps
w, v = whole[1]["series"], vi100[1]["series"]
assert np.array_equal(w["step"][:], v["step"][:])
assert np.array_equal(w["spring_force"][:5], v["spring_force"][:5])        # steps 0-400: the state's past
assert not np.array_equal(w["kinetic_energy"][5:], v["kinetic_energy"][5:])  # then 100 iterations
assert vi100[1].attrs["velocity_iterations"] == 100
print("run --from ok")
PY
# Held by the explicit radial spring instead of the joint: other joints, so they start from zero.
sed 's/"seed": 5/"seed": 5, "intruder_hold": "spring"/' "$dir/saving.json" > "$dir/spring.json"
"$bin" run "$dir/spring.json" -o "$dir/spring.h5" --from "$dir/at400.h5" > /dev/null
sed 's/"seed": 5/"seed": 6/' "$dir/saving.json" > "$dir/other_seed.json"
sed 's/"seed": 5/"seed": 5, "dt": 0.002/' "$dir/saving.json" > "$dir/other_dt.json"
for j in other_seed other_dt; do
  if "$bin" run "$dir/$j.json" -o "$dir/$j.h5" --from "$dir/at400.h5" 2>"$dir/err"; then echo "FAIL: went on from a state of $j"; exit 1; fi
  grep -q "cannot go on from" "$dir/err" && [[ ! -e $dir/$j.h5 ]] || { echo "FAIL: $j: $(cat "$dir/err")"; exit 1; }
done
grep -q "dt 0.001" "$dir/err"
# A number that must be positive says so in a line, before anything is written.
for bad in 0 -1 abc; do
  if "$bin" campaign "$src/sweeps/demo.json" -o "$dir/bad.h5" --checkpoint-seconds "$bad" 2>"$dir/err"; then
    echo "FAIL: --checkpoint-seconds $bad accepted"; exit 1
  fi
  grep -qx -- "--checkpoint-seconds: must be a positive number, not $bad" "$dir/err" && [[ ! -e $dir/bad.h5 && ! -e $dir/bad.h5.runs ]] \
    || { echo "FAIL: --checkpoint-seconds $bad: $(cat "$dir/err")"; exit 1; }
done
echo "cli run ok"
