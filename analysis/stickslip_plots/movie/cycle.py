"""Which samples and snapshots make one stick-slip cycle: a detected stick, from its start,
through the slip that follows, to the start of the next stick (or the end of the run)."""

from dataclasses import dataclass

import numpy as np


@dataclass
class Cycle:
    number: int            # 1 = the run's first detected stick
    start: float           # stick start, sqrt(d/g)
    stick_end: float       # stick end = slip start
    end: float             # next stick's start, or the run's last sample
    complete: bool         # a next stick ends it (not the end of the run)


def cycles(sticks, run_end):
    """One cycle per detected stick ([n, 2] start, end times)."""
    sticks = np.asarray(sticks, dtype=float).reshape(-1, 2)
    out = []
    for i, (start, end) in enumerate(sticks):
        following = i + 1 < len(sticks)
        out.append(Cycle(i + 1, float(start), float(end),
                         float(sticks[i + 1, 0]) if following else float(run_end), following))
    return out


def choose(found, number=None):
    """Cycle `number` (1-based), or by default the first complete one, else the first."""
    if not found:
        raise ValueError("the run has no detected stick (analysis/sticks is empty): no cycle")
    if number is not None:
        if not 1 <= number <= len(found):
            raise ValueError(f"no cycle {number}: the run has {len(found)} detected stick(s)")
        return found[number - 1]
    return next((c for c in found if c.complete), found[0])


def sample_of(series_steps, steps):
    """The series index recorded at each step; ValueError naming a step without one."""
    series_steps = np.asarray(series_steps)
    steps = np.asarray(steps)
    index = np.searchsorted(series_steps, steps)
    inside = index < series_steps.size
    matched = inside & (series_steps[np.minimum(index, series_steps.size - 1)] == steps)
    if not matched.all():
        step = int(steps[~matched][0])
        raise ValueError(f"no series sample at step {step}: snapshots must fall on recorded "
                         f"samples (snapshot_interval a multiple of record_interval)")
    return index


def frames(cycle, snapshot_steps, series_steps, series_time):
    """Indices of the snapshots inside the cycle [start, end], and their series samples."""
    series_time = np.asarray(series_time)
    window = np.asarray(series_steps)[(series_time >= cycle.start) & (series_time <= cycle.end)]
    if window.size == 0:
        raise ValueError(f"cycle {cycle.number} holds no recorded sample")
    snapshot_steps = np.asarray(snapshot_steps)
    chosen = np.flatnonzero((snapshot_steps >= window[0]) & (snapshot_steps <= window[-1]))
    if chosen.size == 0:
        raise ValueError(f"cycle {cycle.number} ({cycle.start:g} to {cycle.end:g}) holds no "
                         f"snapshot")
    return chosen, sample_of(series_steps, snapshot_steps[chosen])
