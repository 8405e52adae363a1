#!/usr/bin/python3
"""What touches the intruder in the steady state, from a run's grain snapshots (a diagnostic of
this study, not a statistic of the product: it reads positions, which no stored analysis holds).

    studies/model/intruder_contacts.py FILE... [--from REVOLUTIONS]

FILE: run files, checkpoints or kept states with snapshots (the steady-state campaigns take one
every 10 time units). At each snapshot after --from (default 2) drive revolutions, a grain
touches the intruder when their centres are within the sum of their radii plus 0.02 d; it is
ahead when the direction to it is within 60 degrees of the intruder's motion (counter-clockwise
tangent), beside (outer or inner) otherwise in front of the perpendicular, behind else. The
intruder's state at the snapshot is the recorded omega against the stick threshold (0.001444 rad
per time unit) and whether the spring pulls. Then: how long each grain stays ahead in contact,
and how far the intruder carries it. Prints a Markdown table.
"""
import argparse
import json

import h5py
import numpy as np

THRESHOLD = 0.001444  # rad per time unit: the paper's 0.04 rad/s
TOUCH = 0.02          # d: contact tolerance beyond the radii
R_INTRUDER = 0.625    # d: the paper's intruder, 1.25 d across
REVOLUTION = 2 * np.pi / 0.00432  # time units: one turn of the paper's drive
STATES = ("moving", "stuck, spring pulling", "stuck, spring slack")


def snapshots(path, first_revolution):
    """Per snapshot after first_revolution: (intruder state, grains ahead (set), counts, intruder
    angle), and first the time units between snapshots."""
    with h5py.File(path, "r") as f:
        run = f if "snapshots" in f else next(iter(f["runs"].values()))
        job = json.loads(run.attrs["job_json"] if "job_json" in run.attrs else f.attrs["job_json"])
        orbit = job["cell"]["intruder_orbit_radius"]
        yield job["snapshot_interval"] * job["dt"]
        s, snap = run["series"], run["snapshots"]
        step, theta, omega, force, time = (s[n][()] for n in ("step", "theta_intruder", "omega_intruder",
                                                            "spring_force", "time"))
        radius = snap["radius"][()]
        for k, at in enumerate(snap["step"][()]):
            i = np.searchsorted(step, at)
            if i >= len(step) or step[i] != at or time[i] < first_revolution * REVOLUTION:
                continue
            centre = orbit * np.array([np.cos(theta[i]), np.sin(theta[i])])
            tangent = np.array([-np.sin(theta[i]), np.cos(theta[i])])
            d = snap["xy"][k].astype(float) - centre
            dist = np.hypot(d[:, 0], d[:, 1])
            touching = np.flatnonzero(dist < radius + R_INTRUDER + TOUCH)
            along = (d[touching] @ tangent) / dist[touching]
            outward = (d[touching] @ (centre / orbit)) / dist[touching]
            beside = np.abs(along) <= 0.5
            counts = (np.sum(along > 0.5), np.sum(beside & (outward > 0)), np.sum(beside & (outward < 0)),
                      np.sum(along < -0.5))
            state = 0 if abs(omega[i]) >= THRESHOLD else (1 if force[i] > 0 else 2)
            yield state, set(touching[along > 0.5]), counts, theta[i]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="+")
    parser.add_argument("--from", dest="first", type=float, default=2.0)
    args = parser.parse_args()
    print("| file | intruder | snapshots | grains touching: ahead / outer / inner / behind | share with a grain ahead |")
    print("|---|---|---|---|---|")
    carried = []
    for path in args.files:
        by_state = {s: [] for s in range(3)}
        ahead_since = {}  # grain -> (intruder angle when it came ahead, snapshots since)
        rows = snapshots(path, args.first)
        interval = next(rows)
        for state, ahead, counts, theta in rows:
            by_state[state].append(counts)
            for g, (theta0, n) in ahead_since.items():
                if g not in ahead:
                    carried.append((n * interval, theta - theta0))
            ahead_since = {g: (ahead_since[g][0], ahead_since[g][1] + 1) if g in ahead_since else (theta, 1)
                           for g in ahead}
        for s, rows in by_state.items():
            v = np.array(rows, dtype=float).reshape(-1, 4)
            mean = " / ".join(f"{x:.2f}" for x in v.mean(axis=0)) if len(v) else "-"
            share = f"{np.mean(v[:, 0] > 0):.2f}" if len(v) else "-"
            print(f"| {path.rsplit('/', 1)[-1]} | {STATES[s]} | {len(v)} | {mean} | {share} |")
    n, angle = np.array(carried, dtype=float).reshape(-1, 2).T
    print(f"\n{len(n)} grains came ahead of the intruder and left; each stayed in contact for a median "
          f"{np.median(n):.0f} time units (mean {n.mean():.0f}, longest {n.max():.0f}) while the "
          f"intruder carried it a median {np.degrees(np.median(angle)):.1f} degrees of its orbit "
          f"({np.median(angle) * 15.8:.1f} d; longest {np.degrees(angle.max()):.0f} degrees).")


if __name__ == "__main__":
    main()
