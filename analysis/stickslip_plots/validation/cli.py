"""stickslip-validation ARCHIVE.h5 [ARCHIVE.h5 ...] -o OUTDIR [--margin M]

The validation of methods against the reference (studies/validation/sweeps/validation.json), from a campaign's
archive, or from the archives of its stages read as one: per point and setting, each statistic's
paired deviation in noise floors with its 90% interval, and an equivalence verdict
(stickslip_plots/validation/equivalence.py defines them).
Writes validation_table.md, validation.csv, validation_runs.csv (each run's values),
validation.png and validation_chart.png (cost against the largest deviation with its upper
bound) into OUTDIR, printing each path."""

import argparse
import json
import os
import sys

from ..plotting import announce, notes_of
from ..read.archive import ArchiveError
from ..read.points import read_campaigns, regime_of
from ..method.settings import PAPER_METHOD, make_settings, name_settings, pick_reference
from .chart import validation_chart
from .compare import compare_all
from .figure import validation_figure
from .report import write_csv, write_markdown, write_runs_csv

note = notes_of("validation")


def label_of(physics):
    return ", ".join(f"{k} {physics[k]:g}" for k in ("phi", "mu_d_pb", "mu_s_pb"))


def read_comparisons(paths, reference_keys):
    """({point key: [Comparison]}, {point key: label}, revolution time) of campaign archives
    read as one; ArchiveError when one is no campaign or none holds a reference setting."""
    constants, points = read_campaigns(paths)
    settings = make_settings(points, reference_keys)
    reference = pick_reference(settings, note)
    if reference is None:
        raise ArchiveError(f"no setting is the reference ({json.dumps(reference_keys)}) in {', '.join(paths)}")
    name_settings(settings, reference, reference_keys)
    comparisons = compare_all(settings, reference, constants.revolution_time)
    labels = {key: label_of(regime_of(point.job)) for key, point in reference.points.items()}
    return comparisons, labels, constants.revolution_time


def main(argv=None):
    parser = argparse.ArgumentParser(prog="validation", description=__doc__.split("\n\n")[1])
    parser.add_argument("inputs", nargs="+", metavar="ARCHIVE",
                        help="campaign archive (.h5), or the archives of a sweep's stages")
    parser.add_argument("-o", "--outdir", default=".", help="output folder (default: .)")
    parser.add_argument("--margin", type=float, default=1.0, help="equivalence margin in noise floors (default 1)")
    parser.add_argument("--reference", type=json.loads, default=PAPER_METHOD, metavar="JSON",
                        help="the method keys that pick the reference setting, as a JSON object "
                             "(default: the paper's method, %s)" % json.dumps(PAPER_METHOD))
    args = parser.parse_args(argv)
    try:
        comparisons, labels, revolution_time = read_comparisons(args.inputs, args.reference)
    except ArchiveError as error:
        print(f"validation: {error}", file=sys.stderr)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    written = []
    path = os.path.join(args.outdir, "validation_table.md")
    write_markdown(path, comparisons, labels, args.margin, args.reference)
    announce(path)
    path = os.path.join(args.outdir, "validation.csv")
    write_csv(path, comparisons, labels, args.margin)
    announce(path)
    path = os.path.join(args.outdir, "validation_runs.csv")
    write_runs_csv(path, comparisons, labels, revolution_time)
    announce(path)
    validation_figure(comparisons, labels, args.margin, args.outdir, written)
    validation_chart(comparisons, labels, args.margin, args.outdir, written)
    return 0


if __name__ == "__main__":
    sys.exit(main())
