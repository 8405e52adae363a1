"""The paper-reduced study's claims (studies/paper_reduced/claims) on synthetic phi sweeps whose
answers are known: the paper's claims 2-10 hold by construction, and a creep that grows with phi
breaks claim 8 alone."""

import os
import re
import sys

import h5py
import numpy as np
import pytest

from conftest import ROOT, run
from stickslip_fixtures import CONSTANTS, job, new_file, write_campaign, write_run

# The claim rules are the study's, not the package's: its folder holds the claims package.
STUDY = os.path.join(ROOT, "studies", "paper_reduced")
sys.path.insert(0, STUDY)
CLAIMS = os.path.join(STUDY, "measure_claims")
from claims.points import read_sweeps  # noqa: E402
from claims.rules import evaluate, log_trend, velocity_mode, weighted_slope  # noqa: E402

DRIVE = CONSTANTS["drive_omega"]
PHIS = [0.648, 0.6691, 0.6899, 0.7104, 0.7724]
V_EDGES = np.linspace(-0.002, 0.01, 49)     # 0.00025 wide; the drive speed 0.004 is bin 24
F_EDGES = np.linspace(0.0, 400.0, 81)        # 5 m g wide


def spike(edges, at):
    density = np.full(len(edges) - 1, 1e-3)
    density[np.searchsorted(edges, at) - 1] = 1.0
    return density / (density.sum() * np.diff(edges)[0])


def write_sweep(path, mu_d, forces, creeps, waits, sticks, flowing, force_modes, mu_s=1.0, phis=PHIS, seeds=None):
    """One run per phi (mu_d a number), or per mu_d_pb at one phi (mu_d a list, phis its phi)."""
    jobs = []
    mu_ds = mu_d if isinstance(mu_d, list) else [mu_d] * len(phis)
    phis = phis if len(phis) == len(mu_ds) else phis * len(mu_ds)
    with new_file(path) as h5:
        for i, (phi, mu_d) in enumerate(zip(phis, mu_ds)):
            j = job(phi=phi, mu_d_pb=mu_d, mu_s_pb=mu_s, seed=seeds[i] if seeds else 1)
            jobs.append(j)
            stats = dict(n_sticks=sticks[i], analysed_time=2 * CONSTANTS["revolution_time"], few_sticks=int(sticks[i] < 20),
                         min_sticks_for_statistics=20, mean_force=forces[i], force_se=0.02 * forces[i],
                         force_p10=0.5 * forces[i], force_p90=2 * forces[i], stuck_fraction=0.3 if flowing[i] else 0.8,
                         creep_velocity=creeps[i], creep_velocity_se=0.05 * creeps[i],
                         waiting_time=waits[i], waiting_time_se=0.05 * waits[i])
            pdfs = {"velocity_pdf": (spike(V_EDGES, DRIVE if flowing[i] else 1e-5), V_EDGES),
                    "force_pdf": (spike(F_EDGES, force_modes[i]), F_EDGES)}
            write_run(h5, j, analysis=stats, pdfs=pdfs)
        write_campaign(h5, jobs)


def paper_like(tmp_path, frictional_creep=(1e-4,) * 5):
    frictional, frictionless = tmp_path / "fr.h5", tmp_path / "fl.h5"
    write_sweep(frictional, 0.36, [20, 40, 60, 80, 200], frictional_creep, [30, 15, 15, 15, 10],
                [25] * 5, [True, True, False, False, False], [2.0, 2.0, 60.0, 80.0, 150.0])
    write_sweep(frictionless, 0.0, [5, 6, 7, 8, 20], [5e-4] * 5, [np.nan, np.nan, np.nan, 90, 100],
                [0, 0, 0, 3, 5], [True] * 5, [2.0] * 5)
    return [str(frictional), str(frictionless)]


def verdicts(paths, spread=None):
    return {c.number: c.verdict for c in evaluate(read_sweeps(paths, spread))}


def test_velocity_mode_is_read_in_drive_units():
    class P:
        velocity_pdf = None
    p = P()
    from stickslip_plots.stats.pdf import Pdf
    p.velocity_pdf = Pdf(V_EDGES, spike(V_EDGES, DRIVE))
    mode, kind = velocity_mode(p, DRIVE)
    assert mode == pytest.approx(1.0, abs=0.04) and kind == "drive"
    p.velocity_pdf = Pdf(V_EDGES, spike(V_EDGES, 1e-5))
    assert velocity_mode(p, DRIVE)[1] == "zero"


def test_weighted_slope_of_a_line_is_exact():
    slope, se = weighted_slope([0, 1, 2, 3], [1, 3, 5, 7], [1, 1, 1, 1])
    assert slope == pytest.approx(2.0) and se == pytest.approx(1 / np.sqrt(5.0))


def test_a_trend_is_fitted_in_logs_with_relative_errors():
    """A force growing as exp(40 phi) with a 50% error on every point has slope 40 in ln F, and
    every point weighs alike (a linear fit would follow the small forces); a zero is dropped."""
    class P:
        def __init__(self, phi, force):
            self.phi, self.values, self.errors = phi, {"mean_force": force}, {"mean_force": 0.5 * force}
    phis = [0.70, 0.72, 0.74, 0.76]
    points = [P(phi, 3.0 * np.exp(40 * phi)) for phi in phis] + [P(0.78, 0.0)]
    slope, se = log_trend(points, "mean_force")
    assert slope == pytest.approx(40.0)
    assert se == pytest.approx(0.5 / np.sqrt(np.sum((np.array(phis) - np.mean(phis)) ** 2)))


@pytest.mark.integration
def test_claims_hold_on_a_paper_like_sweep(tmp_path):
    v = verdicts(paper_like(tmp_path))
    for number in (2, 3, 4, 5, 6, 7, 8, 9, 10):
        assert v[number] == "reproduced", (number, v[number])
    for number in (11, 12, 13, 14, 15, 16, 17):             # no mu_d or mu_s sweep given
        assert v[number] == "no data", (number, v[number])


@pytest.mark.integration
def test_a_creep_that_grows_with_phi_breaks_claim_8_only(tmp_path):
    v = verdicts(paper_like(tmp_path, frictional_creep=(1e-4, 1.5e-4, 2e-4, 2.5e-4, 4e-4)))
    assert v[8] == "not reproduced"
    assert v[7] == "reproduced" and v[9] == "reproduced"


MU_D_ABOVE = [0.1, 0.15, 0.25, 0.36]


def mu_d_sweep(path, forces, seeds=None, mu_ds=MU_D_ABOVE):
    """A mu_d sweep at phi 0.7724 in stick-slip: its force p90 is twice the given mean force."""
    n = len(mu_ds)
    write_sweep(path, mu_ds, forces, [1e-4] * n, [15] * n, [25] * n, [False] * n, [100.0] * n,
                phis=[0.7724], seeds=seeds)
    return [str(path)]


@pytest.mark.integration
def test_large_forces_follow_the_p90_trend_over_mu_d(tmp_path):
    """Claim 11 on the slope of ln p90 over 0.1-0.36: p90 from 100 to 400 m g is the paper's
    trend at a 10% spread, the reverse is against it, and a 100% spread cannot tell."""
    rising = mu_d_sweep(tmp_path / "rising.h5", [50, 100, 150, 200])
    falling = mu_d_sweep(tmp_path / "falling.h5", [200, 150, 100, 50])
    assert verdicts(rising, {"force_p90": 0.1})[11] == "reproduced"
    assert verdicts(falling, {"force_p90": 0.1})[11] == "not reproduced"
    assert verdicts(rising, {"force_p90": 1.0})[11] == "inconclusive"
    assert verdicts(rising)[11] == "no data"            # one seed each and no spread: no error


@pytest.mark.integration
def test_a_point_of_several_seeds_has_its_seed_error_floored_by_the_spread(tmp_path):
    path = tmp_path / "seeds.h5"
    mu_d_sweep(path, [50, 100, 150, 200, 100, 150], seeds=[1, 1, 1, 1, 2, 3], mu_ds=MU_D_ABOVE + [0.1, 0.1])
    (point,) = [p for p in read_sweeps([str(path)]).points.values() if p.mu_d == 0.1]
    p90s = [100.0, 200.0, 300.0]
    assert point.errors["force_p90"] == pytest.approx(np.std(p90s, ddof=1) / np.sqrt(3))
    (point,) = [p for p in read_sweeps([str(path)], {"force_p90": 1.0}).points.values() if p.mu_d == 0.1]
    assert point.errors["force_p90"] == pytest.approx(1.0 * point.values["force_p90"] / np.sqrt(3))


@pytest.mark.integration
def test_the_percentile_errors_are_the_tables_and_an_old_table_leaves_the_floor(tmp_path):
    """The force percentiles' seed errors are read from the point table, not computed from the
    runs: a table that stores another value gives that one; a table written before C++ stored
    them gives the floor alone, and the point is named."""
    path = tmp_path / "seeds.h5"
    mu_d_sweep(path, [50, 100, 150, 200, 100, 150], seeds=[1, 1, 1, 1, 2, 3], mu_ds=MU_D_ABOVE + [0.1, 0.1])
    with h5py.File(path, "a") as h5:
        table = h5["campaign/table"]
        row = list(table["mu_d_pb"][()]).index(0.1)
        se = table["force_p90_se"][()]
        se[row] = 7.0
        table["force_p90_se"][...] = se
    sweeps = read_sweeps([str(path)])
    (point,) = [p for p in sweeps.points.values() if p.mu_d == 0.1]
    assert point.errors["force_p90"] == 7.0 and not sweeps.without_percentile_errors
    with h5py.File(path, "a") as h5:
        del h5["campaign/table/force_p10_se"], h5["campaign/table/force_p90_se"]
    sweeps = read_sweeps([str(path)], {"force_p90": 1.0})
    (point,) = [p for p in sweeps.points.values() if p.mu_d == 0.1]
    assert point.errors["force_p90"] == pytest.approx(1.0 * point.values["force_p90"] / np.sqrt(3))
    assert np.isnan(point.errors["force_p10"])
    assert sweeps.without_percentile_errors == [(str(path), point.point_id)]


@pytest.mark.integration
def test_points_are_one_physics_only_when_their_values_are_equal_exactly(tmp_path):
    """The claims' rule for one physics across archives compares exact values: phi 0.7724 in two
    archives is one point, 0.77240001 another (the rounding before it took them for one)."""
    def sweep(name, phi):
        write_sweep(tmp_path / name, [0.1], [100], [1e-4], [15], [25], [False], [100.0], phis=[phi])
        return str(tmp_path / name)
    one = read_sweeps([sweep("a.h5", 0.7724), sweep("b.h5", 0.7724)])
    assert list(one.points) == [(0.7724, 0.1, 1.0)]
    two = read_sweeps([sweep("a.h5", 0.7724), sweep("c.h5", 0.77240001)])
    assert sorted(two.points) == [(0.7724, 0.1, 1.0), (0.77240001, 0.1, 1.0)]
    assert len({p.point_id for p in two.points.values()}) == 2


@pytest.mark.integration
def test_the_pdf_shapes_wait_for_a_low_phi(tmp_path):
    """Two dense frictional phi, both stick-slipping: that says nothing yet of low phi."""
    path = tmp_path / "dense.h5"
    write_sweep(path, 0.36, [150, 200], [1e-4] * 2, [15, 15], [22, 28], [False, False], [80.0, 130.0],
                phis=[0.7513, 0.7724])
    v = verdicts([str(path)])
    assert v[3] == "no data" and v[5] == "no data"


@pytest.mark.integration
def test_claims_command_writes_the_table(tmp_path):
    paths = paper_like(tmp_path)
    r = run([CLAIMS, *paths, "-o", str(tmp_path / "out")])
    assert r.returncode == 0, r.stderr
    text = (tmp_path / "out" / "claims.md").read_text()
    assert re.search(r"\| 9 \| waiting-time ratio of the bases \| at phi 0.7724: frictionless / frictional waiting "
                     r"time 10 ± [0-9.]+ \(5 and 25 sticks\) \| \*\*reproduced\*\*", text)
    r = run([CLAIMS, str(tmp_path / "missing.h5"), "-o", str(tmp_path / "out")])
    assert r.returncode == 2


@pytest.mark.integration
def test_packing_spread_pools_the_reference_and_the_default_only(tmp_path):
    from claims.points import packing_spread
    path = tmp_path / "validation.h5"
    method = dict(phi=0.7724, mu_d_pb=0.36, dt=0.001, basal_friction="paper", intruder_spin="fixed",
                  save_interval=100000)
    forces = {100: [100.0, 120.0], 5: [90.0, 110.0], 10: [10.0, 500.0]}   # vi10 is neither: left out
    jobs = []
    with new_file(path) as h5:
        for vi, values in forces.items():
            for seed, force in enumerate(values, start=1):
                j = job(seed=seed, velocity_iterations=vi, **method)
                jobs.append(j)
                write_run(h5, j, analysis=dict(n_sticks=20, few_sticks=0, analysed_time=1000.0, mean_force=force))
        write_campaign(h5, jobs)
    # Residuals over each method's mean: +-1/11 and +-0.1, over 2 degrees of freedom.
    expected = np.sqrt((2 / 121 + 0.02) / 2)
    assert packing_spread(str(path))["mean_force"] == pytest.approx(expected)


@pytest.mark.integration
def test_the_frictionless_base_takes_its_own_spread_where_it_has_seeds(tmp_path):
    """Seeds 2-4 beside seed 1 at phi 0.7724 on mu_d_pb 0 (mean forces 20, 16, 24, 20: relative
    residuals 0, -0.2, 0.2, 0 over 3 degrees of freedom) set the floor of every frictionless
    point; the frictional base keeps the validation's; a lone seed per point measures nothing."""
    frictional, frictionless = paper_like(tmp_path)
    seeded = tmp_path / "fl_seeds.h5"
    phis = PHIS + [0.7724] * 3
    write_sweep(seeded, 0.0, [5, 6, 7, 8, 20, 16, 24, 20], [5e-4] * 8, [np.nan] * 8, [0] * 8, [True] * 8,
                [2.0] * 8, phis=phis, seeds=[1] * 5 + [2, 3, 4])
    validation = {"mean_force": 0.5}
    sweeps = read_sweeps([frictional, str(seeded)], validation)
    assert sweeps.frictionless_spread["mean_force"] == pytest.approx(np.sqrt(0.08 / 3))
    assert sweeps.frictionless_seeds == [(0.7724, 1.0, 4)]
    lone = sweeps.points[(0.648, 0.0, 1.0)]
    assert lone.errors["mean_force"] == pytest.approx(np.sqrt(0.08 / 3) * 5)
    assert sweeps.points[(0.648, 0.36, 1.0)].errors["mean_force"] == pytest.approx(0.5 * 20)
    assert not read_sweeps([frictional, frictionless], validation).frictionless_spread
    r = run([CLAIMS, frictional, str(seeded), "-o", str(tmp_path / "out")])
    assert r.returncode == 0, r.stderr
    assert "(phi 0.7724, mu_s_pb 1, 4 seeds; relative: mean force 16%" in (tmp_path / "out" / "claims.md").read_text()


@pytest.mark.integration
def test_the_spread_is_the_tables_and_each_statistic_counts_its_own_runs(tmp_path):
    """The seed-to-seed spread comes from the point table's mean, se and the statistic's own
    count (C++), not from the runs again in Python: se sqrt(n) is the seeds' standard deviation,
    and creep, which a run without sticks leaves out, counts 3 of the 4 done runs. A table
    written before the counts is refused, naming the archive, rather than read as no spread."""
    frictional, _ = paper_like(tmp_path)
    seeded = tmp_path / "fl_seeds.h5"
    write_sweep(seeded, 0.0, [5, 6, 7, 8, 20, 16, 24, 20], [5e-4] * 4 + [4e-4, 6e-4, np.nan, 5e-4],
                [np.nan] * 8, [0] * 8, [True] * 8, [2.0] * 8, phis=PHIS + [0.7724] * 3, seeds=[1] * 5 + [2, 3, 4])
    sweeps = read_sweeps([frictional, str(seeded)])
    # Creep residuals -0.2, 0.2, 0 over its own 3 runs: 2 degrees of freedom, not 3.
    assert sweeps.frictionless_spread["creep_velocity"] == pytest.approx(0.2)
    with h5py.File(seeded, "a") as h5:
        table = h5["campaign/table"]
        row = [i for i, n in enumerate(table["n_done"][()]) if n == 4][0]
        se = table["mean_force_se"][()]
        se[row] = 3.0
        table["mean_force_se"][...] = se
    spread = read_sweeps([frictional, str(seeded)]).frictionless_spread["mean_force"]
    assert spread == pytest.approx(3.0 * np.sqrt(4) / 20)
    with h5py.File(seeded, "a") as h5:
        del h5["campaign/table/creep_velocity_n"]
    r = run([CLAIMS, frictional, str(seeded), "-o", str(tmp_path / "out")])
    assert r.returncode == 2 and "fl_seeds.h5" in r.stderr and "creep_velocity_n" in r.stderr, r.stderr


@pytest.mark.integration
def test_claims_takes_the_spread_from_json_and_refuses_a_bad_one(tmp_path):
    paths = paper_like(tmp_path)
    good = tmp_path / "spread.json"
    good.write_text('{"spread": {"mean_force": 0.5, "stuck_fraction": 0.075}}')
    r = run([CLAIMS, *paths, "-o", str(tmp_path / "out"), "--spread", str(good)])
    assert r.returncode == 0, r.stderr
    assert "(relative: mean force 50%, stuck fraction 8%)" in (tmp_path / "out" / "claims.md").read_text()
    bad = tmp_path / "bad.json"
    bad.write_text('{"spread": {"mean_forse": 0.5}}')
    r = run([CLAIMS, *paths, "-o", str(tmp_path / "bad_out"), "--spread", str(bad)])
    assert r.returncode == 2 and "mean_forse" in r.stderr
    assert not (tmp_path / "bad_out").exists()


def test_the_committed_spread_is_readable():
    from claims.cli import read_spread
    spread = read_spread(os.path.join(ROOT, "studies/validation/packing_spread.json"))
    assert spread["mean_force"] == 0.53 and set(spread) == {"mean_force", "force_p10", "force_p90", "creep_velocity",
                                                             "waiting_time", "stuck_fraction"}


@pytest.mark.integration
def test_the_frictionless_reading_that_flows_matches_better(tmp_path):
    paths = paper_like(tmp_path)
    assert verdicts(paths)[19] == "no data"
    stuck = tmp_path / "mu_s0.h5"        # a reading under which the intruder sticks at every phi
    write_sweep(stuck, 0.0, [50] * 5, [1e-5] * 5, [20] * 5, [30] * 5, [False] * 5, [100.0] * 5, mu_s=0.0)
    assert verdicts(paths + [str(stuck)])[19] == "mu_s_pb 1.0 matches better"


@pytest.mark.integration
def test_a_reading_is_not_favoured_for_sticking_where_the_other_never_did(tmp_path):
    """Where the paper's reading never sticks it has no creep to compare: a reading that flows as
    well but sticks once there must not win that phi on the creep check alone."""
    paths = paper_like(tmp_path)
    twin = tmp_path / "mu_s0.h5"         # flows like mu_s_pb 1.0, with a stick at each of the 3 low phi
    write_sweep(twin, 0.0, [5, 6, 7, 8, 20], [5e-4] * 5, [np.nan, np.nan, np.nan, 90, 100],
                [1, 1, 1, 3, 5], [True] * 5, [2.0] * 5, mu_s=0.0)
    assert verdicts(paths + [str(twin)])[19] == "both alike"


@pytest.mark.integration
def test_the_mean_force_on_one_base_is_judged_only_against_the_paper(tmp_path):
    """Claim 7 with the frictional phi sweep alone: a force rising with phi cannot be reproduced
    yet (the frictionless base is missing), a falling one is against the paper already."""
    def frictional(name, forces):
        path = tmp_path / name
        write_sweep(path, 0.36, forces, [1e-4] * 5, [15] * 5, [25] * 5, [False] * 5, [100.0] * 5)
        return [str(path)]
    claims = {c.number: c for c in evaluate(read_sweeps(frictional("rising.h5", [20, 40, 60, 80, 200])))}
    assert claims[7].verdict == "inconclusive" and "frictional" in claims[7].measured
    assert verdicts(frictional("falling.h5", [200, 80, 60, 40, 20]))[7] == "not reproduced"
    two = tmp_path / "two.h5"
    write_sweep(two, 0.36, [150, 200], [1e-4] * 2, [15, 15], [22, 28], [False, False], [80.0, 130.0],
                phis=[0.7513, 0.7724])
    assert verdicts([str(two)])[7] == "no data"


MU_S = [0.36, 0.55, 0.7, 1.0]


def mu_s_sweep(tmp_path, forces):
    """A mu_s sweep at phi 0.7724, one archive per mu_s_pb: on the frictional base (25 sticks)
    the given mean forces, on the frictionless one (3 sticks, so no creep or waiting trend) a
    tenth of them; the force p90 is twice the mean."""
    tmp_path.mkdir(exist_ok=True)
    paths = []
    for mu_s, force in zip(MU_S, forces):
        path = tmp_path / f"mu_s{mu_s}.h5"
        write_sweep(path, [0.0, 0.36], [0.1 * force, force], [3e-4, 1e-4], [np.nan, 15], [3, 25],
                    [True, False], [2.0, 100.0], mu_s=mu_s, phis=[0.7724])
        paths.append(str(path))
    return paths


SPREAD_50 = {"mean_force": 0.5, "force_p90": 0.5, "creep_velocity": 0.5, "waiting_time": 0.5}


@pytest.mark.integration
def test_a_marginal_mu_s_needs_its_effect_bounded_not_just_unseen(tmp_path):
    """Claim 15: flat values with 2-5% errors bound the change far under a factor 2 (reproduced);
    the same values at the 50% packing spread of one seed leave it unbounded (inconclusive); a
    force that triples over the range changes beyond its errors (not reproduced)."""
    flat = mu_s_sweep(tmp_path / "flat", [100.0] * 4)
    assert verdicts(flat)[15] == "reproduced"
    assert verdicts(flat, SPREAD_50)[15] == "inconclusive"
    assert verdicts(mu_s_sweep(tmp_path / "rising", [100.0, 150.0, 200.0, 300.0]))[15] == "not reproduced"


@pytest.mark.integration
def test_strong_forces_follow_the_p90_trend_over_mu_s_on_both_bases(tmp_path):
    """Claim 17 on the slope of ln p90 over every mu_s_pb: rising on both bases beyond a 10%
    spread is the paper's; falling is against it; with one base missing it cannot be reproduced."""
    spread = {"force_p90": 0.1}
    up = mu_s_sweep(tmp_path / "up", [100.0, 150.0, 200.0, 300.0])
    assert verdicts(up, spread)[17] == "reproduced"
    assert verdicts(mu_s_sweep(tmp_path / "down", [300.0, 200.0, 150.0, 100.0]), spread)[17] == "not reproduced"
    assert verdicts(up[:2], spread)[17] == "no data"          # 2 mu_s_pb: no trend


@pytest.mark.integration
def test_a_regime_that_changes_with_mu_s_breaks_claim_17(tmp_path):
    """The paper's main peaks stay where they are over mu_s_pb: a frictional base whose intruder
    flows at the lowest mu_s_pb and sticks above it is against claim 17, however the p90 runs."""
    paths = mu_s_sweep(tmp_path, [100.0, 150.0, 200.0, 300.0])
    write_sweep(paths[0], [0.0, 0.36], [10.0, 100.0], [3e-4, 1e-4], [np.nan, 15], [3, 25], [True, True],
                [2.0, 100.0], mu_s=MU_S[0], phis=[0.7724])
    assert verdicts(paths, {"force_p90": 0.1})[17] == "not reproduced"


@pytest.mark.integration
def test_a_flat_creep_within_wide_errors_does_not_reproduce_claim_8(tmp_path):
    """Claim 8 asks for the creep bounded, not merely within its errors: at a 100% spread per
    point a flat creep is inconclusive."""
    v = verdicts(paper_like(tmp_path), {"creep_velocity": 1.0})
    assert v[8] == "inconclusive"
