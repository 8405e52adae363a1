"""A run's force rise in its sticks (stats/stick_rise.py): measured from its series, or, once
they are gone, as its slim copy (stickslip slim, store/slim_copy.h) kept it."""

import json

import numpy as np

from ..stats.stick_rise import stick_rises
from .attributes import text

# The dataset a slim copy keeps in each run group: a row (slope / (K omega / r), R^2) per stick.
KEPT = "stick_rise"


def run_stick_rises(group, constants):
    """(ratios, R^2) over the sticks of the run group; None when it has neither the series nor
    the kept rises."""
    series = group.get("series")
    if series is None or "time" not in series or "spring_force" not in series or "analysis/sticks" not in group:
        kept = group.get(KEPT)
        return None if kept is None else (kept[:, 0], kept[:, 1])
    job = json.loads(text(group.attrs["job_json"]))
    stuck_rate = constants.spring_constant * constants.drive_omega / job["cell"]["intruder_orbit_radius"]
    return stick_rises(np.asarray(series["time"][()], dtype=float).reshape(-1),
                       np.asarray(series["spring_force"][()], dtype=float).reshape(-1),
                       group["analysis/sticks"][()], stuck_rate)
