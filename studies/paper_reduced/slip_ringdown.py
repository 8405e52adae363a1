#!/usr/bin/env python3
"""How fast the grains come to rest after a slip, per run of a campaign archive or run file (the
full archive: its slim copy has no time series).
  studies/paper_reduced/slip_ringdown.py ../campaigns/mu_d_reduced.h5
Between two consecutive sticks of the run's analysis, the ring-down of the grains' kinetic energy
(stickslip_plots/stats/slip_ringdown.py), set beside the gap between the sticks, the share of
the gaps' samples with the intruder within half the drive speed of it, and 1/mu_d_pb, the time
the base alone takes to stop a grain sliding at sqrt(g d). Prints a markdown table, one
row per run, by mu_d_pb, mu_s_pb, phi, seed, with the job id's first 8 digits."""

import pathlib
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "analysis"))
from stickslip_plots.read.series import runs_with_series, without_series_note  # noqa: E402
from stickslip_plots.stats.slip_ringdown import slip_ringdowns  # noqa: E402


def quartiles(x):
    q1, q2, q3 = np.percentile(x, [25, 50, 75])
    return f"{q2:.1f} [{q1:.1f}, {q3:.1f}]"


def main(path):
    rows = []
    with h5py.File(path, "r") as h5:
        drive = float(h5["constants/drive_omega"][()])
        runs, without_series = runs_with_series(h5)
        for run, job in runs:
            series = run["series"]
            r = slip_ringdowns(series["time"][()], series["kinetic_energy"][()],
                               series["omega_intruder"][()], drive, run["analysis/sticks"][()])
            rows.append(((job["mu_d_pb"], job["mu_s_pb"], job["phi"], job["seed"], run.name), job, r))
    rows.sort(key=lambda row: row[0])
    print("| phi | mu_d_pb | mu_s_pb | seed | gaps | ring-down, median [quartiles] | "
          "gap between sticks | peak kinetic energy (m g d) | in the gaps near the drive speed | "
          "1/mu_d_pb | job |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, job, r in rows:
        # The gaps' share near the drive speed, over all their samples: weighted by gap length.
        cells = ([quartiles(r[:, 0]), quartiles(r[:, 1]), f"{np.median(r[:, 2]):.3g}",
                  f"{np.average(r[:, 3], weights=r[:, 1]):.2f}"] if len(r) else ["-"] * 4)
        base = f"{1 / job['mu_d_pb']:.1f}" if job["mu_d_pb"] > 0 else "-"
        print(f"| {job['phi']:g} | {job['mu_d_pb']:g} | {job['mu_s_pb']:g} | {job['seed']} | "
              f"{len(r)} | " + " | ".join(cells) + f" | {base} | {key[-1].split('/')[-1][:8]} |")
    if without_series:
        print(without_series_note(without_series))


if __name__ == "__main__":
    main(sys.argv[1])
