"""stickslip-slim ARCHIVE.h5 -o SLIM.h5
   stickslip-slim --all-done SLIM.h5 [--jobs FILE]
                                         exit 0 when it holds every planned job (or every job id
                                         FILE lists, one per line; - for stdin) done; else 1

A copy of a campaign archive without each run's time series and snapshots: its planned jobs,
per-point table, constants, and every run's attributes and analysis (sticks, PDFs, statistics)
stay, with each run's force rise in its sticks (read/stick_rise.py), which needs the series.
The claims, the validation table and the point tables read it as they read the archive; only
what needs the series (time-series figures, the per-run tables of the results folders) does not.
A paper-cell run of 2.5 revolutions takes about 0.9 MB of an archive and 33 kB of its slim copy,
which is what a results folder commits, so its numbers can be rebuilt when the campaign folder
is gone.

The copy is written beside SLIM.h5 and moved over it only when whole, so a failed write never
damages a slim copy already there. Its runs' content digests still describe the series, and
`stickslip campaign` refuses to write to it (its `slim_of` attribute says what it is); a
campaign whose folder is gone takes its done runs with `--reuse SLIM.h5`, without series."""

import argparse
import os
import sys

import h5py
import numpy as np

from ..plotting import announce
from ..read.archive import ArchiveError, is_campaign, open_file
from ..read.attributes import text
from ..read.constants import read_constants
from ..read.stick_rise import KEPT, run_stick_rises

DROPPED = ("series", "snapshots")


def copy_attrs(source, target):
    for key, value in source.attrs.items():
        target.attrs[key] = value


def write_slim(h5, path):
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with h5py.File(tmp, "w") as out:
            copy_attrs(h5, out)
            out.attrs["slim_of"] = os.path.basename(h5.filename)
            out.attrs["slim_dropped"] = ", ".join(DROPPED)
            for name, obj in h5.items():
                if name != "runs":
                    h5.copy(obj, out, name)
            runs = out.create_group("runs")
            constants = read_constants(h5)
            for job_id, run in h5.get("runs", {}).items():
                target = runs.create_group(job_id)
                copy_attrs(run, target)
                for name, obj in run.items():
                    if name not in DROPPED:
                        h5.copy(obj, target, name)
                # What the points' tables read from the series, kept (a run reused from an
                # older slim copy has neither).
                rises = run_stick_rises(run, constants) if KEPT not in run else None
                if rises is not None:
                    kept = target.create_dataset(KEPT, data=np.column_stack(rises).reshape(-1, 2))
                    kept.attrs["columns"] = "slope / (K omega / r), R^2: per stick, from the series"
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def all_done(h5, jobs=None):
    """Every job the campaign planned, or every one of `jobs`, has a done run in the file."""
    planned = {text(j) for j in h5["campaign/jobs/job_id"][()]} if jobs is None else set(jobs)
    done = {job_id for job_id, run in h5["runs"].items() if text(run.attrs["status"]) == "done"}
    return planned <= done


def main(argv=None):
    parser = argparse.ArgumentParser(prog="slim", description=__doc__.split("\n\n")[1])
    parser.add_argument("archive", help="a campaign archive (with --all-done: a slim copy)")
    parser.add_argument("-o", "--output", help="the slim copy (replaced when whole)")
    parser.add_argument("--all-done", action="store_true",
                        help="write nothing; exit 0 when the file holds every planned job, done, else 1")
    parser.add_argument("--jobs", metavar="FILE",
                        help="with --all-done: the job ids to look for, one per line (- for stdin), in "
                             "place of the file's planned jobs: those of a sweep grown since")
    args = parser.parse_args(argv)
    if not args.all_done and not args.output:
        parser.error("-o SLIM.h5 is required")
    if not args.all_done and os.path.abspath(args.archive) == os.path.abspath(args.output):
        print("slim: the output would replace the archive itself", file=sys.stderr)
        return 2
    jobs = None
    if args.jobs:
        try:
            with (sys.stdin if args.jobs == "-" else open(args.jobs)) as f:
                jobs = [line.strip() for line in f if line.strip()]
        except OSError as error:
            print(f"slim: cannot read {args.jobs}: {error}", file=sys.stderr)
            return 2
        if not jobs:
            print(f"slim: {args.jobs} lists no job id", file=sys.stderr)
            return 2
    try:
        with open_file(args.archive) as h5:
            if args.all_done:
                return 0 if is_campaign(h5) and all_done(h5, jobs) else 1
            if not is_campaign(h5):
                raise ArchiveError(f"{args.archive} is not a campaign archive (no /campaign)")
            write_slim(h5, args.output)
    except ArchiveError as error:
        print(f"slim: {error}", file=sys.stderr)
        return 1 if args.all_done else 2
    announce(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
