"""Each /runs/<job_id> group as a plain record: its resolved job, status and analysis."""

import json
from dataclasses import dataclass, field

import h5py
import numpy as np

from ..stats.pdf import Pdf
from .archive import ArchiveError, REGENERATE
from .attributes import number, text

# Attributes every reader relies on; a run stored without them predates this reader.
REQUIRED = ("job_json", "point_id", "status", "reason", "reason_code")
PDFS = ("velocity_pdf", "force_pdf")
# Per-event datasets of a run's analysis, computed by C++ (analysis/stick_rise.h, slip_ringdown.h,
# stick_release.h): per stick, per gap between sticks, per save point. Absent from analyses
# stored before them.
EVENTS = ("stick_rise_ratio", "stick_rise_r2", "ringdown_time", "ringdown_gap",
          "ringdown_peak_energy", "ringdown_near_drive", "release_start", "release_time",
          "release_force")


@dataclass
class Run:
    job_id: str
    point_id: str             # hash of the job without its seed: the run's parameter point
    job: dict                 # the resolved job (job_json): every job key with its value
    status: str               # "done" | "failed" | "unstable"
    reason: str               # the message, for people
    reason_code: str          # machine-readable ("nan", "radius", "overlap", ...); "none" if done
    wall_seconds: float
    steps_done: float
    stats: dict = field(default_factory=dict)    # analysis attributes; empty without analysis
    sticks: np.ndarray = None                    # [n, 2] start and end time of each stick
    pdfs: dict = field(default_factory=dict)     # "velocity_pdf" / "force_pdf" -> Pdf
    events: dict = field(default_factory=dict)   # EVENTS name -> 1-D array, those stored

    @property
    def seed(self):
        return int(self.job["seed"])

    @property
    def done(self):
        return self.status == "done"


def read_pdf(group, name):
    """A PDF dataset and its edges, or None when absent or inconsistent."""
    if name not in group or f"{name}_edges" not in group:
        return None
    density = np.asarray(group[name][()], dtype=float).reshape(-1)
    edges = np.asarray(group[f"{name}_edges"][()], dtype=float).reshape(-1)
    if density.size == 0 or edges.size != density.size + 1:
        return None
    return Pdf(edges, density)


def read_run(job_id, group):
    attrs = group.attrs
    missing = [name for name in REQUIRED if name not in attrs]
    if missing:
        raise ArchiveError(f"{group.file.filename}: /runs/{job_id} has no attribute "
                           f"{', '.join(missing)}: {REGENERATE}")
    run = Run(job_id=job_id, point_id=text(attrs["point_id"]),
              job=json.loads(text(attrs["job_json"])), status=text(attrs["status"]),
              reason=text(attrs["reason"]), reason_code=text(attrs["reason_code"]),
              wall_seconds=number(attrs, "wall_seconds"), steps_done=number(attrs, "steps_done"))
    analysis = group.get("analysis")
    if isinstance(analysis, h5py.Group):
        run.stats = {name: number(analysis.attrs, name) for name in analysis.attrs}
        if "sticks" in analysis:
            run.sticks = np.asarray(analysis["sticks"][()], dtype=float).reshape(-1, 2)
        for name in PDFS:
            pdf = read_pdf(analysis, name)
            if pdf is not None:
                run.pdfs[name] = pdf
        for name in EVENTS:
            if name in analysis:
                run.events[name] = np.asarray(analysis[name][()], dtype=float).reshape(-1)
    return run


def read_runs(h5):
    """Every run in the file, in job_id order."""
    runs = h5.get("runs")
    if not isinstance(runs, h5py.Group):
        return []
    return [read_run(job_id, group) for job_id, group in sorted(runs.items())
            if isinstance(group, h5py.Group)]
