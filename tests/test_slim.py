"""stickslip slim: a campaign archive without its series, read by the claims as the archive is."""

import h5py
import numpy as np
import pytest

from conftest import launcher, run, stickslip_binary
from test_claims import CLAIMS, paper_like

pytestmark = pytest.mark.integration


def slim(*args):
    return run([stickslip_binary(), "slim", *map(str, args)])


def add_series(path):
    with h5py.File(path, "a") as h5:
        for run_group in h5["runs"].values():
            run_group["series"].create_dataset("spring_force", data=np.arange(1000.0))


def test_slim_keeps_the_analysis_drops_the_series_and_gives_the_same_claims(tmp_path):
    paths = paper_like(tmp_path)
    add_series(paths[0])
    copies = [str(tmp_path / f"slim{i}.h5") for i in range(2)]
    for full, copy in zip(paths, copies):
        r = slim(full, "-o", copy)
        assert r.returncode == 0, r.stderr
    with h5py.File(paths[0], "r") as full, h5py.File(copies[0], "r") as copy:
        assert copy.attrs["slim_of"] == "fr.h5"
        assert sorted(copy["runs"]) == sorted(full["runs"])
        assert sorted(copy["campaign"]) == sorted(full["campaign"])
        for job_id, run_group in full["runs"].items():
            assert "series" in run_group and "series" not in copy["runs"][job_id]
            assert dict(copy["runs"][job_id].attrs) == dict(run_group.attrs)
            a, b = run_group["analysis"], copy["runs"][job_id]["analysis"]
            assert dict(a.attrs) == dict(b.attrs)
            assert np.array_equal(a["force_pdf"][()], b["force_pdf"][()])
    for name, sources in (("full", paths), ("slim", copies)):
        r = run([CLAIMS, *sources, "-o", str(tmp_path / name)])
        assert r.returncode == 0, r.stderr
    full_text = (tmp_path / "full" / "claims.md").read_text()
    slim_text = (tmp_path / "slim" / "claims.md").read_text().replace("slim0.h5", "fr.h5").replace("slim1.h5", "fl.h5")
    assert slim_text == full_text


def test_a_failed_slim_leaves_the_copy_already_there(tmp_path):
    paths = paper_like(tmp_path)
    copy = tmp_path / "slim.h5"
    assert slim(paths[0], "-o", str(copy)).returncode == 0
    before = copy.read_bytes()
    not_a_campaign = tmp_path / "notes.h5"
    not_a_campaign.write_text("a user's notes")
    r = slim(str(not_a_campaign), "-o", str(copy))
    assert r.returncode == 2 and "notes.h5" in r.stderr
    assert slim(paths[0], "-o", paths[0]).returncode == 2
    assert copy.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fl.h5", "fr.h5", "notes.h5", "slim.h5"]


def test_all_done_says_whether_every_planned_job_is_done(tmp_path):
    paths = paper_like(tmp_path)
    copy = tmp_path / "slim.h5"
    assert slim(paths[0], "-o", str(copy)).returncode == 0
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
    from test_validation import write_validation
    archive, copy = tmp_path / "validation.h5", tmp_path / "slim" / "validation.h5"
    write_validation(archive)
    add_series(archive)
    copy.parent.mkdir()
    assert slim(str(archive), "-o", str(copy)).returncode == 0
    for source, out in ((archive, "full"), (copy, "from_slim")):
        r = run([launcher("validation"), str(source), "-o", str(tmp_path / out)])
        assert r.returncode == 0, r.stderr
    for name in ("validation_table.md", "validation.csv"):
        assert (tmp_path / "from_slim" / name).read_text() == (tmp_path / "full" / name).read_text()
