"""Stickslip files written with h5py, in the layout of README.md "Archive layout", for the Python
tests: what the binary writes, including what it will write once the campaign side stores it
(/constants, /campaign/jobs, per-run point_id and reason_code, the table's point_id and pooled
PDFs).

The constants here are deliberately not the paper's: a reader that used a copy of its own
instead of the file's would draw and compute something else, and the tests would see it."""

import hashlib
import json
import math

import h5py
import numpy as np

CONSTANTS = dict(drive_omega=0.004, spring_constant=3600.0, intruder_mass=400.0,
                 intruder_diameter=1.3, large_diameter=1.3, revolution_time=2 * math.pi / 0.004,
                 lab_small_diameter=0.01, lab_time_unit=0.04, lab_force_unit=0.01,
                 lab_drive_omega=0.1)
CONSTANT_UNITS = dict(drive_omega="rad/sqrt(d/g)", spring_constant="m g d/rad", intruder_mass="m",
                      intruder_diameter="d", large_diameter="d", revolution_time="sqrt(d/g)",
                      lab_small_diameter="m", lab_time_unit="s", lab_force_unit="N",
                      lab_drive_omega="rad/s")

SMALL_CELL = {"inner": {"count": 32, "radius": 4.0, "side": 0.682},
              "intruder_orbit_radius": 9.0,
              "outer": {"count": 112, "radius": 14.0, "side": 0.683}}

# A resolved job: every job key with a value, as a run's job_json holds it (test values).
JOB = {"cell": SMALL_CELL, "continuous": False, "dt": 0.001, "intruder_hold": "joint",
       "max_overlap": 0.1, "max_radius_error": 0.05, "mu_d_pb": 0.36, "mu_s_pb": 1.0,
       "n_large": 114, "n_small": 312, "phi": 0.7724, "position_iterations": 100,
       "radial_stiffness": 10000000.0, "record_interval": 100, "restitution_threshold": 0.0,
       "save_interval": 100000, "seed": 1, "sleeping": False, "snapshot_interval": 0,
       "steps": 20000, "velocity_iterations": 100}

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def job(**overrides):
    out = dict(JOB)
    out.update(overrides)
    return out


def digest(value):
    return hashlib.sha256(json.dumps(value, sort_keys=True).encode()).hexdigest()[:16]


def job_id_of(job_dict):
    return digest(job_dict)


def without_seed(job_dict):
    return {k: v for k, v in job_dict.items() if k != "seed"}


def point_id_of(job_dict):
    return digest(without_seed(job_dict))


def dataset(group, name, data, unit, dtype=None):
    ds = group.create_dataset(name, data=np.asarray(data, dtype=dtype))
    ds.attrs["unit"] = unit
    return ds


def string_dataset(group, name, values):
    return group.create_dataset(name, data=np.array(values, dtype=object),
                                dtype=h5py.string_dtype())


def write_constants(h5, constants=CONSTANTS):
    group = h5.create_group("constants")
    for name, value in constants.items():
        dataset(group, name, value, CONSTANT_UNITS[name])


def new_file(path, constants=CONSTANTS):
    """A stickslip file with root attributes and /constants (None: without, as before)."""
    h5 = h5py.File(path, "w")
    h5.attrs.update(dict(software="stickslip", version="0.1.0", git_commit="test",
                         box2d_version="2.4.1", format_version=1))
    if constants is not None:
        write_constants(h5, constants)
    h5.create_group("runs")
    return h5


def write_run(h5, job_dict, status="done", reason="", reason_code="", wall_seconds=60.0,
              steps_done=None, series=None, analysis=None, sticks=None, pdfs=None,
              string=lambda s: s, events=None):
    """/runs/<job_id>: attributes, series {name: (values, unit)}, analysis attributes, sticks
    [n, 2], pdfs {name: (density, edges)} and events {"stick_rise_ratio": ..., "stick_rise_r2":
    ...}, per stick. string() may turn text into fixed-length bytes."""
    job_id = job_id_of(job_dict)
    g = h5["runs"].create_group(job_id)
    text = json.dumps(job_dict, sort_keys=True, separators=(",", ":"))
    steps_done = job_dict["steps"] if steps_done is None else steps_done
    g.attrs.update(dict(job_id=string(job_id), job_json=string(text),
                        point_id=string(point_id_of(job_dict)), status=string(status),
                        reason=string(reason), reason_code=string(reason_code),
                        host=string("testhost"), rank=1, wall_seconds=wall_seconds,
                        steps_done=np.int64(steps_done),
                        steps_per_second=steps_done / wall_seconds))
    for key, value in job_dict.items():
        if not isinstance(value, dict):
            g.attrs[key] = int(value) if isinstance(value, bool) else (
                string(value) if isinstance(value, str) else value)
    s = g.create_group("series")
    for name, (values, unit) in (series or {}).items():
        dataset(s, name, values, unit, np.int64 if name == "step" else None)
    if analysis is not None:
        a = g.create_group("analysis")
        a.attrs.update(analysis)
        dataset(a, "sticks", np.zeros((0, 2)) if sticks is None else sticks, "sqrt(d/g)")
        units = {"velocity_pdf": ("sqrt(d/g)/rad", "rad/sqrt(d/g)"), "force_pdf": ("1/(m g)", "m g")}
        for name, (density, edges) in (pdfs or {}).items():
            dataset(a, name, density, units[name][0])
            dataset(a, f"{name}_edges", edges, units[name][1])
        for name in ("stick_rise_ratio", "stick_rise_r2"):
            if name in (events or {}):
                dataset(a, name, events[name], "1")
    return job_id


def as_text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


SCALARS = ("mean_force", "force_p10", "force_p90", "creep_velocity", "waiting_time",
           "stuck_fraction")


def mean_se(values):
    values = np.array([v for v in values if np.isfinite(v)], dtype=float)
    if values.size == 0:
        return math.nan, math.nan
    return float(values.mean()), (float(values.std(ddof=1) / math.sqrt(values.size))
                                  if values.size > 1 else math.nan)


def write_campaign(h5, jobs, name="test"):
    """/campaign for the planned jobs: attributes, /campaign/jobs and /campaign/table, the
    table from the runs stored so far (one row per point with a stored run, as C++ does)."""
    c = h5.create_group("campaign")
    c.attrs.update(dict(name=name, sweep_json=json.dumps({"name": name}),
                        sweep_hash="0123456789abcdef", n_jobs=len(jobs)))
    j = c.create_group("jobs")
    string_dataset(j, "job_id", [job_id_of(x) for x in jobs])
    string_dataset(j, "job_json", [json.dumps(x, sort_keys=True, separators=(",", ":"))
                                   for x in jobs])
    string_dataset(j, "point_id", [point_id_of(x) for x in jobs])
    points = {}
    for x in jobs:
        points.setdefault(point_id_of(x), []).append(job_id_of(x))
    rows = []
    for point_id, ids in points.items():
        stored = [h5["runs"][i] for i in ids if i in h5["runs"]]
        if stored:
            rows.append((point_id, ids, stored))
    table = c.create_group("table")
    string_dataset(table, "point_id", [p for p, _, _ in rows])
    string_dataset(table, "point_json", [json.dumps(without_seed(json.loads(as_text(stored[0].attrs["job_json"]))),
                                                    sort_keys=True) for _, _, stored in rows])
    columns = {k: [] for k in ("phi", "mu_d_pb", "mu_s_pb", "n_seeds", "n_done", "n_unstable",
                               "n_failed", "total_sticks", "few_stick_runs")}
    for k in SCALARS:
        columns[k], columns[f"{k}_se"], columns[f"{k}_n"] = [], [], []
    pooled = {"velocity_pdf": [], "force_pdf": []}
    all_samples = {"velocity_pdf": [], "force_pdf": []}
    edges = {}
    for _, ids, stored in rows:
        status = [as_text(g.attrs["status"]) for g in stored]
        done = [g for g, st in zip(stored, status) if st == "done" and "analysis" in g]
        for k in ("phi", "mu_d_pb", "mu_s_pb"):
            columns[k].append(float(stored[0].attrs[k]))
        columns["n_seeds"].append(len(ids))
        columns["n_done"].append(len(done))
        columns["n_unstable"].append(status.count("unstable"))
        columns["n_failed"].append(status.count("failed"))
        columns["total_sticks"].append(sum(int(g["analysis"].attrs["n_sticks"]) for g in done))
        columns["few_stick_runs"].append(sum(int(g["analysis"].attrs["few_sticks"]) for g in done))
        for k in SCALARS:
            values = [float(g["analysis"].attrs.get(k, math.nan)) for g in done]
            m, se = mean_se(values)
            columns[k].append(m)
            columns[f"{k}_se"].append(se)
            columns[f"{k}_n"].append(int(np.isfinite(values).sum()))
        for name in pooled:
            densities = [g["analysis"][name][()] for g in done if name in g["analysis"]]
            shares = [float(g["analysis"].attrs.get(name.replace("_pdf", "_outside_fraction"), 0.0))
                      for g in done if name in g["analysis"]]
            if done and name in done[0]["analysis"]:
                edges[name] = done[0]["analysis"][f"{name}_edges"][()]
            nonzero = [d for d in densities if np.any(d > 0)]
            pooled[name].append(np.mean(nonzero, axis=0) if nonzero else None)
            # C++'s one rule (PoolAllSamples): every run's density of all its samples, and the
            # share beyond the range.
            all_samples[name].append((np.mean([d * (1 - s) for d, s in zip(densities, shares)], axis=0),
                                      float(np.mean(shares))) if densities else None)
        ratios = [x for g in done if "stick_rise_ratio" in g["analysis"] for x in g["analysis"]["stick_rise_ratio"][()]]
        r2 = [x for g in done if "stick_rise_r2" in g["analysis"] for x in g["analysis"]["stick_rise_r2"][()]]
        mean, se = mean_se(ratios)
        for k, v in (("stick_rise", mean), ("stick_rise_se", se), ("stick_rise_sticks", len(ratios)),
                     ("stick_rise_r2_median", float(np.median(r2)) if r2 else math.nan),
                     ("runs_without_stick_rises", sum("stick_rise_ratio" not in g["analysis"] for g in done))):
            columns.setdefault(k, []).append(v)
    for k, values in columns.items():
        dataset(table, k, values, "1")
    for name, values in pooled.items():
        bins = len(edges[name]) - 1 if name in edges else 1
        matrix = np.array([v if v is not None else np.zeros(bins) for v in values]).reshape(-1, bins)
        dataset(table, name, matrix, "1")
        dataset(table, f"{name}_edges", edges.get(name, np.zeros(bins + 1)), "1")
        dataset(table, f"{name}_pooled", np.array([v[0] if v is not None else np.full(bins, np.nan)
                                                   for v in all_samples[name]]).reshape(-1, bins), "1")
        dataset(table, f"{name}_pooled_outside", [v[1] if v is not None else np.nan for v in all_samples[name]], "1")


def png_ok(path):
    """A real PNG of some size: magic, IHDR, and more than 100 x 100 pixels."""
    with open(path, "rb") as f:
        head = f.read(24)
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    return head[:8] == PNG_MAGIC and head[12:16] == b"IHDR" and width > 100 and height > 100
