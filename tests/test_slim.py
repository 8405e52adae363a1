"""stickslip slim: a campaign archive without its series, read by the claims as the archive is.
A copy's table is built again from its runs, so the archives here are ones the binary wrote (a
campaign's, or a committed copy): h5py fixtures have job ids and a sweep the binary cannot
expand."""

import os
import shutil

import h5py
import numpy as np
import pytest

from conftest import ROOT, launcher, run, stickslip_binary
from test_claims import CLAIMS

pytestmark = pytest.mark.integration

# 2 points x 2 seeds on the small cell, 400 steps each: about a second (the C++ archive tests'
# sweep too).
TINY_SWEEP = os.path.join(ROOT, "tests", "data", "tiny_sweep.json")


def slim(*args):
    return run([stickslip_binary(), "slim", *map(str, args)])


def tiny_campaign(tmp_path):
    """A campaign archive the binary wrote, with its series."""
    r = run([stickslip_binary(), "campaign", TINY_SWEEP, "-o", str(tmp_path / "fr.h5")])
    assert r.returncode == 0, r.stderr
    return str(tmp_path / "fr.h5")


def table_of(path):
    with h5py.File(path, "r") as h5:
        return {k: v[()] for k, v in h5["campaign/table"].items()}, dict(h5["campaign/table"].attrs)


def test_slim_keeps_the_analysis_drops_the_series_and_gives_the_same_table_and_claims(tmp_path):
    full = tiny_campaign(tmp_path)
    copy = str(tmp_path / "slim0.h5")
    r = slim(full, "-o", copy)
    assert r.returncode == 0, r.stderr
    with h5py.File(full, "r") as f, h5py.File(copy, "r") as c:
        assert c.attrs["slim_of"] == "fr.h5"
        assert sorted(c["runs"]) == sorted(f["runs"])
        assert sorted(c["campaign"]) == sorted(f["campaign"])
        for job_id, run_group in f["runs"].items():
            assert "series" in run_group and "series" not in c["runs"][job_id]
            assert dict(c["runs"][job_id].attrs) == dict(run_group.attrs)
            a, b = run_group["analysis"], c["runs"][job_id]["analysis"]
            assert a.attrs.keys() == b.attrs.keys()
            assert all(np.array_equal(a.attrs[k], b.attrs[k], equal_nan=True) for k in a.attrs)
            assert np.array_equal(a["force_pdf"][()], b["force_pdf"][()])
    # The table built from the copy's stored analysis is the one the archive built from the series.
    (columns, attrs), (slim_columns, slim_attrs) = table_of(full), table_of(copy)
    assert sorted(slim_columns) == sorted(columns) and slim_attrs == attrs
    for k, v in columns.items():
        assert (np.array_equal(v, slim_columns[k], equal_nan=True) if v.dtype.kind == "f"
                else list(v) == list(slim_columns[k])), k
    assert list(columns["mean_force_n"]) == [2, 2]
    for name, source in (("full", full), ("slim", copy)):
        r = run([CLAIMS, source, "-o", str(tmp_path / name)])
        assert r.returncode == 0, r.stderr
    full_text = (tmp_path / "full" / "claims.md").read_text()
    assert (tmp_path / "slim" / "claims.md").read_text().replace("slim0.h5", "fr.h5") == full_text


def test_a_copy_of_a_copy_whose_table_predates_columns_gets_them(tmp_path):
    """The committed copies were made before the table stored the force percentiles' errors and
    the per-statistic counts; slimming one again gives them, the rest of its table unchanged."""
    full = tiny_campaign(tmp_path)
    old, again = tmp_path / "old.h5", tmp_path / "again.h5"
    assert slim(full, "-o", old).returncode == 0
    with h5py.File(old, "a") as h5:
        for name in ("force_p10_se", "force_p90_se", "mean_force_n", "creep_velocity_n"):
            del h5["campaign/table"][name]
    r = slim(old, "-o", again)
    assert r.returncode == 0, r.stderr
    (columns, _), (again_columns, _) = table_of(full), table_of(again)
    assert sorted(again_columns) == sorted(columns)
    with h5py.File(again, "r") as h5:
        assert h5.attrs["slim_of"] == "old.h5"


def test_a_failed_slim_leaves_the_copy_already_there(tmp_path):
    full = tiny_campaign(tmp_path)
    copy = tmp_path / "slim.h5"
    assert slim(full, "-o", str(copy)).returncode == 0
    before = copy.read_bytes()
    not_a_campaign = tmp_path / "notes.h5"
    not_a_campaign.write_text("a user's notes")
    r = slim(str(not_a_campaign), "-o", str(copy))
    assert r.returncode == 2 and "notes.h5" in r.stderr
    assert slim(full, "-o", full).returncode == 2
    assert copy.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fr.h5", "fr.h5.lock", "fr.h5.runs", "notes.h5", "slim.h5"]


def test_all_done_says_whether_every_planned_job_is_done(tmp_path):
    full = tiny_campaign(tmp_path)
    copy = tmp_path / "slim.h5"
    assert slim(full, "-o", str(copy)).returncode == 0
    assert slim("--all-done", str(copy)).returncode == 0
    # Given the job ids of a sweep grown since, one more than it planned: not done.
    with h5py.File(copy, "r") as h5:
        planned = [j.decode() for j in h5["campaign/jobs/job_id"][()]]
    (tmp_path / "same.txt").write_text("\n".join(planned) + "\n")
    (tmp_path / "grown.txt").write_text("\n".join(planned + ["0123456789abcdef"]) + "\n")
    for name, rc in (("same.txt", 0), ("grown.txt", 1)):
        assert slim("--all-done", str(copy), "--jobs", str(tmp_path / name)).returncode == rc
    (tmp_path / "empty.txt").write_text("\n")
    r = slim("--all-done", str(copy), "--jobs", str(tmp_path / "empty.txt"))
    assert r.returncode == 2 and "lists no job id" in r.stderr
    with h5py.File(copy, "a") as h5:
        h5["runs"][sorted(h5["runs"])[0]].attrs["status"] = "failed"
    assert slim("--all-done", str(copy)).returncode == 1
    with h5py.File(copy, "a") as h5:
        del h5["runs"][sorted(h5["runs"])[0]]
    assert slim("--all-done", str(copy)).returncode == 1
    assert slim("--all-done", str(tmp_path / "missing.h5")).returncode == 1


def test_the_validation_table_from_a_slim_copy_is_the_archives(tmp_path):
    """The committed validation copy read as the archive, and its copy made now."""
    archive, copy = tmp_path / "validation.h5", tmp_path / "slim" / "validation.h5"
    shutil.copy(os.path.join(ROOT, "studies", "validation", "archives", "validation.h5"), archive)
    copy.parent.mkdir()
    assert slim(str(archive), "-o", str(copy)).returncode == 0
    for source, out in ((archive, "full"), (copy, "from_slim")):
        r = run([launcher("validation"), str(source), "-o", str(tmp_path / out)])
        assert r.returncode == 0, r.stderr
    for name in ("validation_table.md", "validation.csv"):
        assert (tmp_path / "from_slim" / name).read_text() == (tmp_path / "full" / name).read_text()
