#!/usr/bin/python3
"""The run-only candidates' cost per time unit, continued from one kept state side by side.

    studies/model/cost.py STATE.h5 [--steps N] [--repeats R]

Each candidate's job (the steady-state sweep's, with its change) goes on from STATE for N steps
(default 5000), R times (default 3) in turn with the others; its cost is the median CPU time of
its process (user + system, from the kernel's accounting of the finished child) less a 1-step
continuation's (reading the state, writing the file). Prints ms per time unit and the ratio to
the model as built.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BIN = os.environ.get("STICKSLIP_BIN", os.path.join(os.path.dirname(os.path.dirname(HERE)), "build", "stickslip"))
CANDIDATES = {
    "as_built": {},
    "intruder_spin_free": {"intruder_spin": "free"},
    "hold_spring_1e4": {"intruder_hold": "spring", "radial_stiffness": 1.0e4},
    "sleeping": {"sleeping": True},
    "bullets": {"continuous": True, "bullets": True},
    "stopped_grain_spin_zeroed": {"stopped_grain_spin": "zeroed"},
}


def cpu_seconds(cmd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("state")
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    job = json.loads(subprocess.run(["/usr/bin/python3", "-c", "import h5py,sys; print(h5py.File(sys.argv[1])"
                                     ".attrs['job_json'])", args.state], capture_output=True, text=True,
                                    check=True).stdout)
    step = int(subprocess.run(["/usr/bin/python3", "-c", "import h5py,sys; print(int(h5py.File(sys.argv[1])"
                                "['series/step'][-1]))", args.state], capture_output=True, text=True,
                               check=True).stdout)
    dt = job["dt"]
    tmp = tempfile.mkdtemp()

    def command(changes, steps):
        path = os.path.join(tmp, f"job{len(os.listdir(tmp))}.json")
        json.dump(dict(job, **changes, steps=step + steps), open(path, "w"))
        return [BIN, "run", path, "-o", os.path.join(tmp, "out.h5"), "--overwrite", "--from", args.state]

    startup = [cpu_seconds(command({}, 1)) for _ in range(args.repeats)]
    times = {name: [] for name in CANDIDATES}
    for _ in range(args.repeats):
        for name, changes in CANDIDATES.items():
            times[name].append(cpu_seconds(command(changes, args.steps)))
    base = statistics.median(startup)
    per_tu = {n: (statistics.median(t) - base) / (args.steps * dt) * 1e3 for n, t in times.items()}
    print(f"| candidate | ms CPU per time unit | ratio to as built |  (from step {step}, {args.steps} steps, "
          f"median of {args.repeats})")
    print("|---|---|---|")
    for name, ms in per_tu.items():
        print(f"| {name} | {ms:.0f} | {ms / per_tu['as_built']:.2f} |")


if __name__ == "__main__":
    main()
