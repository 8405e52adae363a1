"""stickslip-figures FILE.h5 -o OUTDIR [--lab-units] [--run JOB_ID]

Figures (file names in OUTDIR), from a run file or a campaign archive:
  timeseries_<job_id>.png  intruder angular velocity and spring force against the drive angle,
                           detected sticks as thick black overlays (Fig. 3)
  pdf_velocity_phi.png     velocity PDFs coloured by phi, one panel per base (Fig. 4)
  pdf_force_phi.png        force PDFs coloured by phi (Fig. 5)
  summary_phi.png          mean force, creep velocity, waiting time against phi (Fig. 6)
  pdf_mu_d.png             force and velocity PDFs coloured by mu_d_pb (Fig. 7)
  summary_mu_d.png         the three statistics against mu_d_pb (Fig. 8)
  summary_mu_s.png         the three statistics against mu_s_pb (Fig. 9)
  pdf_mu_s.png             force and velocity PDFs coloured by mu_s_pb (Fig. 10)
  points.csv, points.md    each point's numbers, sticks and analysed revolutions behind them
                           (campaign archives; point_table.py)

A point is every job key but the seed (point_id); its values are the archive's seed aggregates.
A curve against one parameter joins the points that share every other job key (the grain counts
aside, which follow phi), when they hold at least two values of it. Only done runs are drawn.
"""

import argparse
import os
import sys

from ..read.archive import ArchiveError, is_campaign, open_file
from ..read.constants import read_constants
from ..read.points import REWRITE_TABLE, read_points
from ..read.runs import read_runs
from . import note
from .pdfs import pdf_friction_figure, pdf_phi_figure
from .point_table import write_point_table
from .summaries import summary_figure
from .timeseries import CAP, choose_runs, timeseries_figure
from .units import Units


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="figures",
        description="Draw the paper's figures (Carlevaro et al. 2020, Figs. 3-10) from a stickslip "
                    "HDF5 file: a single-run file or a campaign archive. Prints each PNG written.")
    parser.add_argument("file", help="stickslip HDF5 file (run file or campaign archive)")
    parser.add_argument("-o", "--outdir", default=".", help="folder for the PNGs (default: .)")
    parser.add_argument("--lab-units", action="store_true",
                        help="label axes in the experiment's units (s, rad/s, N) by the "
                             "calibration stored in the file's /constants, instead of "
                             "simulation units (d, m, g = 1)")
    parser.add_argument("--run", action="append", metavar="JOB_ID", default=[],
                        help="draw the time series of this run only (repeatable); without it, "
                             f"at most {CAP} runs get one")
    return parser.parse_args(argv)


def note_undrawn(runs):
    skipped = {}
    for run in runs:
        if not run.done:
            skipped.setdefault(run.status, []).append(run.job_id)
        elif not run.stats:
            note(f"run {run.job_id} is done but has no analysis group: left out of PDFs and "
                 f"summaries")
    for status, ids in sorted(skipped.items()):
        shown = ", ".join(ids[:3]) + (", ..." if len(ids) > 3 else "")
        note(f"{len(ids)} run(s) with status {status!r} not drawn ({shown})")


def draw(h5, args, written):
    constants = read_constants(h5)
    units = Units(constants, args.lab_units)
    runs = read_runs(h5)
    points = read_points(h5, runs)
    unknown = [job for job in args.run if job not in {r.job_id for r in runs}]
    if unknown:
        raise ArchiveError(f"no run {', '.join(unknown)} in {args.file}")
    for job in args.run:
        if not next(r for r in runs if r.job_id == job).done:
            note(f"run {job} is not done: no time series")
    note_undrawn(runs)

    chosen = choose_runs(points, set(args.run))
    n_done = sum(r.done for r in runs)
    if not args.run and len(chosen) < n_done:
        note(f"time series for {len(chosen)} of {n_done} done runs; use --run JOB_ID for others")
    for run in chosen:
        timeseries_figure(h5, run, units, args.outdir, written)

    # Seed aggregates live in a campaign's table; a run file is one point without one.
    pooled = [p for p in points if p.table.get("n_done", 0) >= 1] if is_campaign(h5) else []
    in_table = sum(p.table.get("n_done", 0) for p in pooled)
    if is_campaign(h5) and in_table < n_done:
        note(f"the archive's point table shows {in_table:g} of its {n_done} done runs: a running "
             "campaign rewrites it every 10 minutes and when its session ends")
    if pooled:
        if any("stick_rise" not in p.table for p in pooled):
            note("the archive's table predates the force rise in sticks: its column is empty; "
                 + REWRITE_TABLE)
        unknown = sum(p.table.get("runs_without_stick_rises", 0) for p in pooled)
        if unknown:
            note(f"{unknown:g} done run(s) have neither series nor the rises a slim copy keeps "
                 "(taken from an older slim copy): the force rise in sticks leaves them out")
        write_point_table(pooled, units, units.revolution_time, args.outdir, written)
    if not is_campaign(h5):
        note("a run file is one parameter point only: no PDF or summary figure (each needs a "
             "campaign sweeping phi, mu_d_pb or mu_s_pb)")
    elif len(pooled) == 0:
        note("no point in the archive's table has a done run: no PDF or summary figures")
    elif len(pooled) == 1:
        note("one parameter point only: no PDF or summary figure (each needs a sweep of "
             "phi, mu_d_pb or mu_s_pb)")
    else:
        pdf_phi_figure(pooled, "velocity", units, args.outdir, written)
        pdf_phi_figure(pooled, "force", units, args.outdir, written)
        for swept in ("phi", "mu_d_pb", "mu_s_pb"):
            summary_figure(pooled, swept, units, args.outdir, written)
        for swept in ("mu_d_pb", "mu_s_pb"):
            pdf_friction_figure(pooled, swept, units, args.outdir, written)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    written = []
    try:
        with open_file(args.file) as h5:
            os.makedirs(args.outdir, exist_ok=True)
            draw(h5, args, written)
    except ArchiveError as error:
        print(f"figures: error: {error}", file=sys.stderr)
        return 2
    if not written:
        note("no figure written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
