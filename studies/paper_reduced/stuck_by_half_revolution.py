#!/usr/bin/env python3
"""The stuck fraction and the share of samples near the drive speed, half revolution by half
revolution, per run of a campaign archive (the full archive: its slim copy has no time series).
  studies/paper_reduced/stuck_by_half_revolution.py ../campaigns/mu_d_reduced.h5
Stuck: the share of samples with |omega| below the run's own stick threshold (its analysis'
omega_threshold, 0.04 rad/s in lab units), a little above the analysis' stuck fraction, which
counts only the time in sticks that last its min_stick_duration; near the drive: within half the
drive speed of it. Prints a markdown table, one row per run, by mu_d_pb, mu_s_pb, phi, seed;
its last columns are the window the run's analysis reads (after its skip_revolutions) and the
job id's first 8 digits, which tell apart the settings of one point."""

import pathlib
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "analysis"))
from stickslip_plots.read.series import runs_with_series, without_series_note  # noqa: E402


def share(omega_intruder, threshold, drive):
    return (f"{np.mean(np.abs(omega_intruder) < threshold):.2f} / "
            f"{np.mean(np.abs(omega_intruder - drive) < drive / 2):.2f}")


def main(path):
    with h5py.File(path, "r") as h5:
        omega = float(h5["constants/drive_omega"][()])
        revolution = float(h5["constants/revolution_time"][()])
        rows = []
        runs, without_series = runs_with_series(h5)
        for run, job in runs:
            series = run["series"]
            turns = series["time"][()] / revolution
            w = series["omega_intruder"][()]
            threshold = float(run["analysis"].attrs["omega_threshold"])
            cells = []
            # The last sample falls just short of the last revolution's end: round, not floor.
            for lo in np.arange(0.0, np.round(turns.max() * 2) / 2, 0.5):
                v = w[(turns >= lo) & (turns < lo + 0.5)]
                cells.append(share(v, threshold, omega))
            analysed = w[turns >= float(run["analysis"].attrs["skip_revolutions"])]
            cells.append(share(analysed, threshold, omega))
            rows.append(((job["mu_d_pb"], job["mu_s_pb"], job["phi"], job["seed"], run.name), job,
                         cells + [run.name.split("/")[-1][:8]]))
    rows.sort(key=lambda r: r[0])
    halves = max((len(c) for _, _, c in rows), default=2) - 2
    columns = [f"{i / 2:g}-{i / 2 + 0.5:g}" for i in range(halves)] + ["analysed", "job"]
    print("| phi | mu_d_pb | mu_s_pb | seed | " + " | ".join(columns) + " |")
    print("| --- | --- | --- | --- | " + " | ".join("---" for _ in columns) + " |")
    for _, job, cells in rows:
        print(f"| {job['phi']:g} | {job['mu_d_pb']:g} | {job['mu_s_pb']:g} | {job['seed']} | "
              + " | ".join(cells) + " |")
    if without_series:
        print(without_series_note(without_series))


if __name__ == "__main__":
    main(sys.argv[1])
