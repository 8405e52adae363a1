"""The tables of jam_swap.md, from campaign runs and their continuations (stickslip run --from)
under other velocity iterations. Made by rebuild.sh beside it:
  jam_swap.py swap TITLE CAMPAIGN_RUN CONTINUATION...   one state, several solvers
  jam_swap.py study TITLE CAMPAIGN_RUN:CONTINUATION...  several states, which lets go first

When the intruder lets go is each run's stored analysis (C++, analysis/stick_release.h): from
its first sample and from each save point, the first sample at which it has advanced 0.05 rad
past its angle there (release_start, release_time, release_force)."""

import json
import math
import sys

import h5py
import numpy as np

# A run analysed before C++ stored the releases.
REANALYSE = ("has no stored releases (analysed before C++ stored them): `stickslip analyze RUN -o NEW`, "
             "with the run's analysis settings, adds them")


def run(path):
    """(job, from_state, series, stick threshold, releases [start, time, force] per row)."""
    f = h5py.File(path, "r")
    (r,) = f["runs"].values()
    s, a = r["series"], r["analysis"]
    if "release_start" not in a:
        sys.exit(f"jam_swap: {path} {REANALYSE}")
    return (json.loads(r.attrs["job_json"]), r.attrs.get("from_state", ""),
            {n: s[n][:] for n in ("step", "time", "theta_intruder", "omega_intruder", "spring_force")},
            a.attrs["omega_threshold"], np.column_stack([a[n][:] for n in ("release_start", "release_time", "release_force")]))


def window(series, t0, t1):
    keep = (series["time"] >= t0) & (series["time"] <= t1)
    return {n: v[keep] for n, v in series.items()}


def release(releases, t0, t1, path):
    """(time, spring force) of the stored release from the save point t0 if it comes by t1, else
    None. A continuation holds the series of the run it goes on from, so it too is read from t0."""
    rows = releases[releases[:, 0] == t0]
    if len(rows) != 1:
        sys.exit(f"jam_swap: {path} stores no release from the save point t = {t0} (its starts: {releases[:, 0]})")
    _, time, force = rows[0]
    return (time, force) if time <= t1 else None   # NaN (never released) <= t1 is false


def row(name, series, threshold, r):
    theta0 = series["theta_intruder"][0]
    released = f"{r[0]:.1f}, at {r[1]:.0f} m g" if r else "not released"
    return (f"| {name} | {np.mean(series['omega_intruder'] < threshold):.3f} | "
            f"{series['theta_intruder'][-1] - theta0:.4f} | {series['spring_force'].max():.0f} | {released} |")


def start_time(from_state, dt):
    return int(from_state.rsplit(" ", 1)[1]) * dt   # from_state: "job ID at step N"


def swap(title, whole_path, *continuations):
    job, _, whole, threshold, releases = run(whole_path)
    runs = [run(p) for p in continuations]
    t0 = start_time(runs[0][1], job["dt"])
    t1 = max(r[2]["time"][-1] for r in runs)
    vi = job["velocity_iterations"]
    lines = [f"## {title}", "",
             f"The campaign's run `{whole_path.split('/')[-1]}` (phi {job['phi']}, mu_d_pb {job['mu_d_pb']}, "
             f"seed {job['seed']}, {vi} velocity iterations), and its state at the save point t = {t0:.0f} "
             f"continued to t = {t1:.0f} under other iterations ({runs[0][1]}).", "",
             "| run | stuck | advance (rad) | max F (m g) | released at t |", "|---|---|---|---|---|",
             row(f"the campaign's run ({vi} iterations)", window(whole, t0, t1), threshold,
                 release(releases, t0, t1, whole_path))]
    for (j, _, series, _, own), path in zip(runs, continuations):
        lines.append(row(f"from t = {t0:.0f}, {j['velocity_iterations']} iterations", window(series, t0, t1), threshold,
                         release(own, t0, t1, path)))
    same = next((s for j, _, s, _, _ in runs if j["velocity_iterations"] == vi), None)
    if same is not None:
        w = window(whole, 0.0, same["time"][-1])
        identical = all(np.array_equal(w[n], same[n]) for n in w)
        lines += ["", f"The continuation under the campaign's own {vi} iterations repeats the campaign's run "
                      f"{'bit for bit' if identical else 'NOT bit for bit'} to t = {same['time'][-1]:.0f} "
                      f"(every recorded series)."]
    print("\n".join(lines + [""]))


def first_to_let_go(a, b):
    """Of two releases (time, force) or None, the campaign run's a and the continuation's b."""
    if a is None and b is None:
        return "neither"
    if b is None or (a is not None and a[0] < b[0]):
        return "campaign"
    return "continued" if a is None or b[0] < a[0] else "together"


def sign_test(n, k):
    """The two-sided sign test of k of n decided states against an even split."""
    if n == 0:
        return "No state decides between them."
    p = min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2**n)
    return (f"Of the {n} states that decide, a split this uneven or more comes by chance with "
            f"probability {p:.2f} if each solver were as likely to let go first (two-sided sign test).")


def mean_gaps(gaps):
    """The continuation's release time and force minus the campaign run's: mean and its standard
    error over the states where both let go."""
    if len(gaps) < 2:
        return ""
    g = np.array(gaps)
    mean, se = g.mean(axis=0), g.std(axis=0, ddof=1) / np.sqrt(len(g))
    return (f"Over the {len(g)} states where both let go, the continuation let go "
            f"{mean[0]:+.1f} ± {se[0]:.1f} time units after the campaign's run, under "
            f"{mean[1]:+.0f} ± {se[1]:.0f} m g more force (mean ± standard error).")


def study(title, *pairs):
    """pairs: WHOLE:CONTINUATION, a campaign run and one continuation of its state under other
    iterations. Which lets go first, and under what force."""
    lines = [f"## {title}", "",
             "| seed | from t | stuck then | F then (m g) | campaign's run: released at t, F | continued: released at t, F | first to let go |",
             "|---|---|---|---|---|---|---|"]
    earlier = {"campaign": 0, "continued": 0, "together": 0, "neither": 0}
    gaps = []   # (release time, release force), continued minus the campaign's, where both let go
    for pair in pairs:
        whole_path, cont_path = pair.split(":")
        job, _, whole, threshold, releases = run(whole_path)
        cjob, origin, cont, _, own = run(cont_path)
        t0 = start_time(origin, job["dt"])
        t1 = cont["time"][-1]
        a, b = release(releases, t0, t1, whole_path), release(own, t0, t1, cont_path)
        first = first_to_let_go(a, b)
        earlier[first] += 1
        if a and b:
            gaps.append((b[0] - a[0], b[1] - a[1]))
        fmt = lambda r: f"{r[0]:.1f}, {r[1]:.0f} m g" if r else f"not by {t1:.0f}"
        then = window(whole, t0, t0)
        stuck = "yes" if then["omega_intruder"][0] < threshold else "no"
        lines.append(f"| {job['seed']} | {t0:.0f} | {stuck} | {then['spring_force'][0]:.0f} | {fmt(a)} | {fmt(b)} | {first} |")
    vi = (job["velocity_iterations"], cjob["velocity_iterations"])
    n, k = earlier["campaign"] + earlier["continued"], min(earlier["campaign"], earlier["continued"])
    lines += ["", f"The campaign's run ({vi[0]} iterations) let go first from {earlier['campaign']}, "
                  f"the continuation ({vi[1]} iterations) from {earlier['continued']}, both at the same "
                  f"sample from {earlier['together']}, neither within the window from {earlier['neither']} "
                  f"of {len(pairs)} states. {sign_test(n, k)} {mean_gaps(gaps)}", ""]
    print("\n".join(lines))


if __name__ == "__main__":
    {"swap": swap, "study": study}[sys.argv[1]](*sys.argv[2:])
