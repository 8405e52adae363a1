"""studies/paper_reduced/measure_claims ARCHIVE.h5... -o OUTDIR [--validation VALIDATION.h5]

The paper's claims (Carlevaro et al. 2020, Secs. IV-V), each measured on the points of the
given campaign archives and judged by a stated rule (studies/paper_reduced/claims/rules.py). Writes
claims.md into OUTDIR and prints its path. With --validation, a one-seed point's error bar is at
least the packing-to-packing spread that the validation's reference and default runs show; on
the frictionless base, where the archives hold points of 3 seeds or more, that base's own."""

import argparse
import json
import os
import sys

from stickslip_plots.plotting import announce
from stickslip_plots.read.archive import ArchiveError
from stickslip_plots.read.points import REWRITE_TABLE
from .points import packing_spread, read_sweeps
from .rules import evaluate

NAMES = {"mean_force": "mean force", "force_p10": "force p10", "force_p90": "force p90",
         "stuck_fraction": "stuck fraction", "creep_velocity": "creep velocity", "waiting_time": "waiting time"}


def without_errors(sweeps):
    """[(archive, [point_id...])] of the points of several seeds without stored percentile errors."""
    by_archive = {}
    for archive, point_id in sweeps.without_percentile_errors:
        by_archive.setdefault(archive, []).append(point_id)
    return list(by_archive.items())


def write_claims(path, claims, sweeps, sources):
    counts = {}
    for c in claims:
        counts[c.verdict] = counts.get(c.verdict, 0) + 1
    spread = ", ".join(f"{NAMES[k]} {100 * v:.0f}%" for k, v in sweeps.spread.items())
    frictionless = ", ".join(f"{NAMES[k]} {100 * v:.0f}%" for k, v in sweeps.frictionless_spread.items())
    where = ", ".join(f"phi {phi:g}, mu_s_pb {mu_s:g}, {n} seeds" for phi, mu_s, n in sweeps.frictionless_seeds)
    missing = "; ".join(f"`{os.path.basename(a)}` (point {', '.join(ids)})" for a, ids in without_errors(sweeps))
    lines = ["# The paper's claims, measured", "",
             f"From {len(sweeps.points)} points of " + ", ".join(f"`{os.path.basename(s)}`" for s in sources) + ". "
             + ", ".join(f"{n} {v}" for v, n in sorted(counts.items())) + ".", "",
             "Error bars: " + (f"a one-seed point's error is the larger of its own and the packing-to-packing "
                               f"spread of the validation's reference and default at phi 0.7724, mu_d_pb 0.36 (relative: {spread})."
                               if spread else "each point's own (no --validation: the packing-to-packing "
                                              "spread is not included, and the force percentiles have none)."),
             *([f"On the frictionless base (mu_d_pb 0) the floor is that base's own spread, pooled over its "
                f"points of 3 seeds or more ({where}; relative: {frictionless})."] if frictionless else []),
             *([f"The force percentiles' seed-to-seed errors are not in the point table of {missing} "
                f"(written before C++ stored them; {REWRITE_TABLE}): there the floor alone is their error."]
               if missing else []),
             "A difference counts beyond 1.645 combined errors; the rules are in "
             "`studies/paper_reduced/claims/rules.py`.", "",
             "| # | claim | measured | verdict | by the rule |", "|---|---|---|---|---|"]
    for c in claims:
        lines.append(f"| {c.number} | {c.title} | {c.measured or '—'} | **{c.verdict}** | {c.why} |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def read_spread(path):
    """{statistic: relative spread} from a JSON file's "spread" object, checked before any work."""
    try:
        with open(path) as f:
            spread = json.load(f)["spread"]
    except (OSError, ValueError, KeyError, TypeError) as error:
        raise ArchiveError(f"cannot read the spread from {path}: {error!r}") from None
    bad = [k for k, v in spread.items() if k not in NAMES or not isinstance(v, (int, float)) or not v > 0]
    if bad:
        raise ArchiveError(f"{path}: spread entries {', '.join(bad)} are not a statistic "
                           f"({', '.join(NAMES)}) with a positive relative value")
    return {k: float(v) for k, v in spread.items()}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="measure_claims", description=__doc__.split("\n\n")[1])
    parser.add_argument("archives", nargs="+", help="campaign archives of the paper sweeps")
    parser.add_argument("-o", "--outdir", default=".", help="output folder (default: .)")
    given = parser.add_mutually_exclusive_group()
    given.add_argument("--validation", help="the validation's archive, for the packing-to-packing spread")
    given.add_argument("--spread", help="the packing-to-packing spread as JSON, {\"spread\": {statistic: "
                                        "relative value}}, where the validation's archive is gone")
    args = parser.parse_args(argv)
    try:
        spread = packing_spread(args.validation) if args.validation else {}
        if args.spread:
            spread = read_spread(args.spread)
        sweeps = read_sweeps(args.archives, spread)
    except ArchiveError as error:
        print(f"claims: {error}", file=sys.stderr)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    path = os.path.join(args.outdir, "claims.md")
    write_claims(path, evaluate(sweeps), sweeps, args.archives)
    announce(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
