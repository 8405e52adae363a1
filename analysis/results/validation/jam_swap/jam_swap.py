"""jam_swap.md: the default's jammed run (validation seed 4) against its continuations from its
state at t = 1200 under 5, 10 and 100 velocity iterations. Arguments: the campaign's run file,
then the continuations' run files. Made by rebuild.sh beside it."""

import json
import sys

import h5py
import numpy as np

SLIP = 0.05  # rad the intruder must advance past its angle at the start to count as released


def run(path):
    f = h5py.File(path, "r")
    (r,) = f["runs"].values()
    s = r["series"]
    return (json.loads(r.attrs["job_json"]), r.attrs.get("from_state", ""),
            {n: s[n][:] for n in ("step", "time", "theta_intruder", "omega_intruder", "spring_force")},
            r["analysis"].attrs["omega_threshold"])


def window(series, t0, t1):
    keep = (series["time"] >= t0) & (series["time"] <= t1)
    return {n: v[keep] for n, v in series.items()}


def row(name, series, threshold):
    theta0 = series["theta_intruder"][0]
    advanced = np.flatnonzero(series["theta_intruder"] - theta0 > SLIP)
    released = (f"{series['time'][advanced[0]]:.1f} at {series['spring_force'][advanced[0]]:.0f} m g"
                if advanced.size else "not released")
    return (f"| {name} | {np.mean(series['omega_intruder'] < threshold):.3f} | "
            f"{series['theta_intruder'][-1] - theta0:.4f} | {series['spring_force'].max():.0f} | {released} |")


def main(whole_path, *continuations):
    job, _, whole, threshold = run(whole_path)
    runs = [run(p) for p in continuations]
    t1 = max(r[2]["time"][-1] for r in runs)
    lines = ["# The default's jam, continued under other solvers", "",
             f"The validation's default run of seed 4 (`{whole_path.split('/')[-1]}`: phi {job['phi']}, "
             f"mu_d_pb {job['mu_d_pb']}, 5 velocity iterations) is stuck from about t = 1020 to its end. "
             f"Its state at the save point t = 1200 goes on for {t1 - 1200:.0f} time units under each "
             f"solver below (`stickslip run JOB --from STATE`; made by `analysis/results/validation/jam_swap/rebuild.sh ../campaigns`, about 40 core-minutes). Over t = 1200-{t1:.0f}: the "
             f"fraction of samples below the stick threshold ({threshold} rad per time unit), how far "
             f"the intruder advanced, the largest spring force, and when it first advanced more than "
             f"{SLIP} rad (released).", "",
             "| run | stuck | advance (rad) | max F (m g) | released at t |", "|---|---|---|---|---|"]
    lines.append(row("the campaign's run (5 iterations)", window(whole, 1200.0, t1), threshold))
    for j, _, series, _ in runs:
        lines.append(row(f"from t = 1200, {j['velocity_iterations']} iterations", window(series, 1200.0, t1),
                         threshold))
    same = next((s for j, _, s, _ in runs if j["velocity_iterations"] == job["velocity_iterations"]), None)
    if same is not None:
        w = window(whole, 0.0, same["time"][-1])
        identical = all(np.array_equal(w[n], same[n]) for n in w)
        lines += ["", f"The continuation under the campaign's own method repeats the campaign's run "
                      f"{'bit for bit' if identical else 'NOT bit for bit'} to t = {same['time'][-1]:.0f} "
                      f"(every recorded series; {runs[0][1]})."]
    print("\n".join(lines))


if __name__ == "__main__":
    main(*sys.argv[1:])
