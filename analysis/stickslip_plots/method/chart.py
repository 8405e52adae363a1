"""method_chart.png: accuracy against cost, one panel per regime, with the Pareto front."""

import matplotlib
import numpy as np
from matplotlib.lines import Line2D

from ..plotting import plt, save
from .accuracy import FEW_SAMPLES, pareto
from .formatting import wrap
from .labels import place_labels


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
        if done < total:
            messages.append(f"{total - done} of {total} planned runs not done yet")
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

