#!/usr/bin/python3
"""The screen's ranking table from its windows (screen.py's CSV: every value computed by
`stickslip windows`): per candidate, each packing's value beside the model as built over the
same window, and the paired deviation with its 90% interval in the noise floor of the model as
built at the point (its seed-to-seed spread: the validation's 4 runs there,
studies/validation/validation_runs.csv, setting vi5).

    studies/model/screen_table.py SCREEN.csv [--point POINT] [--cost COST.md]

POINT names the validation's point whose floors apply, as its CSV writes it (default: phi 0.648).
"""
import argparse
import csv
import os
import re
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(TOP, "analysis"))
from stickslip_plots.stats.paired import noise_floor  # noqa: E402
from stickslip_plots.validation.equivalence import paired_scalar  # noqa: E402

POINTS = ["phi 0.648, mu_d_pb 0.36, mu_s_pb 1", "phi 0.7724, mu_d_pb 0.05, mu_s_pb 1", "phi 0.7724, mu_d_pb 0.36, mu_s_pb 1"]
# (the windows' column, the validation's column, how to print a value)
STATISTICS = [("stuck_fraction", "stuck_fraction", "{:.3f}"), ("creep_velocity", "creep_velocity", "{:.2e}"),
              ("mean_force", "mean_force", "{:.1f}")]
REFERENCE = "as_built"


def floors(point):
    rows = [r for r in csv.DictReader(open(os.path.join(TOP, "studies/validation/validation_runs.csv")))
            if r["point"] == point and r["setting"] == "vi5"]
    return {w: noise_floor({int(r["seed"]): float(r[v]) for r in rows})[1] for w, v, _ in STATISTICS}


def screen_windows(path):
    """{candidate: {seed: row}} of each file's first window (the screen's own)."""
    rows = list(csv.DictReader(open(path)))
    first = min(float(r["revolution_begin"]) for r in rows)
    by = defaultdict(dict)
    for r in rows:
        m = re.match(r"(.+)_s(\d+)\.h5:", r["run"])
        if m and float(r["revolution_begin"]) == first:
            by[m.group(1)][int(m.group(2))] = r
    return by, first, float(next(r for r in rows if float(r["revolution_begin"]) == first)["revolution_end"])


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("screen_csv")
    p.add_argument("--point", choices=POINTS, default=POINTS[0])
    p.add_argument("--cost", help="cost.py's table (ms of CPU per time unit)")
    args = p.parse_args()
    by, begin, end = screen_windows(args.screen_csv)
    cost = {}
    if args.cost:
        for line in open(args.cost):
            m = re.match(r"\| ([^|]+) \| (\d+) \| ([\d.]+) \|", line)
            if m:
                cost[m.group(1).strip()] = m.group(3)
    floor = floors(args.point)
    ref = {w: {s: float(r[w]) for s, r in by[REFERENCE].items()} for w, _, _ in STATISTICS}
    seeds = sorted(by[REFERENCE])
    print(f"Window: revolutions {begin:.3f}-{end:.3f}; packings (seeds) {seeds}; noise floors (the model as "
          f"built's seed-to-seed spread at the point, 4 packings): "
          + ", ".join(f"{w} {floor[w]:.3g}" for w, _, _ in STATISTICS) + ".\n")
    head = ["candidate"] + [f"{w} by seed" for w, _, _ in STATISTICS] + \
           [f"d {w} [90%], floors" for w, _, _ in STATISTICS] + ["sticks by seed", "mode / drive", "cost"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    order = [REFERENCE] + sorted(c for c in by if c != REFERENCE)
    for c in order:
        runs = by[c]
        cells = [c.replace("_", " ")]
        for w, _, fmt in STATISTICS:
            cells.append(" / ".join(fmt.format(float(runs[s][w])) if s in runs else "-" for s in seeds))
        for w, _, _ in STATISTICS:
            d = paired_scalar({s: float(r[w]) for s, r in runs.items()}, ref[w], floor[w])
            cells.append("-" if c == REFERENCE else
                         (f"{d.value:+.2f} [{d.lower:+.2f}, {d.upper:+.2f}]" if d.n >= 2 else f"n = {d.n}"))
        cells.append(" / ".join(runs[s]["sticks"] if s in runs else "-" for s in seeds))
        cells.append(" / ".join(f"{float(runs[s]['velocity_mode_over_drive']):.2f}" if s in runs else "-" for s in seeds))
        cells.append(cost.get(c, "-"))
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
