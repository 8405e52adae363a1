#!/usr/bin/python3
"""The frozen Python values of the statistics moved to C++ (issue 37, "Statistics once"), for
statistics_moved_test.cpp. Run once, with the package as it was before the move:

    git archive dd1fe3d | tar -x -C OLD
    freeze_old_python_statistics.py OLD ARCHIVE > moved_statistics_python.json

ARCHIVE is moved_statistics.h5 beside this file: the C++ analysis of a small campaign (two
points, two seeds each; sweep below), re-analysed by `stickslip analyze` under settings that give
every run sticks, gaps and samples beyond the PDFs' ranges (moved_statistics_settings.json). Each
value is computed by the old Python function on the runs' series and stored analysis:
  stick_rise      read/stick_rise.py run_stick_rises; figures/point_table.py rise_of per point
  slip_ringdown   stats/slip_ringdown.py slip_ringdowns; results/paper_reduced/slip_ringdown.py's
                  per-run summary (quartiles, median peak, gap-weighted share near the drive)
  release         results/validation/jam_swap/jam_swap.py release(window(series, t0, end)), from
                  the run's first sample and each save point
  pooled PDFs     stats/pdf.py pooled(run_pdf(run, name) for the point's done runs)
  force_p10/p90   claims/points.py seed_error(done, name)"""

import importlib.util
import json
import sys

import h5py
import numpy as np

old, archive = sys.argv[1], sys.argv[2]
sys.path.insert(0, f"{old}/analysis")
from stickslip_plots.claims.points import seed_error  # noqa: E402
from stickslip_plots.figures.point_table import rise_of  # noqa: E402
from stickslip_plots.read.constants import read_constants  # noqa: E402
from stickslip_plots.read.points import read_campaign  # noqa: E402
from stickslip_plots.read.stick_rise import run_stick_rises  # noqa: E402
from stickslip_plots.stats.pdf import pooled, run_pdf  # noqa: E402
from stickslip_plots.stats.slip_ringdown import slip_ringdowns  # noqa: E402

spec = importlib.util.spec_from_file_location("jam_swap", f"{old}/analysis/results/validation/jam_swap/jam_swap.py")
jam_swap = importlib.util.module_from_spec(spec)
spec.loader.exec_module(jam_swap)


def plain(x):
    return [None if not np.isfinite(v) else float(v) for v in np.asarray(x, dtype=float).reshape(-1)]


def ringdown_summary(r):
    if not len(r):
        return None
    q = lambda x: plain(np.percentile(x, [25, 50, 75]))
    return {"ringdown": q(r[:, 0]), "gap": q(r[:, 1]), "peak_energy_median": float(np.median(r[:, 2])),
            "near_drive": float(np.average(r[:, 3], weights=r[:, 1]))}


out = {"runs": {}, "points": {}}
with h5py.File(archive, "r") as h5:
    constants = read_constants(h5)
    for job_id, group in h5["runs"].items():
        s = group["series"]
        series = {n: s[n][()] for n in ("step", "time", "theta_intruder", "omega_intruder", "spring_force")}
        ratios, r2 = run_stick_rises(group, constants)
        rings = slip_ringdowns(s["time"][()], s["kinetic_energy"][()], s["omega_intruder"][()],
                               constants.drive_omega, group["analysis/sticks"][()])
        job = json.loads(group.attrs["job_json"])
        dt, every = job["dt"], job["save_interval"]
        starts = [series["time"][0]] + [k * every * dt for k in range(1, int(series["step"][-1] // every) + 1)]
        releases = []
        for t0 in starts:
            r = jam_swap.release(jam_swap.window(series, t0, np.inf))
            first = jam_swap.window(series, t0, np.inf)["time"][0]
            releases.append([float(first)] + ([float(r[0]), float(r[1])] if r else [None, None]))
        out["runs"][job_id] = {"stick_rise_ratio": plain(ratios), "stick_rise_r2": plain(r2),
                               "ringdown": [plain(row) for row in rings], "ringdown_summary": ringdown_summary(rings),
                               "releases": releases}
_, points = read_campaign(archive)
for point in points:
    done = point.done_runs
    entry = {"runs": sorted(r.job_id for r in done),
             "force_p10_se": seed_error(done, "force_p10"), "force_p90_se": seed_error(done, "force_p90")}
    for name in ("velocity_pdf", "force_pdf"):
        pdf = pooled([run_pdf(r, name) for r in done])
        entry[name] = {"edges": plain(pdf.edges), "density": plain(pdf.density)}
    ratios = [x for r in done for x in out["runs"][r.job_id]["stick_rise_ratio"]]
    r2 = [np.nan if x is None else x for r in done for x in out["runs"][r.job_id]["stick_rise_r2"]]
    entry["stick_rise"] = {k: (None if not np.isfinite(v) else v) for k, v in rise_of(ratios, r2).items()}
    out["points"][point.point_id] = entry
json.dump(out, sys.stdout, indent=1)
print()
