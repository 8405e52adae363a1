"""stickslip-method-chart ARCHIVE.h5 -o OUTDIR

Speed against accuracy of the simulation method, from a method campaign's archive
(sweeps/method_*.json). Reads the archive read-only: its runs, its planned jobs (/campaign/jobs,
to know what is still missing), its per-point table (the seed-pooled PDFs) and its /constants.
The archive is updated as each job finishes, so a running campaign can be charted too. Writes
into OUTDIR, printing each path on stdout (notes go to stderr):

  method_chart.png    accuracy against cost, one panel per regime (mu_d_pb), Pareto front
  method_table.md     the numbers, per regime, sorted by cost; the verdict
  stability_map.png   which methods went unstable: dt against velocity iterations, and the
                      explicit spring's stiffness against its limit sqrt(k/M) dt < 2

  setting     a point's method: its job keys but the physics (phi, mu_d_pb, mu_s_pb and the
              grain counts that follow phi).
  regime      the physics (mu_d_pb: 0.36 stick-slip, 0.05 intermittent).
  reference   the paper's method: dt 0.001, 100 velocity and 100 position iterations, the joint
              hold, no sleeping, restitution threshold 0.
  The deviations and the cost are defined in stickslip_plots/method/accuracy.py.
"""

import argparse
import math
import os
import sys

from ..plotting import announce
from ..read.archive import ArchiveError, is_campaign, open_file
from ..read.constants import read_constants
from ..read.points import REWRITE_TABLE, read_points
from ..read.runs import read_runs
from . import note
from .accuracy import build_regimes
from .chart import chart_figure
from .local_errors import read_local_errors
from .settings import PAPER_METHOD, described, make_settings, name_settings, pick_reference
from .stability import stability_figure
from .table import missing_report, verdict_of, write_table


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="method_chart",
        description="Accuracy against cost of the simulation method, from a method campaign "
                    "archive. Writes method_chart.png, method_table.md and stability_map.png; "
                    "prints each path written.")
    parser.add_argument("input", help="campaign archive (.h5)")
    parser.add_argument("-o", "--outdir", default=".", help="output folder (default: .)")
    return parser.parse_args(argv)


def read_archive(path):
    """(points, per-run local errors, constants) of a campaign archive."""
    with open_file(path) as h5:
        if not is_campaign(h5):
            raise ArchiveError(f"{path} is not a campaign archive (no /campaign): the method "
                               f"chart compares the points of a campaign")
        constants = read_constants(h5)
        runs = read_runs(h5)
        points = read_points(h5, runs)
        errors = {r.job_id: read_local_errors(h5, r) for r in runs}
    return points, errors, constants


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        points, errors, constants = read_archive(args.input)
    except ArchiveError as error:
        print(f"method_chart: error: {error}", file=sys.stderr)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    old_pool = [p for p in points if any(not math.isfinite(s) for s in p.outside.values())]
    if old_pool:
        note(f"the archive's table pooled the PDFs of {len(old_pool)} point(s) in range only (written "
             "before the pooled PDFs of all samples were stored): their PDF deviations leave out the "
             "samples beyond the range; " + REWRITE_TABLE)
    settings = make_settings(points, PAPER_METHOD)
    reference = pick_reference(settings, note)
    name_settings(settings, reference, PAPER_METHOD)
    if reference is None:
        note(f"no reference setting ({described(PAPER_METHOD)}): costs only, no accuracy")
    regimes = build_regimes(settings, reference, errors)
    missing = missing_report(regimes)
    for line in missing:
        note(line)
    verdict = verdict_of(regimes, settings, reference)
    note(verdict.replace("**", ""))
    written = []
    chart_figure(regimes, args.outdir, written)
    table = os.path.join(args.outdir, "method_table.md")
    write_table(regimes, verdict, missing, table)
    announce(table)
    stability_figure(settings, constants.intruder_mass, args.outdir, written)
    return 0


if __name__ == "__main__":
    sys.exit(main())
