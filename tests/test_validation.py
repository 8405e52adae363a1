"""The validation's statistics (stickslip_plots/validation) against cases whose answer is known,
and analysis/validation end to end on a synthetic validation campaign."""

import csv
import importlib.util
import json
import math
import os
import signal
import subprocess
import time
from types import SimpleNamespace

import numpy as np
import pytest

from conftest import ROOT, launcher, run
from stickslip_fixtures import CONSTANTS, job, new_file, png_ok, write_campaign, write_run
from stickslip_plots.method.settings import PAPER_METHOD
from stickslip_plots.stats.pdf import Pdf, l1_distance, merge_band, with_outside_bin
from stickslip_plots.validation.compare import Comparison, compare
from stickslip_plots.validation.chart import chart_points
from stickslip_plots.validation.cli import read_comparisons
from stickslip_plots.validation.equivalence import (MIN_SEEDS, Deviation, paired_scalar,
                                                   pooled_pdf_distance, t95)

EDGES = np.linspace(0.0, 1.0, 11)
REBUILD = os.path.join(ROOT, "studies/validation/rebuild.sh")


def pdf(weights):
    w = np.asarray(weights, dtype=float)
    return Pdf(EDGES, w / (w.sum() * 0.1))


def test_t_quantiles_are_students():
    assert t95(3) == pytest.approx(2.353)
    assert t95(1) == pytest.approx(6.314)
    assert t95(11) == pytest.approx(1.812)      # the next smaller tabulated df: conservative
    assert t95(1000) == pytest.approx(1.671)     # t(60): never below the tabulated df's


def test_a_constant_bias_is_known_exactly():
    ref = {1: 10.0, 2: 12.0, 3: 9.0, 4: 11.0}
    biased = {s: v + 0.5 for s, v in ref.items()}
    d = paired_scalar(biased, ref, 2.0)
    assert d.value == pytest.approx(0.25) and d.se == pytest.approx(0.0) and d.n == 4
    assert d.bound == pytest.approx(0.25) and d.verdict(1.0) == "equivalent"
    assert paired_scalar({s: v + 5.0 for s, v in ref.items()}, ref, 2.0).verdict(1.0) == "different"


def test_paired_interval_is_mean_plus_minus_t_se():
    ref = {1: 0.0, 2: 0.0, 3: 0.0, 4: 0.0}
    d = paired_scalar({1: 0.2, 2: -0.4, 3: 0.6, 4: 0.0}, ref, 1.0)
    se = np.std([0.2, -0.4, 0.6, 0.0], ddof=1) / 2
    assert d.value == pytest.approx(0.1) and d.se == pytest.approx(se)
    assert d.upper == pytest.approx(0.1 + 2.353 * se) and d.lower == pytest.approx(0.1 - 2.353 * se)
    assert d.bound == pytest.approx(0.1 + 2.353 * se)
    assert d.least == 0.0                         # the interval holds zero
    assert d.bound == pytest.approx(0.59, abs=0.01)
    assert d.verdict(1.0) == "equivalent"
    assert d.verdict(0.5) == "inconclusive"       # the bound is above 0.5, the interval holds 0
    assert d.verdict(0.05) == "inconclusive"


def test_no_sticks_and_too_few_seeds_give_no_verdict():
    ref = {1: 1.0, 2: 2.0}
    assert math.isnan(paired_scalar({1: math.nan, 2: 1.0}, ref, 1.0).bound)
    assert paired_scalar({1: math.nan, 2: 1.0}, ref, 1.0).verdict(1.0) == "n/a"


def test_a_statistic_without_a_floor_is_equal_only_where_every_seed_agrees():
    # F p10 at phi 0.648: 0 on every reference run, so the reference's floor is 0.
    zero = {1: 0.0, 2: 0.0, 3: 0.0, 4: 0.0}
    same = paired_scalar(dict(zero), zero, 0.0)
    assert (same.value, same.bound, same.n) == (0.0, 0.0, 4) and same.verdict(1.0) == "equivalent"
    assert paired_scalar({1: 0.0, 2: 0.1, 3: 0.0, 4: 0.0}, zero, 0.0).verdict(1.0) == "n/a"   # no scale
    assert paired_scalar({1: 0.0}, zero, 0.0).verdict(1.0) == "n/a"                   # one seed


def test_fewer_than_four_paired_seeds_decide_nothing():
    # phi 0.648's free spin at 2 seeds: mean F -2.02 [-2.74, -1.31] floors, "different" then;
    # at 4 seeds -0.98 [-2.00, +0.05]. Below MIN_SEEDS an interval is shown, never a verdict.
    assert MIN_SEEDS == 4
    ref = {1: 10.0, 2: 12.0, 3: 9.0, 4: 11.0}
    far = {s: v + 5.0 for s, v in ref.items()}
    near = {s: v + 0.1 for s, v in ref.items()}
    for n, decided in ((2, False), (3, False), (4, True)):
        seeds = range(1, n + 1)
        d_far = paired_scalar({s: far[s] for s in seeds}, ref, 2.0)
        d_near = paired_scalar({s: near[s] for s in seeds}, ref, 2.0)
        assert d_far.least > 1.0 and d_near.bound < 1.0          # the intervals alone would decide
        assert d_far.verdict(1.0) == ("different" if decided else "inconclusive")
        assert d_near.verdict(1.0) == ("equivalent" if decided else "inconclusive")
    two = paired_scalar({1: 10.0, 2: 12.5}, ref, 2.0)
    assert two.seeds_to_decide(1.0) >= MIN_SEEDS                  # never "decided at 2"


def test_seeds_to_decide_grow_with_the_spread():
    narrow = Deviation(0.2, 0.2, 4, 0.2 - 2.353 * 0.2, 0.2 + 2.353 * 0.2)
    wide = Deviation(0.2, 0.4, 4, 0.2 - 2.353 * 0.4, 0.2 + 2.353 * 0.4)
    assert narrow.seeds_to_decide(1.0) <= wide.seeds_to_decide(1.0)
    n = wide.seeds_to_decide(1.0)
    assert t95(n - 1) * 0.4 * 2 / math.sqrt(n) < 0.8 <= t95(n - 2) * 0.4 * 2 / math.sqrt(n - 1)
    assert Deviation(1.2, 0.1, 4, 1.0, 1.4).seeds_to_decide(1.0) is None


def test_identical_pdfs_are_zero_apart_and_a_shift_is_not():
    ref = {s: pdf(np.roll([1, 2, 3, 4, 3, 2, 1, 1, 1, 1], s)) for s in range(1, 5)}
    same = paired = pooled_pdf_distance(ref, ref)
    assert same.value == 0.0 and same.se == 0.0 and same.verdict(1.0) == "equivalent"
    shifted = {s: Pdf(EDGES, np.roll(p.density, 3)) for s, p in ref.items()}
    far = pooled_pdf_distance(shifted, ref)
    assert far.value > 0.5 and far.n == 4
    assert paired.n == 4


# The velocity PDF's bins in a campaign: -0.002 to 0.04 rad per time unit, 2e-4 wide.
V_EDGES = np.round(np.arange(-0.002, 0.0401, 0.0002), 6)


def test_merging_the_stuck_band_keeps_its_probability_and_the_rest_of_the_pdf():
    mass = np.zeros(V_EDGES.size - 1)
    mass[[9, 10, 16, 31]] = [0.3, 0.4, 0.1, 0.2]     # both sides of zero, inside; 0.0012; the drive speed
    p = Pdf(V_EDGES, mass / np.diff(V_EDGES))
    m = merge_band(p, 0.001444)
    inside = np.abs(p.centres) < 0.001444                # centres -0.0013 ... +0.0013: 14 bins
    assert inside.sum() == 14 and m.density.size == p.density.size - 13
    merged_mass = m.density * np.diff(m.edges)
    assert merged_mass.sum() == pytest.approx(1.0)
    assert merged_mass[3] == pytest.approx(0.8)         # bins 3..16 became bin 3
    assert m.edges[3] == pytest.approx(-0.0014) and m.edges[4] == pytest.approx(0.0014)
    assert merged_mass[31 - 13] == pytest.approx(0.2)   # the drive speed's bin, as it was


def test_the_share_outside_the_range_is_one_more_bin():
    inside = Pdf(np.linspace(0, 400, 81), np.ones(80) / 400.0)
    jammed = with_outside_bin(inside, 0.8)      # 80% of its forces above 400 m g
    free = with_outside_bin(inside, 0.0)
    for p in (jammed, free):
        assert p.edges[-1] == pytest.approx(405.0)
        assert np.sum(p.density * np.diff(p.edges)) == pytest.approx(1.0)
    assert l1_distance(jammed, free) == pytest.approx(1.6)   # 0.8 inside, 0.8 beyond
    unknown = with_outside_bin(inside, math.nan)              # not stored: none outside
    assert l1_distance(unknown, free) == 0.0


def comparison(**deviations):
    runs = SimpleNamespace(runs=[])
    return Comparison(None, runs, runs, deviations=deviations)


def test_a_setting_is_equivalent_only_if_every_statistic_is():
    near, far = Deviation(0.1, 0.0, 4, 0.1, 0.1), Deviation(3.0, 0.0, 4, 3.0, 3.0)
    assert comparison(mean_force=near, force_p90=near).verdict(1.0) == "equivalent"
    assert comparison(mean_force=near, waiting_time=Deviation(n=1)).verdict(1.0) == "inconclusive"
    assert comparison(mean_force=far, waiting_time=Deviation(n=1)).verdict(1.0) == "different"
    assert comparison(mean_force=Deviation(n=1)).verdict(1.0) == "n/a"


def test_the_means_shown_are_over_the_seeds_both_ran():
    def point(values):
        return SimpleNamespace(runs=[SimpleNamespace(seed=s, done=True, status="done", pdfs={},
                                                     stats={"mean_force": v}) for s, v in values.items()])
    reference = SimpleNamespace(points={"p": point({1: 100.0, 2: 110.0, 3: 95.0, 4: 105.0})})
    setting = SimpleNamespace(points={"p": point({1: 101.0, 2: 111.0})})
    c = compare(setting, reference, "p", 1.0)
    assert c.means["mean_force"] == (pytest.approx(106.0), pytest.approx(105.0))
    assert c.floors["mean_force"] == pytest.approx(FLOOR)   # the floor: all 4 reference seeds


# --- End to end: a synthetic validation campaign at one point, 4 seeds --------------------

FLOOR = np.std([100.0, 110.0, 95.0, 105.0], ddof=1)
REFERENCE = {"mean_force": [100.0, 110.0, 95.0, 105.0], "stuck_fraction": [0.6, 0.7, 0.65, 0.62]}
# The share of a run's forces above the force PDF's range (400 m g): "biased" jams.
FORCE_OUTSIDE = {"biased": 0.5}
SETTINGS = {  # name: (method overrides, mean-force offset per seed in floors)
    "reference": ({"velocity_iterations": 100}, [0, 0, 0, 0]),
    "same": ({"velocity_iterations": 5}, [0, 0, 0, 0]),
    "biased": ({"velocity_iterations": 10}, [5, 5, 5, 5]),
    "noisy": ({"velocity_iterations": 30}, [1.5, -1.0, 0.5, -0.8]),
}


def velocity_pdf(seed, stuck_below_zero):
    """Stuck 70% of the time, the rest at a seed's speed near the drive's. "same" sits stuck
    just below zero where the reference sits just above: the residual's sign, nothing else."""
    mass = np.zeros(V_EDGES.size - 1)
    mass[9 if stuck_below_zero else 10] = 0.7
    mass[30 + seed] = 0.3
    return mass / np.diff(V_EDGES), V_EDGES


def write_validation(path, seeds=(1, 2, 3, 4), constants=CONSTANTS):
    jobs = []
    with new_file(path, constants) as h5:
        for name, (method, offsets) in SETTINGS.items():
            for i, seed in enumerate(range(1, 5)):
                if seed not in seeds:
                    continue
                j = job(seed=seed, steps=2_000_000, intruder_spin="fixed", **method)
                jobs.append(j)
                stats = dict(n_sticks=20 + i, analysed_time=1454.4, analysed_samples=14544, few_sticks=0,
                             mean_force=REFERENCE["mean_force"][i] + offsets[i] * FLOOR,
                             stuck_fraction=REFERENCE["stuck_fraction"][i], force_p10=10.0 + i,
                             force_p90=200.0 + i, creep_velocity=2e-4 + 1e-5 * i, waiting_time=50.0 + i)
                stats["omega_threshold"] = 0.001444
                stats["force_outside_fraction"] = FORCE_OUTSIDE.get(name, 0.0)
                force_mass = np.zeros(80)
                force_mass[[20, 40 + seed]] = [0.9, 0.1]   # seed to seed 0.2 apart (L1)
                write_run(h5, j, wall_seconds=100.0, analysis=stats,
                          sticks=np.array([[10.0, 20.0], [30.0, 40.0 + seed]]),   # the longest 10 + seed
                          pdfs={"force_pdf": (force_mass / 5.0, np.linspace(0, 400, 81)),
                                "velocity_pdf": velocity_pdf(seed, name == "same")})
        write_campaign(h5, jobs, name="validation")


@pytest.mark.integration
def test_validation_command_gives_the_known_verdicts(tmp_path):
    archive = tmp_path / "validation.h5"
    write_validation(archive)
    out = tmp_path / "out"
    r = run([launcher("validation"), str(archive), "-o", str(out)])
    assert r.returncode == 0, r.stderr
    for name in ("validation_table.md", "validation.csv", "validation.png", "validation_chart.png"):
        assert str(out / name) in r.stdout
        assert name.endswith(".md") or name.endswith(".csv") or png_ok(out / name)
    rows = {line.split("|")[1].strip(): line for line in (out / "validation_table.md").read_text().splitlines()
            if line.startswith("| vi")}
    assert rows["vi5"].rstrip(" |").endswith("equivalent")
    assert rows["vi10"].rstrip(" |").endswith("different")
    assert rows["vi30"].rstrip(" |").endswith("inconclusive")
    with open(out / "validation.csv") as f:
        rows = list(csv.DictReader(f))
    # vi5's stuck samples sit on the other side of zero: far apart bin by bin, not when judged.
    fine = next(r for r in rows if r["setting"] == "vi5" and r["statistic"] == "velocity_pdf")
    merged = next(r for r in rows if r["setting"] == "vi5" and r["statistic"] == "velocity_pdf_stuck_merged")
    assert float(fine["deviation"]) > 2.0 and fine["verdict"] == "different"
    assert float(merged["deviation"]) == pytest.approx(0.0, abs=1e-12) and merged["verdict"] == "equivalent"
    # vi10's forces are the reference's inside 0-400 m g, but half its samples lie beyond.
    beyond = next(r for r in rows if r["setting"] == "vi10" and r["statistic"] == "force_pdf")
    assert float(beyond["deviation"]) == pytest.approx(5.0) and beyond["verdict"] == "different"
    biased = next(r for r in rows if r["setting"] == "vi10" and r["statistic"] == "mean_force")
    assert float(biased["deviation"]) == pytest.approx(5.0, rel=1e-6)   # 5 floors, exactly
    assert float(biased["se"]) == pytest.approx(0.0, abs=1e-9) and biased["n"] == "4"
    # The values behind them, run by run: the reference's first, each seed once.
    with open(out / "validation_runs.csv") as f:
        runs = list(csv.DictReader(f))
    assert [(r["setting"], r["seed"]) for r in runs[:4]] == [("reference", str(s)) for s in (1, 2, 3, 4)]
    assert sorted({r["setting"] for r in runs}) == ["reference", "vi10", "vi30", "vi5"] and len(runs) == 16
    by = {(r["setting"], int(r["seed"])): r for r in runs}
    assert float(by["reference", 3]["mean_force"]) == pytest.approx(95.0)
    assert float(by["vi10", 1]["mean_force"]) == pytest.approx(100.0 + 5 * FLOOR, rel=1e-5)
    assert by["vi10", 2]["n_sticks"] == "21" and float(by["vi10", 2]["longest_stick"]) == pytest.approx(12.0)
    assert float(by["vi5", 4]["longest_stick"]) == pytest.approx(14.0)
    per_revolution = 20 * CONSTANTS["revolution_time"] / 1454.4
    assert float(by["reference", 1]["sticks_per_revolution"]) == pytest.approx(per_revolution, rel=1e-5)


@pytest.mark.integration
def test_rebuild_draws_the_table_against_the_default_too(tmp_path):
    """The default (vi5) as the reference: the paper's method becomes a setting paired with it."""
    results = tmp_path / "results"
    (results / "archives").mkdir(parents=True)
    write_validation(results / "archives" / "validation.h5")   # drawn from its "slim copy"
    r = run([REBUILD, "--draw-only", str(tmp_path / "campaigns")],
            env=dict(os.environ, VALIDATION_RESULTS=str(results)))
    assert r.returncode == 0, r.stderr
    table = (results / "against_default" / "validation_table.md").read_text()
    rows = {line.split("|")[1].strip(): line.rstrip(" |") for line in table.splitlines() if line.startswith("| vi")}
    assert sorted(rows) == ["vi10", "vi100", "vi30"]
    assert "The reference: the setting with dt 0.001, velocity_iterations 5, save_interval 100000" in table
    assert rows["vi100"].endswith("equivalent") and rows["vi10"].endswith("different")


@pytest.mark.integration
def test_chart_places_each_setting_at_its_largest_deviation_and_colours_it_by_its_bound(tmp_path):
    archive = tmp_path / "validation.h5"
    write_validation(archive)
    comparisons, _, _ = read_comparisons([str(archive)], PAPER_METHOD)
    (ref_cost, points), = chart_points(comparisons, 1.0).values()
    by_name = {p.name: p for p in points}
    assert ref_cost == pytest.approx(50.0)               # 100 s over 2000 time units
    assert by_name["vi5"].largest == 0.0 and by_name["vi5"].bound == 0.0
    assert by_name["vi5"].verdict == "equivalent" and by_name["vi5"].runs == 4
    assert by_name["vi10"].largest == pytest.approx(5.0) and by_name["vi10"].verdict == "different"
    # A small mean with a wide spread: the point sits below the margin, its bar above it.
    noisy = by_name["vi30"]
    assert noisy.largest == pytest.approx(0.05) and noisy.bound > 1.0 and noisy.verdict == "inconclusive"


@pytest.mark.integration
def test_a_sweep_run_in_stages_reads_as_one_archive(tmp_path):
    """Seeds 1 and 3 in one stage's archive, 2 and 4 in another's, seed 4 in both (once stopped
    part way): the table is the one archive's, byte for byte."""
    whole, first, second = tmp_path / "whole.h5", tmp_path / "a.h5", tmp_path / "b.h5"
    write_validation(whole)
    write_validation(first, seeds=(1, 3, 4))
    write_validation(second, seeds=(2, 4))
    for out, archives in (("one", [whole]), ("stages", [first, second])):
        r = run([launcher("validation"), *map(str, archives), "-o", str(tmp_path / out)])
        assert r.returncode == 0, r.stderr
    for name in ("validation_table.md", "validation.csv"):
        assert (tmp_path / "stages" / name).read_text() == (tmp_path / "one" / name).read_text()
    comparisons, _, _ = read_comparisons([str(first), str(second)], PAPER_METHOD)
    (point,) = comparisons.values()
    assert {c.setting.name: len(c.done) for c in point}["vi10"] == 4


@pytest.mark.integration
def test_stages_made_with_other_constants_are_refused(tmp_path):
    write_validation(tmp_path / "a.h5", seeds=(1, 2))
    write_validation(tmp_path / "b.h5", seeds=(3, 4), constants=dict(CONSTANTS, drive_omega=0.01))
    r = run([launcher("validation"), str(tmp_path / "a.h5"), str(tmp_path / "b.h5"), "-o", str(tmp_path / "o")])
    assert r.returncode == 2 and "b.h5: its /constants differ" in r.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.integration
def test_validation_refuses_an_archive_without_a_reference(tmp_path):
    archive = tmp_path / "v.h5"
    with new_file(archive) as h5:
        j = job(seed=1, velocity_iterations=5)
        write_run(h5, j, analysis=dict(n_sticks=1, few_sticks=1, analysed_time=10.0, mean_force=1.0))
        write_campaign(h5, [j])
    r = run([launcher("validation"), str(archive), "-o", str(tmp_path / "o")])
    assert r.returncode == 2 and "no setting is the reference" in r.stderr
    # Another reference may be named: here the only setting, compared with nothing else.
    r = run([launcher("validation"), str(archive), "-o", str(tmp_path / "o"),
             "--reference", '{"velocity_iterations": 5}'])
    assert r.returncode == 0, r.stderr


def fake_stickslip(tmp_path, fail_stage="", seconds=0.5):
    """A stand-in for the binary under cluster/run-campaign: its dry run plans one job to run,
    its campaign logs when it starts and ends (or is asked to stop: exit 3) to tmp_path/log; its
    slim finds no committed copy done (rebuild.sh asks it, as it asked analysis/slim before).
    Its one job writes a checkpoint naming its archive as it starts, and its run file when it
    ends unstopped; tmp_path/log.found gets the checkpoint each campaign found at its start.
    The table, slim copies and kept checkpoints go to tmp_path/results."""
    log = tmp_path / "log"
    fake = tmp_path / "stickslip"
    fake.write_text(f"""#!/bin/bash
# slim --all-done: no committed slim copy here, so not done; slim ARCHIVE -o SLIM: never reached.
if [[ $1 == slim ]]; then [[ $2 == --all-done ]] && exit 1; exit 0; fi
sweep=$(basename "$2" .json) archive=$(basename "$4" .h5) job=$4.runs/0123456789abcdef
if [[ ${{5:-}} == --dry-run ]]; then echo "0123456789abcdef  0.7724  to run"; exit 0; fi
[[ ${{OMPI_COMM_WORLD_RANK:-0}} == 0 ]] || exit 0  # one log line a campaign, from its rank 0
echo "$archive $sweep ${{OMPI_COMM_WORLD_SIZE:-1}}" >> {log}.ranks
echo "$archive $(cat $job.checkpoint.h5 2> /dev/null || echo none)" >> {log}.found
mkdir -p $4.runs && echo $archive > $job.checkpoint.h5
echo "start $archive $sweep $(date +%s.%N)" >> {log}
trap 'echo "stop $archive $sweep $(date +%s.%N)" >> {log}; exit 3' USR1
sleep {seconds} & wait $!
echo "end $archive $sweep $(date +%s.%N)" >> {log}
[[ $sweep == "{fail_stage}" ]] && exit 3
touch $job.h5
exit 0
""")
    fake.chmod(0o755)
    return dict(os.environ, STICKSLIP_BIN=str(fake), VALIDATION_RESULTS=str(tmp_path / "results")), log


def read_log(log):
    return [line.split() for line in log.read_text().splitlines()] if log.exists() else []


@pytest.mark.integration
def test_rebuild_runs_two_lanes_and_never_two_campaigns_on_one_archive(tmp_path):
    """Two lanes of one rank each take stage 2's archives in turn, both at once, every stage
    once; then stages 1a and 1 (one archive) run in order on both ranks, after every lane has
    ended; the last stage's stop (exit 3) ends the command before it draws anything."""
    # Each stage's checks (a dry run, a Python call) take a second or more on a loaded machine:
    # a stage of 3 s still overlaps the other lane's.
    env, log = fake_stickslip(tmp_path, fail_stage="validation_stage1", seconds=3)
    r = run([REBUILD, str(tmp_path / "campaigns"), "2", "2"], env=env)
    assert r.returncode == 3, r.stderr
    events = read_log(log)
    starts = [(e[1], e[2]) for e in events if e[0] == "start"]
    assert len(starts) == 10 and len(set(starts)) == 10
    assert sum(a.startswith("validation_2_") for a, _ in starts) == 8
    running, most = {}, 0
    for kind, archive, stage, _ in sorted(events, key=lambda e: float(e[3])):
        if kind == "start":
            assert archive not in running, f"two campaigns on {archive}"
            running[archive] = stage
        else:
            del running[archive]
        most = max(most, len(running))
    assert most == 2
    order = [s for a, s in starts if a == "validation"]
    assert order == ["validation_stage1a", "validation_stage1"]
    stage2_ended = max(float(e[3]) for e in events if e[0] == "end" and e[1] != "validation")
    assert min(float(e[3]) for e in events if e[0] == "start" and e[1] == "validation") > stage2_ended
    ranks = {sweep: int(n) for _, sweep, n in read_log(tmp_path / "log.ranks")}
    assert {s: n for s, n in ranks.items() if not s.startswith("validation_2_")} \
        == {"validation_stage1a": 2, "validation_stage1": 2}
    assert {n for s, n in ranks.items() if s.startswith("validation_2_")} == {1}
    r = run([REBUILD, str(tmp_path / "campaigns"), "2", "3"], env=env)
    assert r.returncode == 2 and "LANES (3) must divide RANKS (2)" in r.stderr


@pytest.mark.integration
def test_rebuild_runs_phi_0648s_four_seeds_before_the_rest_of_phi_07724(tmp_path):
    """One lane takes the archives in the order rebuild.sh states: a phi 0.648 stage fits a
    session, so the point's four seeds come right after the first stage."""
    env, log = fake_stickslip(tmp_path, seconds=0.1)
    r = run([REBUILD, str(tmp_path / "campaigns"), "1", "1"], env=env)
    assert r.returncode != 2, r.stderr
    stages = [e[2] for e in read_log(log) if e[0] == "start"]
    assert stages == (["validation_2_phi0.7724_mu_d0.05_seed1"]
                      + [f"validation_2_phi0.648_mu_d0.36_seed{s}" for s in (1, 2, 3, 4)]
                      + [f"validation_2_phi0.7724_mu_d0.05_seed{s}" for s in (2, 3, 4)]
                      + ["validation_stage1a", "validation_stage1"])


@pytest.mark.integration
def test_rebuild_keeps_unfinished_jobs_checkpoints_and_resumes_a_lost_folder_from_them(tmp_path):
    """A stage with no run files in the campaign folder starts from its kept checkpoint; after
    the stop, only the unfinished job's checkpoint is kept, and none once it has finished."""
    kept = tmp_path / "results" / "checkpoints"
    seed2, seed3 = "validation_2_phi0.648_mu_d0.36_seed2", "validation_2_phi0.648_mu_d0.36_seed3"
    (kept / seed2).mkdir(parents=True)
    (kept / seed2 / "0123456789abcdef.checkpoint.h5").write_text("kept\n")
    env, log = fake_stickslip(tmp_path, fail_stage=seed3, seconds=0.1)
    r = run([REBUILD, str(tmp_path / "campaigns"), "1", "1"], env=env)
    assert r.returncode == 3, r.stderr
    found = dict(line.split() for line in (tmp_path / "log.found").read_text().splitlines())
    assert found == {"validation_2_phi0.7724_mu_d0.05_seed1": "none", "validation_2_phi0.648_mu_d0.36_seed1": "none",
                     seed2: "kept", seed3: "none"}
    assert sorted(p.name for p in kept.iterdir()) == [seed3]
    assert (kept / seed3 / "0123456789abcdef.checkpoint.h5").read_text() == seed3 + "\n"
    (tmp_path / "campaigns" / f"{seed3}.h5.runs" / "0123456789abcdef.h5").touch()  # it finishes
    run([REBUILD, "--draw-only", str(tmp_path / "campaigns")], env=env)  # nothing to draw: exit 1
    assert not kept.exists()


JAM_SWAP = os.path.join(ROOT, "studies/validation/jam_swap/rebuild.sh")
JAM_SWAP_RUNS = ("7cae88103c1f2b1e", "325c90dbe66ce3cf", "8a91e255a8d8ee90", "8b1ff6b82a162a59", "a82a000264e2937c")


@pytest.mark.integration
def test_jam_swap_keeps_the_runs_it_starts_from_and_starts_nothing_before_all_are_stored(tmp_path):
    """The jam-swap study copies each campaign run it starts from that is stored, and refuses,
    naming the missing ones, before it makes anything."""
    stored = tmp_path / "campaigns" / "validation.h5.runs"
    stored.mkdir(parents=True)
    for id in ("7cae88103c1f2b1e", "a82a000264e2937c"):
        (stored / f"{id}.h5").write_text(f"run {id}\n")
    kept = tmp_path / "results" / "runs"
    env = dict(os.environ, JAM_SWAP_RESULTS=str(tmp_path / "results"), STICKSLIP_BIN="/bin/false")
    r = run([JAM_SWAP, str(tmp_path / "campaigns")], env=env)
    assert r.returncode == 1
    assert "not stored run(s) 325c90dbe66ce3cf 8a91e255a8d8ee90 8b1ff6b82a162a59 yet" in r.stderr
    assert {p.name: p.read_text() for p in kept.iterdir()} == {
        "7cae88103c1f2b1e.h5": "run 7cae88103c1f2b1e\n", "a82a000264e2937c.h5": "run a82a000264e2937c\n"}
    assert not (tmp_path / "campaigns" / "jam_swap").exists()


@pytest.mark.integration
def test_jam_swap_makes_each_state_once_goes_on_from_a_kept_one_and_keeps_its_table_on_failure(tmp_path):
    """Both lanes make every state at its time with --make-state but the one runs/ keeps (the
    reference's, the campaign's checkpoint), and each continuation goes on from its state for
    300 time units; a table that cannot be drawn leaves the one before whole."""
    import h5py
    results = tmp_path / "results"
    (results / "runs").mkdir(parents=True)
    for i, id in enumerate(JAM_SWAP_RUNS):
        with h5py.File(results / "runs" / f"{id}.h5", "w") as f:
            f.create_group(f"runs/{id}").attrs["job_json"] = json.dumps({"dt": 0.001, "seed": i, "velocity_iterations": 5})
    kept_state = results / "runs" / "reference_s3_t600_state.h5"
    kept_state.write_text("the campaign's checkpoint\n")
    (results / "jam_swap.md").write_text("the table before\n")
    log, fake = tmp_path / "log", tmp_path / "stickslip"
    fake.write_text(f'#!/bin/bash\necho "$*" >> {log}\ncase $1 in bench) touch "$3";; run) touch "$4";; esac\n')
    fake.chmod(0o755)
    r = run([JAM_SWAP, str(tmp_path / "campaigns")], env=dict(os.environ, JAM_SWAP_RESULTS=str(results), STICKSLIP_BIN=str(fake)))
    assert r.returncode != 0  # the stand-in's continuations are empty files: no table
    assert (results / "jam_swap.md").read_text() == "the table before\n"
    dir = tmp_path / "campaigns" / "jam_swap"
    calls = sorted(line.replace(str(dir) + "/", "").replace(str(results) + "/", "") for line in log.read_text().splitlines())
    made = sorted(c for c in calls if c.startswith("bench"))
    assert made == sorted([f"bench --make-state default_s4_t1200_state.h5 --job default_s4_t1200.json --make-state-time 1200"] + [
        f"bench --make-state study_{id[:6]}_t{t}_state.h5 --job study_{id[:6]}_t{t}.json --make-state-time {t}"
        for id in JAM_SWAP_RUNS[:4] for t in (500, 1000)])
    assert sorted(c for c in calls if c.startswith("run")) == sorted(
        [f"run default_s4_t1200_vi{vi}.json -o default_s4_t1200_vi{vi}.h5 --from default_s4_t1200_state.h5" for vi in (5, 100, 10)]
        + [f"run reference_s3_t600_vi{vi}.json -o reference_s3_t600_vi{vi}.h5 --from runs/reference_s3_t600_state.h5" for vi in (5, 10)]
        + [f"run study_{id[:6]}_t{t}_vi100.json -o study_{id[:6]}_t{t}_vi100.h5 --from study_{id[:6]}_t{t}_state.h5"
           for id in JAM_SWAP_RUNS[:4] for t in (500, 1000)])
    assert json.loads((dir / "reference_s3_t600_vi10.json").read_text()) == {
        "dt": 0.001, "seed": 4, "velocity_iterations": 10, "steps": 900_000}
    assert kept_state.read_text() == "the campaign's checkpoint\n"


def jam_swap_module():
    spec = importlib.util.spec_from_file_location("jam_swap", os.path.join(ROOT, "studies/validation/jam_swap/jam_swap.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.integration
def test_jam_swap_study_counts_a_tie_apart_and_gives_the_splits_chance():
    js = jam_swap_module()
    assert [js.first_to_let_go(a, b) for a, b in [(None, None), ((5.0, 1), None), (None, (5.0, 1)),
                                                  ((5.0, 1), (6.0, 1)), ((6.0, 1), (5.0, 1)), ((5.0, 1), (5.0, 2))]] == \
        ["neither", "campaign", "continued", "campaign", "continued", "together"]
    # 2**-8 * 2 for 8 of 8; 2 * (1 + 7 + 21) / 128 for 5 of 7 or more uneven
    assert "probability 0.01 " in js.sign_test(8, 0) and "probability 0.45 " in js.sign_test(7, 2)
    assert "probability 1.00 " in js.sign_test(4, 2) and js.sign_test(0, 0) == "No state decides between them."
    assert "-25.0 ± 25.0 time units" in js.mean_gaps([(-50.0, -10.0), (0.0, 10.0)]) and js.mean_gaps([(1.0, 1.0)]) == ""


@pytest.mark.integration
def test_jam_swap_takes_the_stored_release_from_the_save_point_and_only_by_the_windows_end(tmp_path):
    """The release is the analysis's (release_start/time/force), read from the row of the save
    point, counted only by the window's end; a run analysed before them is refused, saying so."""
    import h5py
    js = jam_swap_module()
    releases = np.array([[0.0, 30.0, 100.0], [500.0, 571.1, 208.0], [1000.0, np.nan, np.nan]])
    assert js.release(releases, 500.0, 800.0, "run.h5") == (571.1, 208.0)
    assert js.release(releases, 500.0, 571.0, "run.h5") is None
    assert js.release(releases, 1000.0, 1300.0, "run.h5") is None
    with pytest.raises(SystemExit, match="stores no release from the save point t = 600.0"):
        js.release(releases, 600.0, 900.0, "run.h5")
    path = tmp_path / "old.h5"
    with h5py.File(path, "w") as f:
        g = f.create_group("runs/0123456789abcdef")
        g.attrs["job_json"] = json.dumps({"dt": 0.001})
        g.create_group("series")
        g.create_group("analysis")
    with pytest.raises(SystemExit, match="has no stored releases .*stickslip analyze RUN -o NEW"):
        js.run(str(path))


@pytest.mark.integration
def test_a_draw_beside_a_save_keeps_the_jobs_last_checkpoint_from_its_prev(tmp_path):
    """A draw that comes while a save has moved a job's checkpoint to .prev and not yet renamed
    the new one in keeps the .prev; a job with both keeps the newer, and a finished one none."""
    runs = tmp_path / "campaigns" / "validation.h5.runs"
    runs.mkdir(parents=True)
    (runs / "0000000000000001.checkpoint.h5.prev").write_text("prev of 1\n")    # mid-save
    (runs / "0000000000000002.checkpoint.h5").write_text("new of 2\n")
    (runs / "0000000000000002.checkpoint.h5.prev").write_text("prev of 2\n")
    (runs / "0000000000000003.checkpoint.h5.prev").write_text("prev of 3\n")
    (runs / "0000000000000003.h5").touch()                                      # finished
    env = dict(os.environ, VALIDATION_RESULTS=str(tmp_path / "results"))
    run([REBUILD, "--draw-only", str(tmp_path / "campaigns")], env=env)  # nothing to draw: exit 1
    kept = tmp_path / "results" / "checkpoints" / "validation"
    assert {p.name: p.read_text() for p in kept.iterdir()} == {
        "0000000000000001.checkpoint.h5": "prev of 1\n", "0000000000000002.checkpoint.h5": "new of 2\n"}


@pytest.mark.integration
def test_rebuild_stops_every_lane_on_sigterm_and_starts_nothing_more(tmp_path):
    env, log = fake_stickslip(tmp_path, seconds=60)
    p = subprocess.Popen([REBUILD, str(tmp_path / "campaigns"), "2", "2"], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while sum(e[0] == "start" for e in read_log(log)) < 2 and time.time() < deadline:
        time.sleep(0.2)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 3, err
    events = read_log(log)
    assert [e[0] for e in events].count("start") == 2 and [e[0] for e in events].count("stop") == 2
