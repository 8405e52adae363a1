"""validation_table.md and validation.csv: every deviation with its interval, and the verdicts;
validation_runs.csv: the values they are drawn from, run by run."""

import csv
import math
import statistics

from ..method.accuracy import analysed, cost_ms as run_cost_ms
from ..method.formatting import fmt
from ..method.settings import PAPER_METHOD, described
from .compare import DIAGNOSTICS, PDFS, SCALARS, STATISTICS, run_value
from .equivalence import MIN_SEEDS

SHORT = {"mean_force": "mean F", "force_p10": "F p10", "force_p90": "F p90",
         "stuck_fraction": "stuck frac", "creep_velocity": "creep v", "waiting_time": "wait t",
         "sticks_per_revolution": "sticks/rev", "force_pdf": "F PDF",
         "velocity_pdf_stuck_merged": "v PDF", "velocity_pdf": "v PDF, fine (not judged)"}


def cost_ms(runs):
    """Median ms of one core per simulated time unit over the done runs (campaign wall time)."""
    costs = [c for c in (run_cost_ms(r) for r in runs if r.done) if math.isfinite(c)]
    return statistics.median(costs) if costs else math.nan


def cell(d, margin, judged=True):
    if not math.isfinite(d.bound):
        return "—"
    text = f"{d.value:+.2f} [{d.lower:+.2f}, {d.upper:+.2f}]"
    verdict = d.verdict(margin) if judged else "shown"
    return f"**{text}**" if verdict == "different" else (f"*{text}*" if verdict == "inconclusive" else text)


def sticks(point):
    return sum(int(r.stats.get("n_sticks", 0)) for r in analysed(point.runs))


def write_markdown(path, comparisons, labels, margin, reference_def=PAPER_METHOD):
    lines = [
        "# Validation: each setting against the reference", "",
        f"The reference: the setting with {described(reference_def)}.", "",
        f"Deviation of each statistic in noise floors (the reference's seed-to-seed standard "
        f"deviation; PDFs: pooled L1 distance over the reference's mean seed-to-seed L1, the "
        f"share of samples outside the stored range as one more bin; the velocity PDF with the "
        f"stuck band, |omega| below the stick threshold, as one bin), with its two-sided 90% "
        f"interval over the paired seeds. **equivalent**: the upper 90% bound of |deviation| is "
        f"below the margin {margin:g}; **different** (bold): the lower bound is above it; "
        f"*inconclusive* (italic) otherwise, and always on fewer than {MIN_SEEDS} paired seeds, "
        f"where the floor and the spread rest on one or two degrees of freedom. A setting is "
        f"different if one statistic is, "
        f"equivalent only if every one is. The floor is taken as exact, though it is measured "
        f"too: on 4 reference seeds the spread it estimates lies within 0.62-2.92 times it (90%, "
        f"chi-square with 3 degrees of freedom), so a \"different\" whose lower bound is below "
        f"2.92, or an \"equivalent\" whose upper bound is above 0.62, could rest on a floor "
        f"small or large by chance. Cost: median ms of one core per "
        f"simulated time unit in the campaign (campaign wall time, shared machine: use "
        f"`stickslip bench` for speed claims). The stored velocity PDF, bin by bin, is shown "
        f"and not judged: inside the stuck band its bins resolve the sign of the stuck "
        f"intruder's residual solver velocity (stickslip_plots/validation/compare.py).", ""]
    for key, rows in comparisons.items():
        if not rows:
            continue
        ref = rows[0].reference_point
        ref_done = [r for r in ref.runs if r.done]
        lines += [f"## {labels[key]}", "",
                  f"Reference: {len(ref_done)} of {len(ref.job_ids)} runs done, {sticks(ref)} sticks, "
                  f"cost {fmt(cost_ms(ref.runs))} ms/t.u.; noise floors: "
                  + ", ".join(f"{SHORT[n]} {fmt(rows[0].floors.get(n, math.nan))}"
                              for n in STATISTICS if n not in PDFS), ""]
        header = ["setting", "runs", "sticks", "ms/t.u."] + [SHORT[n] for n in STATISTICS] + ["largest bound", "verdict"]
        lines += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for c in rows:
            name, worst = c.largest()
            runs = f"{len(c.done)}/{len(c.point.job_ids)}" + (f", {len(c.unstable)} unstable" if c.unstable else "")
            bound = f"{worst.bound:.2f} ({SHORT[name]}, n={worst.n})" if name else "—"
            lines.append("| " + " | ".join([c.setting.name, runs, str(sticks(c.point)), fmt(cost_ms(c.point.runs))]
                                          + [cell(c.deviations[n], margin, n not in DIAGNOSTICS) for n in STATISTICS]
                                          + [bound, c.verdict(margin)]) + " |")
        lines.append("")
    lines += [
        "Seeds to decide: where a verdict is inconclusive, the number of paired seeds at which the "
        "upper bound would fall below the margin if the mean and per-seed spread stayed as "
        "measured (none: the mean itself is at or beyond the margin).", ""]
    for key, rows in comparisons.items():
        for c in rows:
            undecided = [(n, d) for n, d in c.judged() if d.verdict(margin) == "inconclusive"]
            if undecided:
                need = ", ".join(f"{SHORT[n]} {d.seeds_to_decide(margin) or 'none'}" for n, d in undecided)
                lines.append(f"- {labels[key]}, {c.setting.name}: {need}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_csv(path, comparisons, labels, margin):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "setting", "statistic", "n", "deviation", "se", "lower90", "upper90",
                    "bound_abs", "verdict", "method_mean", "reference_mean", "noise_floor"])
        for key, rows in comparisons.items():
            for c in rows:
                for n in STATISTICS:
                    d = c.deviations[n]
                    m, r = c.means.get(n, (math.nan, math.nan))
                    w.writerow([labels[key], c.setting.name, n, d.n] +
                               [f"{x:.6g}" for x in (d.value, d.se, d.lower, d.upper, d.bound)] +
                               [d.verdict(margin)] + [f"{x:.6g}" for x in (m, r, c.floors.get(n, math.nan))])


def longest_stick(run):
    if run.sticks is None or not len(run.sticks):
        return 0.0
    return float((run.sticks[:, 1] - run.sticks[:, 0]).max())


def write_runs_csv(path, comparisons, labels, revolution_time):
    """Each done run's statistics, the reference's first at each point, then each setting's."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "setting", "seed", "job_id"] + list(SCALARS)
                   + ["n_sticks", "longest_stick", "wall_seconds"])
        for key, rows in comparisons.items():
            if not rows:
                continue
            for name, point in [("reference", rows[0].reference_point)] + [(c.setting.name, c.point) for c in rows]:
                for r in sorted(analysed(point.runs), key=lambda r: r.seed):
                    w.writerow([labels[key], name, r.seed, r.job_id]
                               + [f"{run_value(r, n, revolution_time):.6g}" for n in SCALARS]
                               + [f"{r.stats.get('n_sticks', math.nan):.0f}", f"{longest_stick(r):.6g}",
                                  f"{r.wall_seconds:.0f}"])
