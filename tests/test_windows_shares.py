"""`stickslip windows`' below_threshold_fraction and near_drive_fraction (C++,
analysis/window_statistics.h) against the formula of the Python script they replaced
(studies/paper_reduced/stuck_by_half_revolution.py, deleted when the shares moved to C++), on a
committed archive with series: studies/model/runs/author_conventions_phi0648.h5 (2 runs of 2.5
revolutions). The script windowed by time / revolution_time, C++ by theta_drive / 2 pi: the same
samples fall in each window, and the shares agree to the 4 decimals C++ prints."""

import csv
import io
import os

import h5py
import numpy as np

from conftest import ROOT, run, stickslip_binary

ARCHIVE = os.path.join(ROOT, "studies/model/runs/author_conventions_phi0648.h5")


def windows(*options):
    proc = run([stickslip_binary(), "windows", ARCHIVE, *options, "--csv"])
    assert proc.returncode == 0, proc.stderr
    return list(csv.DictReader(io.StringIO(proc.stdout)))


def old_script_shares(omega, threshold, drive):
    """stuck_by_half_revolution.py's share(), unrounded: below the stick threshold, near the drive."""
    return np.mean(np.abs(omega) < threshold), np.mean(np.abs(omega - drive) < drive / 2)


def test_the_windows_shares_are_the_deleted_scripts():
    halves, analysed = windows("--window", "0.5"), windows("--from", "1", "--window", "10")
    checked = 0
    with h5py.File(ARCHIVE, "r") as h5:
        drive = float(h5["constants/drive_omega"][()])
        revolution = float(h5["constants/revolution_time"][()])
        for id_, run_group in h5["runs"].items():
            series = run_group["series"]
            turns = series["time"][()] / revolution
            omega = series["omega_intruder"][()]
            threshold = float(run_group["analysis"].attrs["omega_threshold"])
            skip = float(run_group["analysis"].attrs["skip_revolutions"])
            name = f"author_conventions_phi0648.h5:{id_}"
            expected = [(lo, omega[(turns >= lo) & (turns < lo + 0.5)])
                        for lo in np.arange(0.0, np.round(turns.max() * 2) / 2, 0.5)]
            expected.append((skip, omega[turns >= skip]))
            rows = [r for r in halves if r["run"] == name] + [r for r in analysed if r["run"] == name]
            assert len(rows) == len(expected) == 6, (name, len(rows))
            for row, (lo, v) in zip(rows, expected):
                assert float(row["revolution_begin"]) == lo
                assert int(row["samples"]) == v.size
                below, near = old_script_shares(v, threshold, drive)
                assert row["below_threshold_fraction"] == f"{below:.4f}", (name, lo)
                assert row["near_drive_fraction"] == f"{near:.4f}", (name, lo)
                checked += 1
    assert checked == 12
