"""Every setting against the reference at every point: one Comparison per (setting, point) and
statistic, from the runs' own analysis (what C++ computed and stored)."""

import math
from dataclasses import dataclass, field

from ..method.accuracy import analysed
from ..stats.paired import noise_floor
from ..stats.pdf import merge_band, run_pdf
from .equivalence import paired_scalar, pooled_pdf_distance, Deviation

SCALARS = ("mean_force", "force_p10", "force_p90", "stuck_fraction", "creep_velocity",
           "waiting_time", "sticks_per_revolution")
PDFS = ("force_pdf", "velocity_pdf_stuck_merged", "velocity_pdf")
STATISTICS = SCALARS + PDFS
# Shown, not judged. The stored velocity PDF's bins (2e-4 rad per time unit) resolve a stuck
# intruder's residual velocity: its sign, at |omega| ~ 1e-5, too small for its float position to
# follow, splits the stuck peak between the bins either side of zero, by the solver's
# convergence. The judged form merges |omega| below the stick threshold into one bin; the
# stuck fraction and creep velocity read that band.
DIAGNOSTICS = ("velocity_pdf",)


def run_value(run, name, revolution_time):
    """A statistic of one done run; sticks per revolution from its sticks and analysed time."""
    if name == "sticks_per_revolution":
        time = run.stats.get("analysed_time", math.nan)
        return run.stats.get("n_sticks", math.nan) * revolution_time / time if time > 0 else math.nan
    return run.stats.get(name, math.nan)


def judged_pdf(run, name):
    """The run's PDF as judged, over all its samples (stats.pdf.run_pdf); None if not stored."""
    if name != "velocity_pdf_stuck_merged":
        return run_pdf(run, name)
    pdf = run_pdf(run, "velocity_pdf")
    if pdf is None or "omega_threshold" not in run.stats:
        return None
    return merge_band(pdf, run.stats["omega_threshold"])


def by_seed(point, name, revolution_time):
    runs = analysed(point.runs)
    if name in PDFS:
        pdfs = {r.seed: judged_pdf(r, name) for r in runs}
        return {seed: pdf for seed, pdf in pdfs.items() if pdf is not None}
    return {r.seed: run_value(r, name, revolution_time) for r in runs}


@dataclass
class Comparison:
    setting: object                  # method.settings.Setting
    point: object                    # read.points.Point of this setting
    reference_point: object
    deviations: dict = field(default_factory=dict)    # statistic -> Deviation
    floors: dict = field(default_factory=dict)        # statistic -> floor (own units; PDFs: L1)
    means: dict = field(default_factory=dict)         # statistic -> (method mean, reference mean)

    @property
    def done(self):
        return self.point.done_runs

    @property
    def unstable(self):
        return [r for r in self.point.runs if r.status == "unstable"]

    def judged(self):
        return [(n, d) for n, d in self.deviations.items() if n not in DIAGNOSTICS]

    def largest(self):
        """The statistic with the largest upper bound of |deviation|, and that Deviation."""
        usable = [(n, d) for n, d in self.judged() if math.isfinite(d.bound)]
        return max(usable, key=lambda nd: nd[1].bound) if usable else (None, Deviation())

    def verdict(self, margin):
        """Different if one statistic is; equivalent only if every one is (a statistic without
        a bound, such as a waiting time a jam leaves undefined, keeps it inconclusive)."""
        if self.unstable:
            return "unstable"
        verdicts = {d.verdict(margin) for _, d in self.judged()}
        if "different" in verdicts:
            return "different"
        if verdicts == {"equivalent"}:
            return "equivalent"
        return "n/a" if verdicts <= {"n/a"} else "inconclusive"


def compare(setting, reference, key, revolution_time):
    point, ref_point = setting.points[key], reference.points[key]
    c = Comparison(setting, point, ref_point)
    for name in STATISTICS:
        values, ref = by_seed(point, name, revolution_time), by_seed(ref_point, name, revolution_time)
        if name in PDFS:
            c.deviations[name] = pooled_pdf_distance(values, ref)
        else:
            c.floors[name] = noise_floor(ref)[1]  # the reference's seed spread, over all its seeds
            shared = [s for s in values if s in ref and math.isfinite(values[s]) and math.isfinite(ref[s])]
            c.means[name] = tuple(noise_floor({s: v[s] for s in shared})[0] for v in (values, ref))
            c.deviations[name] = paired_scalar(values, ref, c.floors[name])
    return c


def compare_all(settings, reference, revolution_time):
    """{point key: [Comparison per setting but the reference]}, points in the reference's order."""
    out = {}
    for key in reference.points:
        out[key] = [compare(s, reference, key, revolution_time)
                    for s in settings if s is not reference and key in s.points]
    return out
