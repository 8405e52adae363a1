"""Parameter points: all job keys but the seed, identified by point_id, as in C++.

A campaign archive lists its planned jobs in /campaign/jobs and its seed-pooled statistics per
point in /campaign/table; a run file holds one run, hence one point and no table."""

import json
import math
from dataclasses import dataclass, field

import numpy as np

from ..stats.pdf import Pdf
from .archive import ArchiveError, is_campaign, open_file, require
from .attributes import strings
from .constants import read_constants
from .runs import read_runs

# A point is the archive's point_id (C++: the hash of every job key but the seed); its values are
# not its identity. A regime (the physics) groups the points that differ only in method: they
# share these job keys, exactly, and every other key but the seed is the method. The grain counts
# follow phi (Table I's for its phi values), so a sweep varies, and a figure's axes and a claim's
# physics name, REGIME_AXES alone.
REGIME_AXES = ("phi", "mu_d_pb", "mu_s_pb")
GRAIN_COUNTS = ("n_large", "n_small")
REGIME_KEYS = REGIME_AXES + GRAIN_COUNTS

JOBS = "campaign/jobs"
TABLE = "campaign/table"
POOLED_PDFS = ("velocity_pdf", "force_pdf")
# What adds to a table what it was written without: a re-analysis rewrites it from the series.
REWRITE_TABLE = ("`stickslip analyze FILE -o NEW` writes them for an archive with its series, "
                 "`stickslip slim COPY -o NEW` for a slim copy")


@dataclass
class PlannedJob:
    job_id: str
    job: dict          # the fully resolved job, as the run will store it
    point_id: str


@dataclass
class Point:
    point_id: str
    job: dict                                   # every job key but the seed
    job_ids: list = field(default_factory=list)    # its planned jobs, in sweep order
    runs: list = field(default_factory=list)       # its stored runs
    table: dict = field(default_factory=dict)      # its /campaign/table row; empty without one
    # Seed-pooled PDFs from the table, pooled by C++ under one rule (analysis/seed_aggregate.h,
    # PoolAllSamples): the density of all the point's samples, so its bins integrate to the share
    # in range, and outside[name] the share beyond the range. A table written before that rule
    # holds only the in-range pool: its PDFs integrate to 1 in range and outside is NaN.
    pdfs: dict = field(default_factory=dict)
    outside: dict = field(default_factory=dict)

    @property
    def done_runs(self):
        return [r for r in self.runs if r.done]

    def value(self, key):
        return self.job[key]


def read_planned_jobs(h5):
    """/campaign/jobs in sweep order."""
    require(h5, [f"{JOBS}/job_id", f"{JOBS}/job_json", f"{JOBS}/point_id"], "campaign archive")
    group = h5[JOBS]
    return [PlannedJob(job_id, json.loads(text), point_id) for job_id, text, point_id
            in zip(strings(group["job_id"]), strings(group["job_json"]), strings(group["point_id"]))]


def pooled_datasets(table, name):
    """(density rows, outside shares or None) of the pooled PDF `name`: the one rule's datasets
    (`<name>_pooled`, `<name>_pooled_outside`), or in a table written before them the in-range pool."""
    if f"{name}_pooled" in table and f"{name}_pooled_outside" in table:
        return table[f"{name}_pooled"][()], np.asarray(table[f"{name}_pooled_outside"][()], dtype=float)
    return table[name][()], None


def read_table(h5):
    """{point_id: (scalar columns, pooled PDFs, their shares outside)} from /campaign/table."""
    names = ["point_id"] + [f"{p}{suffix}" for p in POOLED_PDFS for suffix in ("", "_edges")]
    require(h5, [f"{TABLE}/{n}" for n in names], "campaign archive")
    table = h5[TABLE]
    ids = strings(table["point_id"])
    if not ids:
        return {}
    columns = {name: np.asarray(ds[()], dtype=float) for name, ds in table.items()
               if ds.ndim == 1 and ds.dtype.kind in "iuf" and not name.endswith("_edges")
               and not name.endswith("_outside")}
    edges = {p: np.asarray(table[f"{p}_edges"][()], dtype=float) for p in POOLED_PDFS}
    stored = {p: pooled_datasets(table, p) for p in POOLED_PDFS}
    densities = {p: np.asarray(stored[p][0], dtype=float).reshape(len(ids), -1) for p in POOLED_PDFS}
    rows = {}
    for i, point_id in enumerate(ids):
        scalars = {name: float(values[i]) for name, values in columns.items()}
        pdfs, outside = {}, {}
        for p in POOLED_PDFS:
            density = densities[p][i]
            share = math.nan if stored[p][1] is None else float(stored[p][1][i])
            # A point without done runs pools to NaN; one with no samples in range, to zeros.
            if np.all(np.isfinite(density)) and (np.any(density > 0) or share > 0):
                pdfs[p], outside[p] = Pdf(edges[p], density), share
        rows[point_id] = (scalars, pdfs, outside)
    return rows


def regime_of(job):
    """A job's regime: its REGIME_KEYS values (those it holds), exact."""
    return {k: job[k] for k in REGIME_KEYS if k in job}


def without_seed(job):
    return {k: v for k, v in job.items() if k != "seed"}


def read_points(h5, runs):
    """The file's points in sweep order (a run file: its runs' points), each with its runs."""
    points = {}
    if is_campaign(h5):
        for planned in read_planned_jobs(h5):
            point = points.setdefault(planned.point_id,
                                      Point(planned.point_id, without_seed(planned.job)))
            point.job_ids.append(planned.job_id)
        for point_id, (scalars, pdfs, outside) in read_table(h5).items():
            if point_id in points:
                point = points[point_id]
                point.table, point.pdfs, point.outside = scalars, pdfs, outside
    for run in runs:
        point = points.setdefault(run.point_id, Point(run.point_id, without_seed(run.job)))
        point.runs.append(run)
        if run.job_id not in point.job_ids:     # a run file: its runs are its jobs
            point.job_ids.append(run.job_id)
    return list(points.values())


def read_campaign(path):
    """(Constants, points) of a campaign archive; ArchiveError when it is none."""
    with open_file(path) as h5:
        if not is_campaign(h5):
            raise ArchiveError(f"{path} is not a campaign archive (no /campaign)")
        return read_constants(h5), read_points(h5, read_runs(h5))


def read_campaigns(paths):
    """(Constants, points) of several campaign archives read as one campaign, as a sweep run in
    stages, one archive each, is: a point stored in several pools their runs (a job stored twice
    counts once, done if either is), and its seed-pooled table, which covers one archive's runs
    only, is dropped. ArchiveError when the archives' constants differ."""
    constants, merged = None, {}
    for path in paths:
        these, points = read_campaign(path)
        if constants is None:
            constants = these
        elif these != constants:
            raise ArchiveError(f"{path}: its /constants differ from those of {paths[0]}")
        for point in points:
            if point.point_id not in merged:
                merged[point.point_id] = point
                continue
            into = merged[point.point_id]
            into.table, into.pdfs, into.outside = {}, {}, {}
            into.job_ids += [j for j in point.job_ids if j not in into.job_ids]
            stored = {r.job_id: i for i, r in enumerate(into.runs)}
            for run in point.runs:
                if run.job_id not in stored:
                    into.runs.append(run)
                elif run.done and not into.runs[stored[run.job_id]].done:
                    into.runs[stored[run.job_id]] = run
    return constants, list(merged.values())
