#!/usr/bin/env python3
"""Figures of a stickslip archive (Carlevaro et al., PRE 101, 012909 (2020), Figs. 3-10).

Reads only the HDF5 file, through the layout documented in README.md ("Archive layout"), the same
way a user's own script would. A single-run file and a campaign archive are read alike; every
figure is drawn from what the file holds and skipped, with a one-line note, when the file lacks
what it needs. Only runs with status "done" are drawn.

    figures FILE.h5 -o OUTDIR [--lab-units] [--run JOB_ID]

Figures (file names in OUTDIR):
  timeseries_<job_id>.png  intruder angular velocity and spring force against the drive angle,
                           detected sticks as thick black overlays (Fig. 3)
  pdf_velocity_phi.png     velocity PDFs coloured by phi, one panel per base (Fig. 4)
  pdf_force_phi.png        force PDFs coloured by phi (Fig. 5)
  summary_phi.png          mean force, creep velocity, waiting time against phi (Fig. 6)
  pdf_mu_d.png             force and velocity PDFs coloured by mu_d_pb (Fig. 7)
  summary_mu_d.png         the three statistics against mu_d_pb (Fig. 8)
  summary_mu_s.png         the three statistics against mu_s_pb (Fig. 9)
  pdf_mu_s.png             force and velocity PDFs coloured by mu_s_pb (Fig. 10)

A parameter point is (phi, mu_d_pb, mu_s_pb); its seeds are pooled. A curve against one
parameter is drawn for each group of points sharing the other two that holds at least two
distinct values of the swept one.
"""

import argparse
import math
import os
import sys
from dataclasses import dataclass, field

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
import h5py  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # archive_common beside this file
from archive_common import Pdf, number, pooled_pdf, save, text  # noqa: E402

FORMAT_VERSION = 1

# --- The simulation's fixed numbers (core/units.h) -----------------------------------------
DRIVE_OMEGA = 0.00432          # rad per sqrt(d/g), drive angular velocity of the spring's far end
SPRING_K = 3591.98             # m g d / rad, torsion spring
MIN_STICKS = 20                # the paper shows creep velocity and waiting time only above this

# --- Lab units (Kozlowski et al., PRE 100, 032905 (2019)) ----------------------------------
# Length: d = small-grain diameter = 1.28 cm.  Gravity g = 9.81 m/s^2.
# Time:   t0 = sqrt(d/g) = sqrt(0.0128 m / 9.81 m s^-2) = 0.03612 s, so an angular velocity in
#         rad per t0 becomes rad/s on multiplying by 1/t0 (drive: 0.00432 / t0 = 0.1196 rad/s,
#         the experiment's 0.119 rad/s).
# Force:  the unit m g needs the small-grain mass, which the simulation fixes through the spring:
#         the simulated spring K = 3591.98 (m g) d / rad stands for the experiment's
#         kappa = 0.431 N m / rad, so K * (m g) * d = kappa, i.e.
#         m g = kappa / (K d) = 0.431 / (3591.98 * 0.0128) N = 9.374e-3 N   (m = 0.956 g),
#         and force_N = F[m g] * 0.431 / (3591.98 * 0.0128).
LAB_D_M = 0.0128               # m
LAB_G = 9.81                   # m / s^2
LAB_KAPPA = 0.431              # N m / rad
LAB_T0_S = math.sqrt(LAB_D_M / LAB_G)            # s per sqrt(d/g)
LAB_MG_N = LAB_KAPPA / (SPRING_K * LAB_D_M)      # N per m g
LAB_D_CM = 100.0 * LAB_D_M                       # cm per d

TIMESERIES_CAP = 6             # time-series figures drawn without --run

FRICTIONAL_COLOURS = ["#1b7837", "#5aae61", "#00441b", "#a6dba0"]      # greens (paper: green)
FRICTIONLESS_COLOURS = ["#2166ac", "#4393c3", "#053061", "#92c5de"]    # blues (paper: blue)
MARKERS = ["o", "^", "s", "D", "v", "P", "X", "<", ">"]


def note(message):
    """One line on stderr saying what was skipped and why; stdout carries only written paths."""
    print(f"figures: note: {message}", file=sys.stderr)


# --- Units ---------------------------------------------------------------------------------

class Units:
    """Converts simulation values to what the axes show, and names the units.

    Simulation units: length d, mass m, g = 1, time sqrt(d/g). With --lab-units the axes show
    the experiment's units (cm, s, N, rad/s) through the calibration above.
    """

    def __init__(self, lab):
        self.lab = lab
        self.time = LAB_T0_S if lab else 1.0          # per sqrt(d/g)
        self.angvel = 1.0 / LAB_T0_S if lab else 1.0  # per rad/sqrt(d/g)
        self.force = LAB_MG_N if lab else 1.0         # per m g
        self.length = LAB_D_CM if lab else 1.0        # per d
        self.time_unit = "s" if lab else r"$\sqrt{d/g}$"
        self.angvel_unit = "rad/s" if lab else r"rad/$\sqrt{d/g}$"
        self.force_unit = "N" if lab else r"$mg$"
        self.length_unit = "cm" if lab else r"$d$"

    # Dataset `unit` attribute -> (factor, label). Every dataset carries its unit (README).
    def for_unit(self, unit):
        table = {
            "sqrt(d/g)": (self.time, self.time_unit),
            "rad/sqrt(d/g)": (self.angvel, self.angvel_unit),
            "m g": (self.force, self.force_unit),
            "d": (self.length, self.length_unit),
            "rad": (1.0, "rad"),
        }
        if unit in table:
            return table[unit]
        if self.lab:
            note(f"unknown unit {unit!r}: values left in simulation units")
        return 1.0, unit

    def angvel_label(self, what):
        return f"{what} ({self.angvel_unit})"

    def force_label(self, what="spring force $F$"):
        return f"{what} ({self.force_unit})"

    def time_label(self, what):
        return f"{what} ({self.time_unit})"

    def velocity_pdf_label(self):
        return "PDF (s/rad)" if self.lab else r"PDF ($\sqrt{d/g}$/rad)"

    def force_pdf_label(self):
        return f"PDF (1/{self.force_unit})"


# --- Reading the archive -------------------------------------------------------------------

@dataclass
class Run:
    job_id: str
    phi: float
    mu_d: float
    mu_s: float
    seed: int
    stats: dict = field(default_factory=dict)   # analysis attrs; empty without an analysis group
    sticks: np.ndarray = None                   # [n, 2] start, end time
    velocity_pdf: Pdf = None
    force_pdf: Pdf = None


def read_pdf(group, name, job_id):
    if name not in group or f"{name}_edges" not in group:
        return None
    density = np.asarray(group[name][()], dtype=float).reshape(-1)
    edges = np.asarray(group[f"{name}_edges"][()], dtype=float).reshape(-1)
    if edges.size != density.size + 1 or density.size == 0:
        note(f"run {job_id}: {name} has {density.size} bins but {edges.size} edges; not used")
        return None
    return Pdf(edges, density)


STAT_NAMES = ("n_sticks", "mean_force", "force_se", "force_p10", "force_p90", "creep_velocity",
              "waiting_time", "stuck_fraction", "few_sticks", "min_sticks_for_statistics",
              "skip_revolutions")


def read_runs(h5):
    """The runs with status "done", sorted by parameters and seed; notes for the others."""
    if "runs" not in h5 or not isinstance(h5["runs"], h5py.Group):
        note("the file has no /runs group: nothing to draw")
        return []
    runs, skipped = [], {}
    for job_id, group in h5["runs"].items():
        if not isinstance(group, h5py.Group):
            continue
        status = text(group.attrs.get("status", "unknown"))
        if status != "done":
            skipped.setdefault(status, []).append(job_id)
            continue
        attrs = group.attrs
        run = Run(job_id, number(attrs, "phi"), number(attrs, "mu_d_pb"), number(attrs, "mu_s_pb"),
                  int(number(attrs, "seed", 0)))
        if "analysis" in group:
            analysis = group["analysis"]
            run.stats = {name: number(analysis.attrs, name) for name in STAT_NAMES}
            if "sticks" in analysis:
                run.sticks = np.asarray(analysis["sticks"][()], dtype=float).reshape(-1, 2)
            run.velocity_pdf = read_pdf(analysis, "velocity_pdf", job_id)
            run.force_pdf = read_pdf(analysis, "force_pdf", job_id)
        else:
            note(f"run {job_id} is done but has no analysis group: left out of PDFs and summaries")
        runs.append(run)
    for status, ids in sorted(skipped.items()):
        shown = ", ".join(ids[:3]) + (", ..." if len(ids) > 3 else "")
        note(f"{len(ids)} run(s) with status {status!r} not drawn ({shown})")
    runs.sort(key=lambda r: (r.phi, r.mu_d, r.mu_s, r.seed, r.job_id))
    return runs


def read_series(group, names):
    """Series datasets with their unit attributes; None for a missing one."""
    series = group.get("series")
    out = {}
    for name in names:
        if series is None or name not in series:
            out[name] = None
            continue
        dataset = series[name]
        out[name] = (np.asarray(dataset[()], dtype=float).reshape(-1),
                     text(dataset.attrs.get("unit", "")))
    return out


# --- Parameter points: seeds pooled --------------------------------------------------------

def key_of(value):
    return round(value, 9)


def mean_and_se(values):
    values = np.asarray([v for v in values if np.isfinite(v)], dtype=float)
    if values.size == 0:
        return math.nan, math.nan, 0
    if values.size == 1:
        return float(values[0]), math.nan, 1
    return float(values.mean()), float(values.std(ddof=1) / math.sqrt(values.size)), values.size


@dataclass
class Point:
    phi: float
    mu_d: float
    mu_s: float
    runs: list
    n_sticks: int = 0              # total over the seeds
    min_sticks: int = MIN_STICKS   # the analysis setting min_sticks_for_statistics, if stored
    mean_force: float = math.nan
    force_err: float = math.nan
    force_p10: float = math.nan
    force_p90: float = math.nan
    creep: float = math.nan
    creep_err: float = math.nan
    waiting: float = math.nan
    waiting_err: float = math.nan
    velocity_pdf: Pdf = None
    force_pdf: Pdf = None

    def value(self, parameter):
        return {"phi": self.phi, "mu_d": self.mu_d, "mu_s": self.mu_s}[parameter]

    @property
    def few_sticks(self):
        # Counted over all seeds: creep velocity and waiting time are means over stick events,
        # so what matters is how many events the pooled value rests on (the paper's Fig. 8 notes
        # "computed from only 11 events"). With one seed this is the run's own few_sticks.
        return self.n_sticks < self.min_sticks


def make_points(runs):
    """One Point per (phi, mu_d_pb, mu_s_pb), pooling the seeds of runs that have an analysis."""
    by_key = {}
    for run in runs:
        if run.stats:
            by_key.setdefault((key_of(run.phi), key_of(run.mu_d), key_of(run.mu_s)), []).append(run)
    points = []
    for (phi, mu_d, mu_s), members in sorted(by_key.items()):
        point = Point(phi, mu_d, mu_s, members)
        stat = lambda name: [r.stats.get(name, math.nan) for r in members]  # noqa: E731
        point.n_sticks = int(sum(n for n in stat("n_sticks") if np.isfinite(n)))
        thresholds = [n for n in stat("min_sticks_for_statistics") if np.isfinite(n)]
        point.min_sticks = int(max(thresholds)) if thresholds else MIN_STICKS
        point.mean_force, se, n = mean_and_se(stat("mean_force"))
        # Standard error across seeds; with one seed, that run's own standard error.
        point.force_err = se if n >= 2 else mean_and_se(stat("force_se"))[0]
        point.force_p10 = mean_and_se(stat("force_p10"))[0]
        point.force_p90 = mean_and_se(stat("force_p90"))[0]
        point.creep, point.creep_err, _ = mean_and_se(stat("creep_velocity"))
        point.waiting, point.waiting_err, _ = mean_and_se(stat("waiting_time"))
        point.velocity_pdf = pooled_pdf([r.velocity_pdf for r in members])
        point.force_pdf = pooled_pdf([r.force_pdf for r in members])
        points.append(point)
    return points


PARAMETERS = ("phi", "mu_d", "mu_s")
SYMBOL = {"phi": r"$\phi$", "mu_d": r"$\mu_{\rm d}^{\rm pb}$", "mu_s": r"$\mu_{\rm s}^{\rm pb}$"}


def fmt(value):
    return f"{value:.4g}"


def sweeps(points, swept):
    """Groups of points sharing the other two parameters, each with >= 2 values of `swept`."""
    others = [p for p in PARAMETERS if p != swept]
    groups = {}
    for point in points:
        groups.setdefault(tuple(point.value(p) for p in others), []).append(point)
    out = []
    for fixed, members in sorted(groups.items()):
        members.sort(key=lambda pt: pt.value(swept))
        if len({pt.value(swept) for pt in members}) >= 2:
            out.append((dict(zip(others, fixed)), members))
    return out


def drawn_sweeps(points, swept, figure, cap):
    """The sweeps a figure draws. Where some group holds three or more values of `swept`, the
    two-value groups are left out: they are the ends of another sweep (a phi sweep run on a
    frictional and a frictionless base gives a two-value mu_d "sweep" at every phi) and would
    bury the real sweep under a dozen two-point curves. At most `cap` groups, richest first."""
    groups = sweeps(points, swept)
    size = lambda g: len({pt.value(swept) for pt in g[1]})  # noqa: E731
    if any(size(g) >= 3 for g in groups):
        pairs = [g for g in groups if size(g) == 2]
        if pairs:
            note(f"{figure}: {len(pairs)} group(s) with only two values of {swept} left out "
                 f"(e.g. {group_label_plain(pairs[0][0])})")
        groups = [g for g in groups if size(g) >= 3]
    if len(groups) > cap:
        ranked = sorted(groups, key=lambda g: -size(g))
        keep = {id(g) for g in ranked[:cap]}
        note(f"{figure}: {len(groups) - cap} of {len(groups)} groups left out (at most {cap})")
        groups = [g for g in groups if id(g) in keep]
    return groups


def group_label(fixed):
    return ", ".join(f"{SYMBOL[p]} = {fmt(v)}" for p, v in fixed.items())


def group_label_plain(fixed):
    return ", ".join(f"{p if p == 'phi' else p + '_pb'} = {fmt(v)}" for p, v in fixed.items())


def base_name(mu_d):
    return "frictional base" if mu_d > 0 else "frictionless base"


# --- Figures -------------------------------------------------------------------------------

def stick_overlay(x, y, time, sticks):
    """The samples inside each stick, NaN-separated, so one plot call draws them all."""
    if sticks is None or len(sticks) == 0:
        return None, None
    xs, ys = [], []
    for start, end in sticks:
        # A stick runs from its first to its last stuck sample, both included.
        lo = np.searchsorted(time, start, side="left")
        hi = min(max(np.searchsorted(time, end, side="right"), lo + 1), time.size)
        xs.extend([x[lo:hi], [np.nan]])
        ys.extend([y[lo:hi], [np.nan]])
    return np.concatenate(xs), np.concatenate(ys)


def timeseries_figure(h5, run, units, outdir, written):
    data = read_series(h5["runs"][run.job_id],
                       ["time", "theta_drive", "omega_intruder", "spring_force"])
    missing = [name for name in ("omega_intruder", "spring_force") if data[name] is None]
    if missing or (data["theta_drive"] is None and data["time"] is None):
        note(f"run {run.job_id}: series lacks {', '.join(missing) or 'theta_drive and time'}; "
             f"no time series")
        return
    time = data["time"][0] if data["time"] is not None else None
    theta = data["theta_drive"][0] if data["theta_drive"] is not None else DRIVE_OMEGA * time
    if time is None:
        time = theta / DRIVE_OMEGA
    if theta.size == 0:
        note(f"run {run.job_id}: empty series; no time series")
        return
    vel_factor, vel_unit = units.for_unit(data["omega_intruder"][1])
    force_factor, force_unit = units.for_unit(data["spring_force"][1])
    omega = data["omega_intruder"][0] * vel_factor
    force = data["spring_force"][0] * force_factor

    fig, (ax_v, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(11, 6.2))
    ax_v.plot(theta, omega, lw=0.6, color="tab:blue", label="intruder")
    stick_x, stick_y = stick_overlay(theta, omega, time, run.sticks)
    n_sticks = 0 if run.sticks is None else len(run.sticks)
    if stick_x is not None:
        ax_v.plot(stick_x, stick_y, lw=3.0, color="black", solid_capstyle="butt",
                  label=f"detected sticks ({n_sticks})")
    ax_v.axhline(DRIVE_OMEGA * units.angvel, color="0.3", ls=":", lw=1.0, label=r"drive $\omega$")
    ax_f.plot(theta, force, lw=0.8, color="tab:red")
    # The first revolution is transient: the paper's statistics leave it out (the analysis
    # setting skip_revolutions says how many this run's statistics left out).
    skip = run.stats.get("skip_revolutions", math.nan)
    skip = 1.0 if not np.isfinite(skip) else skip
    transient = ("first revolution" if skip == 1 else f"first {fmt(skip)} revolutions")
    for ax in (ax_v, ax_f):
        if skip > 0 and theta[0] < 2 * math.pi * skip:
            ax.axvspan(theta[0], min(2 * math.pi * skip, theta[-1]), color="0.9", zorder=0, lw=0,
                       label=f"{transient} (transient)")
        ax.margins(x=0)
        ax.grid(alpha=0.3, lw=0.5)
    ax_v.set_ylabel(f"angular velocity ({vel_unit})")
    ax_f.set_ylabel(f"spring force ({force_unit})")
    ax_f.set_xlabel(r"drive angle $\theta = \omega t$ (rad)")
    fig.legend(*ax_v.get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=9,
               frameon=False)
    fig.suptitle(f"run {run.job_id}: {SYMBOL['phi']} = {fmt(run.phi)}, {SYMBOL['mu_d']} = "
                 f"{fmt(run.mu_d)}, {SYMBOL['mu_s']} = {fmt(run.mu_s)}, seed {run.seed} "
                 f"({base_name(run.mu_d)})", fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    save(fig, outdir, f"timeseries_{run.job_id}.png", written)


def choose_timeseries_runs(runs, wanted):
    if wanted:
        return [r for r in runs if r.job_id in wanted]
    if len(runs) <= TIMESERIES_CAP:
        return runs
    # One run per parameter point (lowest seed), spread evenly from the first to the last.
    first_of_point = {}
    for run in runs:
        first_of_point.setdefault((key_of(run.phi), key_of(run.mu_d), key_of(run.mu_s)), run)
    candidates = list(first_of_point.values())
    if len(candidates) > TIMESERIES_CAP:
        picks = np.unique(np.linspace(0, len(candidates) - 1, TIMESERIES_CAP).round().astype(int))
        candidates = [candidates[i] for i in picks]
    return candidates[:TIMESERIES_CAP]


def colour_scale(values):
    values = sorted(set(values))
    lo, hi = values[0], values[-1]
    if hi == lo:
        lo, hi = lo - 0.5, hi + 0.5
    norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi)
    return norm, matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis")


def pdf_values(pdf, kind, units):
    if kind == "velocity":
        factor = units.angvel
    else:
        factor = units.force
    # A density per unit of x scales with 1/factor when x is scaled by factor.
    return pdf.centres * factor, pdf.density / factor


def draw_pdfs(ax, points, swept, kind, units, mappable):
    lo, hi, positive = math.inf, -math.inf, False
    for point in points:
        pdf = point.velocity_pdf if kind == "velocity" else point.force_pdf
        if pdf is None:
            continue
        x, y = pdf_values(pdf, kind, units)
        ax.plot(x, y, lw=1.4, drawstyle="steps-mid", color=mappable.to_rgba(point.value(swept)))
        nonzero = np.flatnonzero(y > 0)
        if nonzero.size:
            positive = True
            lo, hi = min(lo, x[nonzero[0]]), max(hi, x[nonzero[-1]])
    if kind == "velocity":
        drive = DRIVE_OMEGA * units.angvel
        ax.axvline(drive, color="0.2", ls=":", lw=1.2)
        ax.set_xlabel(units.angvel_label("intruder angular velocity"))
        ax.set_ylabel(units.velocity_pdf_label())
        if positive:
            # Log scale: the stick peak at zero and the flow peak at the drive differ by decades.
            ax.set_yscale("log")
            lo, hi = min(lo, drive), max(hi, drive)
            pad = 0.04 * (hi - lo)
            ax.set_xlim(lo - pad, hi + pad)
    else:
        ax.set_xlabel(units.force_label())
        ax.set_ylabel(units.force_pdf_label())
        ax.set_ylim(bottom=0)
        ax.set_xlim(0, 1.04 * hi if positive and hi > 0 else None)
    ax.grid(alpha=0.3, lw=0.5)


def add_drive_legend(ax):
    ax.legend(handles=[Line2D([], [], color="0.2", ls=":", lw=1.2, label="drive velocity")],
              loc="upper right", fontsize=9)


def finish_with_colourbar(fig, axes, mappable, label, title):
    """Suptitle on top, one colour bar for all panels on the right (constrained layout)."""
    fig.suptitle(title, fontsize=11)
    bar = fig.colorbar(mappable, ax=[ax for ax in axes.flat if ax.get_visible()],
                       fraction=0.04, pad=0.02, aspect=30)
    bar.set_label(label, rotation=0, labelpad=14, fontsize=12)


def with_pdf(points, kind):
    return [p for p in points
            if (p.velocity_pdf if kind == "velocity" else p.force_pdf) is not None]


def pdf_phi_figure(points, kind, units, outdir, written):
    name = f"pdf_{kind}_phi.png"
    groups = drawn_sweeps(with_pdf(points, kind), "phi", name, cap=4)
    if not groups:
        note(f"{name} not drawn: no (mu_d_pb, mu_s_pb) with PDFs at two or more phi")
        return
    # Frictional base first (the paper's panels a-b), then frictionless (d-e).
    groups.sort(key=lambda g: (g[0]["mu_d"] == 0, -g[0]["mu_d"], -g[0]["mu_s"]))
    ncols = min(2, len(groups))
    nrows = math.ceil(len(groups) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.6 * ncols + 1.2, 4.3 * nrows + 0.4),
                             squeeze=False, constrained_layout=True)
    _, mappable = colour_scale([p.phi for _, members in groups for p in members])
    for ax, (fixed, members) in zip(axes.flat, groups):
        draw_pdfs(ax, members, "phi", kind, units, mappable)
        ax.set_title(f"{base_name(fixed['mu_d'])}: {group_label(fixed)}", fontsize=10)
        if kind == "velocity":
            add_drive_legend(ax)
    for ax in list(axes.flat)[len(groups):]:
        ax.set_visible(False)
    what = "velocity" if kind == "velocity" else "spring force"
    finish_with_colourbar(fig, axes, mappable, SYMBOL["phi"],
                          f"intruder {what} PDF against packing fraction {SYMBOL['phi']}")
    save(fig, outdir, name, written)


def pdf_friction_figure(points, swept, units, outdir, written):
    name = f"pdf_{swept}.png"
    usable = [p for p in points if p.velocity_pdf is not None or p.force_pdf is not None]
    groups = drawn_sweeps(usable, swept, name, cap=4)
    if not groups:
        others = " and ".join(f"{p}_pb" if p != "phi" else p for p in PARAMETERS if p != swept)
        note(f"{name} not drawn: no fixed {others} with PDFs at two or more {swept}_pb")
        return
    fig, axes = plt.subplots(len(groups), 2, figsize=(12.2, 4.0 * len(groups) + 0.4),
                             squeeze=False, constrained_layout=True)
    _, mappable = colour_scale([p.value(swept) for _, members in groups for p in members])
    for row, (fixed, members) in zip(axes, groups):
        draw_pdfs(row[0], members, swept, "force", units, mappable)
        draw_pdfs(row[1], members, swept, "velocity", units, mappable)
        add_drive_legend(row[1])
        for ax, what in zip(row, ("spring force", "velocity")):
            ax.set_title(f"{what} PDF: {group_label(fixed)}", fontsize=10)
    kind = "dynamic" if swept == "mu_d" else "static"
    finish_with_colourbar(fig, axes, mappable, SYMBOL[swept],
                          f"PDFs against basal {kind} friction {SYMBOL[swept]}")
    save(fig, outdir, name, written)


def group_styles(groups, swept):
    styles, frictional, frictionless, other = [], 0, 0, 0
    for i, (fixed, _) in enumerate(groups):
        if swept == "phi":
            if fixed["mu_d"] > 0:
                colour = FRICTIONAL_COLOURS[frictional % len(FRICTIONAL_COLOURS)]
                frictional += 1
            else:
                colour = FRICTIONLESS_COLOURS[frictionless % len(FRICTIONLESS_COLOURS)]
                frictionless += 1
        else:
            colour = f"C{other % 10}"
            other += 1
        styles.append((colour, MARKERS[i % len(MARKERS)]))
    return styles


def autoscale_log(ax, values):
    values = np.asarray([v for v in values if np.isfinite(v)])
    if values.size >= 2 and np.all(values > 0) and values.max() / values.min() > 30:
        ax.set_yscale("log")


def plot_points(ax, x, y, err, few, colour, marker):
    x, y, err, few = map(np.asarray, (x, y, err, few))
    ok = np.isfinite(y)
    if not ok.any():
        return
    ax.plot(x[ok], y[ok], color=colour, lw=1.0, zorder=2)
    has_err = ok & np.isfinite(err)
    if has_err.any():
        ax.errorbar(x[has_err], y[has_err], yerr=err[has_err], fmt="none", ecolor=colour,
                    elinewidth=1.0, capsize=3, zorder=3)
    for mask, face in ((ok & ~few, colour), (ok & few, "white")):
        if mask.any():
            ax.plot(x[mask], y[mask], ls="none", marker=marker, ms=7, mec=colour, mfc=face,
                    mew=1.4, zorder=4)


def summary_figure(points, swept, units, outdir, written):
    name = f"summary_{swept}.png"
    groups = drawn_sweeps(points, swept, name, cap=8)
    if not groups:
        others = ", ".join(p if p == "phi" else f"{p}_pb" for p in PARAMETERS if p != swept)
        swept_name = swept if swept == "phi" else f"{swept}_pb"
        note(f"{name} not drawn: no fixed ({others}) with runs at two or more {swept_name}")
        return
    if swept == "phi":
        groups.sort(key=lambda g: (g[0]["mu_d"] == 0, -g[0]["mu_d"], -g[0]["mu_s"]))
    fig, (ax_f, ax_c, ax_w) = plt.subplots(1, 3, figsize=(15.5, 4.8), sharex=True)
    handles, few_thresholds, creep_all, wait_all = [], set(), [], []
    for (fixed, members), (colour, marker) in zip(groups, group_styles(groups, swept)):
        x = [p.value(swept) for p in members]
        few = [p.few_sticks for p in members]
        few_thresholds |= {p.min_sticks for p in members if p.few_sticks}
        mean = np.array([p.mean_force for p in members]) * units.force
        p10 = np.array([p.force_p10 for p in members]) * units.force
        p90 = np.array([p.force_p90 for p in members]) * units.force
        band = np.isfinite(p10) & np.isfinite(p90)
        if band.any():
            ax_f.fill_between(np.asarray(x)[band], p10[band], p90[band], color=colour, alpha=0.15,
                              lw=0, zorder=1)
        plot_points(ax_f, x, mean, np.array([p.force_err for p in members]) * units.force, few,
                    colour, marker)
        creep = np.array([p.creep for p in members]) * units.angvel
        wait = np.array([p.waiting for p in members]) * units.time
        plot_points(ax_c, x, creep, np.array([p.creep_err for p in members]) * units.angvel, few,
                    colour, marker)
        plot_points(ax_w, x, wait, np.array([p.waiting_err for p in members]) * units.time, few,
                    colour, marker)
        creep_all.extend(creep)
        wait_all.extend(wait)
        label = group_label(fixed)
        if swept == "phi":
            label = f"{base_name(fixed['mu_d'])} ({label})"
        handles.append(Line2D([], [], color=colour, marker=marker, mfc=colour, mec=colour,
                              label=label))
    handles.append(matplotlib.patches.Patch(color="0.5", alpha=0.3, label="force 10%-90% range"))
    if few_thresholds:
        few = (f"fewer than {few_thresholds.pop()} sticks" if len(few_thresholds) == 1
               else "too few sticks")
        handles.append(Line2D([], [], ls="none", marker="o", mfc="white", mec="0.3", mew=1.4,
                              label=f"open: {few}"))
    autoscale_log(ax_c, creep_all)
    autoscale_log(ax_w, wait_all)
    ax_f.set_ylabel(units.force_label("mean spring force"))
    ax_c.set_ylabel(units.angvel_label("creep velocity"))
    ax_w.set_ylabel(units.time_label("waiting time"))
    for ax, letter in zip((ax_f, ax_c, ax_w), "abc"):
        ax.set_xlabel(SYMBOL[swept])
        ax.grid(alpha=0.3, lw=0.5)
        if ax.get_yscale() == "linear":
            ax.ticklabel_format(axis="y", useOffset=False)
        ax.set_title(f"({letter})", loc="left", fontsize=11, fontweight="bold")
        if not ax.has_data():
            ax.text(0.5, 0.5, "no sticks detected", transform=ax.transAxes, ha="center",
                    color="0.4")
    ax_f.set_ylim(bottom=0)
    ncol = min(len(handles), 3)
    legend_rows = math.ceil(len(handles) / ncol)
    fig.legend(handles=handles, loc="upper center", ncol=ncol, fontsize=9, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.065 * legend_rows))
    save(fig, outdir, name, written)


# --- Command line --------------------------------------------------------------------------

def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="figures",
        description="Draw the paper's figures (Carlevaro et al. 2020, Figs. 3-10) from a stickslip "
                    "HDF5 file: a single-run file or a campaign archive. Prints each PNG written.")
    parser.add_argument("file", help="stickslip HDF5 file (run file or campaign archive)")
    parser.add_argument("-o", "--outdir", default=".", help="folder for the PNGs (default: .)")
    parser.add_argument("--lab-units", action="store_true",
                        help="label axes in the experiment's units (d = 1.28 cm, g = 9.81 m/s^2: "
                             "s, rad/s, N) instead of simulation units (d, m, g = 1)")
    parser.add_argument("--run", action="append", metavar="JOB_ID", default=[],
                        help="draw the time series of this run only (repeatable); without it, "
                             f"at most {TIMESERIES_CAP} runs get one")
    return parser.parse_args(argv)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        h5 = h5py.File(args.file, "r")
    except (OSError, ValueError) as error:
        print(f"figures: error: cannot open {args.file}: {error}", file=sys.stderr)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    units = Units(args.lab_units)
    written = []
    with h5:
        if text(h5.attrs.get("software", "stickslip")) != "stickslip":
            note(f"{args.file} does not say software=stickslip; reading it anyway")
        version = number(h5.attrs, "format_version", FORMAT_VERSION)
        if version > FORMAT_VERSION:
            note(f"archive format_version {version:g} is newer than {FORMAT_VERSION}; "
                 f"reading it as version {FORMAT_VERSION}")
        runs = read_runs(h5)
        all_ids = set(h5["runs"].keys()) if "runs" in h5 else set()
        unknown = [job for job in args.run if job not in all_ids]
        if unknown:
            print(f"figures: error: no run {', '.join(unknown)} in {args.file}", file=sys.stderr)
            return 2
        for job in args.run:
            if job not in {r.job_id for r in runs}:
                note(f"run {job} is not done: no time series")

        chosen = choose_timeseries_runs(runs, set(args.run))
        if not args.run and len(chosen) < len(runs):
            note(f"time series for {len(chosen)} of {len(runs)} done runs; "
                 f"use --run JOB_ID for others")
        for run in chosen:
            timeseries_figure(h5, run, units, args.outdir, written)

        points = make_points(runs)
        if not points:
            note("no done run with an analysis group: no PDF or summary figures")
        elif len(points) == 1:
            note("one parameter point only: no PDF or summary figure (each needs a sweep of "
                 "phi, mu_d_pb or mu_s_pb)")
        else:
            pdf_phi_figure(points, "velocity", units, args.outdir, written)
            pdf_phi_figure(points, "force", units, args.outdir, written)
            summary_figure(points, "phi", units, args.outdir, written)
            summary_figure(points, "mu_d", units, args.outdir, written)
            summary_figure(points, "mu_s", units, args.outdir, written)
            pdf_friction_figure(points, "mu_d", units, args.outdir, written)
            pdf_friction_figure(points, "mu_s", units, args.outdir, written)
    if not written:
        note("no figure written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
