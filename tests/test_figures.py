#!/usr/bin/python3
"""Tests of the figure command, analysis/figures, on small synthetic archives.

A plain script (no pytest): /usr/bin/python3 tests/test_figures.py [--keep DIR]
It writes archives with h5py following README.md "Archive layout", runs analysis/figures on each
through subprocess as a user would, and checks the PNGs it writes. Exits non-zero on a failure.
--keep DIR leaves the archives and figures in DIR for a look.

The series are a toy stick-slip model, not physics: the intruder sticks (creeps below the stick
threshold) until the spring force passes a random yield force, then flows viscously; it clogs
often on a frictional base and rarely on a frictionless one. Enough to give every figure shape.
"""

import hashlib
import importlib.util
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # script_checks beside this file
from script_checks import Results, work_folder, dataset, png_ok  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIGURES = os.path.join(ROOT, "analysis", "figures")

OMEGA = 0.00432                  # rad per sqrt(d/g)
K = 3591.98                      # m g d / rad
ORBIT = 15.8                     # d
STICK_OMEGA = 0.001444           # rad per sqrt(d/g): 0.04 rad/s
STICK_DURATION = 11.08           # sqrt(d/g): 0.4 s
REVOLUTION = 2 * math.pi / OMEGA


# --- Synthetic runs ------------------------------------------------------------------------

def toy_series(phi, mu_d, mu_s, seed, revolutions, dt):
    rng = np.random.default_rng([seed, int(phi * 1e4), int(mu_d * 100), int(mu_s * 100)])
    n = int(revolutions * REVOLUTION / dt)
    t = np.arange(n) * dt
    theta_d = OMEGA * t
    theta_i = np.zeros(n)
    omega_i = np.zeros(n)
    force = np.zeros(n)
    frictional = mu_d > 0
    drag = (6.0 if frictional else 2.0) / OMEGA          # flow force / velocity, m g per rad/t
    strength = 40 + 900 * max(phi - 0.64, 0) * (min(mu_d, 0.36) / 0.36) ** 0.3 * (0.6 + 0.4 * mu_s)
    clog_rate = 0.02 if frictional else 0.0004 * max(phi - 0.68, 0) / 0.1   # per time unit
    creep = (1.5e-4 if frictional else 6e-4)
    stuck, yield_force = False, 0.0
    angle = 0.0
    for i in range(n):
        f = K * max(theta_d[i] - angle, 0.0) / ORBIT
        if stuck:
            w = creep * (1 + 0.3 * rng.standard_normal())
            if f > yield_force:
                stuck = False
        else:
            w = f / drag + 0.15 * OMEGA * rng.standard_normal()
            if rng.random() < clog_rate * dt:
                stuck, yield_force = True, strength * rng.gamma(3.0, 1 / 3.0)
        angle += w * dt
        theta_i[i], omega_i[i], force[i] = angle, w, f
    return t, theta_d, theta_i, omega_i, force


def detect_sticks(t, omega):
    below = np.concatenate([[False], omega < STICK_OMEGA, [False]])
    edges = np.flatnonzero(np.diff(below.astype(int)))
    starts, ends = edges[::2], edges[1::2] - 1
    keep = (t[ends] - t[starts]) >= STICK_DURATION
    return np.column_stack([t[starts[keep]], t[ends[keep]]]) if keep.any() else np.zeros((0, 2))


def toy_analysis(t, theta_d, omega, force):
    steady = theta_d >= 2 * math.pi                     # the first revolution is transient
    sticks = detect_sticks(t[steady], omega[steady])
    in_stick = np.zeros(t.size, bool)
    for start, end in sticks:
        in_stick |= (t >= start) & (t <= end)
    f = force[steady]
    waiting = np.mean(sticks[1:, 0] - sticks[:-1, 1]) if len(sticks) > 1 else math.nan
    attrs = dict(n_sticks=len(sticks), mean_force=f.mean(),
                 force_se=f.std() / math.sqrt(f.size / 50),
                 force_p10=np.percentile(f, 10), force_p90=np.percentile(f, 90),
                 creep_velocity=omega[in_stick].mean() if len(sticks) else math.nan,
                 waiting_time=waiting,
                 stuck_fraction=in_stick[steady].mean(), few_sticks=int(len(sticks) < 20),
                 omega_threshold=STICK_OMEGA, min_stick_duration=STICK_DURATION,
                 skip_revolutions=1.0, min_sticks_for_statistics=20)
    velocity_pdf, velocity_edges = np.histogram(omega[steady], bins=np.linspace(-0.005, 0.06, 131),
                                                density=True)
    force_pdf, force_edges = np.histogram(f, bins=np.linspace(0, 400, 161), density=True)
    return attrs, sticks, (velocity_pdf, velocity_edges), (force_pdf, force_edges)


def job_id_of(job):
    return hashlib.sha256(json.dumps(job, sort_keys=True).encode()).hexdigest()[:16]


def write_run(runs, phi, mu_d, mu_s, seed, status="done", revolutions=2.0, dt=0.5,
              fixed_length_strings=False, with_analysis=True):
    job = dict(phi=phi, mu_d_pb=mu_d, mu_s_pb=mu_s, seed=seed, revolutions=revolutions)
    job_id = job_id_of(job)
    g = runs.create_group(job_id)
    string = (lambda s: np.bytes_(s.encode())) if fixed_length_strings else (lambda s: s)
    record_interval = int(round(dt / 0.001))
    steps = int(revolutions * REVOLUTION / 0.001)
    g.attrs.update(dict(
        job_json=string(json.dumps(job, sort_keys=True)), phi=phi, mu_d_pb=mu_d, mu_s_pb=mu_s,
        seed=np.uint64(seed), steps=np.int64(steps), n_large=292, n_small=805, dt=0.001,
        velocity_iterations=100, position_iterations=100, restitution_threshold=0.0, sleeping=0,
        continuous=0, intruder_hold=string("joint"), radial_stiffness=1e7,
        record_interval=record_interval, snapshot_interval=0, status=string(status),
        reason=string("" if status == "done" else "max_overlap 0.31 d > 0.1 d at step 81200"),
        host=string("testhost"), rank=1, start_time=string("2024-01-01T00:00:00Z"),
        end_time=string("2024-01-01T01:00:00Z"), wall_seconds=3600.0, steps_done=steps,
        steps_per_second=steps / 3600.0))
    t, theta_d, theta_i, omega, force = toy_series(phi, mu_d, mu_s, seed, revolutions, dt)
    if status != "done":                  # an unstable run stops early and has no analysis
        n = t.size // 3
        t, theta_d, theta_i, omega, force = t[:n], theta_d[:n], theta_i[:n], omega[:n], force[:n]
    s = g.create_group("series")
    dataset(s, "step", np.arange(t.size) * record_interval, "step", np.int64)
    dataset(s, "time", t, "sqrt(d/g)")
    dataset(s, "theta_drive", theta_d, "rad")
    dataset(s, "theta_intruder", theta_i, "rad")
    dataset(s, "omega_intruder", omega, "rad/sqrt(d/g)")
    dataset(s, "spring_force", force, "m g")
    dataset(s, "max_overlap", np.full(t.size, 0.004), "d")
    dataset(s, "contacts", np.full(t.size, 2900), "1", np.int32)
    dataset(s, "kinetic_energy", np.abs(omega) * 10, "m g d")
    dataset(s, "intruder_radius", np.full(t.size, ORBIT), "d")
    if status == "done" and with_analysis:
        attrs, sticks, (vp, ve), (fp, fe) = toy_analysis(t, theta_d, omega, force)
        a = g.create_group("analysis")
        a.attrs.update(attrs)
        dataset(a, "sticks", sticks, "sqrt(d/g)")
        dataset(a, "velocity_pdf", vp, "sqrt(d/g)/rad")
        dataset(a, "velocity_pdf_edges", ve, "rad/sqrt(d/g)")
        dataset(a, "force_pdf", fp, "1/(m g)")
        dataset(a, "force_pdf_edges", fe, "m g")
    return job_id


def new_archive(path):
    h5 = h5py.File(path, "w")
    h5.attrs.update(dict(software="stickslip", version="0.1.0", git_commit="test",
                         box2d_version="2.4.1", format_version=1))
    return h5, h5.create_group("runs")


def make_single_run(path):
    h5, runs = new_archive(path)
    with h5:
        return write_run(runs, 0.7724, 0.36, 1.0, 1, revolutions=2.5)


PHIS = [0.6998, 0.7203, 0.7414, 0.7619, 0.7724]
MU_DS = [0.0, 0.05, 0.1, 0.2, 0.36]
MU_SS = [0.36, 0.6, 1.0]


def campaign_points():
    points = {(phi, mu_d, 1.0) for phi in PHIS for mu_d in (0.0, 0.36)}     # Figs. 4-6
    points |= {(0.7724, mu_d, 1.0) for mu_d in MU_DS}                        # Figs. 7-8
    points |= {(0.7724, mu_d, mu_s) for mu_d in (0.0, 0.36) for mu_s in MU_SS if mu_d <= mu_s}
    return sorted(points)


def make_campaign(path):
    h5, runs = new_archive(path)
    with h5:
        ids = [write_run(runs, phi, mu_d, mu_s, seed, revolutions=1.6, dt=1.0)
               for phi, mu_d, mu_s in campaign_points() for seed in (1, 2)]
        c = h5.create_group("campaign")
        c.attrs["sweep_json"] = json.dumps({"name": "test"})
        c.attrs["sweep_hash"] = "0123456789abcdef"
        table = c.create_group("table")
        points = campaign_points()
        for i, column in enumerate(("phi", "mu_d_pb", "mu_s_pb")):
            dataset(table, column, [p[i] for p in points], "1")
    return ids


def make_partial(path):
    """Done runs at two phi, a frictionless one with zero sticks, an unstable run, a failed run
    with nothing but attributes, a done run without analysis; fixed-length string attributes."""
    h5, runs = new_archive(path)
    with h5:
        ids = dict(
            a=write_run(runs, 0.7414, 0.36, 1.0, 1, fixed_length_strings=True),
            b=write_run(runs, 0.7724, 0.36, 1.0, 1, fixed_length_strings=True),
            zero=write_run(runs, 0.6998, 0.0, 1.0, 1, fixed_length_strings=True),
            zero2=write_run(runs, 0.7203, 0.0, 1.0, 1),
            unstable=write_run(runs, 0.7724, 0.0, 1.0, 1, status="unstable"),
            bare=write_run(runs, 0.7724, 0.1, 1.0, 1, with_analysis=False))
        failed = runs.create_group("00000000deadbeef")
        failed.attrs.update(dict(status="failed", reason="worker died", phi=0.7, mu_d_pb=0.1,
                                 mu_s_pb=1.0, seed=3))
        ids["failed"] = "00000000deadbeef"
    return ids


# --- Checks --------------------------------------------------------------------------------

def run_figures(archive, outdir, *extra, env=None):
    command = [FIGURES, archive, "-o", outdir, *extra]
    return subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)


def path_with_bad_python(work):
    """An environment whose first python3 on PATH has no h5py (like a pyenv shim)."""
    bin_dir = os.path.join(work, "bad_python_bin")
    os.makedirs(bin_dir, exist_ok=True)
    fake = os.path.join(bin_dir, "python3")
    with open(fake, "w") as f:
        f.write("#!/bin/sh\necho 'ModuleNotFoundError: No module named h5py' >&2\nexit 1\n")
    os.chmod(fake, 0o755)
    return dict(os.environ, PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))


def pngs(outdir):
    if not os.path.isdir(outdir):
        return []
    return sorted(f for f in os.listdir(outdir) if f.endswith(".png"))


def check_run(results, label, proc, outdir, expected, absent=()):
    results.check(proc.returncode == 0, f"{label}: exit code 0 (got {proc.returncode})"
                  + ("" if proc.returncode == 0 else f"\n{proc.stderr}"))
    printed = [line for line in proc.stdout.splitlines() if line.strip()]
    for name in expected:
        path = os.path.join(outdir, name)
        results.check(png_ok(path), f"{label}: {name} is a valid non-empty PNG")
        results.check(path in printed, f"{label}: {name} path printed")
    for name in absent:
        results.check(not os.path.exists(os.path.join(outdir, name)), f"{label}: no {name}")
    results.check(set(printed) == {os.path.join(outdir, f) for f in pngs(outdir)},
                  f"{label}: printed paths are exactly the PNGs written")
    results.check("Traceback" not in proc.stderr, f"{label}: no traceback")


PHI_FIGURES = ["pdf_velocity_phi.png", "pdf_force_phi.png", "summary_phi.png"]
FRICTION_FIGURES = ["summary_mu_d.png", "summary_mu_s.png", "pdf_mu_d.png", "pdf_mu_s.png"]


def load_figures_module():
    spec = importlib.util.spec_from_file_location("figures", os.path.join(ROOT, "analysis",
                                                                         "figures.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main():
    results = Results()
    with work_folder("stickslip_figures_") as work:
        print("launcher")
        results.check(os.access(FIGURES, os.X_OK), "analysis/figures is executable")
        proc = subprocess.run([FIGURES, "--help"], capture_output=True, text=True, timeout=120)
        results.check(proc.returncode == 0 and "--lab-units" in proc.stdout, "--help works")

        print("calibration")
        figures = load_figures_module()
        results.check(abs(figures.LAB_T0_S - 0.036122) < 1e-5, f"t0 = {figures.LAB_T0_S:.6f} s")
        results.check(abs(figures.LAB_MG_N - 0.431 / (3591.98 * 0.0128)) < 1e-12
                      and abs(figures.LAB_MG_N - 9.374e-3) < 1e-6,
                      f"m g = {figures.LAB_MG_N:.4e} N")
        results.check(abs(figures.DRIVE_OMEGA / figures.LAB_T0_S - 0.119) < 0.001,
                      "drive 0.00432 rad/t0 = 0.119 rad/s")

        print("single-run file")
        single = os.path.join(work, "single.h5")
        job = make_single_run(single)
        out = os.path.join(work, "single")
        proc = run_figures(single, out)
        check_run(results, "single", proc, out, [f"timeseries_{job}.png"],
                  absent=PHI_FIGURES + FRICTION_FIGURES)
        results.check(pngs(out) == [f"timeseries_{job}.png"], "single: only the time series")
        results.check("one parameter point only" in proc.stderr,
                      "single: note on the missing curves")

        print("campaign archive")
        campaign = os.path.join(work, "campaign.h5")
        ids = make_campaign(campaign)
        out = os.path.join(work, "campaign")
        proc = run_figures(campaign, out)
        check_run(results, "campaign", proc, out, PHI_FIGURES + FRICTION_FIGURES)
        series = [f for f in pngs(out) if f.startswith("timeseries_")]
        results.check(len(series) == 6, f"campaign: time series capped at 6 (got {len(series)})")
        results.check("summary_mu_d.png: 6 group(s) with only two values of mu_d left out"
                      in proc.stderr, "campaign: two-value mu_d groups of the phi sweep left out")

        out = os.path.join(work, "campaign_bad_path")
        proc = run_figures(campaign, out, "--run", ids[0], env=path_with_bad_python(work))
        check_run(results, "python3 without h5py first on PATH", proc, out,
                  [f"timeseries_{ids[0]}.png"] + PHI_FIGURES + FRICTION_FIGURES)

        out = os.path.join(work, "campaign_pipe")
        # bash waits for every command of a pipeline; PIPESTATUS[0] is the figure command's.
        pipeline = f"'{FIGURES}' '{campaign}' -o '{out}' | head -n 1; exit ${{PIPESTATUS[0]}}"
        proc = subprocess.run(["/bin/bash", "-c", pipeline], capture_output=True, text=True,
                              timeout=600)
        results.check(proc.returncode == 0 and len(pngs(out)) == 13
                      and "Traceback" not in proc.stderr,
                      f"output piped into head: every figure still written ({len(pngs(out))})")

        out = os.path.join(work, "campaign_lab")
        proc = run_figures(campaign, out, "--lab-units", "--run", ids[3])
        check_run(results, "campaign --lab-units --run", proc, out,
                  PHI_FIGURES + FRICTION_FIGURES + [f"timeseries_{ids[3]}.png"])
        series = [f for f in pngs(out) if f.startswith("timeseries_")]
        results.check(series == [f"timeseries_{ids[3]}.png"], "--run: only that run's time series")

        proc = run_figures(campaign, os.path.join(work, "unknown"), "--run", "ffffffffffffffff")
        results.check(proc.returncode != 0 and "no run ffffffffffffffff" in proc.stderr,
                      "--run with an unknown job id: clear error, non-zero exit")

        print("partial archive")
        partial = os.path.join(work, "partial.h5")
        ids = make_partial(partial)
        with h5py.File(partial, "r") as h5:
            results.check(h5["runs"][ids["zero"]]["analysis"].attrs["n_sticks"] == 0,
                          "partial: the frictionless run has zero sticks")
        out = os.path.join(work, "partial")
        proc = run_figures(partial, out)
        done = [ids[k] for k in ("a", "b", "zero", "zero2", "bare")]
        check_run(results, "partial", proc, out,
                  [f"timeseries_{j}.png" for j in done] + PHI_FIGURES,
                  absent=[f"timeseries_{ids['unstable']}.png", f"timeseries_{ids['failed']}.png"]
                  + FRICTION_FIGURES)
        results.check("'unstable' not drawn" in proc.stderr and "'failed' not drawn" in proc.stderr,
                      "partial: notes on the unstable and failed runs")
        results.check("no analysis group" in proc.stderr,
                      "partial: note on the run without analysis")
        proc = run_figures(partial, os.path.join(work, "partial_unstable"),
                           "--run", ids["unstable"])
        results.check(proc.returncode == 0 and "is not done" in proc.stderr
                      and not any(f.startswith("timeseries_")
                                  for f in pngs(os.path.join(work, "partial_unstable"))),
                      "--run on an unstable run: note, no time series, exit 0")
        out = os.path.join(work, "partial_lab")
        proc = run_figures(partial, out, "--lab-units")
        check_run(results, "partial --lab-units", proc, out, PHI_FIGURES)

        print("not an archive")
        junk = os.path.join(work, "junk.h5")
        with open(junk, "w") as f:
            f.write("not hdf5\n")
        proc = run_figures(junk, os.path.join(work, "junk"))
        results.check(proc.returncode != 0 and "cannot open" in proc.stderr
                      and "Traceback" not in proc.stderr, "a non-HDF5 file: clear error")
        empty = os.path.join(work, "empty.h5")
        new_archive(empty)[0].close()
        proc = run_figures(empty, os.path.join(work, "empty"))
        results.check(proc.returncode == 0 and "Traceback" not in proc.stderr,
                      "an archive with no runs: no crash")
    print(f"{results.passed} passed, {results.failed} failed")
    return 1 if results.failed else 0


if __name__ == "__main__":
    sys.exit(main())
