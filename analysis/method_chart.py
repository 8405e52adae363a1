#!/usr/bin/env python3
"""Speed against accuracy of the simulation method, from a method campaign (sweeps/method_*.json).

    method_chart ARCHIVE.h5 -o OUTDIR
    method_chart ARCHIVE.h5.runs/ -o OUTDIR      (a folder of run files, e.g. of a running campaign)

Reads only HDF5 files in the layout of README.md ("Archive layout"), read-only, and the sweep
(the archive's /campaign sweep_json, or sweep.json in the runs folder) to know what is still
missing. Writes into OUTDIR, printing each path on stdout (notes go to stderr):

  method_chart.png    accuracy against cost, one panel per regime (mu_d_pb), Pareto front
  method_table.md     the numbers, per regime, sorted by cost; the verdict
  stability_map.png   which methods went unstable: dt against velocity iterations, and the
                      explicit spring's stiffness against its limit sqrt(k/M) dt < 2

Definitions (what the table and charts show):
  setting     a run's method: its job_json without seed, phi, mu_d_pb, mu_s_pb and the grain
              counts n_large, n_small (which follow phi). Runs are grouped by it.
  regime      the mu_d_pb value (0.36 stick-slip, 0.05 intermittent).
  reference   the setting with dt 0.001, 100 velocity and 100 position iterations, the joint hold,
              no sleeping, restitution threshold 0.
  cost        mean over the setting's runs of wall_seconds / (steps_done * dt), in ms of one core
              per simulated time unit sqrt(d/g).
  deviation   of a statistic s in {mean_force, stuck_fraction, creep_velocity, waiting_time}
              (the runs' analysis attrs): |mean over the seeds both ran of (setting - reference)|
              / noise floor, the noise floor being the seed-to-seed standard deviation (ddof 1) of
              all the reference's runs; its error is the std of those differences / sqrt(n), in
              noise floors. With fewer than 2 shared seeds: |mean of the setting's runs - mean
              of the reference's| / noise floor, without an error. Of a PDF (force, velocity): the L1 distance (sum |p - q| dx)
              between the setting's seed-pooled PDF (the mean of its runs' densities) and the
              reference's, over the noise floor = the mean pairwise L1 distance between the
              reference's seeds. NaN values (no sticks) are left out; a statistic whose reference
              has fewer than two finite values or a zero spread is not usable in that regime.
  accuracy    the largest usable deviation; <= 1 is "within the noise floor". An unstable
              setting (any run with status "unstable") has none.
"""

import argparse
import glob
import itertools
import json
import math
import os
import re
import sys
from dataclasses import dataclass, field

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.transforms import offset_copy  # noqa: E402
import h5py  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # archive_common beside this file
from archive_common import Pdf, number, pooled_pdf, save, text  # noqa: E402

FORMAT_VERSION = 1
INTRUDER_MASS = 380.0               # m, core/units.h
EXPLICIT_SPRING_LIMIT = 2.0         # sqrt(k/M) dt below this for an explicit spring
PAPER_ORBIT = 15.8                  # d, the paper's cell (core/cell.h)
REVOLUTION = 2 * math.pi / 0.00432  # time units per drive revolution

# Job keys that are not the method: the physics point, and the grain counts that follow phi.
NOT_METHOD = ("seed", "phi", "mu_d_pb", "mu_s_pb", "n_large", "n_small")
# Run-length keys: part of a setting, but a sweep gives revolutions where a run stores steps.
RUN_LENGTH = ("steps", "revolutions")

# The resolved defaults of a job file (README "A job file"), to expand a sweep into settings.
JOB_DEFAULTS = {
    "dt": 0.001, "velocity_iterations": 5, "position_iterations": 100,
    "restitution_threshold": 0.0, "sleeping": False, "continuous": False,
    "intruder_hold": "joint", "radial_stiffness": 1e7, "record_interval": 100,
    "snapshot_interval": 0, "max_overlap": 0.1, "max_radius_error": 0.05,
    "cell": {"inner": {"radius": 8.810, "count": 72, "side": 0.682},
             "outer": {"radius": 22.800, "count": 180, "side": 0.683},
             "intruder_orbit_radius": 15.8},
}

# The reference: the paper's method, found by these attributes.
REFERENCE = {"dt": 0.001, "velocity_iterations": 100, "position_iterations": 100,
             "intruder_hold": "joint", "sleeping": False, "restitution_threshold": 0.0}

SCALARS = ("mean_force", "stuck_fraction", "creep_velocity", "waiting_time")
PDFS = ("force_pdf", "velocity_pdf")
STATISTICS = SCALARS + PDFS
SHORT = {"mean_force": "mean F", "stuck_fraction": "stuck frac", "creep_velocity": "creep v",
         "waiting_time": "wait t", "force_pdf": "F PDF", "velocity_pdf": "v PDF"}
REGIME_NAMES = {0.36: "stick-slip", 0.05: "intermittent"}
FEW_SAMPLES = 100                   # analysed samples per run below which a setting is flagged


def note(message):
    print(f"method_chart: note: {message}", file=sys.stderr)


# --- Small helpers -------------------------------------------------------------------------

def normal(value):
    """A JSON value with numbers made comparable (1 == 1.0, 1e7 == 10000000.0)."""
    if isinstance(value, dict):
        return {k: normal(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [normal(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(f"{float(value):.12g}")
    return value


def key_of(method):
    return json.dumps(normal(method), sort_keys=True)


def regime_key(mu_d):
    return round(float(mu_d), 9)


def regime_label(mu_d):
    name = REGIME_NAMES.get(regime_key(mu_d))
    return f"mu_d_pb = {mu_d:g}" + (f" ({name})" if name else "")


def short_number(x):
    """1e7 -> '1e7', 3e9 -> '3e9', 0.005 -> '0.005', 10 -> '10'."""
    x = float(x)
    if x != 0 and (abs(x) >= 1e5 or abs(x) < 1e-4):
        exponent = int(math.floor(math.log10(abs(x))))
        mantissa = x / 10 ** exponent
        m = f"{mantissa:.3g}"
        return f"{m}e{exponent}"
    return f"{x:g}"


def fmt(x, digits=3):
    if x is None or not np.isfinite(x):
        return "—"
    if abs(x) < 1e-12:
        return "0"
    if abs(x) >= 1000 or abs(x) < 0.01:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


# --- Reading -------------------------------------------------------------------------------

@dataclass
class Run:
    job_id: str
    source: str
    job: dict
    status: str
    reason: str
    mu_d: float
    phi: float
    mu_s: float
    seed: int
    dt: float
    steps_done: float
    wall: float
    stats: dict = field(default_factory=dict)      # analysis attrs; empty without analysis
    pdfs: dict = field(default_factory=dict)       # force_pdf / velocity_pdf -> Pdf
    overlap_sum: float = 0.0                       # of series/max_overlap, for the mean
    overlap_count: int = 0
    overlap_max: float = math.nan
    radius_error: float = math.nan                 # max |intruder_radius - orbit radius|
    samples: float = math.nan                      # analysis attr analysed_samples

    @property
    def cost_ms(self):
        """ms of one core per simulated time unit; NaN without a usable wall time."""
        simulated = self.steps_done * self.dt
        if not (np.isfinite(simulated) and simulated > 0 and np.isfinite(self.wall)
                and self.wall > 0):
            return math.nan
        return 1000.0 * self.wall / simulated


def read_pdf(group, name):
    if name not in group or f"{name}_edges" not in group:
        return None
    density = np.asarray(group[name][()], dtype=float).reshape(-1)
    edges = np.asarray(group[f"{name}_edges"][()], dtype=float).reshape(-1)
    if density.size == 0 or edges.size != density.size + 1:
        return None
    return Pdf(edges, density)


def job_from_attrs(attrs):
    """The method as far as the attributes say, for a run stored without job_json."""
    job = {}
    for name in ("dt", "velocity_iterations", "position_iterations", "restitution_threshold",
                 "radial_stiffness", "record_interval", "snapshot_interval", "steps"):
        if name in attrs:
            job[name] = number(attrs, name)
    for name in ("sleeping", "continuous"):
        if name in attrs:
            job[name] = bool(number(attrs, name, 0))
    if "intruder_hold" in attrs:
        job["intruder_hold"] = text(attrs["intruder_hold"])
    return job


def read_run(job_id, group, source):
    attrs = group.attrs
    job = None
    if "job_json" in attrs:
        try:
            job = json.loads(text(attrs["job_json"]))
        except ValueError:
            note(f"run {job_id} ({source}): job_json is not JSON; method read from attributes")
    if not isinstance(job, dict):
        job = job_from_attrs(attrs)
    dt = number(attrs, "dt", float(job.get("dt", math.nan)))
    run = Run(job_id=job_id, source=source, job=job,
              status=text(attrs.get("status", "unknown")), reason=text(attrs.get("reason", "")),
              mu_d=number(attrs, "mu_d_pb", float(job.get("mu_d_pb", math.nan))),
              phi=number(attrs, "phi", float(job.get("phi", math.nan))),
              mu_s=number(attrs, "mu_s_pb", float(job.get("mu_s_pb", math.nan))),
              seed=int(number(attrs, "seed", float(job.get("seed", 0)))),
              dt=dt, steps_done=number(attrs, "steps_done"), wall=number(attrs, "wall_seconds"))
    if run.status == "done" and "analysis" in group:
        analysis = group["analysis"]
        run.stats = {name: number(analysis.attrs, name) for name in SCALARS}
        run.samples = number(analysis.attrs, "analysed_samples")
        for name in PDFS:
            pdf = read_pdf(analysis, name)
            if pdf is not None:
                run.pdfs[name] = pdf
    elif run.status == "done":
        note(f"run {job_id} is done but has no analysis group: no statistics from it")
    series = group.get("series")
    if isinstance(series, h5py.Group):
        if "max_overlap" in series:
            overlap = np.asarray(series["max_overlap"][()], dtype=float).reshape(-1)
            overlap = overlap[np.isfinite(overlap)]
            if overlap.size:
                run.overlap_sum, run.overlap_count = float(overlap.sum()), int(overlap.size)
                run.overlap_max = float(overlap.max())
        if "intruder_radius" in series:
            radius = np.asarray(series["intruder_radius"][()], dtype=float).reshape(-1)
            orbit = PAPER_ORBIT
            cell = job.get("cell")
            if isinstance(cell, dict) and "intruder_orbit_radius" in cell:
                orbit = float(cell["intruder_orbit_radius"])
            finite = radius[np.isfinite(radius)]
            if finite.size:
                run.radius_error = float(np.max(np.abs(finite - orbit)))
            if finite.size < radius.size:
                run.radius_error = math.inf
    return run


def read_file(path, runs, seen):
    """Appends the runs of one HDF5 file; returns its sweep JSON text if it holds one."""
    sweep = None
    try:
        h5 = h5py.File(path, "r")
    except (OSError, ValueError) as error:
        note(f"cannot open {path} ({error}); skipped")
        return None
    with h5:
        version = number(h5.attrs, "format_version", FORMAT_VERSION)
        if version > FORMAT_VERSION:
            note(f"{path}: format_version {version:g} is newer than {FORMAT_VERSION}")
        if "campaign" in h5 and "sweep_json" in h5["campaign"].attrs:
            sweep = text(h5["campaign"].attrs["sweep_json"])
        group = h5.get("runs")
        if not isinstance(group, h5py.Group):
            note(f"{path} has no /runs group")
            return sweep
        for job_id, run_group in group.items():
            if not isinstance(run_group, h5py.Group) or job_id in seen:
                continue
            try:
                runs.append(read_run(job_id, run_group, os.path.basename(path)))
                seen.add(job_id)
            except (OSError, KeyError, ValueError, TypeError) as error:
                note(f"run {job_id} in {path} unreadable ({error}); skipped")
    return sweep


def read_input(path):
    """(runs, sweep dict or None) from an archive or a folder of run files."""
    runs, seen, sweep_text = [], set(), None
    if os.path.isdir(path):
        files = sorted(glob.glob(os.path.join(path, "*.h5")))
        if not files:
            note(f"no *.h5 run files in {path} yet")
        for name in files:
            found = read_file(name, runs, seen)
            sweep_text = sweep_text or found
        sweep_file = os.path.join(path, "sweep.json")
        if os.path.isfile(sweep_file):
            with open(sweep_file) as f:
                sweep_text = f.read()
    else:
        sweep_text = read_file(path, runs, seen)
    sweep = None
    if sweep_text:
        try:
            sweep = json.loads(sweep_text)
        except ValueError:
            note("the sweep text is not JSON: totals unknown")
    return runs, sweep


# --- Settings ------------------------------------------------------------------------------

def method_of(job):
    return {k: v for k, v in job.items() if k not in NOT_METHOD}


def plan_key(method, keys):
    """The method without its run length, over a fixed set of keys, defaults filled in."""
    resolved = {}
    for k in keys:
        if k in method:
            value = method[k]
            if k == "cell" and isinstance(value, dict):
                value = merged(JOB_DEFAULTS["cell"], value)
            resolved[k] = value
        elif k in JOB_DEFAULTS:
            resolved[k] = JOB_DEFAULTS[k]
    return key_of(resolved)


def merged(base, over):
    out = dict(base)
    for k, v in over.items():
        out[k] = merged(base[k], v) if isinstance(v, dict) and isinstance(base.get(k), dict) else v
    return out


def duration_of(method):
    dt = float(method.get("dt", JOB_DEFAULTS["dt"]))
    if "steps" in method:
        return float(method["steps"]) * dt
    if "revolutions" in method:
        return float(method["revolutions"]) * REVOLUTION
    return math.nan


def is_reference(method):
    m = normal(dict(JOB_DEFAULTS, **method))
    return all(m.get(k) == normal(v) for k, v in REFERENCE.items())


@dataclass
class Setting:
    key: str
    method: dict
    name: str = ""
    runs: dict = field(default_factory=dict)       # regime -> [Run]
    planned: dict = field(default_factory=dict)    # regime -> jobs in the sweep
    reference: bool = False


def expand_sweep(sweep):
    """[(method dict, regime, seeds)] for each combination of the sweep."""
    defaults = dict(sweep.get("defaults", {}))
    out = []
    for grid in sweep.get("grids", []):
        grid = dict(grid)
        seeds = grid.pop("seeds", sweep.get("seeds", 1))  # a grid's own seeds, else the sweep's
        n_seeds = seeds if isinstance(seeds, int) else len(seeds)
        names = sorted(grid)
        values = [grid[k] if isinstance(grid[k], list) else [grid[k]] for k in names]
        for combo in itertools.product(*values):
            job = dict(defaults)
            job.update(zip(names, combo))
            if "record_every" in job:  # as a job file resolves it (campaign/job_json.cpp)
                dt = float(job.get("dt", JOB_DEFAULTS["dt"]))
                job["record_interval"] = max(1, round(float(job.pop("record_every")) / dt))
            out.append((job, regime_key(job.get("mu_d_pb", 0.36)), n_seeds))
    return out


def make_settings(runs, sweep):
    """Settings from the runs (grouped by their whole method) and from the sweep's plan.

    A planned combination is matched to a setting on the keys a sweep can set (the job keys of
    README "A job file" and those the sweep names), defaults filled in, and on the run's length
    in time units: a run's job_json may carry more resolved keys (e.g. save_interval) than the
    sweep text says."""
    plan = []
    if sweep:
        try:
            plan = expand_sweep(sweep)
        except (TypeError, AttributeError, ValueError) as error:
            note(f"cannot expand the sweep ({error}): totals unknown")
    keys = set(JOB_DEFAULTS)
    for job, _, _ in plan:
        keys |= set(method_of(job))
    keys = sorted(keys - set(NOT_METHOD) - set(RUN_LENGTH))

    def match_key(method):
        duration = duration_of(method)
        return (plan_key(method, keys),
                float(f"{duration:.3g}") if np.isfinite(duration) else None)

    settings = {}
    for run in runs:
        method = method_of(run.job)
        key = key_of(method)
        setting = settings.setdefault(key, Setting(key, method))
        setting.runs.setdefault(regime_key(run.mu_d), []).append(run)
    by_match = {}
    for setting in settings.values():
        by_match.setdefault(match_key(setting.method), []).append(setting)
    ambiguous = set()
    for job, regime, n_seeds in plan:
        method = method_of(job)
        match = match_key(method)
        if match not in by_match:
            setting = Setting(f"planned:{match}", method)
            settings[setting.key] = setting
            by_match[match] = [setting]
        elif len(by_match[match]) > 1:
            ambiguous.add(by_match[match][0].key)
        setting = by_match[match][0]
        setting.planned[regime] = setting.planned.get(regime, 0) + n_seeds
    if ambiguous:
        note(f"{len(ambiguous)} planned combination(s) match more than one stored setting "
             f"(they differ in keys the sweep does not set); totals go to the first")
    settings = list(settings.values())
    for s in settings:
        s.reference = is_reference(s.method)
    return settings, bool(plan)


def pick_reference(settings):
    candidates = [s for s in settings if s.reference]
    if not candidates:
        return None
    candidates.sort(key=lambda s: -sum(len([r for r in rs if r.status == "done"])
                                       for rs in s.runs.values()))
    if len(candidates) > 1:
        note(f"{len(candidates)} settings match the reference's attributes; taking the one with "
             f"most done runs")
        for s in candidates[1:]:
            s.reference = False
    return candidates[0]


def same_sampling(method, base):
    """True when a run samples as often in time as the base, or every step where it cannot."""
    want = base.get("record_interval", 100) * base.get("dt", 0.001)
    dt = method.get("dt", 0.001)
    return method.get("record_interval", 100) == max(1, round(want / dt))


def name_settings(settings, reference):
    base = normal(dict(JOB_DEFAULTS, **(reference.method if reference else REFERENCE)))
    base_duration = duration_of(reference.method) if reference else math.nan
    order = ["dt", "velocity_iterations", "position_iterations", "intruder_hold",
             "radial_stiffness", "sleeping", "restitution_threshold", "continuous"]
    abbrev = {"dt": "dt", "velocity_iterations": "vi", "position_iterations": "pi",
              "restitution_threshold": "rt", "record_interval": "rec"}
    for s in settings:
        if s is reference:
            s.name = "reference"
            continue
        m = normal(dict(JOB_DEFAULTS, **s.method))
        parts = []
        hold = m.get("intruder_hold")
        keys = order + sorted(k for k in m if k not in order and k not in RUN_LENGTH)
        for k in keys:
            if k == "record_interval" and same_sampling(m, base):
                continue
            if k not in m or m.get(k) == base.get(k):
                if not (k == "radial_stiffness" and hold == "spring" and k in m
                        and base.get("intruder_hold") != "spring"):
                    continue
            v = m[k]
            if k == "intruder_hold":
                parts.append(str(v) if v != "spring" else
                             f"spring k={short_number(m.get('radial_stiffness', 1e7))}")
            elif k == "radial_stiffness":
                if hold == "spring" and base.get("intruder_hold") == "spring":
                    parts.append(f"k={short_number(v)}")
            elif k == "sleeping":
                parts.append("sleep" if v else "no sleep")
            elif k == "continuous":
                parts.append("ccd" if v else "no ccd")
            elif k in abbrev:
                parts.append(f"{abbrev[k]}{short_number(v)}")
            elif k == "cell":
                parts.append("cell*")
            else:
                parts.append(f"{k}={v if not isinstance(v, float) else short_number(v)}")
        duration = duration_of(s.method)
        if (np.isfinite(duration) and np.isfinite(base_duration)
                and abs(duration / base_duration - 1) > 0.01):
            parts.append(f"T={duration:.4g}")
        s.name = " ".join(parts) or "same as reference"
    seen = {}
    for s in settings:
        count = seen.get(s.name, 0)
        seen[s.name] = count + 1
        if count:
            s.name = f"{s.name} #{count + 1}"


# --- Accuracy ------------------------------------------------------------------------------

def l1_distance(a, b):
    """Sum |p - q| dx on a's bins; b interpolated onto them if it is binned differently."""
    qb = b.density
    if a.edges.shape != b.edges.shape or not np.allclose(a.edges, b.edges):
        qb = np.interp(a.centres, b.centres, b.density, left=0, right=0)
    return float(np.sum(np.abs(a.density - qb) * np.diff(a.edges)))


@dataclass
class Floor:
    """The reference's value and seed-to-seed noise floor of one statistic in one regime."""
    usable: bool
    mean: float = math.nan
    floor: float = math.nan
    n: int = 0
    why: str = ""
    pooled: Pdf = None
    by_seed: dict = field(default_factory=dict)   # seed -> the reference's value (scalars)


def noise_floors(reference_runs):
    analysed = [r for r in reference_runs if r.status == "done" and r.stats]
    floors = {}
    for name in SCALARS:
        values = np.array([r.stats.get(name, math.nan) for r in analysed], dtype=float)
        values = values[np.isfinite(values)]
        if values.size < 2:
            floors[name] = Floor(False, float(values.mean()) if values.size else math.nan,
                                 n=int(values.size),
                                 why=f"{values.size} finite reference value(s); 2 needed")
            continue
        spread = float(values.std(ddof=1))
        by_seed = {r.seed: r.stats[name] for r in analysed if np.isfinite(r.stats.get(name, math.nan))}
        floors[name] = Floor(spread > 0, float(values.mean()), spread, int(values.size),
                             "" if spread > 0 else "zero seed-to-seed spread", by_seed=by_seed)
    for name in PDFS:
        pdfs = [r.pdfs[name] for r in analysed if name in r.pdfs]
        if len(pdfs) < 2:
            floors[name] = Floor(False, n=len(pdfs), why=f"{len(pdfs)} reference PDF(s); 2 needed")
            continue
        pairs = [l1_distance(a, b) for a, b in itertools.combinations(pdfs, 2)]
        spread = float(np.mean(pairs))
        floors[name] = Floor(spread > 0, 0.0, spread, len(pdfs),
                             "" if spread > 0 else "identical reference PDFs", pooled_pdf(pdfs))
    return floors


@dataclass
class Row:
    """One setting in one regime."""
    setting: Setting
    runs: list
    planned: int
    cost: float = math.nan
    deviations: dict = field(default_factory=dict)   # statistic -> deviation (NaN: n/a)
    errors: dict = field(default_factory=dict)       # statistic -> its standard error, paired by seed
    values: dict = field(default_factory=dict)       # statistic -> setting mean (PDF: L1)
    finite: dict = field(default_factory=dict)       # statistic -> finite values used
    accuracy: float = math.nan                       # largest usable deviation
    overlap_mean: float = math.nan
    overlap_max: float = math.nan
    radius_error: float = math.nan
    samples: float = math.nan
    unstable_elsewhere: list = field(default_factory=list)   # other regimes where it failed

    @property
    def few_samples(self):
        return np.isfinite(self.samples) and self.samples < FEW_SAMPLES

    @property
    def is_unstable(self):
        """Unstable in any run, in any regime: such a setting has no accuracy anywhere."""
        return bool(self.unstable or self.unstable_elsewhere)

    @property
    def done(self):
        return [r for r in self.runs if r.status == "done"]

    @property
    def unstable(self):
        return [r for r in self.runs if r.status == "unstable"]

    @property
    def failed(self):
        return [r for r in self.runs if r.status not in ("done", "unstable")]

    @property
    def total(self):
        return max(self.planned, len(self.runs))

    def status(self):
        parts = []
        if self.unstable:
            parts.append(f"unstable {len(self.unstable)}/{len(self.runs)}: "
                         + reason_summary(self.unstable))
        if self.unstable_elsewhere:
            parts.append("unstable at " + ", ".join(self.unstable_elsewhere))
        if self.failed:
            statuses = sorted({r.status for r in self.failed})
            parts.append(f"{len(self.failed)} {'/'.join(statuses)}")
        missing = self.total - len(self.runs)
        if missing > 0:
            parts.append(f"{missing} pending")
        if not parts:
            parts.append("done")
        return ", ".join(parts)


def fmt_dev(d):
    """A deviation in noise floors: two decimals (0 when it is round-off)."""
    if d is None or not np.isfinite(d):
        return "—"
    if abs(d) < 5e-3:
        return "0" if abs(d) < 1e-9 else "0.00"
    return f"{d:.2f}" if d < 100 else f"{d:.0f}"


NUMBER = re.compile(r"[-+]?\d+(\.\d*)?([eE][-+]?\d+)?")


def first_words(reason, n=4):
    """The reason's leading words without its numbers: "intruder 0.87 d off its circle (limit
    0.05 d) at step 1100" -> "intruder off its circle"; "max_overlap 0.31 d > 0.1 d" ->
    "max_overlap"."""
    words, after_number = [], False
    for word in reason.replace(",", " ").split():
        if word in ("at", "(limit") or word.startswith("("):
            break
        if NUMBER.fullmatch(word):
            after_number = True
            continue
        if (after_number and word == "d") or word in (">", "<", ">=", "<="):
            after_number = False
            continue
        after_number = False
        words.append(word)
        if len(words) == n:
            break
    return " ".join(words) if words else (reason.split()[0] if reason.split() else "no reason")


def reason_summary(runs):
    """Each distinct reason (numbers aside) once, with one full example and a count."""
    groups = {}
    for r in runs:
        groups.setdefault(NUMBER.sub("#", r.reason), []).append(r.reason)
    parts = []
    for _, reasons in sorted(groups.items()):
        parts.append(reasons[0] + (f" (and {len(reasons) - 1} similar)" if len(reasons) > 1
                                   else ""))
    return "; ".join(parts) or "no reason given"


def paired_deviation(analysed, name, floor):
    """(deviation, its standard error), in noise floors, from the differences to the reference
    on the seeds both ran: a seed is a packing, and the same packing under two methods gives
    strongly correlated statistics, so the differences vary far less than the seeds do.
    (NaN, NaN) below 2 shared seeds."""
    differences = [r.stats[name] - floor.by_seed[r.seed] for r in analysed
                   if r.seed in floor.by_seed and np.isfinite(r.stats.get(name, math.nan))]
    if len(differences) < 2:
        return math.nan, math.nan
    return (abs(float(np.mean(differences))) / floor.floor,
            float(np.std(differences, ddof=1) / math.sqrt(len(differences)) / floor.floor))


def evaluate(setting, regime, floors):
    runs = setting.runs.get(regime, [])
    row = Row(setting, runs, setting.planned.get(regime, 0))
    costs = [r.cost_ms for r in runs if np.isfinite(r.cost_ms)]
    row.cost = float(np.mean(costs)) if costs else math.nan
    count = sum(r.overlap_count for r in runs)
    if count:
        row.overlap_mean = sum(r.overlap_sum for r in runs) / count
        row.overlap_max = max(r.overlap_max for r in runs if r.overlap_count)
    errors = [r.radius_error for r in runs if not math.isnan(r.radius_error)]
    row.radius_error = max(errors) if errors else math.nan
    samples = [r.samples for r in runs if np.isfinite(r.samples)]
    row.samples = float(np.mean(samples)) if samples else math.nan
    analysed = [r for r in row.done if r.stats]
    for name in SCALARS:
        values = np.array([r.stats.get(name, math.nan) for r in analysed], dtype=float)
        values = values[np.isfinite(values)]
        row.finite[name] = int(values.size)
        row.values[name] = float(values.mean()) if values.size else math.nan
        f = floors.get(name) if floors else None
        if f is not None and f.usable and values.size:
            row.deviations[name], row.errors[name] = paired_deviation(analysed, name, f)
            if not np.isfinite(row.deviations[name]):  # too few shared seeds: means of all runs
                row.deviations[name] = abs(row.values[name] - f.mean) / f.floor
        else:
            row.deviations[name] = math.nan
    for name in PDFS:
        pdf = pooled_pdf([r.pdfs.get(name) for r in analysed])
        row.finite[name] = sum(1 for r in analysed if name in r.pdfs)
        f = floors.get(name) if floors else None
        if pdf is not None and f is not None and f.usable:
            row.values[name] = l1_distance(f.pooled, pdf)
            row.deviations[name] = row.values[name] / f.floor
        else:
            row.values[name] = math.nan
            row.deviations[name] = math.nan
    row.unstable_elsewhere = [f"mu_d_pb {other:g}" for other, others in sorted(setting.runs.items())
                              if other != regime and any(r.status == "unstable" for r in others)]
    usable = [d for d in row.deviations.values() if np.isfinite(d)]
    if usable and not row.is_unstable:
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


@dataclass
class Regime:
    mu_d: float
    rows: list
    reference: Row = None
    floors: dict = None
    problem: str = ""            # why there is no accuracy in this regime, if so

    @property
    def label(self):
        return regime_label(self.mu_d)


def build_regimes(settings, reference):
    regimes = sorted({r for s in settings for r in list(s.runs) + list(s.planned)}, reverse=True)
    out = []
    for mu_d in regimes:
        floors, problem = None, ""
        if reference is None:
            problem = "no reference setting (dt 0.001, vi 100, pi 100, joint) in the data"
        else:
            ref_runs = reference.runs.get(mu_d, [])
            analysed = [r for r in ref_runs if r.status == "done" and r.stats]
            if len(analysed) < 2:
                problem = (f"the reference has {len(analysed)} analysed run(s) here; a noise floor "
                           f"needs 2 or more")
            if any(r.status == "unstable" for r in ref_runs):
                problem = "the reference itself went unstable here"
            if not problem:
                floors = noise_floors(ref_runs)
                if not any(f.usable for f in floors.values()):
                    problem = "no statistic has a usable noise floor"
        rows = [evaluate(s, mu_d, floors) for s in settings
                if s.runs.get(mu_d) or s.planned.get(mu_d)]
        regime = Regime(mu_d, rows, floors=floors, problem=problem)
        regime.reference = next((r for r in rows if r.setting is reference), None)
        out.append(regime)
    return out


def sort_rows(rows):
    return sorted(rows, key=lambda r: (not np.isfinite(r.cost), r.cost if np.isfinite(r.cost)
                                       else 0, r.setting.name))


# --- The table -----------------------------------------------------------------------------

def speedup(row, regime):
    ref = regime.reference
    if ref is None or not np.isfinite(ref.cost) or not np.isfinite(row.cost) or row.cost <= 0:
        return math.nan
    return ref.cost / row.cost


def deviation_cell(row, name, regime):
    f = regime.floors.get(name) if regime.floors else None
    if not row.done:
        return "—"
    if f is None or not f.usable:
        return "n/u"
    if row.finite.get(name, 0) == 0:
        return "n/a (no sticks)" if name in ("creep_velocity", "waiting_time") else "n/a"
    d = row.deviations[name]
    cell = fmt_dev(d)
    if np.isfinite(row.errors.get(name, math.nan)):
        cell += f" ± {fmt_dev(row.errors[name])}"
    if name in SCALARS and row.finite[name] < len([r for r in row.done if r.stats]):
        cell += f" ({row.finite[name]})"
    return f"**{cell}**" if d > 1 else cell


def write_table(regimes, verdict, missing_lines, path):
    lines = ["# Method campaign: accuracy against cost", ""]
    lines += [
        "Deviations are |mean per-seed difference to the reference| / noise floor (the "
        "reference's seed-to-seed standard deviation); for the PDFs, the L1 distance between seed-pooled "
        "PDFs over the mean pairwise L1 distance between the reference's seeds. **Bold**: above "
        "1, outside the noise floor. `n/u`: the statistic has no usable noise floor in this "
        "regime; `n/a`: the setting has no finite value (no sticks); `(k)`: only k runs had a "
        "finite value. Cost: ms of one core per simulated time unit (wall_seconds / "
        "(steps_done × dt)). Overlap: series/max_overlap, mean / largest (d); radius error: "
        "largest |intruder_radius − orbit radius| (d).",
        "",
        "Every setting runs the reference's seeds, that is the same packings. A packing fixes "
        "much of a short run (mean force and stuck fraction correlate 0.9–1.0 between methods "
        "on the same seed), so a deviation is the mean of the per-seed differences on the seeds both ran, and `± e` "
        "is its standard error from their spread (std / √n, in noise floors): a deviation of 1.2 "
        "± 0.1 is a real bias, one of 1.2 ± 0.6 may be chance. The noise floor itself, from n "
        "reference seeds, is uncertain by about 1/√(2(n−1)) (±32% at 6 seeds).",
        ""]
    if missing_lines:
        lines += ["**Missing data:**", ""] + [f"- {m}" for m in missing_lines] + [""]
    for regime in regimes:
        lines += [f"## {regime.label}", ""]
        if regime.problem:
            lines += [f"No accuracy in this regime: {regime.problem}. Costs only.", ""]
        if regime.floors:
            usable = [f"{n} ({regime.floors[n].n} seeds)" for n in STATISTICS
                      if regime.floors[n].usable]
            unusable = [f"{n} ({regime.floors[n].why})" for n in STATISTICS
                        if not regime.floors[n].usable]
            lines.append("Usable statistics: " + (", ".join(usable) or "none") + ".")
            if unusable:
                lines.append("Not usable: " + ", ".join(unusable) + ".")
            refs = []
            for n in SCALARS:
                f = regime.floors[n]
                if f.usable:
                    refs.append(f"{n} {fmt(f.mean, 4)} ± {fmt(f.floor, 3)}")
            for n in PDFS:
                f = regime.floors[n]
                if f.usable:
                    refs.append(f"{n} seed-to-seed L1 {fmt(f.floor, 3)}")
            lines += ["", "Reference (mean ± noise floor): " + "; ".join(refs) + ".", ""]
        header = (["setting", "runs done/total", "cost ms/t.u.", "speed-up"]
                  + [SHORT[n] for n in STATISTICS]
                  + ["max dev", "max overlap d (mean / max)", "max radius err d", "samples/run",
                     "status"])
        lines.append("| " + " | ".join(header) + " |")
        lines.append("|" + "|".join(["---"] * len(header)) + "|")
        for row in sort_rows(regime.rows):
            s = speedup(row, regime)
            if row.is_unstable:
                accuracy = "unstable"
            elif np.isfinite(row.accuracy):
                accuracy = fmt_dev(row.accuracy)
                accuracy = f"**{accuracy}**" if row.accuracy > 1 else accuracy
            else:
                accuracy = "—"
            cells = [row.setting.name + (" (ref)" if row.setting.reference else "")
                     + ("\\*" if row.few_samples else ""),
                     f"{len(row.done)}/{row.total}", fmt(row.cost, 3),
                     f"{s:.2f}×" if np.isfinite(s) and not row.unstable else "—"]
            cells += [deviation_cell(row, n, regime) if not row.unstable else "—"
                      for n in STATISTICS]
            cells += [accuracy, f"{fmt(row.overlap_mean, 2)} / {fmt(row.overlap_max, 2)}",
                      fmt(row.radius_error, 2),
                      f"{row.samples:.0f}" if np.isfinite(row.samples) else "—", row.status()]
            lines.append("| " + " | ".join(cells) + " |")
        starved = [row for row in regime.rows if row.few_samples]
        if starved:
            lines += ["", f"\\* Fewer than {FEW_SAMPLES} analysed samples per run (the series is "
                      "recorded every record_interval steps, so a large dt with a step-based "
                      "interval records few samples): these statistics rest on few points: "
                      + ", ".join(f"{row.setting.name} ({row.samples:.0f})" for row in starved)
                      + "."]
        front = pareto(regime.rows)
        lines.append("")
        if front:
            lines.append("Pareto front (cheapest first; each is more accurate than every cheaper "
                         "setting): " + ", ".join(
                             f"{r.setting.name} ({fmt(r.cost, 3)} ms, dev {fmt_dev(r.accuracy)})"
                             for r in front) + ".")
        else:
            lines.append("Pareto front: none (no setting has an accuracy here).")
        lines.append("")
    lines += ["## Verdict", "", verdict, ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def verdict_of(regimes, settings, reference):
    """The cheapest non-reference setting with max deviation <= 1 in every regime."""
    wanted = [r for r in regimes if r.mu_d in (0.36, 0.05)] or regimes
    names = ", ".join(r.label for r in wanted)
    if not wanted:
        return "No regime has data: none qualifies."
    if len(wanted) < 2:
        head = f"Only {names} has data, so no setting can be checked in both regimes. "
    else:
        head = ""
    problems = [f"{r.label}: {r.problem}" for r in wanted if r.problem]
    if problems:
        return head + "None qualifies: " + "; ".join(problems) + "."
    candidates = []
    for s in settings:
        if s is reference:
            continue
        rows = [next((row for row in r.rows if row.setting is s), None) for r in wanted]
        if any(row is None for row in rows):
            continue
        candidates.append((s, rows))
    qualified = [(s, rows) for s, rows in candidates
                 if all(np.isfinite(row.accuracy) and row.accuracy <= 1 for row in rows)
                 and all(np.isfinite(row.cost) for row in rows)]
    def mean_cost(rows):
        return float(np.mean([row.cost for row in rows]))
    ref_rows = [r.reference for r in wanted]
    ref_cost = (float(np.mean([row.cost for row in ref_rows]))
                if all(row is not None and np.isfinite(row.cost) for row in ref_rows) else math.nan)
    if qualified and len(wanted) >= 2:
        s, rows = min(qualified, key=lambda item: mean_cost(item[1]))
        per = ", ".join(f"{r.label}: {fmt(row.cost, 3)} ms/t.u., {speedup(row, r):.2f}×, "
                        f"max dev {fmt_dev(row.accuracy)} ({len(row.done)}/{row.total} runs)"
                        for r, row in zip(wanted, rows))
        partial = any(len(row.done) < row.total for row in rows) or any(
            len(r.reference.done) < r.reference.total for r in wanted)
        return (f"The cheapest setting within the noise floor in both regimes: **{s.name}**, "
                f"speed-up {ref_cost / mean_cost(rows):.2f}× against the reference "
                f"(mean cost over the regimes); {per}."
                + (" Provisional: some of its or the reference's runs are still missing."
                   if partial else ""))
    if qualified:
        s, rows = min(qualified, key=lambda item: mean_cost(item[1]))
        return (head + f"Within the noise floor there: {s.name} ({fmt(rows[0].cost, 3)} ms/t.u., "
                f"{speedup(rows[0], wanted[0]):.2f}×, max dev {fmt_dev(rows[0].accuracy)}).")
    # None qualifies: say how close the settings came, regime by regime.
    scored = []
    for s, rows in candidates:
        if any(row.is_unstable for row in rows):
            continue
        known = [row.accuracy for row in rows if np.isfinite(row.accuracy)]
        if known:
            # Settings with an accuracy in every regime first, then by their worst deviation.
            scored.append((len(known) < len(rows), max(known), s, rows))
    scored.sort(key=lambda item: (item[0], item[1]))

    def per_regime(regime, row):
        short = f"{regime.mu_d:g}"
        if not np.isfinite(row.accuracy):
            return f"{short}: no accuracy yet ({len(row.done)}/{row.total} runs)"
        return (f"{short}: max dev {fmt_dev(row.accuracy)}, {speedup(row, regime):.2f}× "
                f"({len(row.done)}/{row.total} runs)")
    numbers = "; ".join(f"{s.name} — " + ", ".join(per_regime(r, row) for r, row
                                                   in zip(wanted, rows))
                        for _, _, s, rows in scored[:8])
    unstable = [s.name for s, rows in candidates if any(row.is_unstable for row in rows)]
    return (head + "None qualifies (no setting other than the reference has max deviation ≤ 1 "
            f"in {'both regimes' if len(wanted) >= 2 else names})."
            + (f" Closest: {numbers}." if numbers else "")
            + (f" Unstable: {', '.join(unstable)}." if unstable else ""))


# --- Figures -------------------------------------------------------------------------------

def place_labels(fig, ax, items):
    """Annotates each (x, y, text, colour) at the first nearby spot that overlaps neither an
    earlier label nor a marker, and stays inside the axes (display coordinates)."""
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    scale = fig.dpi / 72.0
    markers = [ax.transData.transform((x, y)) for x, y, _, _ in items]
    boxes = [matplotlib.transforms.Bbox.from_bounds(mx - 7 * scale, my - 7 * scale,
                                                    14 * scale, 14 * scale)
             for mx, my in markers]
    # Beside the marker first, then further up or down (with a leader line), nearest first.
    candidates = []
    for ring in range(9):
        for dy in ((3 + 10 * ring, -12 - 10 * ring) if ring else (3, -12)):
            for dx, ha in ((6, "left"), (-6, "right")):
                candidates.append((dx, dy, ha))
        if ring:
            candidates += [(0, 8 + 10 * ring, "center"), (0, -17 - 10 * ring, "center")]
    order = sorted(range(len(items)), key=lambda i: (markers[i][1], markers[i][0]))
    placed = []
    for i in order:
        x, y, label, colour = items[i]
        best, best_score = None, math.inf
        for dx, dy, ha in candidates:
            far = abs(dy) > 14 or dx == 0
            annotation = ax.annotate(label, (x, y), xytext=(dx, dy), textcoords="offset points",
                                     fontsize=7, color=colour, ha=ha, va="bottom", zorder=5,
                                     arrowprops=dict(arrowstyle="-", lw=0.5, color=colour,
                                                     alpha=0.6, shrinkA=0, shrinkB=5)
                                     if far else None)
            box = annotation.get_window_extent(renderer)
            score = sum(overlap(box, b) for b in placed)
            score += sum(overlap(box, b) for j, b in enumerate(boxes) if j != i)
            outside = (max(0, frame.x0 - box.x0) + max(0, box.x1 - frame.x1)
                       + max(0, frame.y0 - box.y0) + max(0, box.y1 - frame.y1))
            score += outside * box.height
            if score < best_score:
                if best is not None:
                    best[0].remove()
                best, best_score = (annotation, box), score
            else:
                annotation.remove()
            if score == 0:
                break
        placed.append(best[1])


def overlap(a, b):
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w * h if w > 0 and h > 0 else 0.0


def chart_figure(regimes, outdir, written):
    n = max(len(regimes), 1)
    fig, axes = plt.subplots(1, n, figsize=(9.0 * n, 7.8), squeeze=False)
    all_costs = [r.cost for regime in regimes for r in regime.rows
                 if np.isfinite(r.cost) and r.cost > 0]
    to_label = []
    used = set()
    for ax, regime in zip(axes.flat, regimes):
        rows = regime.rows
        costs = [r.cost for r in rows if np.isfinite(r.cost) and r.cost > 0]
        accurate = [r for r in rows if np.isfinite(r.accuracy) and np.isfinite(r.cost)]
        unstable = [r for r in rows if r.is_unstable and np.isfinite(r.cost)]
        unknown = [r for r in rows if not r.is_unstable and not np.isfinite(r.accuracy)
                   and np.isfinite(r.cost)]
        top = max([r.accuracy for r in accurate] + [3.0]) * 2.2
        front = pareto(rows)
        on_front = {id(r) for r in front}
        labelled = []
        for r in accurate:
            ref = r.setting.reference
            partial = len(r.done) < r.total
            if partial:
                used.add("partial")
            colour = "lightsteelblue" if r.few_samples else "tab:blue"
            if r.few_samples:
                used.add("few")
            ax.plot(r.cost, r.accuracy, ls="none",
                    marker="*" if ref else "o", ms=14 if ref else 8,
                    mfc="white" if partial else ("gold" if ref else colour),
                    mec="darkgoldenrod" if ref else colour, mew=1.5, zorder=4)
            if id(r) in on_front:
                ax.plot(r.cost, r.accuracy, ls="none", marker="o", ms=15, mfc="none",
                        mec="tab:green", mew=1.5, zorder=3)
            labelled.append((r.cost, r.accuracy, r.setting.name
                             + (f" ({len(r.done)}/{r.total})" if partial else "")
                             + ("*" if r.few_samples else ""),
                             "0.45" if r.few_samples else "0.1"))
        if len(front) >= 1:
            xs = [r.cost for r in front]
            ys = [r.accuracy for r in front]
            # A step line: the best deviation reachable at each cost.
            step_x = [xs[0]]
            step_y = [ys[0]]
            for x, y in zip(xs[1:], ys[1:]):
                step_x += [x, x]
                step_y += [step_y[-1], y]
            if all_costs:
                step_x.append(max(all_costs) * 2.6)
                step_y.append(step_y[-1])
            ax.plot(step_x, step_y, color="tab:green", lw=1.6, zorder=2, label="Pareto front")
        used |= {"unstable"} if unstable else set()
        used |= {"unknown"} if unknown else set()
        for r in unstable:
            ax.plot(r.cost, top, ls="none", marker="x", ms=10, mew=2.2, color="tab:red",
                    zorder=4)
            labelled.append((r.cost, top, r.setting.name, "tab:red"))
        for r in unknown:
            ax.plot(r.cost, top / 2.2, ls="none", marker="o", ms=8, mfc="white", mec="0.5",
                    mew=1.5, zorder=4)
            labelled.append((r.cost, top / 2.2, r.setting.name, "0.4"))
        if all_costs:
            ax.set_xscale("log")
            lo, hi = min(all_costs), max(all_costs)
            ax.set_xlim(lo / 1.6, hi * 2.6)
            ax.xaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(
                lambda v, _: f"{v:g}"))
            ax.xaxis.set_minor_formatter(matplotlib.ticker.LogFormatter(
                labelOnlyBase=False, minor_thresholds=(2.5, 1.0)))
        ax.set_yscale("symlog", linthresh=1.0, linscale=1.0)
        ax.set_ylim(-0.12, top * 1.6)
        ticks = [0, 0.25, 0.5, 0.75, 1] + [m * 10 ** e for e in range(0, 6) for m in (2, 5, 10)]
        ticks = [t for t in ticks if t <= top * 1.6]
        ax.set_yticks(ticks)
        ax.set_yticklabels([f"{t:g}" for t in ticks])
        ax.yaxis.set_minor_locator(matplotlib.ticker.NullLocator())
        ax.axhline(1.0, color="0.25", ls="--", lw=1.2, zorder=1)
        ax.axhspan(-0.12, 1.0, color="tab:green", alpha=0.06, lw=0, zorder=0)
        to_label.append((ax, labelled))
        ax.set_xlabel("cost (ms of one core per simulated time unit)")
        ax.set_ylabel("max deviation from the reference (noise floors)")
        ax.grid(alpha=0.3, lw=0.5, which="both")
        done = sum(len(r.done) for r in rows)
        total = sum(r.total for r in rows)
        n_unstable = sum(len(r.unstable) for r in rows)
        title = f"{regime.label}: {done}/{total} runs done" if total else regime.label
        if n_unstable:
            title += f", {n_unstable} unstable"
        ax.set_title(title, fontsize=10.5)
        messages = []
        if regime.problem:
            messages.append(f"no accuracy: {regime.problem}")
        pending = [r.setting.name for r in rows if not r.runs]
        if pending:
            messages.append(f"not run yet: {', '.join(pending[:6])}"
                            + (f" +{len(pending) - 6} more" if len(pending) > 6 else ""))
        if not rows or not costs:
            messages.append("no runs yet")
        # What is missing goes under the panel, where it hides no point.
        messages = messages or ["all planned runs of this regime are in"]
        starved = sorted(r.setting.name for r in rows if r.few_samples)
        if starved:
            messages.append(f"* fewer than {FEW_SAMPLES} analysed samples per run (record_interval "
                            f"steps at a large dt): statistics rest on few points: " + ", ".join(starved))
        ax.text(0.0, -0.13, "\n".join(wrap(m, 95) for m in messages), transform=ax.transAxes,
                fontsize=7.5, color="0.3", va="top", ha="left")
    handles = [
        Line2D([], [], ls="none", marker="*", ms=12, mfc="gold", mec="darkgoldenrod",
               label="reference (0 by definition)"),
        Line2D([], [], ls="none", marker="o", ms=8, mfc="tab:blue", mec="tab:blue",
               label="setting (all runs done)"),
        Line2D([], [], ls="none", marker="o", ms=8, mfc="white", mec="tab:blue",
               label="setting (runs still missing)"),
        Line2D([], [], ls="none", marker="o", ms=15, mfc="none", mec="tab:green",
               label="on the Pareto front"),
        Line2D([], [], color="tab:green", lw=1.6, label="Pareto front"),
        Line2D([], [], color="0.25", ls="--", lw=1.2, label="noise floor (deviation 1)"),
        Line2D([], [], ls="none", marker="x", ms=9, mew=2, color="tab:red",
               label="unstable (no accuracy)"),
        Line2D([], [], ls="none", marker="o", ms=8, mfc="white", mec="0.5",
               label="no accuracy (no usable statistic)"),
        Line2D([], [], ls="none", marker="o", ms=8, mfc="lightsteelblue", mec="lightsteelblue",
               label=f"* < {FEW_SAMPLES} samples per run"),
    ]
    handles = [h for h, kind in zip(handles, ("ref", "done", "partial", "front", "front",
                                               "floor", "unstable", "unknown", "few"))
               if kind in used or kind in ("ref", "done", "front", "floor")]
    fig.legend(handles=handles, loc="upper center", ncol=4, fontsize=8.5, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    fig.canvas.draw()
    for ax, items in to_label:
        place_labels(fig, ax, items)
    save(fig, outdir, "method_chart.png", written)


def wrap(message, width):
    words, lines, line = message.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    if line:
        lines.append(line)
    return "\n".join(lines)


def outcome(setting):
    runs = [r for rs in setting.runs.values() for r in rs]
    planned = sum(setting.planned.values())
    total = max(planned, len(runs))
    unstable = [r for r in runs if r.status == "unstable"]
    done = [r for r in runs if r.status == "done"]
    if unstable:
        return "unstable", done, unstable, total
    if not runs:
        return "pending", done, unstable, total
    if len(done) < total:
        return "partial", done, unstable, total
    return "done", done, unstable, total


STYLE = {"done": ("tab:green", "tab:green"), "partial": ("tab:green", "white"),
         "unstable": ("tab:red", "tab:red"), "pending": ("0.6", "white")}


def hold_marker(method, markers):
    m = normal(dict(JOB_DEFAULTS, **method))
    if m.get("intruder_hold") != "spring":
        label = "joint"
    else:
        label = f"spring k={short_number(m.get('radial_stiffness', 1e7))}"
    if label not in markers:
        shapes = ["o", "s", "D", "^", "v", "P", "X", "<", ">"]
        markers[label] = shapes[len(markers) % len(shapes)]
    return label, markers[label]


def stability_figure(settings, outdir, written):
    fig, (ax, ax_key, ax_k) = plt.subplots(1, 3, figsize=(18.0, 7.0),
                                           gridspec_kw=dict(width_ratios=[2.2, 1.25, 1.45]))
    ax_key.axis("off")
    markers = {"joint": "o"}
    cells = {}
    resolved = {id(s): normal(dict(JOB_DEFAULTS, **s.method)) for s in settings}
    for s in settings:
        m = resolved[id(s)]
        cells.setdefault((m["dt"], m["velocity_iterations"]), []).append(s)
    dts = sorted({c[0] for c in cells})
    vis = sorted({c[1] for c in cells})
    # Numbered along the dt axis, the reference first, so the key reads like the map.
    ordered = sorted(settings, key=lambda s: (not s.reference, resolved[id(s)]["dt"],
                                              resolved[id(s)]["velocity_iterations"], s.name))
    number_of = {id(s): i + 1 for i, s in enumerate(ordered)}
    key_lines = []
    per_row, step = 3, 15
    for (dt, vi), members in sorted(cells.items()):
        members.sort(key=lambda s: number_of[id(s)])
        rows = math.ceil(len(members) / per_row)
        reasons = set()
        for i, s in enumerate(members):
            col, row = i % per_row, i // per_row
            width = min(len(members) - row * per_row, per_row)
            dx, dy = (col - (width - 1) / 2) * step, -row * step
            transform = offset_copy(ax.transData, fig=fig, x=dx, y=dy, units="points")
            state, done, unstable, total = outcome(s)
            edge, face = STYLE[state]
            _, marker = hold_marker(s.method, markers)
            ax.plot(dt, vi, ls="none", marker=marker, ms=11, mec=edge, mfc=face, mew=1.6,
                    transform=transform, zorder=4)
            ax.annotate(str(number_of[id(s)]), (dt, vi), xytext=(dx, dy),
                        textcoords="offset points", ha="center", va="center", fontsize=6.5,
                        color="white" if face != "white" else edge, zorder=5, fontweight="bold")
            reasons |= {first_words(r.reason) for r in unstable}
            counts = f"{len(done)}/{total} done"
            if unstable:
                counts += f", {len(unstable)} unstable: " + "; ".join(
                    sorted({first_words(r.reason) for r in unstable}))
            key_lines.append((number_of[id(s)], f"{s.name}: {counts}",
                              "tab:red" if unstable else "0.1"))
        if reasons:
            # The reasons once per cell, under its markers.
            ax.annotate("\n".join(sorted(reasons)), (dt, vi), xytext=(0, -(rows - 1) * step - 9),
                        textcoords="offset points", ha="center", va="top", fontsize=6.5,
                        color="tab:red", zorder=5)
    if dts:
        ax.set_xscale("log")
        ax.set_xlim(min(dts) / 1.8, max(dts) * 1.8)
        ax.set_xticks(dts)
        ax.set_xticklabels([f"{d:g}" for d in dts], fontsize=8)
        ax.minorticks_off()
    if vis:
        ax.set_yscale("log")
        ax.set_ylim(min(vis) / 1.9, max(vis) * 1.6)
        ax.set_yticks(vis)
        ax.set_yticklabels([f"{v:g}" for v in vis])
    ax.set_xlabel(r"time step dt ($\sqrt{d/g}$)")
    ax.set_ylabel("velocity iterations")
    ax.grid(alpha=0.3, lw=0.5)
    ax.set_title("where the methods fail (each setting over all its runs, both regimes)",
                 fontsize=10)
    key_lines.sort()
    if not key_lines:
        ax_key.text(0.0, 1.0, "no settings", transform=ax_key.transAxes, fontsize=8, va="top")
    handles = [Line2D([], [], ls="none", marker=mk, ms=8, mec="0.2", mfc="0.7", label=lab)
               for lab, mk in markers.items()]
    handles += [Line2D([], [], ls="none", marker="o", ms=8, mec=e, mfc=f, mew=1.5, label=lab)
                for lab, (e, f) in (("all done", STYLE["done"]), ("done so far", STYLE["partial"]),
                                    ("unstable", STYLE["unstable"]),
                                    ("not run yet", STYLE["pending"]))]
    ax.legend(handles=handles, loc="lower right", fontsize=7.5, framealpha=0.9, ncol=2)

    # The explicit spring's limit.
    springs = [s for s in settings if resolved[id(s)].get("intruder_hold") == "spring"]
    ks = [resolved[id(s)]["radial_stiffness"] for s in springs]
    ratios = [math.sqrt(k / INTRUDER_MASS) * resolved[id(s)]["dt"] for s, k in zip(springs, ks)]
    spring_labels = []
    for s, k, ratio in zip(springs, ks, ratios):
        state, done, unstable, total = outcome(s)
        edge, face = STYLE[state]
        _, marker = hold_marker(s.method, markers)
        ax_k.plot(k, ratio, ls="none", marker=marker, ms=10, mec=edge, mfc=face, mew=1.6,
                  zorder=4)
        counts = f"{len(done)}/{total} done" + (f", {len(unstable)} unstable" if unstable else "")
        spring_labels.append((k, ratio, f"{number_of[id(s)]}: dt {resolved[id(s)]['dt']:g}, "
                              f"k={short_number(k)}; {counts}", edge))
    ax_k.axhline(EXPLICIT_SPRING_LIMIT, color="tab:red", ls="--", lw=1.2)
    guide_dts = sorted({resolved[id(s)]["dt"] for s in springs}) or [JOB_DEFAULTS["dt"]]
    lo, hi = (min(ks) / 10, max(ks) * 30) if ks else (1e6, 1e11)
    ax_k.set_xlim(lo, hi)
    ax_k.set_xscale("log")
    ax_k.set_yscale("log")
    y_lo = min(ratios + [math.sqrt(lo / INTRUDER_MASS) * guide_dts[0]]) / 2
    y_hi = max(ratios + [EXPLICIT_SPRING_LIMIT]) * 4
    ax_k.set_ylim(min(y_lo, 0.5), y_hi)
    grid = np.geomspace(lo, hi, 50)
    for dt in guide_dts:
        ax_k.plot(grid, np.sqrt(grid / INTRUDER_MASS) * dt, color="0.6", lw=0.8, ls=":")
        # The line's name where it is at a quarter of the limit, inside the axes.
        k_at = min(max(INTRUDER_MASS * (EXPLICIT_SPRING_LIMIT / 4 / dt) ** 2, lo * 1.5), hi / 3)
        ax_k.annotate(f"dt {dt:g}", (k_at, math.sqrt(k_at / INTRUDER_MASS) * dt), fontsize=7,
                      color="0.45", xytext=(4, -8), textcoords="offset points")
    ax_k.axhspan(EXPLICIT_SPRING_LIMIT, y_hi, color="tab:red", alpha=0.07, lw=0)
    if not ks:
        ax_k.text(0.5, 0.5, "no spring-held settings", transform=ax_k.transAxes, ha="center",
                  color="0.4")
    ax_k.text(0.03, 0.97, r"explicit spring stable while $\sqrt{k/M}\,dt < 2$" + "\n"
              + f"(M = {INTRUDER_MASS:g} m); dotted: one dt", transform=ax_k.transAxes,
              fontsize=8, va="top")
    ax_k.set_xlabel(r"radial stiffness $k$ ($mg/d$)")
    ax_k.set_ylabel(r"$\sqrt{k/M}\,dt$")
    ax_k.grid(alpha=0.3, lw=0.5, which="both")
    ax_k.set_title("explicit radial spring against its limit", fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    place_labels(fig, ax_k, spring_labels)
    # The key, entry under entry, each as tall as it draws.
    renderer = fig.canvas.get_renderer()
    frame = ax_key.get_window_extent(renderer)
    y, fontsize = 1.0, (6.8 if len(key_lines) <= 32 else 5.8)
    for n, t, colour in key_lines:
        entry = ax_key.text(0.0, y, f"{n:2d}  " + wrap(t, 62).replace("\n", "\n    "),
                            transform=ax_key.transAxes, fontsize=fontsize, va="top",
                            family="monospace", color=colour)
        y -= entry.get_window_extent(renderer).height / frame.height + 0.006
    save(fig, outdir, "stability_map.png", written)


# --- Command line --------------------------------------------------------------------------

def missing_report(regimes, settings, has_plan, runs):
    lines = []
    if not has_plan:
        lines.append("no sweep found (archive /campaign sweep_json or sweep.json in the runs "
                     "folder): totals are the runs present")
    for regime in regimes:
        missing = [(row.setting.name, row.total - len(row.runs)) for row in regime.rows
                   if row.total > len(row.runs)]
        if missing:
            count = sum(n for _, n in missing)
            lines.append(f"{regime.label}: {count} run(s) not finished — "
                         + ", ".join(f"{name} ({n})" for name, n in missing))
        single = [row.setting.name for row in regime.rows if len(row.done) == 1]
        if single:
            lines.append(f"{regime.label}: one done run only (no seed average): "
                         + ", ".join(single))
        if regime.problem:
            lines.append(f"{regime.label}: {regime.problem}")
    for mu_d in REGIME_NAMES:
        if not any(abs(r.mu_d - mu_d) < 1e-9 for r in regimes):
            lines.append(f"{regime_label(mu_d)}: no runs and none planned")
    others = {(round(r.phi, 6), round(r.mu_s, 6)) for r in runs}
    if len(others) > 1:
        lines.append(f"the runs span {len(others)} (phi, mu_s_pb) points; a regime is mu_d_pb only")
    return lines


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="method_chart",
        description="Accuracy against cost of the simulation method, from a method campaign "
                    "archive or a folder of its run files. Writes method_chart.png, "
                    "method_table.md and stability_map.png; prints each path written.")
    parser.add_argument("input", help="campaign archive (.h5) or folder of run files (.h5.runs)")
    parser.add_argument("-o", "--outdir", default=".", help="output folder (default: .)")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not os.path.exists(args.input):
        print(f"method_chart: error: {args.input} does not exist", file=sys.stderr)
        return 2
    if not os.path.isdir(args.input):
        try:
            h5py.File(args.input, "r").close()
        except (OSError, ValueError) as error:
            print(f"method_chart: error: cannot open {args.input}: {error}", file=sys.stderr)
            return 2
    runs, sweep = read_input(args.input)
    os.makedirs(args.outdir, exist_ok=True)
    settings, has_plan = make_settings(runs, sweep)
    reference = pick_reference(settings)
    name_settings(settings, reference)
    if reference is None:
        note("no reference setting (dt 0.001, vi 100, pi 100, joint, no sleeping, restitution "
             "threshold 0): costs only, no accuracy")
    regimes = build_regimes(settings, reference)
    missing = missing_report(regimes, settings, has_plan, runs)
    for line in missing:
        note(line)
    verdict = verdict_of(regimes, settings, reference)
    note(verdict.replace("**", ""))
    written = []
    chart_figure(regimes, args.outdir, written)
    table = os.path.join(args.outdir, "method_table.md")
    write_table(regimes, verdict, missing, table)
    written.append(table)
    print(table, flush=True)
    stability_figure(settings, args.outdir, written)
    return 0


if __name__ == "__main__":
    sys.exit(main())
