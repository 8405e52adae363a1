#!/usr/bin/python3
"""Claim 8's creep ratio per candidate, from two screens' windows (screen.py's CSVs, every value
computed by `stickslip windows`): the creep at the loose point over the creep at the dense one,
each the mean over its packings. The paper has the creep independent of phi: a ratio of 1.

    studies/model/creep_ratio.py LOOSE.csv DENSE.csv

The packings differ between the points, so nothing is paired across them: the bracket is the
smallest and largest ratio of one packing's creep at each point (every pairing of them), a
spread, not an interval; none where a packing's creep is not positive. Only candidates in both
screens are listed.
"""
import argparse
import itertools
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from screen_table import REFERENCE, screen_windows  # noqa: E402


def creep(runs):
    """{seed: creep} of one candidate's windows."""
    return {s: float(r["creep_velocity"]) for s, r in sorted(runs.items())}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("loose_csv")
    p.add_argument("dense_csv")
    args = p.parse_args()
    loose, *loose_window = screen_windows(args.loose_csv)
    dense, *dense_window = screen_windows(args.dense_csv)
    print(f"Windows: revolutions {loose_window[0]:.3f}-{loose_window[1]:.3f} ({os.path.basename(args.loose_csv)}) "
          f"and {dense_window[0]:.3f}-{dense_window[1]:.3f} ({os.path.basename(args.dense_csv)}); creep in "
          "rad per time unit.\n")
    head = ["candidate", "creep, loose, by seed", "creep, dense, by seed", "sticks, loose / dense",
            "ratio of the means [spread]", "ratio over the model as built's"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))

    def ratio(c):
        return statistics.mean(creep(loose[c]).values()) / statistics.mean(creep(dense[c]).values())

    for c in [REFERENCE] + sorted(c for c in loose if c in dense and c != REFERENCE):
        pairs = [a / b for a, b in itertools.product(creep(loose[c]).values(), creep(dense[c]).values())]
        # A jammed packing can creep backwards over a window; a ratio's spread then means nothing.
        spread = f"[{min(pairs):.2f}, {max(pairs):.2f}]" if min(pairs) > 0 else "[a creep <= 0]"
        cells = [c.replace("_", " "),
                 " / ".join(f"{v:.2e}" for v in creep(loose[c]).values()),
                 " / ".join(f"{v:.2e}" for v in creep(dense[c]).values()),
                 " / ".join(str(sum(int(r["sticks"]) for r in by[c].values())) for by in (loose, dense)),
                 f"{ratio(c):.2f} {spread}",
                 "-" if c == REFERENCE else f"{ratio(c) / ratio(REFERENCE):.2f}"]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
