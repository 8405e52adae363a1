"""method_table.md: the numbers per regime, sorted by cost, and the verdict."""

import math

import numpy as np

from .accuracy import FEW_SAMPLES, PDFS, REGIME_NAMES, SCALARS, STATISTICS, pareto, regime_name
from .formatting import fmt, fmt_dev

SHORT = {"mean_force": "mean F", "stuck_fraction": "stuck frac", "creep_velocity": "creep v",
         "waiting_time": "wait t", "force_pdf": "F PDF", "velocity_pdf": "v PDF"}


def reason_summary(runs):
    """Each reason code once, with one full message as its example and a count."""
    groups = {}
    for r in sorted(runs, key=lambda r: r.seed):
        groups.setdefault(r.reason_code, []).append(r.reason)
    return "; ".join(reasons[0] + (f" (and {len(reasons) - 1} similar)" if len(reasons) > 1 else "")
                     for _, reasons in sorted(groups.items())) or "no reason given"


def status_cell(row):
    parts = []
    if row.unstable:
        parts.append(f"unstable {len(row.unstable)}/{len(row.runs)}: "
                     + reason_summary(row.unstable))
    if row.unstable_elsewhere:
        parts.append("unstable at " + ", ".join(row.unstable_elsewhere))
    if row.failed:
        parts.append(f"{len(row.failed)} {'/'.join(sorted({r.status for r in row.failed}))}")
    missing = row.total - len(row.runs)
    if missing > 0:
        parts.append(f"{missing} pending")
    return ", ".join(parts) or "done"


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


def sort_rows(rows):
    return sorted(rows, key=lambda r: (not np.isfinite(r.cost), r.cost if np.isfinite(r.cost)
                                       else 0, r.setting.name))


INTRODUCTION = [
    "Deviations are |mean per-seed difference to the reference| / noise floor (the "
    "reference's seed-to-seed standard deviation); for the PDFs, the L1 distance between "
    "seed-pooled PDFs over the mean pairwise L1 distance between the reference's seeds. **Bold**: "
    "above 1, outside the noise floor. `n/u`: the statistic has no usable noise floor in this "
    "regime; `n/a`: the setting has no finite value (no sticks); `(k)`: only k runs had a "
    "finite value. Cost: ms of one core per simulated time unit (wall_seconds / "
    "(steps_done × dt)). Overlap: series/max_overlap, mean / largest (d); radius error: "
    "largest |intruder_radius − orbit radius| (d).",
    "",
    "Every setting runs the reference's seeds, that is the same packings. A packing fixes "
    "much of a short run (mean force and stuck fraction correlate 0.9–1.0 between methods "
    "on the same seed), so a deviation is the mean of the per-seed differences on the seeds both "
    "ran, and `± e` is its standard error from their spread (std / √n, in noise floors): a "
    "deviation of 1.2 ± 0.1 is a real bias, one of 1.2 ± 0.6 may be chance. The noise floor "
    "itself, from n reference seeds, is uncertain by about 1/√(2(n−1)) (±32% at 6 seeds).",
    ""]


def floor_lines(regime):
    usable = [f"{n} ({regime.floors[n].n} seeds)" for n in STATISTICS if regime.floors[n].usable]
    unusable = [f"{n} ({regime.floors[n].why})" for n in STATISTICS
                if not regime.floors[n].usable]
    lines = ["Usable statistics: " + (", ".join(usable) or "none") + "."]
    if unusable:
        lines.append("Not usable: " + ", ".join(unusable) + ".")
    refs = [f"{n} {fmt(regime.floors[n].mean, 4)} ± {fmt(regime.floors[n].floor, 3)}"
            for n in SCALARS if regime.floors[n].usable]
    refs += [f"{n} seed-to-seed L1 {fmt(regime.floors[n].floor, 3)}"
             for n in PDFS if regime.floors[n].usable]
    return lines + ["", "Reference (mean ± noise floor): " + "; ".join(refs) + ".", ""]


def row_cells(row, regime):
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
    cells += [deviation_cell(row, n, regime) if not row.unstable else "—" for n in STATISTICS]
    cells += [accuracy, f"{fmt(row.overlap_mean, 2)} / {fmt(row.overlap_max, 2)}",
              fmt(row.radius_error, 2),
              f"{row.samples:.0f}" if np.isfinite(row.samples) else "—", status_cell(row)]
    return cells


def regime_lines(regime):
    lines = [f"## {regime.label}", ""]
    if regime.problem:
        lines += [f"No accuracy in this regime: {regime.problem}. Costs only.", ""]
    if regime.floors:
        lines += floor_lines(regime)
    header = (["setting", "runs done/total", "cost ms/t.u.", "speed-up"]
              + [SHORT[n] for n in STATISTICS]
              + ["max dev", "max overlap d (mean / max)", "max radius err d", "samples/run",
                 "status"])
    lines.append("| " + " | ".join(header) + " |")
    lines.append("|" + "|".join(["---"] * len(header)) + "|")
    lines += ["| " + " | ".join(row_cells(row, regime)) + " |" for row in sort_rows(regime.rows)]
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
    return lines + [""]


def write_table(regimes, verdict, missing_lines, path):
    lines = ["# Method campaign: accuracy against cost", ""] + INTRODUCTION
    if missing_lines:
        lines += ["**Missing data:**", ""] + [f"- {m}" for m in missing_lines] + [""]
    for regime in regimes:
        lines += regime_lines(regime)
    lines += ["## Verdict", "", verdict, ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def missing_report(regimes):
    lines = []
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
    for mu_d, name in REGIME_NAMES.items():
        if not any(regime_name(r.mu_d) == name for r in regimes):
            lines.append(f"mu_d_pb = {mu_d:g} ({name}): no runs and none planned")
    return lines


def compared_regimes(regimes):
    """The regimes a verdict covers: the named ones (stick-slip, intermittent) where present."""
    return [r for r in regimes if regime_name(r.mu_d)] or regimes


def verdict_of(regimes, settings, reference):
    """The cheapest non-reference setting with max deviation <= 1 in every regime."""
    wanted = compared_regimes(regimes)
    names = ", ".join(r.label for r in wanted)
    if not wanted:
        return "No regime has data: none qualifies."
    head = (f"Only {names} has data, so no setting can be checked in both regimes. "
            if len(wanted) < 2 else "")
    problems = [f"{r.label}: {r.problem}" for r in wanted if r.problem]
    if problems:
        return head + "None qualifies: " + "; ".join(problems) + "."
    candidates = []
    for s in settings:
        rows = [next((row for row in r.rows if row.setting is s), None) for r in wanted]
        if s is not reference and all(row is not None for row in rows):
            candidates.append((s, rows))
    qualified = [(s, rows) for s, rows in candidates
                 if all(np.isfinite(row.accuracy) and row.accuracy <= 1 for row in rows)
                 and all(np.isfinite(row.cost) for row in rows)]

    def mean_cost(rows):
        return float(np.mean([row.cost for row in rows]))
    ref_rows = [r.reference for r in wanted]
    ref_cost = (mean_cost(ref_rows) if all(row is not None and np.isfinite(row.cost)
                                           for row in ref_rows) else math.nan)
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
        known = [row.accuracy for row in rows if np.isfinite(row.accuracy)]
        if known and not any(row.is_unstable for row in rows):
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
