#!/usr/bin/python3
"""Compare the runs of two stickslip archives (README, "Archive layout").

    compare_archives.py A.h5 B.h5                 every run of A equals the same run of B
    compare_archives.py --single RUN.h5 ARCHIVE.h5   the one run in RUN.h5 (from `stickslip run`)
                                                     equals the run with its id inside ARCHIVE.h5
Options:
    --campaign         also compare the root attributes (but hdf5_version) and the /campaign
                       group: its attributes and every dataset of /campaign/table
    --ignore-attr NAME one more run attribute that may differ (repeatable)

Two archives are equal when they hold exactly the same set of run ids and, for every run:
  - the same attributes with the same values (status, reason, job_json and every parameter),
    except the metadata that legitimately differs between two executions of the same job
    (host, rank, start_time, end_time, wall_seconds, steps_per_second) and the run's
    content_digest, which covers them;
  - bit-for-bit equal datasets (dtype, shape and bytes) under series/, snapshots/ and analysis/,
    with equal dataset attributes (unit);
  - equal analysis/ attributes, NaN equal to NaN.
Exit 0 when equal, 1 when they differ (each difference on its own line, at most 25), 2 when a
file cannot be read. Runs with /usr/bin/python3 (Debian's h5py and numpy).
"""
import argparse
import sys

import h5py
import numpy as np

VOLATILE_RUN_ATTRS = {"host", "rank", "start_time", "end_time", "wall_seconds", "steps_per_second",
                      "content_digest"}  # the run's checksum, which covers the metadata above too
RUN_SUBGROUPS = ("series", "snapshots", "analysis")
MAX_REPORTED = 25


class Differences:
    def __init__(self):
        self.count = 0

    def add(self, where, what):
        self.count += 1
        if self.count <= MAX_REPORTED:
            print(f"DIFF {where}: {what}")
        elif self.count == MAX_REPORTED + 1:
            print("DIFF ... (more differences not shown)")


def short(value, limit=120):
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def describe_difference(a, b):
    """Both values, or for long texts the neighbourhood of the first character that differs."""
    if isinstance(a, bytes):
        a = a.decode("utf-8", "replace")
    if isinstance(b, bytes):
        b = b.decode("utf-8", "replace")
    if isinstance(a, str) and isinstance(b, str) and max(len(a), len(b)) > 60:
        i = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        lo = max(0, i - 25)
        return (f"texts differ from character {i}: ...{a[lo:i + 35]!r}... != ...{b[lo:i + 35]!r}..."
                f" (lengths {len(a)}, {len(b)})")
    return f"{short(a)} != {short(b)}"


def as_comparable(value):
    """An attribute value as (kind, payload) so that equal means identical, NaN included."""
    if isinstance(value, bytes):
        value = value.decode("utf-8", "surrogateescape")
    if isinstance(value, str):
        return ("str", value)
    array = np.asarray(value)
    if array.dtype.kind in "OSU":
        return ("strs", array.shape, [x.decode() if isinstance(x, bytes) else str(x) for x in array.ravel()])
    return ("array", array.dtype.str, array.shape, array.tobytes())


def values_equal(a, b):
    ca, cb = as_comparable(a), as_comparable(b)
    if ca == cb:
        return True
    # NaN == NaN even when their payload bits differ; everything else must match bit for bit.
    if ca[0] == cb[0] == "array" and ca[1] == cb[1] and ca[2] == cb[2]:
        x, y = np.asarray(a), np.asarray(b)
        if x.dtype.kind in "fc":
            return bool(np.all((x == y) | (np.isnan(x) & np.isnan(y))))
    return False


def compare_attrs(where, a, b, diffs, ignore=()):
    names_a, names_b = set(a.attrs) - set(ignore), set(b.attrs) - set(ignore)
    for name in sorted(names_a - names_b):
        diffs.add(where, f"attribute {name!r} only in the first file")
    for name in sorted(names_b - names_a):
        diffs.add(where, f"attribute {name!r} only in the second file")
    for name in sorted(names_a & names_b):
        va, vb = a.attrs[name], b.attrs[name]
        if not values_equal(va, vb):
            diffs.add(where, f"attribute {name!r}: {describe_difference(va, vb)}")


def read_dataset(dataset):
    data = dataset[()]
    if dataset.dtype.kind == "O" or h5py.check_string_dtype(dataset.dtype) is not None:
        flat = np.asarray(data, dtype=object).ravel()
        return ("strs", np.shape(data), [x.decode() if isinstance(x, bytes) else str(x) for x in flat])
    array = np.asarray(data)
    return ("array", array.dtype.str, array.shape, array.tobytes())


def compare_dataset(where, a, b, diffs):
    if a.dtype != b.dtype:
        diffs.add(where, f"dtype {a.dtype} != {b.dtype}")
        return
    if a.shape != b.shape:
        diffs.add(where, f"shape {a.shape} != {b.shape}")
        return
    if read_dataset(a) != read_dataset(b):
        x, y = np.asarray(a[()]), np.asarray(b[()])
        detail = ""
        if x.dtype.kind in "iufc" and x.shape == y.shape and x.size:
            differ = ~((x == y) | (np.isnan(x) & np.isnan(y)) if x.dtype.kind in "fc" else (x == y))
            bitwise = np.frombuffer(x.tobytes(), np.uint8).reshape(x.shape + (-1,)) != \
                np.frombuffer(y.tobytes(), np.uint8).reshape(y.shape + (-1,))
            first = np.argwhere(differ | bitwise.any(axis=-1))
            if len(first):
                i = tuple(first[0])
                detail = f" ({len(first)} elements differ; first at {list(i)}: {x[i]!r} != {y[i]!r})"
        diffs.add(where, "data differ" + detail)
    compare_attrs(where, a, b, diffs)


def compare_tree(where, a, b, diffs):
    """Every member of two groups: same names, same kinds, datasets bit for bit, attributes equal."""
    compare_attrs(where, a, b, diffs)
    for name in sorted(set(a) - set(b)):
        diffs.add(f"{where}/{name}", "only in the first file")
    for name in sorted(set(b) - set(a)):
        diffs.add(f"{where}/{name}", "only in the second file")
    for name in sorted(set(a) & set(b)):
        x, y, path = a[name], b[name], f"{where}/{name}"
        if isinstance(x, h5py.Dataset) and isinstance(y, h5py.Dataset):
            compare_dataset(path, x, y, diffs)
        elif isinstance(x, h5py.Group) and isinstance(y, h5py.Group):
            compare_tree(path, x, y, diffs)
        else:
            diffs.add(path, f"{type(x).__name__} != {type(y).__name__}")


def compare_run(job_id, a, b, diffs, ignore):
    where = f"runs/{job_id}"
    for key in ("status", "reason", "job_json"):
        for label, run in (("first", a), ("second", b)):
            if key not in run.attrs:
                diffs.add(where, f"attribute {key!r} missing in the {label} file")
    compare_attrs(where, a, b, diffs, ignore=VOLATILE_RUN_ATTRS | set(ignore))
    for sub in RUN_SUBGROUPS:
        in_a, in_b = sub in a, sub in b
        if in_a != in_b:
            diffs.add(f"{where}/{sub}", "only in the " + ("first" if in_a else "second") + " file")
        elif in_a:
            compare_tree(f"{where}/{sub}", a[sub], b[sub], diffs)
    if "series" not in a and "series" not in b:
        diffs.add(where, "no series/ in either file")


def run_ids(f, label):
    if "runs" not in f:
        raise SystemExit(f"compare_archives: {label} has no /runs group")
    return set(f["runs"])


def open_file(path):
    try:
        return h5py.File(path, "r")
    except (OSError, ValueError) as e:
        print(f"compare_archives: cannot open {path}: {e}", file=sys.stderr)
        sys.exit(2)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--single", action="store_true",
                        help="FIRST is a one-run file; compare it with the same job id in SECOND")
    parser.add_argument("--campaign", action="store_true",
                        help="also compare root attributes and the /campaign group")
    parser.add_argument("--ignore-attr", action="append", default=[],
                        help="one more run attribute that may differ")
    args = parser.parse_args()

    a, b = open_file(args.first), open_file(args.second)
    diffs = Differences()
    ids_a, ids_b = run_ids(a, args.first), run_ids(b, args.second)
    if args.single:
        if len(ids_a) != 1:
            print(f"DIFF {args.first}: holds {len(ids_a)} runs, expected exactly one")
            sys.exit(1)
        ids = ids_a
        if not ids <= ids_b:
            diffs.add(f"runs/{next(iter(ids))}", f"not in {args.second}")
            ids = set()
    else:
        for job_id in sorted(ids_a - ids_b):
            diffs.add(f"runs/{job_id}", "only in the first file")
        for job_id in sorted(ids_b - ids_a):
            diffs.add(f"runs/{job_id}", "only in the second file")
        ids = ids_a & ids_b
    for job_id in sorted(ids):
        compare_run(job_id, a["runs"][job_id], b["runs"][job_id], diffs, args.ignore_attr)

    if args.campaign:
        compare_attrs("/", a, b, diffs, ignore={"hdf5_version"})
        if ("campaign" in a) != ("campaign" in b):
            diffs.add("campaign", "only in the " + ("first" if "campaign" in a else "second") + " file")
        elif "campaign" in a:
            compare_tree("campaign", a["campaign"], b["campaign"], diffs)

    if diffs.count:
        print(f"compare_archives: {diffs.count} difference(s) between {args.first} and {args.second}")
        sys.exit(1)
    print(f"compare_archives: equal ({len(ids)} run(s))")


if __name__ == "__main__":
    main()
