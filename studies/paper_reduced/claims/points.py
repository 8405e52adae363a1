"""The paper sweeps' points, pooled over their archives and keyed by their physics.

A point is the archive's (its point_id). A claim speaks of physics (phi, mu_d_pb, mu_s_pb), not
of a sweep file: phi 0.7724 on the frictional base is a point of the phi, the mu_d and the mu_s
sweeps alike. So the claims take one point per physics (`physics_of`: the regime's axes,
stickslip_plots.read.points.REGIME_AXES): points of any archive given whose three values are
equal, exactly, are one physics, and of those the point analysed over more time is kept.

Error bars. A point of the reduced sweeps has one seed, so its own error bar (the block-averaged
standard error of the mean force, the spread over its sticks for creep and waiting time) leaves
out the packing-to-packing spread. The validation measures that spread where it ran the
reference and the default on the same 4 packings (phi 0.7724, mu_d_pb 0.36): given it
(`spread`), a value's error is the larger of its own and that relative spread times the value
over the square root of its seeds. A point of several seeds has its own seed-to-seed standard
error, which the floor keeps from being trusted when a few seeds happen to agree. Every error
is the point table's (C++, analysis/seed_aggregate.h): a table written before it stored the
force percentiles' (`force_p10_se`, `force_p90_se`) leaves a point of several seeds the floor
alone for them, and the claims say which points.

A stick-slip point's spread need not be a flowing intruder's: where the sweeps themselves hold
frictionless-base points (mu_d_pb 0) of 3 seeds or more, their pooled seed-to-seed spread is
the floor of every frictionless-base point instead (`frictionless_spread`), statistic by
statistic; a statistic they leave unmeasured keeps the validation's. (Decided on 2026-12-21,
before the frictionless phi sweep's results and its seeds 2-4 at phi 0.7724.)"""

import math
from dataclasses import dataclass, field

from stickslip_plots.figures.summaries import summary_of
from stickslip_plots.read.archive import ArchiveError
from stickslip_plots.read.points import REGIME_AXES, REWRITE_TABLE, read_campaign

SCALARS = ("mean_force", "force_p10", "force_p90", "stuck_fraction", "creep_velocity", "waiting_time")


@dataclass
class PhysicsPoint:
    point_id: str                   # the archive's
    phi: float
    mu_d: float
    mu_s: float
    revolutions: float              # analysed, over its seeds
    sticks: int
    values: dict                    # statistic -> value (simulation units)
    errors: dict                    # statistic -> its error, the larger of its own and the spread
    few_sticks: bool                # below the paper's rule (creep and waiting time)
    velocity_pdf: object = None     # stats.pdf.Pdf, seed-pooled
    force_pdf: object = None

    @property
    def key(self):
        return (self.phi, self.mu_d, self.mu_s)


def physics_of(job):
    """The claims' rule for one physics across archives: a job's (phi, mu_d_pb, mu_s_pb), exact.
    Every sweep spells a value the same (0.7724, not 0.77240001), so equal means the same."""
    return tuple(job[k] for k in REGIME_AXES)


@dataclass
class Sweeps:
    points: dict = field(default_factory=dict)    # physics_of -> PhysicsPoint
    drive_omega: float = math.nan                 # rad per sqrt(d/g)
    spread: dict = field(default_factory=dict)    # statistic -> relative seed-to-seed spread
    frictionless_spread: dict = field(default_factory=dict)   # the same, measured on mu_d_pb 0
    frictionless_seeds: list = field(default_factory=list)    # (phi, mu_s, seeds) it comes from
    # Points of several seeds whose table has no force_p10_se / force_p90_se (written before C++
    # stored them): (archive, point_id).
    without_percentile_errors: list = field(default_factory=list)

    def spread_of(self, mu_d):
        return {**self.spread, **self.frictionless_spread} if mu_d == 0 else self.spread

    def curve(self, **fixed):
        """The points holding `fixed` (phi, mu_d, mu_s), sorted by the one that varies."""
        chosen = [p for p in self.points.values() if all(getattr(p, k) == v for k, v in fixed.items())]
        free = [k for k in ("phi", "mu_d", "mu_s") if k not in fixed]
        return sorted(chosen, key=lambda p: tuple(getattr(p, k) for k in free))


def point_of(point, revolution_time, spread):
    done = point.done_runs
    if not done or not point.table:
        return None
    s = summary_of(point)
    t = point.table
    values = {"mean_force": s.mean_force, "force_p10": s.force_p10, "force_p90": s.force_p90,
              "stuck_fraction": t.get("stuck_fraction", math.nan), "creep_velocity": s.creep,
              "waiting_time": s.waiting}
    own = {"mean_force": s.force_err, "force_p10": t.get("force_p10_se", math.nan),
           "force_p90": t.get("force_p90_se", math.nan),
           "stuck_fraction": t.get("stuck_fraction_se", math.nan) if len(done) > 1 else math.nan,
           "creep_velocity": s.creep_err, "waiting_time": s.waiting_err}
    errors = {}
    for name in SCALARS:
        candidates = [own[name]]
        if name in spread:
            candidates.append(spread[name] * abs(values[name]) / math.sqrt(len(done)))
        candidates = [c for c in candidates if math.isfinite(c)]
        errors[name] = max(candidates) if candidates else math.nan
    job = point.job
    return PhysicsPoint(point.point_id, *physics_of(job),
                        sum(r.stats.get("analysed_time", 0.0) for r in done) / revolution_time,
                        int(s.total_sticks), values, errors, s.few_sticks,
                        point.pdfs.get("velocity_pdf"), point.pdfs.get("force_pdf"))


# The methods whose packing-to-packing spread a one-seed point of the paper sweeps shares: the
# reference (the paper's method) and the default the sweeps run, both as the validation runs them.
SPREAD_METHODS = ({"velocity_iterations": 100}, {"velocity_iterations": 5})
SPREAD_COMMON = {"dt": 0.001, "basal_friction": "paper", "intruder_spin": "fixed", "save_interval": 100000}


def packing_spread(validation_path, phi=0.7724, mu_d=0.36, mu_s=1.0):
    """{statistic: relative seed-to-seed standard deviation} at the validation's stick-slip point,
    pooled over the reference and the default: each run's value over its method's mean, the
    squared residuals summed over both methods, over n - 2 degrees of freedom. Empty below 3 runs."""
    _, points = read_campaign(validation_path)
    tables = []
    for point in points:
        job = point.job
        if physics_of(job) != (phi, mu_d, mu_s):
            continue
        if all(job.get(k) == v for k, v in SPREAD_COMMON.items()) and any(
                all(job.get(k) == v for k, v in m.items()) for m in SPREAD_METHODS):
            tables.append(counted(validation_path, point))
    return relative_spread(tables)


def relative_spread(tables):
    """{statistic: relative seed-to-seed standard deviation} of points of one physics and method
    each, from their point-table rows (C++, analysis/seed_aggregate.h): each run's value over its
    point's mean, the squared residuals pooled over the points, over n minus the number of
    points. A point's squared residuals are (n - 1) (sd / mean)^2, its runs' sample standard
    deviation sd (ddof 1) being the table's se times sqrt(n), n the statistic's own count
    (`<name>_n`: creep and waiting time leave out runs with too few sticks). A point adds
    nothing where n < 2 or its mean is 0; a statistic under 2 degrees of freedom is left out."""
    spread = {}
    for name in SCALARS:
        squares, dof = 0.0, 0
        for table in tables:
            n, mean, se = table[f"{name}_n"], table[name], table[f"{name}_se"]
            if n >= 2 and mean != 0:
                squares += (n - 1) * (se * math.sqrt(n) / mean) ** 2
                dof += int(n) - 1
        if dof >= 2:
            spread[name] = math.sqrt(squares / dof)
    return spread


def counted(path, point):
    """The point's table row for relative_spread; ArchiveError when it lacks a statistic's mean,
    se or count (a table written before C++ stored them)."""
    missing = [f"{name}{suffix}" for name in SCALARS for suffix in ("", "_se", "_n")
               if f"{name}{suffix}" not in point.table]
    if missing:
        raise ArchiveError(f"{path}: the point table has no {', '.join(missing)} for point {point.point_id} "
                           f"(written before C++ stored them; {REWRITE_TABLE})")
    return point.table


def read_sweeps(paths, spread=None):
    sweeps = Sweeps(spread=spread or {})
    kept = {}   # physics_of -> (PhysicsPoint without a floor, campaign point, revolution time, archive)
    for path in paths:
        constants, points = read_campaign(path)
        sweeps.drive_omega = constants.drive_omega
        for point in points:
            p = point_of(point, constants.revolution_time, {})
            if p is not None and (p.key not in kept or p.revolutions > kept[p.key][0].revolutions):
                kept[p.key] = (p, point, constants.revolution_time, path)
    seeded = [(p, point, path) for p, point, _, path in kept.values() if p.mu_d == 0 and len(point.done_runs) >= 3]
    sweeps.frictionless_spread = relative_spread([counted(path, point) for _, point, path in seeded])
    sweeps.frictionless_seeds = sorted((p.phi, p.mu_s, len(point.done_runs)) for p, point, _ in seeded)
    for key, (p, point, revolution_time, path) in kept.items():
        sweeps.points[key] = point_of(point, revolution_time, sweeps.spread_of(p.mu_d))
        if len(point.done_runs) > 1 and not {"force_p10_se", "force_p90_se"} <= set(point.table):
            sweeps.without_percentile_errors.append((path, point.point_id))
    return sweeps
