"""How fast the grains come to rest after a slip: the paper's reading of its transition near
mu_d_pb 0.1 ("particle motion is damped strongly enough" above it; below it "particles do not
quickly come to rest after a slip event").

Between two consecutive sticks (a slip and what follows it) the grains' kinetic energy peaks;
its ring-down is the time from that peak until it first falls below a tenth of it. A gap whose
energy never falls that far rings down until the next stick. What the intruder does in the gap
is its share of samples within half the drive speed of it: the paper's intermittent flow."""

import numpy as np


def slip_ringdowns(time, kinetic_energy, omega_intruder, drive_omega, sticks):
    """Rows (ring-down time, gap length, peak kinetic energy, share near the drive speed), one per
    gap between consecutive sticks [start, end] holding at least 2 samples."""
    rows = []
    sticks = np.asarray(sticks, dtype=float).reshape(-1, 2)
    for gap_start, gap_end in zip(sticks[:-1, 1], sticks[1:, 0]):
        inside = (time >= gap_start) & (time < gap_end)
        if inside.sum() < 2:
            continue
        t, k = time[inside], kinetic_energy[inside]
        peak = int(np.argmax(k))
        below = np.nonzero(k[peak:] < k[peak] / 10)[0]
        end = t[peak + below[0]] if len(below) else gap_end
        near_drive = np.mean(np.abs(omega_intruder[inside] - drive_omega) < drive_omega / 2)
        rows.append((end - t[peak], gap_end - gap_start, k[peak], near_drive))
    return np.array(rows, dtype=float).reshape(-1, 4)
