"""validation.png: each statistic's deviation with its 90% interval, per point and setting."""

import math

import numpy as np

from ..plotting import plt, save
from .compare import STATISTICS
from .report import SHORT


def validation_figure(comparisons, labels, margin, outdir, written):
    keys = [k for k, rows in comparisons.items() if rows]
    if not keys:
        return None
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys) + 1.5, 6.5), sharey=True, squeeze=False)
    names = [s.setting.name for s in comparisons[keys[0]]]
    colours = plt.cm.tab10(np.linspace(0, 1, 10))
    for ax, key in zip(axes[0], keys):
        rows = comparisons[key]
        for i, c in enumerate(rows):
            y = np.arange(len(STATISTICS)) + (i - (len(rows) - 1) / 2) * 0.8 / max(1, len(rows))
            value = np.array([c.deviations[n].value for n in STATISTICS])
            lo = np.array([c.deviations[n].lower for n in STATISTICS])
            hi = np.array([c.deviations[n].upper for n in STATISTICS])
            ok = np.isfinite(value)
            ax.errorbar(value[ok], y[ok], xerr=[value[ok] - lo[ok], hi[ok] - value[ok]], fmt="o", ms=3.5,
                        capsize=2, color=colours[names.index(c.setting.name) % 10] if c.setting.name in names
                        else "k", label=c.setting.name)
        for x in (-margin, margin):
            ax.axvline(x, color="0.4", ls="--", lw=0.8)
        ax.axvline(0, color="0.7", lw=0.6)
        ax.set_title(labels[key], fontsize=9)
        ax.set_xlabel("deviation from the reference (noise floors), 90% interval")
        lim = max([margin * 1.5] + [abs(x) for c in rows for n in STATISTICS
                                    for x in (c.deviations[n].lower, c.deviations[n].upper) if math.isfinite(x)])
        ax.set_xlim(-min(lim, 10), min(lim, 10))
    axes[0][0].set_yticks(range(len(STATISTICS)))
    axes[0][0].set_yticklabels([SHORT[n] for n in STATISTICS])
    axes[0][0].invert_yaxis()
    handles, names = axes[0][0].get_legend_handles_labels()
    # Two legend columns per panel: a setting's name is about half a panel wide.
    ncol = max(1, min(4, 2 * len(axes[0]), len(names)))
    fig.legend(handles, names, fontsize=7, loc="lower center", ncol=ncol, frameon=False)
    fig.suptitle(f"Each setting against the reference; dashed: the margin ±{margin:g}", fontsize=10)
    fig.tight_layout(rect=(0, 0.04 + 0.025 * ((len(names) - 1) // ncol + 1), 1, 1))
    return save(fig, outdir, "validation.png", written)
