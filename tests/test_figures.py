"""analysis/figures on small synthetic files, run through its launcher as a user runs it.

The series are a toy stick-slip model, not physics: the intruder sticks (creeps below the stick
threshold) until the spring force passes a random yield force, then flows viscously; it clogs
often on a frictional base and rarely on a frictionless one. Enough to give every figure shape.
"""

import csv
import math
import os
import shutil

import h5py
import numpy as np
import pytest

from conftest import ROOT, launcher, run, stickslip_binary
from stickslip_fixtures import CONSTANTS, SMALL_CELL, job, new_file, png_ok, write_campaign, write_run

FIGURES = launcher("figures")
OMEGA = CONSTANTS["drive_omega"]
K = CONSTANTS["spring_constant"]
ORBIT = 15.8
# The small cell widened to hold the paper's orbit: a job the binary accepts (slim reads it).
CELL = {**SMALL_CELL, "outer": {"count": 160, "radius": 20.0, "side": 0.683}, "intruder_orbit_radius": ORBIT}
STICK_OMEGA = 0.0015             # the toy's own stick threshold, rad per sqrt(d/g)
STICK_DURATION = 11.0            # sqrt(d/g)
REVOLUTION = CONSTANTS["revolution_time"]
PHI_FIGURES = ["pdf_velocity_phi.png", "pdf_force_phi.png", "summary_phi.png"]
FRICTION_FIGURES = ["summary_mu_d.png", "summary_mu_s.png", "pdf_mu_d.png", "pdf_mu_s.png"]
pytestmark = pytest.mark.integration


# --- Synthetic runs ------------------------------------------------------------------------

def toy_series(phi, mu_d, mu_s, seed, revolutions, dt):
    rng = np.random.default_rng([seed, int(phi * 1e4), int(mu_d * 100), int(mu_s * 100)])
    n = int(revolutions * REVOLUTION / dt)
    t = np.arange(n) * dt
    theta_d = OMEGA * t
    theta_i, omega_i, force = np.zeros(n), np.zeros(n), np.zeros(n)
    frictional = mu_d > 0
    drag = (6.0 if frictional else 2.0) / OMEGA          # flow force / velocity
    strength = 40 + 900 * max(phi - 0.64, 0) * (min(mu_d, 0.36) / 0.36) ** 0.3 * (0.6 + 0.4 * mu_s)
    clog_rate = 0.02 if frictional else 0.0004 * max(phi - 0.68, 0) / 0.1   # per time unit
    creep = 1.5e-4 if frictional else 6e-4
    stuck, yield_force, angle = False, 0.0, 0.0
    for i in range(n):
        f = K * max(theta_d[i] - angle, 0.0) / ORBIT
        if stuck:
            w = creep * (1 + 0.3 * rng.standard_normal())
            stuck = f <= yield_force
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
    steady = theta_d >= 2 * math.pi                     # the toy drops its first revolution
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
                 waiting_time=waiting, stuck_fraction=in_stick[steady].mean(),
                 few_sticks=int(len(sticks) < 20), skip_revolutions=1.0,
                 min_sticks_for_statistics=20, analysed_samples=int(steady.sum()),
                 analysed_time=float(t[steady][-1] - t[steady][0]) if steady.any() else 0.0)
    velocity = np.histogram(omega[steady], bins=np.linspace(-0.005, 0.06, 131), density=True)
    forces = np.histogram(f, bins=np.linspace(0, 400, 161), density=True)
    # The force's rise in each stick, as C++ stores it (analysis/stick_rise.h): the slope over
    # K omega / r and R^2.
    rises = [(np.polyfit(t[(t >= a) & (t <= b)], force[(t >= a) & (t <= b)], 1)[0] * ORBIT / (K * OMEGA),
              np.corrcoef(t[(t >= a) & (t <= b)], force[(t >= a) & (t <= b)])[0, 1] ** 2)
             for a, b in sticks if ((t >= a) & (t <= b)).sum() >= 3]
    events = {"stick_rise_ratio": [r[0] for r in rises], "stick_rise_r2": [r[1] for r in rises]}
    return attrs, sticks, {"velocity_pdf": velocity, "force_pdf": forces}, events


def toy_job(phi, mu_d, mu_s, seed, revolutions, dt):
    return job(phi=phi, mu_d_pb=mu_d, mu_s_pb=mu_s, seed=seed, cell=CELL,
               steps=int(revolutions * REVOLUTION / 0.001), record_interval=int(round(dt / 0.001)))


def write_toy_run(h5, phi, mu_d, mu_s, seed, status="done", revolutions=2.0, dt=0.5,
                  fixed_length_strings=False, with_analysis=True, analysis_attrs=None):
    x = toy_job(phi, mu_d, mu_s, seed, revolutions, dt)
    t, theta_d, theta_i, omega, force = toy_series(phi, mu_d, mu_s, seed, revolutions, dt)
    if status != "done":                  # an unstable run stops early and has no analysis
        n = t.size // 3
        t, theta_d, theta_i, omega, force = t[:n], theta_d[:n], theta_i[:n], omega[:n], force[:n]
    series = dict(step=(np.arange(t.size) * x["record_interval"], "step"),
                  time=(t, "sqrt(d/g)"), theta_drive=(theta_d, "rad"),
                  theta_intruder=(theta_i, "rad"), omega_intruder=(omega, "rad/sqrt(d/g)"),
                  spring_force=(force, "m g"), max_overlap=(np.full(t.size, 0.004), "d"),
                  intruder_radius=(np.full(t.size, ORBIT), "d"))
    analysis, sticks, pdfs, events = None, None, None, None
    if status == "done" and with_analysis:
        analysis, sticks, pdfs, events = toy_analysis(t, theta_d, omega, force)
        analysis.update(analysis_attrs or {})
    string = (lambda s: np.bytes_(s.encode())) if fixed_length_strings else (lambda s: s)
    return x, write_run(h5, x, status=status,
                        reason="" if status == "done" else "overlap 0.31 d above the limit 0.1 d",
                        reason_code="" if status == "done" else "overlap",
                        series=series, analysis=analysis, sticks=sticks, pdfs=pdfs, string=string,
                        events=events)


PHIS = [0.6998, 0.7203, 0.7414, 0.7619, 0.7724]
MU_DS = [0.0, 0.05, 0.1, 0.2, 0.36]
MU_SS = [0.36, 0.6, 1.0]


def campaign_points():
    points = {(phi, mu_d, 1.0) for phi in PHIS for mu_d in (0.0, 0.36)}     # Figs. 4-6
    points |= {(0.7724, mu_d, 1.0) for mu_d in MU_DS}                        # Figs. 7-8
    points |= {(0.7724, mu_d, mu_s) for mu_d in (0.0, 0.36) for mu_s in MU_SS if mu_d <= mu_s}
    return sorted(points)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    work = tmp_path_factory.mktemp("figures")
    out = {}
    with new_file(work / "single.h5") as h5:
        _, out["single_job"] = write_toy_run(h5, 0.7724, 0.36, 1.0, 1, revolutions=2.5)
    out["single"] = str(work / "single.h5")

    with new_file(work / "campaign.h5") as h5:
        written = [write_toy_run(h5, phi, mu_d, mu_s, seed, revolutions=1.6, dt=1.0)
                   for phi, mu_d, mu_s in campaign_points() for seed in (1, 2)]
        write_campaign(h5, [x for x, _ in written])
    out["campaign"], out["campaign_ids"] = str(work / "campaign.h5"), [i for _, i in written]

    # Done runs at two phi, a frictionless one with zero sticks, an unstable run, a failed run
    # with nothing but attributes, a done run without analysis, a planned job not run yet;
    # fixed-length string attributes on some.
    with new_file(work / "partial.h5") as h5:
        ids, jobs = {}, []
        for name, args, kwargs in (
                ("a", (0.7414, 0.36, 1.0, 1), dict(fixed_length_strings=True)),
                ("b", (0.7724, 0.36, 1.0, 1), dict(fixed_length_strings=True)),
                ("zero", (0.6998, 0.0, 1.0, 1), dict(fixed_length_strings=True)),
                ("zero2", (0.7203, 0.0, 1.0, 1), {}),
                ("unstable", (0.7724, 0.0, 1.0, 1), dict(status="unstable")),
                ("bare", (0.7724, 0.1, 1.0, 1), dict(with_analysis=False))):
            x, ids[name] = write_toy_run(h5, *args, **kwargs)
            jobs.append(x)
        failed = job(phi=0.7, mu_d_pb=0.1, seed=3)
        ids["failed"] = write_run(h5, failed, status="failed", reason="worker died",
                                  reason_code="exception", steps_done=0)
        jobs += [failed, job(phi=0.7, mu_d_pb=0.1, seed=4)]
        write_campaign(h5, jobs)
    out["partial"], out["partial_ids"] = str(work / "partial.h5"), ids
    return out


def pngs(outdir):
    return sorted(f for f in os.listdir(outdir) if f.endswith(".png")) if os.path.isdir(outdir) else []


def check_drawn(proc, outdir, expected, absent=()):
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    printed = [line for line in proc.stdout.splitlines() if line.strip()]
    for name in expected:
        path = os.path.join(outdir, name)
        assert os.path.isfile(path) and png_ok(path), f"{name} is not a valid PNG"
        assert path in printed, f"{name} path not printed"
    for name in absent:
        assert not os.path.exists(os.path.join(outdir, name)), f"{name} should not be drawn"
    written = pngs(outdir) + [f for f in ("points.csv", "points.md") if os.path.exists(os.path.join(outdir, f))]
    assert set(printed) == {os.path.join(outdir, f) for f in written}, \
        "printed paths are exactly the files written"


# --- Checks --------------------------------------------------------------------------------

def test_launcher_is_executable_and_has_help():
    assert os.access(FIGURES, os.X_OK)
    proc = run([FIGURES, "--help"])
    assert proc.returncode == 0 and "--lab-units" in proc.stdout


def test_single_run_file_draws_only_its_time_series(files, tmp_path):
    proc = run([FIGURES, files["single"], "-o", str(tmp_path)])
    check_drawn(proc, str(tmp_path), [f"timeseries_{files['single_job']}.png"],
                absent=PHI_FIGURES + FRICTION_FIGURES)
    assert pngs(tmp_path) == [f"timeseries_{files['single_job']}.png"]
    assert "one parameter point only" in proc.stderr


def test_campaign_draws_every_figure_with_capped_time_series(files, tmp_path):
    proc = run([FIGURES, files["campaign"], "-o", str(tmp_path)])
    check_drawn(proc, str(tmp_path), PHI_FIGURES + FRICTION_FIGURES)
    assert len([f for f in pngs(tmp_path) if f.startswith("timeseries_")]) == 6
    # The phi sweep on two bases makes a two-value mu_d "sweep" at each of the other 4 phi,
    # and at phi 0.7724 the mu_s sweep gives two more (mu_s 0.36, 0.6 at mu_d 0 and 0.36).
    assert "summary_mu_d.png: 6 group(s) with only two values of mu_d_pb left out" in proc.stderr


def test_campaign_writes_each_points_numbers_and_what_stands_behind_them(files, tmp_path):
    proc = run([FIGURES, files["campaign"], "-o", str(tmp_path)])
    assert proc.returncode == 0, proc.stderr
    with open(tmp_path / "points.csv") as f:
        rows = list(csv.DictReader(f))
    with h5py.File(files["campaign"], "r") as h5:
        table = h5["campaign/table"]
        n_done = table["n_done"][()]
        sticks = {(round(p, 4), round(d, 4), round(s, 4)): int(n) for p, d, s, n, k in zip(
            table["phi"][()], table["mu_d_pb"][()], table["mu_s_pb"][()], table["total_sticks"][()], n_done) if k > 0}
        analysed = sum(g["analysis"].attrs["analysed_time"] for g in h5["runs"].values()
                       if "analysis" in g and g.attrs["status"] in ("done", b"done"))
    assert len(rows) == len(sticks)
    for r in rows:
        key = (round(float(r["phi"]), 4), round(float(r["mu_d_pb"]), 4), round(float(r["mu_s_pb"]), 4))
        assert int(r["sticks"]) == sticks[key]
        assert r["rule_met"] == ("yes" if int(r["sticks"]) >= 20 else "no")
        # The toy's intruder creeps at 1.5e-4 (frictional) or 6e-4 during a stick: the force rises
        # at K (omega - creep) / r, along a line.
        if int(r["sticks"]):
            creep = 1.5e-4 if float(r["mu_d_pb"]) > 0 else 6e-4
            assert float(r["stick_rise"]) == pytest.approx(1 - creep / OMEGA, abs=0.01), r
            assert float(r["stick_rise_r2_median"]) > 0.99
    assert analysed > 0
    assert sum(float(r["analysed_revolutions"]) for r in rows) == pytest.approx(analysed / REVOLUTION, rel=1e-5)  # 6 digits in the CSV
    md = (tmp_path / "points.md").read_text()
    assert md.count("\n") == len(rows) + 2 and "revolutions analysed" in md


def test_the_force_rise_is_the_tables_and_a_table_without_it_says_so(tmp_path):
    """The rise in sticks is stored by C++ in the table: the points' table drawn from a slim copy
    (no series; a committed one, as slim builds its table from runs the binary wrote) and from its
    copy made now are the same, and from a table written before the rise the column is empty
    and a note says how to add it."""
    archive = str(tmp_path / "phi_frictional_reduced.h5")
    shutil.copy(os.path.join(ROOT, "studies", "paper_reduced", "archives", "phi_frictional_reduced.h5"), archive)
    slim = str(tmp_path / "slim.h5")
    proc = run([stickslip_binary(), "slim", archive, "-o", slim])
    assert proc.returncode == 0, proc.stderr
    tables = {}
    for name, source in (("full", archive), ("slim", slim)):
        proc = run([FIGURES, source, "-o", str(tmp_path / name)])
        assert proc.returncode == 0, proc.stderr
        with open(tmp_path / name / "points.csv") as f:
            tables[name] = list(csv.DictReader(f))
    assert any(not math.isnan(float(r["stick_rise"])) for r in tables["full"])
    assert tables["slim"] == tables["full"]
    with h5py.File(slim, "a") as h5:
        for name in ("stick_rise", "stick_rise_se", "stick_rise_sticks", "stick_rise_r2_median",
                     "runs_without_stick_rises"):
            del h5["campaign/table"][name]
    proc = run([FIGURES, slim, "-o", str(tmp_path / "older")])
    assert proc.returncode == 0, proc.stderr
    assert "the archive's table predates the force rise in sticks" in proc.stderr
    with open(tmp_path / "older" / "points.csv") as f:
        assert all(math.isnan(float(r["stick_rise"])) for r in csv.DictReader(f))


def test_launcher_uses_debian_python_when_another_comes_first(files, tmp_path, bad_python_env):
    ids = files["campaign_ids"]
    proc = run([FIGURES, files["campaign"], "-o", str(tmp_path), "--run", ids[0]],
               env=bad_python_env)
    check_drawn(proc, str(tmp_path), [f"timeseries_{ids[0]}.png"] + PHI_FIGURES + FRICTION_FIGURES)


def test_output_piped_into_head_still_writes_every_figure(files, tmp_path):
    # bash waits for every command of a pipeline; PIPESTATUS[0] is the figure command's.
    pipeline = (f"'{FIGURES}' '{files['campaign']}' -o '{tmp_path}' | head -n 1; "
                f"exit ${{PIPESTATUS[0]}}")
    proc = run(["/bin/bash", "-c", pipeline])
    assert proc.returncode == 0 and "Traceback" not in proc.stderr
    assert len(pngs(tmp_path)) == 13


def test_lab_units_with_one_run(files, tmp_path):
    job_id = files["campaign_ids"][3]
    proc = run([FIGURES, files["campaign"], "-o", str(tmp_path), "--lab-units", "--run", job_id])
    check_drawn(proc, str(tmp_path), PHI_FIGURES + FRICTION_FIGURES + [f"timeseries_{job_id}.png"])
    assert [f for f in pngs(tmp_path) if f.startswith("timeseries_")] == [f"timeseries_{job_id}.png"]


def test_unknown_run_is_a_clear_error(files, tmp_path):
    proc = run([FIGURES, files["campaign"], "-o", str(tmp_path), "--run", "ffffffffffffffff"])
    assert proc.returncode != 0 and "no run ffffffffffffffff" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_partial_campaign_draws_what_it_can_and_says_what_not(files, tmp_path):
    ids = files["partial_ids"]
    with h5py.File(files["partial"], "r") as h5:
        assert h5["runs"][ids["zero"]]["analysis"].attrs["n_sticks"] == 0
    proc = run([FIGURES, files["partial"], "-o", str(tmp_path)])
    done = [ids[k] for k in ("a", "b", "zero", "zero2", "bare")]
    check_drawn(proc, str(tmp_path), [f"timeseries_{j}.png" for j in done] + PHI_FIGURES,
                absent=[f"timeseries_{ids['unstable']}.png", f"timeseries_{ids['failed']}.png"]
                + FRICTION_FIGURES)
    assert "'unstable' not drawn" in proc.stderr and "'failed' not drawn" in proc.stderr
    assert "no analysis group" in proc.stderr


def test_run_option_on_an_unstable_run_draws_nothing_and_says_so(files, tmp_path):
    proc = run([FIGURES, files["partial"], "-o", str(tmp_path), "--run",
                files["partial_ids"]["unstable"]])
    assert proc.returncode == 0 and "is not done" in proc.stderr
    assert not any(f.startswith("timeseries_") for f in pngs(tmp_path))


def test_partial_campaign_in_lab_units(files, tmp_path):
    proc = run([FIGURES, files["partial"], "-o", str(tmp_path), "--lab-units"])
    check_drawn(proc, str(tmp_path), PHI_FIGURES)


def test_not_an_hdf5_file_is_a_clear_error(tmp_path):
    junk = tmp_path / "junk.h5"
    junk.write_text("not hdf5\n")
    proc = run([FIGURES, str(junk), "-o", str(tmp_path / "out")])
    assert proc.returncode != 0 and "cannot open" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_a_file_without_runs_draws_nothing_without_crashing(tmp_path):
    new_file(tmp_path / "empty.h5").close()
    proc = run([FIGURES, str(tmp_path / "empty.h5"), "-o", str(tmp_path / "out")])
    assert proc.returncode == 0 and "Traceback" not in proc.stderr
    assert "no figure written" in proc.stderr


def test_a_file_from_before_constants_is_refused_naming_what_is_missing(tmp_path):
    path = tmp_path / "old.h5"
    with new_file(path, constants=None) as h5:
        write_toy_run(h5, 0.7724, 0.36, 1.0, 1, revolutions=1.2, dt=2.0)
    proc = run([FIGURES, str(path), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "has no /constants" in proc.stderr and "stickslip analyze" in proc.stderr
    assert pngs(tmp_path / "out") == []


def test_a_campaign_from_before_the_job_list_is_refused(files, tmp_path):
    path = tmp_path / "old_campaign.h5"
    with h5py.File(files["campaign"], "r") as source, h5py.File(path, "w") as h5:
        h5.attrs.update(source.attrs)  # format_version 1, as every file ever written has
        for name in ("constants", "runs", "campaign"):
            source.copy(name, h5)
        del h5["campaign/jobs"]
    proc = run([FIGURES, str(path), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "has no /campaign/jobs:" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_a_one_seed_points_error_bars_are_its_runs_own():
    # One seed has no seed-to-seed spread: the block-averaged force error and the spread over
    # the run's sticks (creep) and waits stand in; with two seeds, the archive's seed errors.
    from types import SimpleNamespace

    from stickslip_plots.figures.summaries import summary_of
    table = dict(mean_force=10.0, mean_force_se=math.nan, force_p10=5.0, force_p90=15.0,
                 creep_velocity=1e-4, creep_velocity_se=math.nan, waiting_time=30.0,
                 waiting_time_se=math.nan, total_sticks=25)
    run = SimpleNamespace(stats=dict(force_se=0.5, creep_velocity_se=2e-5, waiting_time_se=4.0))
    one = summary_of(SimpleNamespace(table=table, done_runs=[run]))
    assert (one.force_err, one.creep_err, one.waiting_err) == (0.5, 2e-5, 4.0)
    old = summary_of(SimpleNamespace(table=table, done_runs=[SimpleNamespace(stats={})]))
    assert all(math.isnan(e) for e in (old.force_err, old.creep_err, old.waiting_err))
    seeds = dict(table, mean_force_se=0.7, creep_velocity_se=3e-5, waiting_time_se=6.0)
    two = summary_of(SimpleNamespace(table=seeds, done_runs=[run, run]))
    assert (two.force_err, two.creep_err, two.waiting_err) == (0.7, 3e-5, 6.0)


def test_a_pdf_missing_many_of_its_samples_says_how_many(tmp_path):
    # A dense pack's forces can lie mostly beyond the force PDF's range: its density is then of
    # the few samples within it, and the figure must say so.
    path = tmp_path / "dense.h5"
    with new_file(path) as h5:
        jobs = [write_toy_run(h5, phi, 0.36, 1.0, 1, revolutions=1.6, dt=1.0,
                              analysis_attrs={"force_outside_fraction": share, "velocity_outside_fraction": 0.0})[0]
                for phi, share in ((0.7414, 0.004), (0.7724, 0.62))]
        write_campaign(h5, jobs)
    proc = run([FIGURES, str(path), "-o", str(tmp_path / "out")])
    assert proc.returncode == 0, proc.stderr
    assert "force PDF: samples beyond its range" in proc.stderr and "phi 0.7724: 62%" in proc.stderr
    assert "0.7414" not in proc.stderr.split("force PDF:")[1].splitlines()[0]    # 0.4% is not said
    assert "velocity PDF: samples beyond" not in proc.stderr


def test_a_table_older_than_the_runs_is_said(tmp_path):
    # A running campaign's table lags its runs (C++ rewrites it every 10 minutes and at the end).
    path = tmp_path / "running.h5"
    with new_file(path) as h5:
        jobs = [write_toy_run(h5, 0.7724, 0.36, 1.0, seed, revolutions=1.6, dt=1.0)[0] for seed in (1, 2)]
        write_campaign(h5, jobs + [toy_job(0.7724, 0.36, 1.0, 3, 1.6, 1.0)])
        write_toy_run(h5, 0.7724, 0.36, 1.0, 3, revolutions=1.6, dt=1.0)
    proc = run([FIGURES, str(path), "-o", str(tmp_path / "out")])
    assert proc.returncode == 0, proc.stderr
    assert "the archive's point table shows 2 of its 3 done runs" in proc.stderr
