"""Figs. 6, 8, 9: mean force, creep velocity and waiting time of points along a sweep.

Each point's values are the archive's seed aggregates (/campaign/table): the mean over its done
seeds with the standard error std/sqrt(n)."""

import math
from dataclasses import dataclass

import matplotlib
import numpy as np
from matplotlib.lines import Line2D

from ..plotting import plt, save
from . import note
from .curves import FILE_NAME, PHYSICS, SYMBOL, base_name, drawn_curves, label, varying_keys
from .pdfs import frictional_first

FRICTIONAL_COLOURS = ["#1b7837", "#5aae61", "#00441b", "#a6dba0"]      # greens (paper: green)
FRICTIONLESS_COLOURS = ["#2166ac", "#4393c3", "#053061", "#92c5de"]    # blues (paper: blue)
MARKERS = ["o", "^", "s", "D", "v", "P", "X", "<", ">"]


@dataclass
class Summary:
    """One point's values as the summary figures draw them."""
    mean_force: float
    force_err: float
    force_p10: float
    force_p90: float
    creep: float
    creep_err: float
    waiting: float
    waiting_err: float
    total_sticks: float
    min_sticks: float     # the runs' analysis setting min_sticks_for_statistics; NaN if unknown

    @property
    def few_sticks(self):
        # Counted over all seeds: creep velocity and waiting time are means over stick events,
        # so what matters is how many events the pooled value rests on (the paper's Fig. 8 notes
        # "computed from only 11 events").
        return bool(np.isfinite(self.min_sticks) and self.total_sticks < self.min_sticks)


def summary_of(point):
    t = point.table
    done = point.done_runs
    # With one seed there is no seed-to-seed error: that run's own, the block-averaged one of
    # its force and the spread over its sticks (its waits); NaN from files written before it.
    def error(table_key, run_key):
        return t[table_key] if len(done) != 1 else done[0].stats.get(run_key, math.nan)
    thresholds = [r.stats.get("min_sticks_for_statistics", math.nan) for r in done]
    thresholds = [n for n in thresholds if np.isfinite(n)]
    return Summary(t["mean_force"], error("mean_force_se", "force_se"), t["force_p10"], t["force_p90"],
                   t["creep_velocity"], error("creep_velocity_se", "creep_velocity_se"),
                   t["waiting_time"], error("waiting_time_se", "waiting_time_se"), t["total_sticks"],
                   max(thresholds) if thresholds else math.nan)


def curve_styles(found, swept):
    styles, frictional, frictionless = [], 0, 0
    for i, curve in enumerate(found):
        if swept != "phi":
            colour = f"C{i % 10}"
        elif curve.fixed["mu_d_pb"] > 0:
            colour = FRICTIONAL_COLOURS[frictional % len(FRICTIONAL_COLOURS)]
            frictional += 1
        else:
            colour = FRICTIONLESS_COLOURS[frictionless % len(FRICTIONLESS_COLOURS)]
            frictionless += 1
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
    name = f"summary_{FILE_NAME[swept]}.png"
    found = drawn_curves(points, swept, name, cap=8)
    if not found:
        others = ", ".join(k for k in PHYSICS if k != swept)
        note(f"{name} not drawn: no fixed ({others}) with runs at two or more {swept}")
        return
    if swept == "phi":
        found.sort(key=frictional_first)
    others = varying_keys(found)
    fig, (ax_f, ax_c, ax_w) = plt.subplots(1, 3, figsize=(15.5, 4.8), sharex=True)
    handles, few_thresholds, creep_all, wait_all = [], set(), [], []
    for curve, (colour, marker) in zip(found, curve_styles(found, swept)):
        x = np.array([p.value(swept) for p in curve.points])
        s = [summary_of(p) for p in curve.points]
        column = lambda name, factor: np.array([getattr(v, name) for v in s]) * factor  # noqa: E731
        few = [v.few_sticks for v in s]
        few_thresholds |= {v.min_sticks for v in s if v.few_sticks}
        p10, p90 = column("force_p10", units.force), column("force_p90", units.force)
        band = np.isfinite(p10) & np.isfinite(p90)
        if band.any():
            ax_f.fill_between(x[band], p10[band], p90[band], color=colour, alpha=0.15, lw=0,
                              zorder=1)
        plot_points(ax_f, x, column("mean_force", units.force), column("force_err", units.force),
                    few, colour, marker)
        creep, wait = column("creep", units.angvel), column("waiting", units.time)
        plot_points(ax_c, x, creep, column("creep_err", units.angvel), few, colour, marker)
        plot_points(ax_w, x, wait, column("waiting_err", units.time), few, colour, marker)
        creep_all.extend(creep)
        wait_all.extend(wait)
        text = label(curve, swept, others)
        if swept == "phi":
            text = f"{base_name(curve.fixed['mu_d_pb'])} ({text})"
        handles.append(Line2D([], [], color=colour, marker=marker, mfc=colour, mec=colour,
                              label=text))
    handles.append(matplotlib.patches.Patch(color="0.5", alpha=0.3, label="force 10%-90% range"))
    if few_thresholds:
        few = (f"fewer than {int(few_thresholds.pop())} sticks" if len(few_thresholds) == 1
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
