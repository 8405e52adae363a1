"""analysis/method_chart on small synthetic method campaigns, run through its launcher.

The campaign: two regimes (mu_d_pb 0.36 and 0.05), 3 seeds each, six settings:
  reference          dt 0.001, vi 100, pi 100 (the paper's method), wall 100 s
  vi10               the reference's statistics plus 0.1 noise floors: cheap and accurate, 20 s
  vi5                mean force biased by 5 noise floors in both regimes, 10 s
  vi10 pi3           accurate at 0.36, mean force biased by 3 noise floors at 0.05, 15 s
  dt0.05 vi10 pi10   unstable (overlap), 1 s
  vi10 pi10 spring k=3e9  unstable (intruder off its circle), 2 s
so the cheapest setting within the noise floor in both regimes is vi10.
"""

import math
import os

import h5py
import numpy as np
import pytest

from conftest import launcher, run
from stickslip_fixtures import (CONSTANTS, job, job_id_of, new_file, png_ok, point_id_of,
                                write_campaign, write_run)

CHART = launcher("method_chart")
REVOLUTION = CONSTANTS["revolution_time"]
OUTPUTS = ("method_chart.png", "method_table.md", "stability_map.png")
pytestmark = pytest.mark.integration

# name -> (method overrides, wall seconds, {regime: mean-force bias in noise floors}, status)
SETTINGS = {
    "reference": ({}, 100.0, {}, "done"),
    "vi10": ({"velocity_iterations": 10}, 20.0, {0.36: 0.1, 0.05: 0.1}, "done"),
    "vi5": ({"velocity_iterations": 5}, 10.0, {0.36: 5.0, 0.05: 5.0}, "done"),
    "vi10 pi3": ({"velocity_iterations": 10, "position_iterations": 3}, 15.0,
                 {0.36: 0.1, 0.05: 3.0}, "done"),
    "dt0.05 vi10 pi10": ({"velocity_iterations": 10, "position_iterations": 10, "dt": 0.05,
                          "record_interval": 2}, 1.0, {}, "unstable"),
    "vi10 pi10 spring k=3e9": ({"velocity_iterations": 10, "position_iterations": 10,
                                "intruder_hold": "spring", "radial_stiffness": 3e9}, 2.0, {},
                               "unstable"),
}
# Messages differ from seed to seed, in words too; the reason code groups them.
REASONS = {
    "dt0.05 vi10 pi10": ("overlap", ["overlap 0.31 d above the limit 0.1 d at step 1200",
                                     "grains overlap by 0.4 d at step 900",
                                     "overlap 0.12 d above the limit 0.1 d at step 30"]),
    "vi10 pi10 spring k=3e9": ("radius", ["intruder_radius 9.3 d off its circle by 0.3 d"] * 3),
}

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


def method_job(name, mu_d, seed):
    overrides = SETTINGS[name][0]
    dt = overrides.get("dt", 0.001)
    return job(mu_d_pb=mu_d, seed=seed, steps=int(round(0.2 * REVOLUTION / dt)), **overrides)


def density(edges, centre, width):
    x = 0.5 * (edges[1:] + edges[:-1])
    p = np.exp(-0.5 * ((x - centre) / width) ** 2)
    return p / np.sum(p * np.diff(edges))


def write_method_run(h5, name, mu_d, seed):
    _, wall, biases, status = SETTINGS[name]
    x = method_job(name, mu_d, seed)
    steps_done = x["steps"] if status == "done" else x["steps"] // 3
    n = steps_done // 100
    overlap = np.full(n, 0.004 if status == "done" else 0.02)
    if status != "done" and n:
        overlap[-1] = 0.31
    series = dict(step=(np.arange(n) * 100, "step"), time=(np.arange(n) * 100 * x["dt"], "sqrt(d/g)"),
                  max_overlap=(overlap, "d"), intruder_radius=(np.full(n, 9.0 + 2e-5), "d"))
    analysis = pdfs = None
    if status == "done":
        stats = {k: v[seed - 1] for k, v in REFERENCE_STATS[mu_d].items()}
        floor = np.std(REFERENCE_STATS[mu_d]["mean_force"], ddof=1)
        if name != "reference":
            # Every seed shifted by the same amount: the setting's mean moves by exactly that.
            small = {k: 0.1 * np.nanstd(v, ddof=1) if np.isfinite(v).sum() > 1 else 0.0
                     for k, v in REFERENCE_STATS[mu_d].items()}
            for k in ("stuck_fraction", "creep_velocity", "waiting_time"):
                stats[k] = stats[k] + small[k]
            stats["mean_force"] = stats["mean_force"] + biases.get(mu_d, 0.0) * floor
        analysis = dict(stats, n_sticks=5, force_se=2.0, force_p10=0.0, force_p90=200.0,
                        few_sticks=0, analysed_samples=n, skip_revolutions=0.05,
                        min_sticks_for_statistics=5)
        # The reference's PDFs, seed by seed; the other settings reuse them (PDF distance 0).
        ref_force = REFERENCE_STATS[mu_d]["mean_force"][seed - 1]
        pdfs = {"force_pdf": (density(FORCE_EDGES, ref_force, 30.0), FORCE_EDGES),
                "velocity_pdf": (density(VELOCITY_EDGES, 0.004 + 0.0005 * seed, 0.003),
                                 VELOCITY_EDGES)}
    code, messages = REASONS.get(name, ("", [""] * 3))
    return write_run(h5, x, status=status, reason=messages[seed - 1], reason_code=code,
                     wall_seconds=wall * (1 + 0.01 * seed), steps_done=steps_done, series=series,
                     analysis=analysis, pdfs=pdfs)


def all_jobs():
    return [(name, mu_d, seed) for name in SETTINGS for mu_d in (0.36, 0.05) for seed in (1, 2, 3)]


def make_archive(path, present, planned=None):
    """An archive planning `planned` (default: all jobs) with runs stored for `present`."""
    with new_file(path) as h5:
        for x in present:
            write_method_run(h5, *x)
        write_campaign(h5, [method_job(*x) for x in (planned or all_jobs())])
    return str(path)


def chart(archive, outdir):
    proc = run([CHART, archive, "-o", str(outdir)])
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    printed = set(proc.stdout.split())
    for name in OUTPUTS:
        path = os.path.join(outdir, name)
        assert path in printed
        assert png_ok(path) if name.endswith(".png") else os.path.getsize(path) > 200
    return open(os.path.join(outdir, "method_table.md")).read(), proc


def table_rows(table, regime_heading):
    """{setting name: {column: cell}} of the table under the heading that starts so."""
    lines = table.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("## " + regime_heading))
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
        rows[cells[0].replace(" (ref)", "")] = dict(zip(header, cells))
    return rows


def value(cell):
    try:
        return float(cell.replace("*", "").split()[0].rstrip("×"))
    except (ValueError, IndexError, AttributeError):
        return math.nan


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    work = tmp_path_factory.mktemp("method")
    archive = make_archive(work / "full.h5", all_jobs())
    table, _ = chart(archive, work / "out")
    return table


def test_launcher_is_executable_and_has_help():
    assert os.access(CHART, os.X_OK)
    proc = run([CHART, "--help"])
    assert proc.returncode == 0 and "--outdir" in proc.stdout


def test_verdict_names_the_cheapest_setting_within_the_noise_floor(full):
    assert "cheapest setting within the noise floor in both regimes: **vi10**" in full


def test_every_setting_in_both_regimes(full):
    assert set(table_rows(full, "mu_d_pb = 0.36")) == set(SETTINGS)
    assert set(table_rows(full, "mu_d_pb = 0.05")) == set(SETTINGS)


@pytest.mark.parametrize("regime", ["0.36", "0.05"])
def test_deviations_costs_and_statuses(full, regime):
    rows = table_rows(full, f"mu_d_pb = {regime}")
    biased = rows["vi5"]
    assert abs(value(biased["max dev"]) - 5.0) <= 0.5
    assert abs(value(biased["mean F"]) - 5.0) <= 0.5
    # The same bias on every seed: the paired differences have no spread.
    assert biased["mean F"].endswith("± 0**")
    assert "unstable" in rows["dt0.05 vi10 pi10"]["status"]
    assert rows["dt0.05 vi10 pi10"]["max dev"] == "unstable"
    assert value(rows["vi10"]["max dev"]) <= 1.0
    assert abs(value(rows["vi10"]["speed-up"]) - 5.0) < 0.2
    assert value(rows["reference"]["max dev"]) == 0.0
    assert rows["reference"]["runs done/total"] == "3/3"


def test_a_bias_in_one_regime_only_disqualifies(full):
    assert abs(value(table_rows(full, "mu_d_pb = 0.05")["vi10 pi3"]["max dev"]) - 3.0) <= 0.3


def test_statistics_without_enough_finite_reference_values_are_not_usable(full):
    assert "creep_velocity (1 finite reference value(s); 2 needed)" in full
    assert "waiting_time (0 finite reference value(s); 2 needed)" in full


def test_pareto_fronts(full):
    front = [line.split(":", 1)[-1] for line in full.splitlines() if line.startswith("Pareto front")]
    assert len(front) == 2
    # 0.36: vi5, vi10 pi3, ... (vi10 is dominated by the cheaper, equally accurate vi10 pi3).
    assert front[0].startswith(" vi5 (") and "vi10 pi3 (" in front[0] and "vi10 (" not in front[0]
    assert "vi10 (" in front[1] and "reference (" in front[1]


def test_unstable_runs_are_grouped_by_reason_code_with_one_full_message(full):
    status = table_rows(full, "mu_d_pb = 0.36")["dt0.05 vi10 pi10"]["status"]
    assert "unstable 3/3: overlap 0.31 d above the limit 0.1 d at step 1200 (and 2 similar)" in status
    spring = table_rows(full, "mu_d_pb = 0.36")["vi10 pi10 spring k=3e9"]["status"]
    assert "intruder_radius 9.3 d off its circle" in spring and "(and 2 similar)" in spring


def test_pooled_pdfs_are_the_tables_with_the_samples_outside_the_range(tmp_path):
    """The points' PDFs are the table's, pooled by C++ over all samples, the share beyond the range
    as one more bin: vi5's row, half its density with half beyond 400 m g, deviates by that half;
    vi10's row, shifted while its runs are the reference's, deviates though its runs do not."""
    archive = make_archive(tmp_path / "a.h5", all_jobs())
    with h5py.File(archive, "r+") as h5:
        def runs_pdfs(setting):
            return [h5["runs"][job_id_of(method_job(setting, 0.36, s))]["analysis"] for s in (1, 2, 3)]
        vi5 = np.mean([a["force_pdf"][()] for a in runs_pdfs("vi5")], axis=0)
        ref_pdfs = [a["force_pdf"][()] for a in runs_pdfs("reference")]
        table = h5["campaign/table"]
        ids = [p.decode() for p in table["point_id"][()]]
        row = ids.index(point_id_of(method_job("vi5", 0.36, 1)))
        table["force_pdf_pooled"][row] = 0.5 * vi5
        table["force_pdf_pooled_outside"][row] = 0.5
        table["force_pdf_pooled"][ids.index(point_id_of(method_job("vi10", 0.36, 1)))] = density(FORCE_EDGES, 160.0, 30.0)
    dx = np.diff(FORCE_EDGES)
    pairs = [np.sum(np.abs(a - b) * dx) for i, a in enumerate(ref_pdfs) for b in ref_pdfs[i + 1:]]
    expected = (np.sum(np.abs(0.5 * vi5 - np.mean(ref_pdfs, axis=0)) * dx) + 0.5) / np.mean(pairs)
    table_md, _ = chart(archive, tmp_path / "out")
    assert abs(value(table_rows(table_md, "mu_d_pb = 0.36")["vi5"]["F PDF"]) - expected) < 0.01
    assert value(table_rows(table_md, "mu_d_pb = 0.36")["vi10"]["F PDF"]) > 1.0


def test_a_table_pooled_before_the_one_rule_is_named(tmp_path):
    archive = make_archive(tmp_path / "a.h5", all_jobs())
    with h5py.File(archive, "r+") as h5:
        for name in ("force_pdf_pooled", "force_pdf_pooled_outside"):
            del h5["campaign/table"][name]
    proc = run([CHART, archive, "-o", str(tmp_path / "out")])
    assert proc.returncode == 0, proc.stderr
    assert "pooled the PDFs of" in proc.stderr and "in range only" in proc.stderr


def test_partial_campaign_one_regime_pending_runs(tmp_path):
    present = [j for j in all_jobs() if j[1] == 0.36 and not (j[0] == "vi10" and j[2] > 1)]
    table, _ = chart(make_archive(tmp_path / "a.h5", present), tmp_path / "out")
    assert "not finished" in table and "one done run only" in table
    assert "1/3" in table_rows(table, "mu_d_pb = 0.36")["vi10"]["runs done/total"]
    assert "None qualifies" in table


def test_one_reference_seed_in_a_regime_gives_no_noise_floor(tmp_path):
    present = [j for j in all_jobs() if not (j[0] == "reference" and j[1] == 0.05 and j[2] > 1)]
    table, _ = chart(make_archive(tmp_path / "a.h5", present), tmp_path / "out")
    assert "a noise floor needs 2 or more" in table and "None qualifies" in table


def test_no_reference_gives_costs_only(tmp_path):
    jobs = [j for j in all_jobs() if j[0] != "reference"]
    table, _ = chart(make_archive(tmp_path / "a.h5", jobs, planned=jobs), tmp_path / "out")
    assert "no reference setting" in table
    assert "vi10" in table_rows(table, "mu_d_pb = 0.36")


def test_nothing_finished_yet_reports_every_planned_run_missing(tmp_path):
    table, _ = chart(make_archive(tmp_path / "a.h5", []), tmp_path / "out")
    for regime in ("mu_d_pb = 0.36 (stick-slip)", "mu_d_pb = 0.05 (intermittent)"):
        assert f"{regime}: 18 run(s) not finished" in table


@pytest.mark.parametrize("make, message", [
    (lambda p: None, "No such file"),
    (lambda p: p.write_text("not hdf5\n"), "cannot open"),
])
def test_unreadable_input_is_a_clear_error(tmp_path, make, message):
    path = tmp_path / "input.h5"
    make(path)
    proc = run([CHART, str(path), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and message in proc.stderr and "Traceback" not in proc.stderr


def test_a_run_file_is_not_a_campaign(tmp_path):
    with new_file(tmp_path / "run.h5") as h5:
        write_method_run(h5, "reference", 0.36, 1)
    proc = run([CHART, str(tmp_path / "run.h5"), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "not a campaign archive" in proc.stderr


def test_an_archive_from_before_reason_codes_is_refused(tmp_path):
    archive = make_archive(tmp_path / "a.h5", all_jobs()[:6])
    with h5py.File(archive, "r+") as h5:
        for group in h5["runs"].values():
            del group.attrs["reason_code"]
    proc = run([CHART, archive, "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "has no attribute reason_code" in proc.stderr
    assert "stickslip analyze" in proc.stderr and "Traceback" not in proc.stderr
