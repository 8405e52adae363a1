#!/usr/bin/python3
"""Tests of the method chart, analysis/method_chart, on small synthetic method campaigns.

A plain script (no pytest): /usr/bin/python3 tests/test_method_chart.py [--keep DIR]
It writes folders of run files (and one archive) with h5py following README.md "Archive layout",
runs analysis/method_chart on them through subprocess as a user would, and checks what it
writes. Exits non-zero on a failure. --keep DIR leaves the inputs and outputs in DIR.

The campaign: two regimes (mu_d_pb 0.36 and 0.05), 3 seeds each, five settings:
  reference          dt 0.001, vi 100, pi 100 (the paper's method), wall 100 s
  vi10               the reference's statistics plus 0.1 noise floors: cheap and accurate, 20 s
  vi5                mean force biased by 5 noise floors in both regimes, 10 s
  vi10 pi3           accurate at 0.36, mean force biased by 3 noise floors at 0.05, 15 s
  dt0.05 vi10 pi10   unstable (max_overlap), 1 s
  vi10 pi10 spring k=3e9  unstable (intruder off its circle), 2 s
so the cheapest setting within the noise floor in both regimes is vi10.
"""

import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # script_checks beside this file
from script_checks import Results, work_folder, dataset, png_ok  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CHART = os.path.join(ROOT, "analysis", "method_chart")
REVOLUTION = 2 * math.pi / 0.00432
CELL = {"inner": {"count": 32, "radius": 4.0, "side": 0.682},
        "intruder_orbit_radius": 9.0,
        "outer": {"count": 112, "radius": 14.0, "side": 0.683}}

SWEEP = {
    "name": "method_test",
    "defaults": {"phi": 0.7724, "mu_s_pb": 1.0, "revolutions": 0.2, "dt": 0.001,
                 "velocity_iterations": 100, "position_iterations": 100, "cell": CELL,
                 "record_every": 0.1},
    "seeds": 3,
    "grids": [
        {"mu_d_pb": [0.36, 0.05], "seeds": [1, 2, 3]},
        {"mu_d_pb": [0.36, 0.05], "velocity_iterations": [5, 10]},
        {"mu_d_pb": [0.36, 0.05], "velocity_iterations": 10, "position_iterations": [3]},
        {"mu_d_pb": [0.36, 0.05], "velocity_iterations": 10, "position_iterations": 10,
         "dt": [0.05]},
        {"mu_d_pb": [0.36, 0.05], "velocity_iterations": 10, "position_iterations": 10,
         "intruder_hold": "spring", "radial_stiffness": [3e9]},
    ],
    "analysis": {"skip_revolutions": 0.05, "min_sticks_for_statistics": 5},
}

# name -> (method overrides, wall seconds, {regime: mean-force bias in noise floors}, status)
SETTINGS = {
    "reference": ({}, 100.0, {}, "done"),
    "vi10": ({"velocity_iterations": 10}, 20.0, {0.36: 0.1, 0.05: 0.1}, "done"),
    "vi5": ({"velocity_iterations": 5}, 10.0, {0.36: 5.0, 0.05: 5.0}, "done"),
    "vi10 pi3": ({"velocity_iterations": 10, "position_iterations": 3}, 15.0,
                 {0.36: 0.1, 0.05: 3.0}, "done"),
    "dt0.05 vi10 pi10": ({"velocity_iterations": 10, "position_iterations": 10, "dt": 0.05,
                          "record_interval": 2}, 1.0,
                         {}, "unstable"),
    "vi10 pi10 spring k=3e9": ({"velocity_iterations": 10, "position_iterations": 10,
                                "intruder_hold": "spring", "radial_stiffness": 3e9}, 2.0, {},
                               "unstable"),
}
REASONS = {"dt0.05 vi10 pi10": "max_overlap 0.31 d > 0.1 d at step 1200",
           "vi10 pi10 spring k=3e9": "intruder_radius 9.3 d off its circle by 0.3 d > 0.05 d"}

# Reference statistics per regime and seed (seeds 1, 2, 3). NaN: no sticks in that run.
REFERENCE_STATS = {
    0.36: dict(mean_force=[100.0, 110.0, 95.0], stuck_fraction=[0.60, 0.70, 0.65],
               creep_velocity=[2.0e-4, 3.0e-4, 2.5e-4], waiting_time=[12.0, 15.0, 10.0]),
    0.05: dict(mean_force=[30.0, 34.0, 27.0], stuck_fraction=[0.10, 0.05, 0.08],
               creep_velocity=[math.nan, 3.0e-4, math.nan],
               waiting_time=[math.nan, math.nan, math.nan]),
}
FORCE_EDGES = np.linspace(0.0, 400.0, 81)
VELOCITY_EDGES = np.linspace(-0.002, 0.04, 211)


def fnv1a64(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


def resolved_job(overrides, mu_d, seed):
    dt = overrides.get("dt", 0.001)
    job = {"cell": CELL, "continuous": False, "dt": 0.001, "intruder_hold": "joint",
           "max_overlap": 0.1, "max_radius_error": 0.05, "mu_d_pb": mu_d, "mu_s_pb": 1.0,
           "n_large": 114, "n_small": 312, "phi": 0.7724, "position_iterations": 100,
           "radial_stiffness": 10000000.0, "record_interval": 100,
           "restitution_threshold": 0.0, "seed": seed, "sleeping": False,
           "save_interval": 100000,   # resolved by the program, absent from the sweep text
           "snapshot_interval": 0, "steps": int(round(0.2 * REVOLUTION / dt)),
           "velocity_iterations": 100}
    job.update(overrides)
    return job


def density(edges, centre, width):
    x = 0.5 * (edges[1:] + edges[:-1])
    p = np.exp(-0.5 * ((x - centre) / width) ** 2)
    return p / np.sum(p * np.diff(edges))


def write_run_file(folder, name, mu_d, seed, archive_runs=None):
    overrides, wall, biases, status = SETTINGS[name]
    job = resolved_job(overrides, mu_d, seed)
    text = json.dumps(job, sort_keys=True, separators=(",", ":"))
    job_id = fnv1a64(text.encode())
    if archive_runs is None:
        h5 = h5py.File(os.path.join(folder, f"{job_id}.h5"), "w")
        h5.attrs.update(dict(software="stickslip", version="0.1.0", git_commit="test",
                             box2d_version="2.4.1", format_version=1))
        runs = h5.create_group("runs")
    else:
        h5, runs = None, archive_runs
    g = runs.create_group(job_id)
    steps = job["steps"]
    steps_done = steps if status == "done" else steps // 3
    g.attrs.update(dict(
        job_json=text, phi=0.7724, mu_d_pb=mu_d, mu_s_pb=1.0, seed=np.uint64(seed),
        steps=np.int64(steps), n_large=114, n_small=312, dt=job["dt"],
        velocity_iterations=job["velocity_iterations"],
        position_iterations=job["position_iterations"], restitution_threshold=0.0, sleeping=0,
        continuous=0, intruder_hold=job["intruder_hold"],
        radial_stiffness=job["radial_stiffness"], record_interval=job["record_interval"],
        snapshot_interval=0, status=status,
        reason=REASONS.get(name, ""),
        host="testhost", rank=1, start_time="2024-01-01T00:00:00Z",
        end_time="2024-01-01T00:01:00Z", wall_seconds=wall * (1 + 0.01 * seed),
        steps_done=np.int64(steps_done), steps_per_second=steps_done / wall))
    n = steps_done // 100
    s = g.create_group("series")
    dataset(s, "step", np.arange(n) * 100, "step", np.int64)
    dataset(s, "time", np.arange(n) * 100 * job["dt"], "sqrt(d/g)")
    for series in ("theta_drive", "theta_intruder", "omega_intruder", "spring_force",
                   "kinetic_energy"):
        dataset(s, series, np.zeros(n), "1")
    overlap = np.full(n, 0.004 if status == "done" else 0.02)
    if status != "done" and n:
        overlap[-1] = 0.31
    dataset(s, "max_overlap", overlap, "d")
    dataset(s, "contacts", np.full(n, 900), "1", np.int32)
    dataset(s, "intruder_radius", np.full(n, 9.0 + 2e-5), "d")
    if status == "done":
        stats = {k: v[seed - 1] for k, v in REFERENCE_STATS[mu_d].items()}
        floor = np.std(REFERENCE_STATS[mu_d]["mean_force"], ddof=1)
        bias = biases.get(mu_d, 0.0)
        if name != "reference":
            # Every seed shifted by the same amount: the setting's mean moves by exactly that.
            small = {k: 0.1 * np.nanstd(v, ddof=1) if np.isfinite(v).sum() > 1 else 0.0
                     for k, v in REFERENCE_STATS[mu_d].items()}
            for k in ("stuck_fraction", "creep_velocity", "waiting_time"):
                stats[k] = stats[k] + small[k]
            stats["mean_force"] = stats["mean_force"] + bias * floor
        a = g.create_group("analysis")
        a.attrs.update(dict(stats, n_sticks=5, force_se=2.0, force_p10=0.0, force_p90=200.0,
                            few_sticks=0, analysed_samples=n, skip_revolutions=0.05,
                            min_sticks_for_statistics=5))
        # The reference's PDFs, seed by seed; the other settings reuse them (PDF distance 0).
        ref_force = REFERENCE_STATS[mu_d]["mean_force"][seed - 1]
        dataset(a, "force_pdf", density(FORCE_EDGES, ref_force, 30.0), "1/(m g)")
        dataset(a, "force_pdf_edges", FORCE_EDGES, "m g")
        dataset(a, "velocity_pdf", density(VELOCITY_EDGES, 0.004 + 0.0005 * seed, 0.003),
                "sqrt(d/g)/rad")
        dataset(a, "velocity_pdf_edges", VELOCITY_EDGES, "rad/sqrt(d/g)")
        dataset(a, "sticks", np.zeros((0, 2)), "sqrt(d/g)")
    if h5 is not None:
        h5.close()
    return job_id


def all_jobs():
    return [(name, mu_d, seed) for name in SETTINGS for mu_d in (0.36, 0.05)
            for seed in (1, 2, 3)]


def make_folder(folder, jobs, sweep=True):
    shutil.rmtree(folder, ignore_errors=True)      # a --keep folder from an earlier run
    os.makedirs(folder)
    if sweep:
        with open(os.path.join(folder, "sweep.json"), "w") as f:
            json.dump(SWEEP, f, sort_keys=True)
    return [write_run_file(folder, *job) for job in jobs]


def make_archive(path, jobs):
    with h5py.File(path, "w") as h5:
        h5.attrs.update(dict(software="stickslip", version="0.1.0", git_commit="test",
                             box2d_version="2.4.1", format_version=1))
        runs = h5.create_group("runs")
        for job in jobs:
            write_run_file(None, *job, archive_runs=runs)
        c = h5.create_group("campaign")
        c.attrs["sweep_json"] = json.dumps(SWEEP, sort_keys=True)
        c.attrs["sweep_hash"] = "0123456789abcdef"


# --- Checks --------------------------------------------------------------------------------

def run_chart(source, outdir):
    return subprocess.run([CHART, source, "-o", outdir], capture_output=True, text=True,
                          timeout=600)


OUTPUTS = ("method_chart.png", "method_table.md", "stability_map.png")


def check_outputs(results, label, proc, outdir):
    results.check(proc.returncode == 0, f"{label}: exit code 0 (got {proc.returncode})"
                  + ("" if proc.returncode == 0 else f"\n{proc.stderr}"))
    results.check("Traceback" not in proc.stderr, f"{label}: no traceback"
                  + ("" if "Traceback" not in proc.stderr else f"\n{proc.stderr}"))
    printed = set(proc.stdout.split())
    for name in OUTPUTS:
        path = os.path.join(outdir, name)
        if name.endswith(".png"):
            results.check(png_ok(path), f"{label}: {name} is a valid PNG")
        else:
            results.check(os.path.isfile(path) and os.path.getsize(path) > 200,
                          f"{label}: {name} written")
        results.check(path in printed, f"{label}: {name} path printed")
    path = os.path.join(outdir, "method_table.md")
    return open(path).read() if os.path.isfile(path) else ""


def table_rows(table, regime_heading):
    """{setting name: {column: cell}} of the table under the heading that starts so."""
    lines = table.splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith("## " + regime_heading))
    except StopIteration:
        return {}
    header, rows = None, {}
    for line in lines[start + 1:]:
        if line.startswith("## "):
            break
        if not line.startswith("|") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if header is None:
            header = cells
            continue
        name = cells[0].replace(" (ref)", "")
        rows[name] = dict(zip(header, cells))
    return rows


def value(cell):
    try:
        return float(cell.replace("*", "").split()[0].rstrip("×"))
    except (ValueError, IndexError, AttributeError):
        return math.nan


def main():
    results = Results()
    with work_folder("stickslip_method_chart_") as work:
        print("launcher")
        results.check(os.access(CHART, os.X_OK), "analysis/method_chart is executable")
        proc = subprocess.run([CHART, "--help"], capture_output=True, text=True, timeout=120)
        results.check(proc.returncode == 0 and "--outdir" in proc.stdout, "--help works")

        print("complete campaign (folder of run files)")
        folder = os.path.join(work, "full.h5.runs")
        make_folder(folder, all_jobs())
        out = os.path.join(work, "full_out")
        proc = run_chart(folder, out)
        table = check_outputs(results, "full", proc, out)
        results.check("cheapest setting within the noise floor in both regimes: **vi10**"
                      in table, "full: vi10 named the cheapest setting within the noise floor")
        stick = table_rows(table, "mu_d_pb = 0.36")
        inter = table_rows(table, "mu_d_pb = 0.05")
        results.check(set(stick) == set(SETTINGS) and set(inter) == set(SETTINGS),
                      f"full: every setting in both regimes ({sorted(stick)})")
        for regime, rows in (("0.36", stick), ("0.05", inter)):
            biased = rows.get("vi5", {})
            dev = value(biased.get("max dev", ""))
            results.check(abs(dev - 5.0) <= 0.5,
                          f"full {regime}: vi5 deviation {dev} within 10% of 5")
            results.check(abs(value(biased.get("mean F", "")) - 5.0) <= 0.5,
                          f"full {regime}: vi5 mean-force deviation ≈ 5")
            results.check(biased.get("mean F", "").endswith("± 0**"),
                          f"full {regime}: the same bias on every seed has no paired error "
                          f"({biased.get('mean F')})")
            unstable = rows.get("dt0.05 vi10 pi10", {})
            results.check("unstable" in unstable.get("status", "")
                          and unstable.get("max dev") == "unstable",
                          f"full {regime}: dt0.05 vi10 pi10 listed as unstable")
            accurate = rows.get("vi10", {})
            results.check(value(accurate.get("max dev", "")) <= 1.0,
                          f"full {regime}: vi10 within the noise floor "
                          f"({accurate.get('max dev')})")
            results.check(abs(value(accurate.get("speed-up", "")) - 5.0) < 0.2,
                          f"full {regime}: vi10 speed-up ≈ 5× ({accurate.get('speed-up')})")
            ref = rows.get("reference", {})
            results.check(value(ref.get("max dev", "")) == 0.0
                          and ref.get("runs done/total") == "3/3",
                          f"full {regime}: the reference has deviation 0 and 3/3 runs")
        results.check(abs(value(inter.get("vi10 pi3", {}).get("max dev", "")) - 3.0) <= 0.3,
                      "full 0.05: vi10 pi3 deviation ≈ 3 (so it does not qualify)")
        results.check("creep_velocity (1 finite reference value(s); 2 needed)" in table
                      and "waiting_time (0 finite reference value(s); 2 needed)" in table,
                      "full 0.05: the NaN statistics are reported as not usable")
        results.check("Pareto front" in table, "full: Pareto front listed")
        front = [line.split(":", 1)[-1] for line in table.splitlines()
                 if line.startswith("Pareto front")]
        results.check(len(front) == 2 and front[0].startswith(" vi5 (")
                      and "vi10 pi3 (" in front[0] and "vi10 (" not in front[0],
                      "full 0.36: the front is vi5, vi10 pi3, ... (vi10 dominated by vi10 pi3)")
        results.check(len(front) == 2 and "vi10 (" in front[1] and "reference (" in front[1],
                      "full 0.05: the front holds vi10 and the reference")
        spring = stick.get("vi10 pi10 spring k=3e9", {})
        results.check("unstable" in spring.get("status", "") and "intruder_radius"
                      in spring.get("status", ""),
                      "full: the stiff spring is unstable, with its reason")

        print("the same campaign as one archive")
        archive = os.path.join(work, "full.h5")
        make_archive(archive, all_jobs())
        out = os.path.join(work, "archive_out")
        proc = run_chart(archive, out)
        table2 = check_outputs(results, "archive", proc, out)
        results.check("cheapest setting within the noise floor in both regimes: **vi10**"
                      in table2, "archive: the same verdict")

        print("partial: one regime, a setting with one run, runs pending")
        jobs = [j for j in all_jobs() if j[1] == 0.36
                and not (j[0] == "vi10" and j[2] > 1)]
        folder = os.path.join(work, "partial.h5.runs")
        make_folder(folder, jobs)
        out = os.path.join(work, "partial_out")
        proc = run_chart(folder, out)
        table = check_outputs(results, "partial", proc, out)
        results.check("not finished" in table and "one done run only" in table,
                      "partial: missing runs and single-run settings reported")
        results.check("1/3" in table_rows(table, "mu_d_pb = 0.36").get("vi10", {}).get(
            "runs done/total", ""), "partial: vi10 shows 1/3 runs")
        results.check("no setting can be checked in both regimes" in table
                      or "None qualifies" in table,
                      "partial: no both-regime verdict without the second regime")

        print("partial: the reference with one seed in a regime")
        jobs = [j for j in all_jobs() if not (j[0] == "reference" and j[1] == 0.05 and j[2] > 1)]
        folder = os.path.join(work, "oneref.h5.runs")
        make_folder(folder, jobs)
        out = os.path.join(work, "oneref_out")
        proc = run_chart(folder, out)
        table = check_outputs(results, "one reference seed", proc, out)
        results.check("a noise floor needs 2 or more" in table and "None qualifies" in table,
                      "one reference seed: no noise floor there, and said so")

        print("partial: no reference, no sweep")
        jobs = [j for j in all_jobs() if j[0] != "reference"]
        folder = os.path.join(work, "noref.h5.runs")
        make_folder(folder, jobs, sweep=False)
        out = os.path.join(work, "noref_out")
        proc = run_chart(folder, out)
        table = check_outputs(results, "no reference", proc, out)
        results.check("no reference setting" in table and "no sweep found" in table,
                      "no reference: costs only, and said so")

        print("partial: nothing finished yet")
        folder = os.path.join(work, "empty.h5.runs")
        make_folder(folder, [])
        out = os.path.join(work, "empty_out")
        proc = run_chart(folder, out)
        table = check_outputs(results, "empty", proc, out)
        results.check("not finished" in table, "empty: every planned run reported missing")

        print("bad inputs")
        proc = run_chart(os.path.join(work, "does_not_exist.h5"), os.path.join(work, "x"))
        results.check(proc.returncode != 0 and "does not exist" in proc.stderr
                      and "Traceback" not in proc.stderr, "a missing input: clear error")
        junk = os.path.join(work, "junk.h5")
        with open(junk, "w") as f:
            f.write("not hdf5\n")
        proc = run_chart(junk, os.path.join(work, "junk_out"))
        results.check(proc.returncode != 0 and "cannot open" in proc.stderr
                      and "Traceback" not in proc.stderr, "a non-HDF5 file: clear error")
        folder = os.path.join(work, "junkrun.h5.runs")
        make_folder(folder, all_jobs()[:6])
        shutil.copy(junk, os.path.join(folder, "ffffffffffffffff.h5"))
        out = os.path.join(work, "junkrun_out")
        proc = run_chart(folder, out)
        check_outputs(results, "a broken run file in the folder", proc, out)
        results.check("cannot open" in proc.stderr, "a broken run file: skipped with a note")
    print(f"{results.passed} passed, {results.failed} failed")
    return 1 if results.failed else 0


if __name__ == "__main__":
    sys.exit(main())
