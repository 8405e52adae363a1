#!/usr/bin/python3
"""Random mutations of everything stickslip reads (README, "Hostile input").

    mutation_test.py BUILD/stickslip [--seed N] [--seconds S] [--keep]

Job files (read by `stickslip run`), sweep files and their analysis blocks (`stickslip campaign
--dry-run`, on a copy of a finished campaign) are mutated as text (truncated, bytes flipped,
inserted or deleted, brackets nested 10 to 100 000 deep) and as JSON (a value of another type or
range, a key removed, renamed or added). Run files, archives and checkpoints of a finished or an
interrupted campaign are damaged: truncated, bytes flipped, a block zeroed, or with h5py an
attribute or dataset given another type or shape, or removed. Every case must end without a
crash (no signal, no exit code of 128 or more, no hang) and:
  - refused: a non-zero exit below 128 with a message, and nothing stored changed; or
  - accepted: a valid job runs, a valid sweep lists its jobs; or
  - recovered where the product promises it: a campaign over a damaged run file takes its run
    back from the archive's copy (or reruns it), over
    a damaged archive rebuilds it, over a damaged checkpoint falls back to the one before or the
    start; each ends bit-identical to the uninterrupted campaign, the other run files untouched.
A file may be kept as it is when its damage is in unused bytes (HDF5 files have some) or outside
what the campaign reads back from it; its runs must then equal the reference's. (Run files and the archive's /campaign group carry a
content digest, so any changed value, type or shape is seen; /constants and the root attributes
do not, and compare_archives.py does not compare /constants: a change there would pass unseen.)

Cases are drawn from a seeded random generator (the seed is printed; --seed repeats a run) in a
shuffled order over the kinds, until each kind's quota or the time budget (--seconds, default
75) is spent; past the budget, only until each kind has had 5 cases. Exit 0 when every case
passed; the counts per kind and outcome are printed.
"""
import argparse
import collections
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
COMPARE = [sys.executable, os.path.join(HERE, "compare_archives.py")]
QUOTA = {"job": 40, "sweep": 20, "analysis": 12, "run file": 10, "archive": 10, "checkpoint": 8}
CASE_TIMEOUT = 60  # seconds; a case that takes longer is a hang

CELL = {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
        "outer": {"radius": 10.0, "count": 80, "side": 0.683}, "intruder_orbit_radius": 7.0}
JOB = {"phi": 0.7, "mu_d_pb": 0.2, "mu_s_pb": 0.5, "seed": 1, "steps": 200,
       "velocity_iterations": 10, "position_iterations": 5, "cell": CELL}
ANALYSIS = {"skip_revolutions": 0, "min_stick_duration": 0.5, "velocity_bins": 40, "force_max": 400.0}
SWEEP = {"name": "mutation", "description": "mutation_test.py", "seeds": [1, 2],
         "defaults": {"phi": 0.7, "steps": 1000, "velocity_iterations": 10, "position_iterations": 5,
                      "cell": CELL},
         "grids": [{"mu_d_pb": [0.2, 0.3], "mu_s_pb": 0.5}], "analysis": ANALYSIS}
LONG = {"name": "mutation-checkpoints", "seeds": [1, 2, 3],
        "defaults": {"phi": 0.7, "steps": 6000, "save_interval": 500, "velocity_iterations": 10,
                     "position_iterations": 5, "cell": CELL},
        "grids": [{"mu_d_pb": 0.2, "mu_s_pb": 0.5}], "analysis": ANALYSIS}
# Singleton MPI without its helper daemon: the same code, a third of a second less per start.
ENV = dict(os.environ, OMPI_MCA_ess_singleton_isolated="1")


class CaseFailed(Exception):
    pass


def run(command, cwd=None):
    """(exit code, output) of a command; a hang is a failure."""
    try:
        p = subprocess.run(command, capture_output=True, text=True, errors="replace",
                           timeout=CASE_TIMEOUT, env=ENV, cwd=cwd)
    except subprocess.TimeoutExpired:
        raise CaseFailed(f"hung for {CASE_TIMEOUT} s: {' '.join(command)}")
    return p.returncode, p.stdout + p.stderr


def require_no_crash(rc, output, what):
    if rc < 0 or rc >= 128 or "core dumped" in output or "terminate called" in output:
        raise CaseFailed(f"{what} crashed (exit {rc}): {output[-600:]}")


def require_refusal_or(rc, output, what, accepted=(0,)):
    """No crash; a non-zero exit says why. Returns 'refused' or 'accepted'."""
    require_no_crash(rc, output, what)
    if rc in accepted:
        return "accepted"
    if "stickslip" not in output:
        raise CaseFailed(f"{what} exited {rc} without a message: {output[-600:]}")
    return "refused"


def fingerprint(folder):
    """Every file's name and md5 under folder (the lock file aside)."""
    prints = {}
    for base, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(base, name)
            if not name.endswith(".lock"):
                with open(path, "rb") as f:
                    prints[os.path.relpath(path, folder)] = hashlib.md5(f.read()).hexdigest()
    return prints


def equal_archives(a, b, *flags):
    return subprocess.run(COMPARE + list(flags) + [a, b], capture_output=True, text=True).returncode == 0


# --- Mutations of JSON ------------------------------------------------------------------------

def mutate_text(rng, text):
    data = bytearray(text.encode())
    how = rng.choice(["truncate", "flip", "insert", "delete", "nest", "repeat"])
    at = rng.randrange(len(data))
    if how == "truncate":
        del data[at:]
    elif how == "flip":
        for _ in range(rng.randint(1, 4)):
            data[rng.randrange(len(data))] ^= rng.randint(1, 255)
    elif how == "insert":
        data[at:at] = bytes(rng.choice([b"\0", b"\xff\xfe", b"{", b"]", b",", b'"', b"\\u0000", b"1e999", b"-"]))
    elif how == "delete":
        del data[at:at + rng.randint(1, 8)]
    elif how == "nest":  # a value nested 10 to 100 000 deep, where a value may stand
        depth = rng.choice([10, 17, 100, 1000, 100000])
        colon = text.find(":", at)
        at = colon + 1 if colon >= 0 else at
        data[at:at] = ("[" * depth + "1" + "]" * depth + ",").encode()
    else:
        data[at:at] = data[at:at + rng.randint(1, 40)] * rng.randint(2, 50)
    return f"text {how}", bytes(data)


HOSTILE = [None, True, "7", "", -1, 0, 0.5, 3, 2.5, 1e308, -1e308, 4294967297, 2 ** 63, 18446744073709551615,
           [], {}, [1, 2], {"x": 1}, "\u0000", "é" * 5000]


def nodes(value, path=()):
    """Every (container, key) pair in a JSON value."""
    found = []
    items = value.items() if isinstance(value, dict) else enumerate(value) if isinstance(value, list) else []
    for key, child in items:
        found.append((value, key))
        found.extend(nodes(child, path + (key,)))
    return found


def mutate_tree(rng, value):
    value = json.loads(json.dumps(value))
    places = nodes(value)
    container, key = rng.choice(places)
    how = rng.choice(["retype", "retype", "remove", "rename", "add"])
    if how == "retype":
        container[key] = rng.choice(HOSTILE)
    elif how == "remove":
        del container[key]
    elif how == "rename" and isinstance(container, dict):
        container[key + rng.choice(["_", "s", "X"])] = container.pop(key)
    else:
        target = container[key] if isinstance(container[key], dict) else container
        if isinstance(target, dict):
            target[rng.choice(["bogus", "seed", "phi", "grids", "analysis"])] = rng.choice(HOSTILE)
        else:
            target.append(rng.choice(HOSTILE))
    return f"json {how}", json.dumps(value).encode()


def mutated_json(rng, value):
    return mutate_text(rng, json.dumps(value, indent=1)) if rng.random() < 0.5 else mutate_tree(rng, value)


# --- Damage to HDF5 files ---------------------------------------------------------------------

def damage_bytes(rng, path):
    size = os.path.getsize(path)
    how = rng.choice(["truncate", "flip", "zero block"])
    with open(path, "r+b") as f:
        if how == "truncate":
            f.truncate(rng.randrange(size))
        elif how == "flip":
            for _ in range(rng.randint(1, 8)):
                at = rng.randrange(size)
                f.seek(at)
                byte = f.read(1)[0]
                f.seek(at)
                f.write(bytes([byte ^ rng.randint(1, 255)]))
        else:
            at = rng.randrange(size)
            f.seek(at)
            f.write(b"\0" * min(size - at, rng.choice([8, 64, 512, 4096])))
    return how


def damage_types(rng, path):
    """With h5py: an attribute or a dataset of another type or shape, or an object removed."""
    with h5py.File(path, "r+") as f:
        objects = []
        f.visititems(lambda name, obj: objects.append(name))
        name = rng.choice(objects)
        obj = f[name]
        how = rng.choice(["attribute", "dataset", "remove"] if isinstance(obj, h5py.Dataset) or obj.attrs
                         else ["remove"])
        if how == "attribute" and obj.attrs:
            attr = rng.choice(sorted(obj.attrs))
            old = obj.attrs[attr]
            obj.attrs[attr] = "text" if not isinstance(old, (str, bytes)) else rng.choice([7, 2.5, np.arange(3)])
            return f"attribute {name}@{attr} retyped"
        if how == "dataset" and isinstance(obj, h5py.Dataset):
            data = obj[()]
            del f[name]
            shape = rng.choice(["strings", "int8", "shape"])
            if shape == "strings":
                f.create_dataset(name, data=np.array(["x"] * max(1, np.size(data)), dtype=h5py.string_dtype()))
            elif shape == "int8":
                f.create_dataset(name, data=np.zeros(np.shape(data), dtype=np.int8))
            else:
                f.create_dataset(name, data=np.zeros((np.size(data) + 1,)))
            return f"dataset {name} as {shape}"
        del f[name]
        return f"{name} removed"


def damage(rng, path):
    if rng.random() < 0.5:
        return damage_bytes(rng, path)
    try:
        return damage_types(rng, path)
    except (OSError, KeyError, ValueError, TypeError) as error:  # the file itself refused h5py
        return f"h5py could not damage it ({type(error).__name__}); left as is"


# --- The cases --------------------------------------------------------------------------------

class Mutations:
    def __init__(self, binary, work, rng):
        self.bin, self.work, self.rng = binary, work, rng
        self.counts = collections.Counter()
        self.failures = []
        self.n = 0
        self.how = ""  # the case's mutation, for its failure message

    def path(self, name):
        return os.path.join(self.work, name)

    def write(self, name, data):
        with open(self.path(name), "wb") as f:
            f.write(data if isinstance(data, bytes) else json.dumps(data, indent=1).encode())
        return self.path(name)

    def campaign(self, sweep, folder, *extra):
        return run([self.bin, "campaign", sweep, "-o", os.path.join(folder, "a.h5"), *extra])

    def fresh_copy(self, source):
        self.n += 1
        folder = self.path(f"case{self.n}")
        shutil.copytree(source, folder)
        return folder

    # Set-up: the uninterrupted campaigns, and one stopped with checkpoints left.
    def prepare(self):
        for name, sweep in (("ref", SWEEP), ("long", LONG)):
            os.makedirs(self.path(name))
            rc, out = self.campaign(self.write(f"{name}.json", sweep), self.path(name))
            if rc != 0:
                sys.exit(f"the reference campaign {name} failed: {out[-800:]}")
        # Stopped (SIGTERM) mid-job, after a run was stored and the job had saved twice. The job
        # may end between the look and the signal: then try again.
        for _ in range(10):
            shutil.rmtree(self.path("stopped"), ignore_errors=True)
            os.makedirs(self.path("stopped"))
            p = subprocess.Popen([self.bin, "campaign", self.path("long.json"), "-o", self.path("stopped/a.h5"),
                                  "--checkpoint-seconds", "0.01"], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL, env=ENV, start_new_session=True)
            runs = self.path("stopped/a.h5.runs")
            names = lambda: os.listdir(runs) if os.path.isdir(runs) else []
            while p.poll() is None and not (any(n.endswith(".checkpoint.h5.prev") for n in names())
                                            and any(len(n) == 19 for n in names())):
                time.sleep(0.02)
            p.send_signal(signal.SIGTERM)
            if p.wait(CASE_TIMEOUT) == 3 and any(".checkpoint." in n for n in names()):
                return
        sys.exit("could not stop the checkpoint campaign mid-job with a run stored")

    def json_case(self, kind):
        if kind == "job":
            how, data = mutated_json(self.rng, JOB)
            self.how = how
            job = self.write("job.json", data)
            rc, out = run([self.bin, "run", job, "-o", self.path("job.h5"), "--overwrite"])
            outcome = require_refusal_or(rc, out, "run", accepted=(0, 2))
            if outcome == "accepted" and not os.path.exists(self.path("job.h5")):
                raise CaseFailed(f"run exited {rc} without writing its file")
            return how, outcome
        if kind == "sweep":
            how, data = mutated_json(self.rng, SWEEP)
        else:
            how, analysis = mutated_json(self.rng, ANALYSIS)
            data = json.dumps(SWEEP).replace(json.dumps(ANALYSIS), analysis.decode("utf-8", "replace")).encode()
        self.how = how
        sweep = self.write("sweep.json", data)
        before = fingerprint(self.path("ref"))
        rc, out = self.campaign(sweep, self.path("ref"), "--dry-run")
        if fingerprint(self.path("ref")) != before:
            raise CaseFailed("a dry run changed the stored campaign")
        return how, require_refusal_or(rc, out, "campaign --dry-run")

    def run_file_case(self):
        folder = self.fresh_copy(self.path("ref"))
        runs = os.path.join(folder, "a.h5.runs")
        victim = os.path.join(runs, self.rng.choice(sorted(n for n in os.listdir(runs) if len(n) == 19)))
        how = self.how = damage(self.rng, victim)
        others = {k: v for k, v in fingerprint(runs).items() if k != os.path.basename(victim) and k != "sweep.json"}
        damaged = fingerprint(runs).get(os.path.basename(victim))
        rc, out = self.campaign(self.path("ref.json"), folder)
        after = fingerprint(runs)
        if any(after.get(k) != v for k, v in others.items()):
            raise CaseFailed("another run file changed")
        if require_refusal_or(rc, out, "campaign over a damaged run file") == "refused":
            return how, "refused"
        if after.get(os.path.basename(victim)) == damaged:  # kept: its content digest still matched
            if not equal_archives(victim, self.path("ref/a.h5"), "--single"):
                raise CaseFailed("a run file whose content changed was kept as stored")
            return how, "kept: its run unchanged (damage outside it, or in unused bytes)"
        if not equal_archives(self.path("ref/a.h5"), os.path.join(folder, "a.h5"), "--campaign"):
            raise CaseFailed("the recovered campaign differs from the reference")
        return how, "recovered from the archive or rerun, equal to the reference"

    def archive_case(self):
        folder = self.fresh_copy(self.path("ref"))
        archive = os.path.join(folder, "a.h5")
        how = self.how = damage(self.rng, archive)
        runs = fingerprint(os.path.join(folder, "a.h5.runs"))
        rc, out = run([self.bin, "status", archive])
        status = require_refusal_or(rc, out, "status of a damaged archive")
        rc, out = self.campaign(self.path("ref.json"), folder)
        after = fingerprint(os.path.join(folder, "a.h5.runs"))
        if after != runs:
            changed = sorted(n for n in set(runs) | set(after) if runs.get(n) != after.get(n))
            raise CaseFailed(f"run files changed: {', '.join(changed)}")
        if require_refusal_or(rc, out, "campaign over a damaged archive") == "refused":
            return how, f"status {status}, campaign refused"
        if "rebuilt" in out:
            if not equal_archives(self.path("ref/a.h5"), archive, "--campaign"):
                raise CaseFailed("the rebuilt archive differs from the reference")
            return how, f"status {status}, rebuilt, equal to the reference"
        if not equal_archives(self.path("ref/a.h5"), archive, "--campaign"):
            raise CaseFailed("an archive whose content changed was kept")
        return how, f"status {status}, kept: its runs and campaign unchanged"

    def checkpoint_case(self):
        folder = self.fresh_copy(self.path("stopped"))
        runs = os.path.join(folder, "a.h5.runs")
        victim = os.path.join(runs, self.rng.choice(sorted(n for n in os.listdir(runs) if ".checkpoint." in n)))
        how = self.how = os.path.basename(victim).split(".", 1)[1] + ": " + damage(self.rng, victim)
        stored = {k: v for k, v in fingerprint(runs).items() if len(k) == 19}
        rc, out = self.campaign(self.path("long.json"), folder)
        require_no_crash(rc, out, "campaign over a damaged checkpoint")
        if rc != 0:
            raise CaseFailed(f"a damaged checkpoint stopped the campaign (exit {rc}): {out[-600:]}")
        if any(fingerprint(runs).get(k) != v for k, v in stored.items()):
            raise CaseFailed("a stored run file changed")
        if not equal_archives(self.path("long/a.h5"), os.path.join(folder, "a.h5"), "--campaign"):
            raise CaseFailed("the campaign resumed over a damaged checkpoint differs from the uninterrupted one")
        used = "not used" if "checkpoint not used" in out else "resumed from it"
        return how, f"fell back ({used}), equal to the reference"

    def one(self, kind):
        if kind in ("job", "sweep", "analysis"):
            return self.json_case(kind)
        return {"run file": self.run_file_case, "archive": self.archive_case,
                "checkpoint": self.checkpoint_case}[kind]()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("binary")
    parser.add_argument("--seed", type=int, default=int(time.time() * 1000) % 100000)
    parser.add_argument("--seconds", type=float, default=75.0)
    parser.add_argument("--keep", action="store_true")
    args = parser.parse_args()
    print(f"mutation seed {args.seed} (--seed {args.seed} repeats these cases)", flush=True)
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="mutation.", dir="/tmp")
    binary = os.path.join(work, "stickslip")
    shutil.copy(args.binary, binary)  # a rebuild while the test runs must not swap it
    m = Mutations(binary, work, rng)
    started = time.monotonic()
    m.prepare()
    deadline = started + args.seconds
    tried = collections.Counter()
    outcomes = collections.defaultdict(collections.Counter)
    kinds = [k for k, n in QUOTA.items() for _ in range(n)]
    rng.shuffle(kinds)
    for kind in kinds:
        # Past the budget, only kinds still short of 5 cases go on: a few slow cases (a damaged
        # archive that stalls HDF5 costs the checker's 20 s) must not leave a kind untested.
        if time.monotonic() > deadline and tried[kind] >= min(5, QUOTA[kind]):
            continue
        tried[kind] += 1
        try:
            how, outcome = m.one(kind)
            outcomes[kind][outcome] += 1
            if "kept" in outcome:
                print(f"  {kind} #{tried[kind]}: {how}: {outcome}", flush=True)
        except CaseFailed as failure:
            m.failures.append(f"{kind} #{tried[kind]} ({m.how}): {failure}")
            print(f"FAIL {kind} #{tried[kind]} ({m.how}, case{m.n}): {failure}", flush=True)
    print(f"{sum(tried.values())} mutation cases in {time.monotonic() - started:.0f} s (set-up included):")
    for kind in QUOTA:
        detail = ", ".join(f"{n} {o}" for o, n in sorted(outcomes[kind].items()))
        print(f"  {kind:10s} {tried[kind]:3d} tried: {detail}")
    if args.keep:
        print(f"kept {work}")
    else:
        shutil.rmtree(work)
    if m.failures:
        print(f"FAIL: {len(m.failures)} case(s) failed")
        return 1
    print("PASS: no crash; every case refused with a message, accepted as valid, or recovered as promised")
    return 0


if __name__ == "__main__":
    sys.exit(main())
