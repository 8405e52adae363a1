"""Figs. 4, 5, 7, 10: the seed-pooled velocity and force PDFs of points along a sweep.

The pooled PDFs are the archive's (/campaign/table), pooled by the C++ side over all samples, each
seed weighing alike: a point whose samples partly lie beyond the range has its density there
lower by that share, which the plot states. A table pooled before that rule (in range only, a
run wholly beyond it dropped) is drawn as it is, with a note."""

import math

import matplotlib
import numpy as np
from matplotlib.lines import Line2D

from ..plotting import plt, save
from ..read.points import REWRITE_TABLE
from . import note
from .curves import FILE_NAME, PHYSICS, SYMBOL, base_name, drawn_curves, label, varying_keys

PDF_NAME = {"velocity": "velocity_pdf", "force": "force_pdf"}
SHOWN_OUTSIDE = 0.01         # a PDF with more of its samples beyond its range says so on the plot


def outside_share(point, kind):
    """The share of the point's samples beyond the PDF's range (the table's, seed-pooled by C++);
    NaN from a table pooled before it was stored."""
    return point.outside.get(PDF_NAME[kind], math.nan)


def colour_scale(values):
    values = sorted(set(values))
    lo, hi = values[0], values[-1]
    if hi == lo:
        lo, hi = lo - 0.5, hi + 0.5
    norm = matplotlib.colors.Normalize(vmin=lo, vmax=hi)
    return matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis")


def pdf_values(pdf, kind, units):
    factor = units.angvel if kind == "velocity" else units.force
    # A density per unit of x scales with 1/factor when x is scaled by factor.
    return pdf.centres * factor, pdf.density / factor


def draw_pdfs(ax, points, swept, kind, units, mappable, log_force=False):
    lo, hi, positive, beyond, old_pool = math.inf, -math.inf, False, [], []
    smallest = math.inf
    for point in points:
        pdf = point.pdfs.get(PDF_NAME[kind])
        if pdf is None:
            continue
        x, y = pdf_values(pdf, kind, units)
        ax.plot(x, y, lw=1.4, drawstyle="steps-mid", color=mappable.to_rgba(point.value(swept)))
        nonzero = np.flatnonzero(y > 0)
        if nonzero.size:
            positive = True
            lo, hi = min(lo, x[nonzero[0]]), max(hi, x[nonzero[-1]])
            smallest = min(smallest, y[nonzero].min())
        share = outside_share(point, kind)
        if not math.isfinite(share):
            old_pool.append(f"{swept} {point.value(swept):g}")
        elif share > SHOWN_OUTSIDE:
            beyond.append(f"{swept} {point.value(swept):g}: {100 * share:.0f}%")
    if old_pool:
        note(f"{kind} PDF: the archive's table pooled {', '.join(old_pool)} in range only (written "
             "before the pooled PDFs of all samples were stored); " + REWRITE_TABLE)
    if beyond:
        # The density is of all samples; these points have many beyond the range.
        # Top right, under the legend: the curves' tails run along the bottom.
        ax.text(0.98, 0.85, "samples beyond the range:\n" + "\n".join(beyond), transform=ax.transAxes,
                ha="right", va="top", fontsize=8, color="0.25")
        note(f"{kind} PDF: samples beyond its range (the analysis' {kind}_min/max), not in its "
             f"bins: {'; '.join(beyond)}")
    if kind == "velocity":
        ax.axvline(units.drive, color="0.2", ls=":", lw=1.2)
        ax.set_xlabel(units.angvel_label("intruder angular velocity"))
        ax.set_ylabel(units.velocity_pdf_label())
        if positive:
            # Log scale: the stick peak at zero and the flow peak at the drive differ by decades.
            ax.set_yscale("log")
            lo, hi = min(lo, units.drive), max(hi, units.drive)
            pad = 0.04 * (hi - lo)
            ax.set_xlim(lo - pad, hi + pad)
    else:
        ax.set_xlabel(units.force_label())
        ax.set_ylabel(units.force_pdf_label())
        if log_force and positive:
            # A frictionless base's spike at zero force is 20 times the others' peaks: on a log
            # scale all stay visible, as the paper's insets do.
            ax.set_yscale("log")
            ax.set_ylim(bottom=smallest / 2)
        else:
            ax.set_ylim(bottom=0)
        ax.set_xlim(0, 1.04 * hi if positive and hi > 0 else None)
    ax.grid(alpha=0.3, lw=0.5)


def add_drive_legend(ax):
    ax.legend(handles=[Line2D([], [], color="0.2", ls=":", lw=1.2, label="drive velocity")],
              loc="upper right", fontsize=9)


def finish_with_colourbar(fig, axes, mappable, bar_label, title):
    """Suptitle on top, one colour bar for all panels on the right (constrained layout)."""
    fig.suptitle(title, fontsize=11)
    bar = fig.colorbar(mappable, ax=[ax for ax in axes.flat if ax.get_visible()],
                       fraction=0.04, pad=0.02, aspect=30)
    bar.set_label(bar_label, rotation=0, labelpad=14, fontsize=12)


def frictional_first(curve):
    """The paper's panel order: frictional base first (a-b), then frictionless (d-e)."""
    return (curve.fixed["mu_d_pb"] == 0, -curve.fixed["mu_d_pb"], -curve.fixed["mu_s_pb"])


def pdf_phi_figure(points, kind, units, outdir, written):
    name = f"pdf_{kind}_phi.png"
    found = drawn_curves([p for p in points if PDF_NAME[kind] in p.pdfs], "phi", name, cap=4)
    if not found:
        note(f"{name} not drawn: no (mu_d_pb, mu_s_pb) with PDFs at two or more phi")
        return
    found.sort(key=frictional_first)
    others = varying_keys(found)
    ncols = min(2, len(found))
    nrows = math.ceil(len(found) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.6 * ncols + 1.2, 4.3 * nrows + 0.4),
                             squeeze=False, constrained_layout=True)
    mappable = colour_scale([p.value("phi") for c in found for p in c.points])
    for ax, curve in zip(axes.flat, found):
        draw_pdfs(ax, curve.points, "phi", kind, units, mappable)
        ax.set_title(f"{base_name(curve.fixed['mu_d_pb'])}: {label(curve, 'phi', others)}",
                     fontsize=10)
        if kind == "velocity":
            add_drive_legend(ax)
    for ax in list(axes.flat)[len(found):]:
        ax.set_visible(False)
    what = "velocity" if kind == "velocity" else "spring force"
    finish_with_colourbar(fig, axes, mappable, SYMBOL["phi"],
                          f"intruder {what} PDF against packing fraction {SYMBOL['phi']}")
    save(fig, outdir, name, written)


def pdf_friction_figure(points, swept, units, outdir, written):
    name = f"pdf_{FILE_NAME[swept]}.png"
    found = drawn_curves([p for p in points if p.pdfs], swept, name, cap=4)
    if not found:
        others = " and ".join(k for k in PHYSICS if k != swept)
        note(f"{name} not drawn: no fixed {others} with PDFs at two or more {swept}")
        return
    others = varying_keys(found)
    fig, axes = plt.subplots(len(found), 2, figsize=(12.2, 4.0 * len(found) + 0.4),
                             squeeze=False, constrained_layout=True)
    mappable = colour_scale([p.value(swept) for c in found for p in c.points])
    for row, curve in zip(axes, found):
        draw_pdfs(row[0], curve.points, swept, "force", units, mappable, log_force=True)
        draw_pdfs(row[1], curve.points, swept, "velocity", units, mappable)
        add_drive_legend(row[1])
        for ax, what in zip(row, ("spring force", "velocity")):
            ax.set_title(f"{what} PDF: {label(curve, swept, others)}", fontsize=10)
    kind = "dynamic" if swept == "mu_d_pb" else "static"
    finish_with_colourbar(fig, axes, mappable, SYMBOL[swept],
                          f"PDFs against basal {kind} friction {SYMBOL[swept]}")
    save(fig, outdir, name, written)
