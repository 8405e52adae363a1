#!/usr/bin/env python3
"""How fast the grains come to rest after a slip, per run of a campaign archive, run file or
slim copy, as its stored analysis has it.
  studies/paper_reduced/slip_ringdown.py ../campaigns/mu_d_reduced.h5
Between two consecutive sticks of the run's analysis, the ring-down of the grains' kinetic energy
(computed by C++, analysis/slip_ringdown.h, and stored per gap in the run's analysis:
ringdown_time, ringdown_gap, with the run's quartiles, median peak and share as attributes), set
beside the gap between the sticks, the share of the gaps' samples with the intruder within half
the drive speed of it, and 1/mu_d_pb, the time the base alone takes to stop a grain sliding at
sqrt(g d). Prints a markdown table, one row per run, by mu_d_pb, mu_s_pb, phi, seed, with the job
id's first 8 digits."""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "analysis"))
from stickslip_plots.read.archive import open_file  # noqa: E402
from stickslip_plots.read.runs import read_runs  # noqa: E402


def quartiles(stats, name):
    return f"{stats[name + '_median']:.1f} [{stats[name + '_q1']:.1f}, {stats[name + '_q3']:.1f}]"


def main(path):
    with open_file(path) as h5:
        runs = read_runs(h5)
    stored = [r for r in runs if "ringdown_time" in r.events]
    without = sorted(r.job_id for r in runs if "ringdown_time" not in r.events)
    stored.sort(key=lambda r: (r.job["mu_d_pb"], r.job["mu_s_pb"], r.job["phi"], r.seed, r.job_id))
    print("| phi | mu_d_pb | mu_s_pb | seed | gaps | ring-down, median [quartiles] | "
          "gap between sticks | peak kinetic energy (m g d) | in the gaps near the drive speed | "
          "1/mu_d_pb | job |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in stored:
        job, gaps = r.job, len(r.events["ringdown_time"])
        # The gaps' share near the drive speed, over all their samples: weighted by gap length.
        cells = ([quartiles(r.stats, "ringdown"), quartiles(r.stats, "ringdown_gap"),
                  f"{r.stats['ringdown_peak_energy_median']:.3g}", f"{r.stats['ringdown_near_drive_share']:.2f}"]
                 if gaps else ["-"] * 4)
        base = f"{1 / job['mu_d_pb']:.1f}" if job["mu_d_pb"] > 0 else "-"
        print(f"| {job['phi']:g} | {job['mu_d_pb']:g} | {job['mu_s_pb']:g} | {job['seed']} | "
              f"{gaps} | " + " | ".join(cells) + f" | {base} | {r.job_id[:8]} |")
    if without:
        print(f"\nWithout a stored ring-down (no analysis, or analysed before C++ stored it), so not "
              f"in the table: {len(without)} run(s), {', '.join(without)}. `stickslip analyze FILE -o NEW` "
              "stores it for a file that still has its series.")


if __name__ == "__main__":
    main(sys.argv[1])
