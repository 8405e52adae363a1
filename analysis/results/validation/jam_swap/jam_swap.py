"""One table of jam_swap.md: a campaign run against its continuations from its state at a save
point under other velocity iterations. Arguments: a title, the campaign's run file, then the
continuations' run files (stickslip run --from). Made by rebuild.sh beside it."""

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
    released = (f"{series['time'][advanced[0]]:.1f}, at {series['spring_force'][advanced[0]]:.0f} m g"
                if advanced.size else "not released")
    return (f"| {name} | {np.mean(series['omega_intruder'] < threshold):.3f} | "
            f"{series['theta_intruder'][-1] - theta0:.4f} | {series['spring_force'].max():.0f} | {released} |")


def main(title, whole_path, *continuations):
    job, _, whole, threshold = run(whole_path)
    runs = [run(p) for p in continuations]
    t0 = int(runs[0][1].rsplit(" ", 1)[1]) * job["dt"]   # from_state: "job ID at step N"
    t1 = max(r[2]["time"][-1] for r in runs)
    vi = job["velocity_iterations"]
    lines = [f"## {title}", "",
             f"The campaign's run `{whole_path.split('/')[-1]}` (phi {job['phi']}, mu_d_pb {job['mu_d_pb']}, "
             f"seed {job['seed']}, {vi} velocity iterations), and its state at the save point t = {t0:.0f} "
             f"continued to t = {t1:.0f} under other iterations ({runs[0][1]}).", "",
             "| run | stuck | advance (rad) | max F (m g) | released at t |", "|---|---|---|---|---|",
             row(f"the campaign's run ({vi} iterations)", window(whole, t0, t1), threshold)]
    for j, _, series, _ in runs:
        lines.append(row(f"from t = {t0:.0f}, {j['velocity_iterations']} iterations", window(series, t0, t1), threshold))
    same = next((s for j, _, s, _ in runs if j["velocity_iterations"] == vi), None)
    if same is not None:
        w = window(whole, 0.0, same["time"][-1])
        identical = all(np.array_equal(w[n], same[n]) for n in w)
        lines += ["", f"The continuation under the campaign's own {vi} iterations repeats the campaign's run "
                      f"{'bit for bit' if identical else 'NOT bit for bit'} to t = {same['time'][-1]:.0f} "
                      f"(every recorded series)."]
    print("\n".join(lines + [""]))


if __name__ == "__main__":
    main(*sys.argv[1:])
