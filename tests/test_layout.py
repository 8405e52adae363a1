"""The Python readers (stickslip_plots.read) against campaign/format/layout.json, the one
description of the layout: every group, dataset and attribute they look up is described there
for the kinds of file they read, the names they require are required there, and the versions
they accept are the described ones. (tests/layout_description_test.cpp holds the files the C++ code
writes to the same description.)"""

import json
import os
import posixpath
import re
import sys

import h5py
import numpy as np
import pytest

from stickslip_fixtures import job, new_file, write_campaign, write_run
from stickslip_plots.read import archive, constants, points, runs, series

LAYOUT = json.load(open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                     "campaign", "format", "layout.json")))
NODES = LAYOUT["format_versions"][str(LAYOUT["current_format_version"])]
RUN_KINDS = {"run_file", "archive", "slim_copy"}


def pattern(path):
    return re.sub(r"^/runs/[^/]+", "/runs/{job_id}", posixpath.normpath(path))


class Lookups:
    """Every name the readers look up, recorded by wrapping h5py's lookups while they read."""

    def __init__(self, monkeypatch):
        self.paths, self.attributes = set(), set()
        for cls, record in ((h5py.Group, self.path), (h5py.AttributeManager, self.attribute)):
            for method in ("__getitem__", "get", "__contains__"):
                original = getattr(cls, method)
                monkeypatch.setattr(cls, method, self.wrap(original, record))

    @staticmethod
    def wrap(original, record):
        def looked_up(obj, name, *args, **kwargs):
            # Names the package asks for; not those h5py looks up for it while it iterates
            # over what a file holds (a table's columns, say).
            caller = sys._getframe(1).f_globals.get("__name__", "")
            if isinstance(name, (str, bytes)) and caller.startswith("stickslip_plots"):
                record(obj, name.decode() if isinstance(name, bytes) else name)
            return original(obj, name, *args, **kwargs)
        return looked_up

    def path(self, group, name):
        self.paths.add(pattern(name if name.startswith("/") else posixpath.join(group.name, name)))

    def attribute(self, attrs, name):
        self.attributes.add((pattern(h5py.h5i.get_name(attrs._id).decode()), name))


def job_keys():
    return set(job())


@pytest.fixture
def files(tmp_path):
    """A run file and a campaign archive as the fixtures write them, with series and rises."""
    jobs = [job(seed=seed) for seed in (1, 2)]
    stats = dict(n_sticks=1, mean_force=1.0, force_p10=0.5, force_p90=1.5, creep_velocity=0.0,
                 waiting_time=10.0, stuck_fraction=0.1, few_sticks=1)
    pdfs = {"velocity_pdf": (np.ones(4) / 4, np.arange(5.0)), "force_pdf": (np.ones(2) / 2, np.arange(3.0))}
    made = {}
    for kind in ("run_file", "archive"):
        path = tmp_path / f"{kind}.h5"
        with new_file(path) as h5:
            for j in (jobs[:1] if kind == "run_file" else jobs):
                t = np.arange(0.0, 100.0, 1.0)
                write_run(h5, j, series={"time": (t, "sqrt(d/g)"), "spring_force": (t * 2.0, "m g")},
                          analysis=stats, sticks=np.array([[10.0, 20.0]]), pdfs=pdfs)
            if kind == "archive":
                write_campaign(h5, jobs)
        made[kind] = str(path)
    return made


def read_everything(path):
    """Each reader of stickslip_plots.read on the file, as the tools call them."""
    with archive.open_file(path) as h5:
        constants.read_constants(h5)
        read = runs.read_runs(h5)
        if archive.is_campaign(h5):
            points.read_points(h5, read)
        series.runs_with_series(h5)
    return read


def test_every_name_the_readers_look_up_is_described(files, monkeypatch):
    lookups = Lookups(monkeypatch)
    for path in files.values():
        assert read_everything(path)
    assert {"/runs/{job_id}/analysis/sticks", "/constants/drive_omega", "/campaign/jobs/job_id"} <= lookups.paths
    undescribed = sorted(p for p in lookups.paths if p not in NODES or not RUN_KINDS & set(NODES[p]["in"]))
    assert not undescribed, f"looked up, not in layout.json: {undescribed}"
    keys = job_keys()
    for path, name in sorted(lookups.attributes):
        node = NODES[path]
        described = set(node.get("attributes", {}))
        if node["kind"] == "dataset":
            described |= set(LAYOUT["every_dataset_attributes"])
        if node.get("job_attributes"):
            described |= keys
        assert name in described, f"{path} @{name}: looked up, not in layout.json"


def required_in(path, kinds):
    node = NODES.get(path)
    return node is not None and set(kinds) <= set(node["in"]) and node.get("required", True)


def test_the_names_the_readers_require_are_required_in_the_description():
    for name in runs.REQUIRED:
        spec = NODES["/runs/{job_id}"]["attributes"][name]
        assert not spec.get("optional"), name
    for field in constants.fields(constants.Constants):
        assert required_in(f"/constants/{field.name}", RUN_KINDS), field.name
    for name in ("job_id", "job_json", "point_id"):
        assert required_in(f"/{points.JOBS}/{name}", {"archive", "slim_copy"}), name
    for pdf in points.POOLED_PDFS:
        for suffix in ("", "_edges"):
            assert required_in(f"/{points.TABLE}/{pdf}{suffix}", {"archive", "slim_copy"}), pdf


def test_the_versions_the_readers_accept_are_the_described_ones():
    assert list(archive.READABLE_FORMAT_VERSIONS) == LAYOUT["readable_format_versions"]
    assert LAYOUT["current_format_version"] in LAYOUT["readable_format_versions"]
    assert "format_version" in NODES["/"]["attributes"]


def test_a_name_the_description_lacks_is_caught(files, monkeypatch):
    """The recorder sees a lookup of an undescribed name: the check above can fail."""
    lookups = Lookups(monkeypatch)
    with archive.open_file(files["run_file"]) as h5:
        exec('h5.get("runs/not_a_run/secret"); h5.attrs.get("undescribed")',
             {"__name__": "stickslip_plots.probe", "h5": h5})
    assert "/runs/{job_id}/secret" in lookups.paths and "/runs/{job_id}/secret" not in NODES
    assert ("/", "undescribed") in lookups.attributes
