#!/usr/bin/python3
"""How many runs of a stickslip archive each host and rank stored (the runs' host and rank
attributes), one line per host: `host a: 7 runs (rank 0: 3, rank 1: 4)`.

    runs_per_host.py ARCHIVE.h5 [--expect HOST]... [--ended-after TIME]
        --expect HOST       exit 1 unless HOST stored a run
        --ended-after TIME  count only the runs that ended after TIME (ISO 8601 UTC, as end_time)
"""
import argparse
import collections
import sys

import h5py

parser = argparse.ArgumentParser()
parser.add_argument("archive")
parser.add_argument("--expect", action="append", default=[], metavar="HOST")
parser.add_argument("--ended-after", default="", metavar="TIME")
args = parser.parse_args()

counts = collections.defaultdict(collections.Counter)
with h5py.File(args.archive, "r") as f:
    for run in f["runs"].values():
        text = {k: v.decode() if isinstance(v, bytes) else str(v)
                for k, v in run.attrs.items() if k in ("host", "end_time")}
        if text["end_time"] > args.ended_after:  # ISO 8601 in UTC sorts as text
            counts[text["host"]][int(run.attrs["rank"])] += 1
for host in sorted(counts):
    ranks = ", ".join(f"rank {r}: {n}" for r, n in sorted(counts[host].items()))
    print(f"host {host}: {sum(counts[host].values())} runs ({ranks})")
missing = [h for h in args.expect if h not in counts]
if missing:
    print(f"FAIL: no run stored by host(s) {', '.join(missing)}")
    sys.exit(1)
