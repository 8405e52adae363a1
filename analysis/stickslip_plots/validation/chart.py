"""validation_chart.png: cost against accuracy at the paper's scale, with the uncertainty.

The method chart (stickslip_plots/method) places each setting at its largest point deviation.
Here each setting also carries its 90% interval: the marker is the largest |deviation| over the
statistics, the bar reaches the largest upper bound, and the colour is the verdict against the
margin. A setting is shown equivalent only when its whole bar lies below the margin."""

import math
from dataclasses import dataclass

import matplotlib

from ..method.labels import place_labels
from ..plotting import plt, save
from .report import cost_ms

COLOURS = {"equivalent": "tab:green", "inconclusive": "tab:orange", "different": "tab:red",
           "unstable": "k", "n/a": "0.6"}


@dataclass
class ChartPoint:
    name: str
    cost: float              # median ms of one core per simulated time unit
    largest: float           # the largest |deviation| over the statistics, in floors
    bound: float             # the largest upper 90% bound of |deviation|
    verdict: str
    runs: int


def chart_points(comparisons, margin):
    """{point key: (reference cost, [ChartPoint per setting])}."""
    out = {}
    for key, rows in comparisons.items():
        if not rows:
            continue
        points = []
        for c in rows:
            values = [abs(d.value) for _, d in c.judged() if math.isfinite(d.bound)]
            points.append(ChartPoint(c.setting.name, cost_ms(c.point.runs), max(values, default=math.nan),
                                     c.largest()[1].bound, c.verdict(margin), len(c.done)))
        out[key] = (cost_ms(rows[0].reference_point.runs), points)
    return out


def validation_chart(comparisons, labels, margin, outdir, written):
    charted = chart_points(comparisons, margin)
    if not charted:
        return None
    fig, axes = plt.subplots(1, len(charted), figsize=(7.5 * len(charted), 6.2), squeeze=False)
    items = []
    for ax, (key, (ref_cost, points)) in zip(axes[0], charted.items()):
        labelled = []
        top = max([margin * 3] + [p.bound for p in points if math.isfinite(p.bound)]) * 1.5
        for p in points:
            if not (math.isfinite(p.cost) and math.isfinite(p.largest)):
                continue
            colour = COLOURS.get(p.verdict, "0.6")
            ax.errorbar([p.cost], [p.largest], yerr=[[0.0], [max(p.bound - p.largest, 0.0)]], fmt="o", ms=7,
                        color=colour, capsize=3, zorder=4)
            labelled.append((p.cost, p.largest, f"{p.name} (n={p.runs})", colour))
        if math.isfinite(ref_cost):
            ax.plot([ref_cost], [0.0], marker="*", ms=14, mfc="gold", mec="darkgoldenrod", ls="none", zorder=4)
            labelled.append((ref_cost, 0.0, "reference", "0.1"))
        costs = [p.cost for p in points if math.isfinite(p.cost)] + [ref_cost]
        costs = [c for c in costs if math.isfinite(c) and c > 0]
        if costs:
            ax.set_xscale("log")
            ax.set_xlim(min(costs) / 1.8, max(costs) * 3.0)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.set_ylim(-0.1, top)
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        ax.axhline(margin, color="0.3", ls="--", lw=1.0)
        ax.axhspan(-0.1, margin, color="tab:green", alpha=0.06, lw=0)
        ax.set_title(labels[key], fontsize=10)
        ax.set_xlabel("cost (ms of one core per simulated time unit, in the campaign)")
        ax.set_ylabel("largest |deviation| (noise floors); bar: its upper 90% bound")
        ax.grid(alpha=0.3, lw=0.5, which="both")
        items.append((ax, labelled))
    handles = [plt.Line2D([], [], ls="none", marker="o", color=c, label=v)
               for v, c in COLOURS.items() if any(p.verdict == v for _, ps in charted.values() for p in ps)]
    handles.append(plt.Line2D([], [], color="0.3", ls="--", label=f"margin {margin:g}"))
    fig.legend(handles=handles, loc="upper center", ncol=len(handles), fontsize=8.5, frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.canvas.draw()
    for ax, labelled in items:
        place_labels(fig, ax, labelled)
    return save(fig, outdir, "validation_chart.png", written)
