#!/usr/bin/python3
"""The model study's screen: every candidate of a screen file goes on from each packing's kept
steady state (campaign --keep-states), one change at a time, then one table of window
statistics (stickslip windows) over the same window for the candidates and the reference.

    studies/model/screen.py SCREEN.json CAMPAIGN_DIR [--lanes N] [--dry-run]

Continuations land in CAMPAIGN_DIR/screen/NAME/CANDIDATE_sSEED.h5 (written whole by
`stickslip run`, so a stopped screen resumes by running only what is missing), beside
as_built_sSEED.h5, a link to the reference; the windows go to stdout as CSV (screen_table.py
makes the ranking table of them). Nothing here computes a statistic: the windows come from `stickslip windows`.
"""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
BIN = os.environ.get("STICKSLIP_BIN", os.path.join(TOP, "build", "stickslip"))
STEPS_PER_REVOLUTION = 1454441  # at dt 0.001 (stickslip's StepsForRevolutions)


def planned_jobs(sweep_path):
    """(job_id, seed) of the base sweep, from its --dry-run listing."""
    out = subprocess.run([BIN, "campaign", sweep_path, "-o", "/dev/null/x.h5", "--dry-run"],
                         capture_output=True, text=True, check=True).stdout
    jobs = []
    for line in out.splitlines():
        m = re.match(r"^([0-9a-f]{16})\s+\S+\s+\S+\s+\S+\s+(\d+)\s", line)
        if m:
            jobs.append((m.group(1), int(m.group(2))))
    return jobs


def reference(runs_dir, job_id, end):
    """The campaign's own run over the window: its run file once it is done, else the first kept
    state at or after the window's end (a state holds the series to its step)."""
    run = os.path.join(runs_dir, f"{job_id}.h5")
    if os.path.exists(run):
        return run
    kept = sorted((int(m.group(1)), f) for f in os.listdir(runs_dir)
                  if (m := re.match(rf"{job_id}\.state-(\d+)\.h5$", f)) and int(m.group(1)) >= end)
    return os.path.join(runs_dir, kept[0][1]) if kept else run


def job_of(sweep, seed, changes, steps):
    """The base sweep's job for `seed` (one grid), with the candidate's changes and length."""
    (grid,) = sweep["grids"]
    job = dict(sweep["defaults"], **grid, seed=seed, **changes)
    job.pop("revolutions", None)
    job["steps"] = steps
    return job


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("screen")
    parser.add_argument("campaign_dir")
    parser.add_argument("--lanes", type=int, default=2)
    parser.add_argument("--dry-run", action="store_true", help="list the continuations and their states; run nothing")
    args = parser.parse_args()
    screen = json.load(open(args.screen))
    base_path = os.path.join(os.path.dirname(os.path.abspath(args.screen)), screen["base_sweep"])
    base = json.load(open(base_path))
    start = int(screen["start_step"])
    end = start + round(screen["revolutions"] * STEPS_PER_REVOLUTION)
    runs_dir = os.path.join(args.campaign_dir, base["name"] + ".h5.runs")
    out_dir = os.path.join(args.campaign_dir, "screen", screen["name"])
    os.makedirs(out_dir, exist_ok=True)

    tasks, missing = [], []
    for job_id, seed in planned_jobs(base_path):
        state = os.path.join(runs_dir, f"{job_id}.state-{start}.h5")
        # The reference under the name a candidate would have: as_built_sSEED.h5.
        link = os.path.join(out_dir, f"as_built_s{seed}.h5")
        if os.path.lexists(link):
            os.remove(link)
        os.symlink(os.path.abspath(reference(runs_dir, job_id, end)), link)
        if not os.path.exists(state):
            missing.append(state)
        for name, changes in screen["candidates"].items():
            out = os.path.join(out_dir, f"{name}_s{seed}.h5")
            job_path = out[:-3] + ".json"
            json.dump(job_of(base, seed, changes, end), open(job_path, "w"), indent=1)
            if not os.path.exists(out):
                tasks.append((job_path, out, state))
    if missing:
        sys.exit("screen: no kept state " + ", ".join(missing) + " (run the steady-state campaign first)")
    if args.dry_run:
        for job_path, out, state in tasks:
            print(f"{os.path.basename(out)} from {os.path.basename(state)} to step {end}")
        print(f"{len(tasks)} continuation(s) to run, each {end - start} steps")
        return

    def run(task):
        job_path, out, state = task
        log = out[:-3] + ".log"
        with open(log, "w") as f:
            rc = subprocess.call(["nice", "-n", "19", BIN, "run", job_path, "-o", out, "--from", state],
                                 stdout=f, stderr=subprocess.STDOUT)
        return out, rc

    with concurrent.futures.ThreadPoolExecutor(args.lanes) as pool:
        for out, rc in pool.map(run, tasks):
            print(f"screen: {os.path.basename(out)}: exit {rc}", file=sys.stderr)

    # One window over the continuation's span, for every candidate and the reference.
    revolution = start / STEPS_PER_REVOLUTION
    files = sorted(os.path.join(out_dir, f) for f in os.listdir(out_dir)
                   if f.endswith(".h5") and os.path.exists(os.path.join(out_dir, f)))
    subprocess.run([BIN, "windows", *files, "--from", f"{revolution:.6f}", "--window", str(screen["revolutions"]),
                    "--csv"], check=True)


if __name__ == "__main__":
    main()
