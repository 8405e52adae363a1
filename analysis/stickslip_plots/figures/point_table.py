"""points.csv and points.md: each point's numbers beside the figures, with what stands behind them.

Per point (every job key but the seed): the seed aggregates of /campaign/table (summaries.py says
which error bar a one-seed point gets), the 10-90% band of the force, the sticks counted over all
seeds and the revolutions analysed, and whether the paper's rule (creep velocity and waiting time
from at least min_sticks_for_statistics sticks, 20 by default) is met. Values in the units the
figures use: simulation units, or the experiment's with --lab-units."""

import csv
import math
import os

from ..plotting import announce
from .summaries import summary_of

COLUMNS = ("phi", "mu_d_pb", "mu_s_pb", "seeds_done", "analysed_revolutions", "sticks", "rule_met",
           "mean_force", "mean_force_se", "force_p10", "force_p90", "stuck_fraction", "stuck_fraction_se",
           "creep_velocity", "creep_velocity_se", "waiting_time", "waiting_time_se",
           "stick_rise", "stick_rise_se", "stick_rise_r2_median")


def rise_of(point):
    """The force's rise in the point's sticks, as C++ stored it in the table (analysis/stick_rise.h):
    mean slope over K omega / r over all sticks of its seeds, its standard error over the sticks,
    and the median R^2; NaN from a table written before it."""
    return {name: point.table.get(name, math.nan)
            for name in ("stick_rise", "stick_rise_se", "stick_rise_r2_median")}


def row_of(point, units, revolution_time):
    s = summary_of(point)
    done = point.done_runs
    analysed = sum(r.stats.get("analysed_time", 0.0) for r in done) / revolution_time
    t = point.table
    stuck_se = t.get("stuck_fraction_se", math.nan)
    return {"phi": point.job["phi"], "mu_d_pb": point.job["mu_d_pb"], "mu_s_pb": point.job["mu_s_pb"],
            "seeds_done": len(done), "analysed_revolutions": analysed, "sticks": int(s.total_sticks),
            "rule_met": "" if not math.isfinite(s.min_sticks) else ("no" if s.few_sticks else "yes"),
            "mean_force": s.mean_force * units.force, "mean_force_se": s.force_err * units.force,
            "force_p10": s.force_p10 * units.force, "force_p90": s.force_p90 * units.force,
            "stuck_fraction": t.get("stuck_fraction", math.nan), "stuck_fraction_se": stuck_se,
            "creep_velocity": s.creep * units.angvel, "creep_velocity_se": s.creep_err * units.angvel,
            "waiting_time": s.waiting * units.time, "waiting_time_se": s.waiting_err * units.time,
            **rise_of(point)}


def number(x, digits=4):
    if isinstance(x, str):
        return x
    if isinstance(x, int):
        return str(x)
    return "—" if not math.isfinite(x) else f"{x:.{digits}g}"


def with_error(value, error):
    return number(value) + ("" if not math.isfinite(error) else f" ± {number(error, 2)}")


def write_point_table(points, units, revolution_time, outdir, written):
    """points.csv and points.md in outdir; revolution_time in sqrt(d/g)."""
    rows = sorted((row_of(p, units, revolution_time) for p in points),
                  key=lambda r: (-r["mu_d_pb"], r["mu_s_pb"], r["phi"]))
    csv_path = os.path.join(outdir, "points.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    force, angvel, time = units.force_unit, units.angvel_unit, units.time_unit
    plain = lambda u: u.replace("$", "").replace("\\sqrt{d/g}", "sqrt(d/g)")
    header = ["phi", "mu_d_pb", "mu_s_pb", "seeds", "revolutions analysed", "sticks", ">= 20 sticks",
              f"mean force ({plain(force)})", f"10-90% band ({plain(force)})", "stuck fraction",
              f"creep velocity ({plain(angvel)})", f"waiting time ({plain(time)})",
              "force rise in sticks / (K omega / r)", "its median R^2"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        lines.append("| " + " | ".join([
            number(r["phi"]), number(r["mu_d_pb"]), number(r["mu_s_pb"]), str(r["seeds_done"]),
            number(r["analysed_revolutions"], 3), str(r["sticks"]), r["rule_met"] or "—",
            with_error(r["mean_force"], r["mean_force_se"]),
            f"{number(r['force_p10'])} - {number(r['force_p90'])}",
            with_error(r["stuck_fraction"], r["stuck_fraction_se"]),
            with_error(r["creep_velocity"], r["creep_velocity_se"]),
            with_error(r["waiting_time"], r["waiting_time_se"]),
            with_error(r["stick_rise"], r["stick_rise_se"]), number(r["stick_rise_r2_median"], 6)]) + " |")
    md_path = os.path.join(outdir, "points.md")
    with open(md_path, "w") as f:
        f.write("\n".join(lines) + "\n")
    for path in (csv_path, md_path):
        written.append(path)
        announce(path)
