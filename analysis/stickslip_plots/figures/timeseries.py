"""Fig. 3: a run's intruder velocity and spring force against the drive angle, sticks overlaid."""

import math

import numpy as np

from ..plotting import plt, save
from . import note
from .curves import SYMBOL, base_name, fmt

SERIES = ("time", "theta_drive", "omega_intruder", "spring_force")
CAP = 6                     # time-series figures drawn without --run


def read_series(group):
    """{name: (values, unit)} of the series this figure needs; None if any is missing."""
    series = group.get("series")
    if series is None or any(name not in series for name in SERIES):
        return None
    return {name: (np.asarray(series[name][()], dtype=float).reshape(-1),
                   str(series[name].attrs.get("unit", ""))) for name in SERIES}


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


def choose_runs(points, wanted):
    """The runs to draw: those asked for; else all done runs if few, else the lowest seed of
    each point, spread evenly from the first point to the last."""
    done = [r for p in points for r in sorted(p.done_runs, key=lambda r: r.seed)]
    if wanted:
        return [r for r in done if r.job_id in wanted]
    if len(done) <= CAP:
        return done
    firsts = [min(p.done_runs, key=lambda r: r.seed) for p in points if p.done_runs]
    if len(firsts) > CAP:
        picks = np.unique(np.linspace(0, len(firsts) - 1, CAP).round().astype(int))
        firsts = [firsts[i] for i in picks]
    return firsts[:CAP]


def timeseries_figure(h5, run, units, outdir, written):
    data = read_series(h5["runs"][run.job_id])
    if data is None or data["time"][0].size == 0:
        note(f"run {run.job_id}: no series of {', '.join(SERIES)}; no time series")
        return
    time, theta = data["time"][0], data["theta_drive"][0]
    vel_factor, vel_unit = units.for_unit(data["omega_intruder"][1])
    force_factor, force_unit = units.for_unit(data["spring_force"][1])
    omega = data["omega_intruder"][0] * vel_factor
    force = data["spring_force"][0] * force_factor

    fig, (ax_v, ax_f) = plt.subplots(2, 1, sharex=True, figsize=(11, 6.2))
    ax_v.plot(theta, omega, lw=0.6, color="tab:blue", label="intruder")
    stick_x, stick_y = stick_overlay(theta, omega, time, run.sticks)
    if stick_x is not None:
        ax_v.plot(stick_x, stick_y, lw=3.0, color="black", solid_capstyle="butt",
                  label=f"detected sticks ({len(run.sticks)})")
    ax_v.axhline(units.drive, color="0.3", ls=":", lw=1.0, label=r"drive $\omega$")
    ax_f.plot(theta, force, lw=0.8, color="tab:red")
    # The transient the run's statistics left out (its analysis setting skip_revolutions).
    skip = run.stats.get("skip_revolutions", math.nan)
    for ax in (ax_v, ax_f):
        if np.isfinite(skip) and skip > 0 and theta[0] < 2 * math.pi * skip:
            transient = "first revolution" if skip == 1 else f"first {fmt(skip)} revolutions"
            ax.axvspan(theta[0], min(2 * math.pi * skip, theta[-1]), color="0.9", zorder=0, lw=0,
                       label=f"{transient} (transient)")
        ax.margins(x=0)
        ax.grid(alpha=0.3, lw=0.5)
    ax_v.set_ylabel(f"angular velocity ({vel_unit})")
    ax_f.set_ylabel(f"spring force ({force_unit})")
    ax_f.set_xlabel(r"drive angle $\theta = \omega t$ (rad)")
    fig.legend(*ax_v.get_legend_handles_labels(), loc="lower center", ncol=4, fontsize=9,
               frameon=False)
    job = run.job
    fig.suptitle(f"run {run.job_id}: {SYMBOL['phi']} = {fmt(job['phi'])}, {SYMBOL['mu_d_pb']} = "
                 f"{fmt(job['mu_d_pb'])}, {SYMBOL['mu_s_pb']} = {fmt(job['mu_s_pb'])}, seed "
                 f"{run.seed} ({base_name(job['mu_d_pb'])})", fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    save(fig, outdir, f"timeseries_{run.job_id}.png", written)
