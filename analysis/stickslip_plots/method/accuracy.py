"""Accuracy of each setting in each regime: deviations from the reference in noise floors.

Definitions (what the table and charts show):
  cost        mean over the point's runs of wall_seconds / (steps_done * dt), in ms of one core
              per simulated time unit sqrt(d/g).
  deviation   of a statistic s in {mean_force, stuck_fraction, creep_velocity, waiting_time}
              (the runs' analysis attributes): |mean over the seeds both ran of (setting -
              reference)| / noise floor, the noise floor being the seed-to-seed standard
              deviation (ddof 1) of all the reference's runs; its error is the std of those
              differences / sqrt(n), in noise floors. With fewer than 2 shared seeds: |mean of
              the setting's runs - mean of the reference's| / noise floor, without an error.
              Of a PDF (force, velocity): the L1 distance (sum |p - q| dx) between the setting's
              and the reference's seed-pooled PDFs (the archive's table, pooled over all samples
              by C++, the share outside the stored range as one more bin), over the noise floor =
              the mean pairwise L1 distance between the reference's seeds' PDFs (each run's
              share outside as one more bin). NaN
              values (no sticks) are left out; a statistic whose reference has fewer than two
              finite values or a zero spread is not usable in that regime.
  accuracy    the largest usable deviation; <= 1 is "within the noise floor". An unstable
              setting (any run with status "unstable") has none.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from ..stats.paired import noise_floor, paired_deviation, unpaired_deviation
from ..stats.pdf import l1_distance, mean_pairwise_l1, point_pdf, run_pdf

SCALARS = ("mean_force", "stuck_fraction", "creep_velocity", "waiting_time")
PDFS = ("force_pdf", "velocity_pdf")
STATISTICS = SCALARS + PDFS
FEW_SAMPLES = 100                   # analysed samples per run below which a setting is flagged


def analysed(runs):
    return [r for r in runs if r.done and r.stats]


def by_seed(runs, name):
    return {r.seed: r.stats.get(name, math.nan) for r in runs}


def cost_ms(run):
    """ms of one core per simulated time unit; NaN without a usable wall time."""
    simulated = run.steps_done * run.job["dt"]
    if not (np.isfinite(simulated) and simulated > 0 and np.isfinite(run.wall_seconds)
            and run.wall_seconds > 0):
        return math.nan
    return 1000.0 * run.wall_seconds / simulated


@dataclass
class Floor:
    """The reference's value and seed-to-seed noise floor of one statistic in one regime."""
    usable: bool
    mean: float = math.nan
    floor: float = math.nan
    n: int = 0
    why: str = ""
    pooled: object = None                         # the reference's pooled PDF (PDFs)
    by_seed: dict = field(default_factory=dict)   # seed -> the reference's value (scalars)


def noise_floors(reference_point):
    runs = analysed(reference_point.runs)
    floors = {}
    for name in SCALARS:
        values = {s: v for s, v in by_seed(runs, name).items() if np.isfinite(v)}
        mean, spread, n = noise_floor(values)
        if n < 2:
            floors[name] = Floor(False, mean, n=n, why=f"{n} finite reference value(s); 2 needed")
        else:
            floors[name] = Floor(spread > 0, mean, spread, n,
                                 "" if spread > 0 else "zero seed-to-seed spread", by_seed=values)
    for name in PDFS:
        pdfs = run_pdfs(runs, name)
        if len(pdfs) < 2:
            floors[name] = Floor(False, n=len(pdfs), why=f"{len(pdfs)} reference PDF(s); 2 needed")
        else:
            spread, pool = mean_pairwise_l1(pdfs), point_pdf(reference_point, name)
            if pool is None:
                floors[name] = Floor(False, n=len(pdfs), why="no pooled PDF in the archive's table")
                continue
            floors[name] = Floor(spread > 0, 0.0, spread, len(pdfs),
                                 "" if spread > 0 else "identical reference PDFs", pool)
    return floors


def run_pdfs(runs, name):
    """The runs' PDFs over all their samples (stats.pdf.run_pdf), those that have one."""
    return [p for p in (run_pdf(r, name) for r in runs) if p is not None]


@dataclass
class Row:
    """One setting in one regime: one point."""
    setting: object
    point: object
    cost: float = math.nan
    deviations: dict = field(default_factory=dict)   # statistic -> deviation (NaN: n/a)
    errors: dict = field(default_factory=dict)       # statistic -> its paired standard error
    values: dict = field(default_factory=dict)       # statistic -> setting mean (PDF: L1)
    finite: dict = field(default_factory=dict)       # statistic -> finite values used
    accuracy: float = math.nan                       # largest usable deviation
    overlap_mean: float = math.nan
    overlap_max: float = math.nan
    radius_error: float = math.nan
    samples: float = math.nan
    unstable_elsewhere: list = field(default_factory=list)   # other regimes where it failed

    @property
    def runs(self):
        return self.point.runs

    @property
    def total(self):
        return len(self.point.job_ids)

    @property
    def done(self):
        return [r for r in self.runs if r.done]

    @property
    def unstable(self):
        return [r for r in self.runs if r.status == "unstable"]

    @property
    def failed(self):
        return [r for r in self.runs if r.status not in ("done", "unstable")]

    @property
    def few_samples(self):
        return np.isfinite(self.samples) and self.samples < FEW_SAMPLES

    @property
    def is_unstable(self):
        """Unstable in any run, in any regime: such a setting has no accuracy anywhere."""
        return bool(self.unstable or self.unstable_elsewhere)


def add_local_errors(row, errors):
    count = sum(e.overlap_count for e in errors)
    if count:
        row.overlap_mean = sum(e.overlap_sum for e in errors) / count
        row.overlap_max = max(e.overlap_max for e in errors if e.overlap_count)
    radius = [e.radius_error for e in errors if not math.isnan(e.radius_error)]
    row.radius_error = max(radius) if radius else math.nan


def evaluate(setting, regime_key, floors, errors_of):
    point = setting.points[regime_key]
    row = Row(setting, point)
    costs = [cost_ms(r) for r in point.runs if np.isfinite(cost_ms(r))]
    row.cost = float(np.mean(costs)) if costs else math.nan
    add_local_errors(row, [errors_of[r.job_id] for r in point.runs])
    samples = [r.stats.get("analysed_samples", math.nan) for r in point.runs]
    samples = [s for s in samples if np.isfinite(s)]
    row.samples = float(np.mean(samples)) if samples else math.nan
    runs = analysed(point.runs)
    for name in SCALARS:
        values = by_seed(runs, name)
        finite = [v for v in values.values() if np.isfinite(v)]
        row.finite[name] = len(finite)
        row.values[name] = float(np.mean(finite)) if finite else math.nan
        row.deviations[name] = row.errors[name] = math.nan
        f = floors.get(name) if floors else None
        if f is not None and f.usable and finite:
            row.deviations[name], row.errors[name] = paired_deviation(values, f.by_seed, f.floor)
            if not np.isfinite(row.deviations[name]):  # too few shared seeds: means of all runs
                row.deviations[name] = unpaired_deviation(values, f.mean, f.floor)
    for name in PDFS:
        pdfs = run_pdfs(runs, name)
        row.finite[name] = len(pdfs)
        f = floors.get(name) if floors else None
        row.values[name] = row.deviations[name] = math.nan
        pool = point_pdf(point, name)
        if pdfs and pool is not None and f is not None and f.usable:
            row.values[name] = l1_distance(f.pooled, pool)
            row.deviations[name] = row.values[name] / f.floor
    usable = [d for d in row.deviations.values() if np.isfinite(d)]
    if usable:
        row.accuracy = max(usable)
    return row


def pareto(rows):
    """The non-dominated rows: no other row is both cheaper (or equal) and more accurate."""
    candidates = sorted((r for r in rows if np.isfinite(r.accuracy) and np.isfinite(r.cost)),
                        key=lambda r: (r.cost, r.accuracy))
    front, best = [], math.inf
    for r in candidates:
        if r.accuracy < best:
            front.append(r)
            best = r.accuracy
    return front


REGIME_NAMES = {0.36: "stick-slip", 0.05: "intermittent"}


def regime_name(mu_d):
    """The name of the regime at mu_d_pb (REGIME_NAMES), or None: exact, as the sweeps spell it."""
    return REGIME_NAMES.get(mu_d)


@dataclass
class Regime:
    key: str
    physics: dict
    label: str
    rows: list
    reference: Row = None
    floors: dict = None
    problem: str = ""            # why there is no accuracy in this regime, if so

    @property
    def mu_d(self):
        return self.physics["mu_d_pb"]

    @property
    def short(self):
        return f"mu_d_pb {self.mu_d:g}"


def regime_label(physics, varying):
    """"mu_d_pb = 0.36 (stick-slip)", with phi and mu_s_pb where they vary between regimes."""
    name = regime_name(physics["mu_d_pb"])
    text = f"mu_d_pb = {physics['mu_d_pb']:g}" + (f" ({name})" if name else "")
    return text + "".join(f", {k} = {physics[k]:g}" for k in ("phi", "mu_s_pb") if k in varying)


def regime_problem(reference, reference_point):
    if reference is None:
        return "no reference setting in the data"
    runs = reference_point.runs if reference_point else []
    if any(r.status == "unstable" for r in runs):
        return "the reference itself went unstable here"
    if len(analysed(runs)) < 2:
        return (f"the reference has {len(analysed(runs))} analysed run(s) here; a noise floor "
                f"needs 2 or more")
    return ""


def build_regimes(settings, reference, errors_of):
    physics = {}
    for s in settings:
        for key, point in s.points.items():
            physics.setdefault(key, {k: point.job[k] for k in ("phi", "mu_d_pb", "mu_s_pb")})
    varying = {k for k in ("phi", "mu_s_pb") if len({p[k] for p in physics.values()}) > 1}
    regimes = []
    for key, phys in sorted(physics.items(),
                            key=lambda kv: (-kv[1]["mu_d_pb"], kv[1]["phi"], kv[1]["mu_s_pb"])):
        ref_point = reference.points.get(key) if reference else None
        problem = regime_problem(reference, ref_point)
        floors = None
        if not problem:
            floors = noise_floors(ref_point)
            if not any(f.usable for f in floors.values()):
                problem = "no statistic has a usable noise floor"
        rows = [evaluate(s, key, floors, errors_of) for s in settings if key in s.points]
        regime = Regime(key, phys, regime_label(phys, varying), rows, floors=floors,
                        problem=problem)
        regime.reference = next((r for r in rows if r.setting is reference), None)
        regimes.append(regime)
    # A setting unstable anywhere has no accuracy anywhere.
    for regime in regimes:
        for row in regime.rows:
            row.unstable_elsewhere = [other.short for other in regimes if other is not regime
                                      and any(r.setting is row.setting and r.unstable
                                              for r in other.rows)]
            if row.is_unstable:
                row.accuracy = math.nan
    return regimes

