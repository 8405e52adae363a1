"""The spring force during sticks, the paper's "increases approximately linearly with time".

A stuck intruder loads the spring at K omega / r (drive angular speed omega, torsion constant K,
orbit radius r); one creeping at omega_c during the stick, at K (omega - omega_c) / r. Per stick:
the least-squares slope of force against time, over K omega / r, and R^2, the fraction of the
force's variance about its mean that the line explains."""

import math

import numpy as np


def stick_rises(time, force, sticks, stuck_rate):
    """(slope / stuck_rate, R^2) per stick [start, end] holding at least 3 samples."""
    ratios, r2 = [], []
    for start, end in np.asarray(sticks, dtype=float).reshape(-1, 2):
        inside = (time >= start) & (time <= end)
        if inside.sum() < 3:
            continue
        t, f = time[inside], force[inside]
        slope, intercept = np.polyfit(t, f, 1)
        spread = float(((f - f.mean()) ** 2).sum())
        residual = float(((f - slope * t - intercept) ** 2).sum())
        ratios.append(slope / stuck_rate)
        r2.append(1.0 - residual / spread if spread > 0 else math.nan)
    return np.array(ratios), np.array(r2)
