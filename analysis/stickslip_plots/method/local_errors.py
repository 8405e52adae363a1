"""A run's local errors from its series: overlaps and the intruder's drift off its circle."""

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class LocalErrors:
    overlap_sum: float = 0.0       # of series/max_overlap, for the mean over runs
    overlap_count: int = 0
    overlap_max: float = math.nan
    radius_error: float = math.nan  # max |intruder_radius - orbit radius|; inf if NaN occurred


def local_errors(max_overlap, intruder_radius, orbit):
    """From the series max_overlap and intruder_radius, and the job's orbit radius."""
    errors = LocalErrors()
    overlap = max_overlap[np.isfinite(max_overlap)]
    if overlap.size:
        errors.overlap_sum, errors.overlap_count = float(overlap.sum()), int(overlap.size)
        errors.overlap_max = float(overlap.max())
    finite = intruder_radius[np.isfinite(intruder_radius)]
    if finite.size:
        errors.radius_error = float(np.max(np.abs(finite - orbit)))
    if finite.size < intruder_radius.size:
        errors.radius_error = math.inf
    return errors


def read_local_errors(h5, run):
    series = h5["runs"][run.job_id].get("series")
    read = lambda name: (np.asarray(series[name][()], dtype=float).reshape(-1)  # noqa: E731
                         if series is not None and name in series else np.zeros(0))
    return local_errors(read("max_overlap"), read("intruder_radius"),
                        run.job["cell"]["intruder_orbit_radius"])
