"""Unit tests of stickslip_plots' readers and pure statistics, on files written with h5py."""

import math
import os

import h5py
import numpy as np
import pytest

from stickslip_fixtures import CONSTANTS, job, job_id_of, new_file, write_campaign, write_run
from stickslip_plots.figures.curves import curves, varying_keys
from stickslip_plots.figures.units import Units
from stickslip_plots.method.settings import PAPER_METHOD, make_settings, name_settings
from stickslip_plots.read.archive import ArchiveError
from stickslip_plots.read.constants import read_constants
from stickslip_plots.read.points import read_points
from stickslip_plots.read.runs import read_runs
from stickslip_plots.stats.paired import noise_floor, paired_deviation, unpaired_deviation
from stickslip_plots.stats.pdf import Pdf, l1_distance, mean_pairwise_l1, point_pdf

EDGES = np.linspace(0.0, 4.0, 5)


def analysed(mean_force, density):
    return dict(analysis=dict(mean_force=mean_force, n_sticks=3, few_sticks=0),
                pdfs={"force_pdf": (np.asarray(density, dtype=float), EDGES)})


def campaign(path, stored, planned):
    with new_file(path) as h5:
        for x, kwargs in stored:
            write_run(h5, x, **kwargs)
        write_campaign(h5, planned)
    return h5py.File(path, "r")


# --- Constants and refusals ----------------------------------------------------------------

def test_constants_come_from_the_file(tmp_path):
    with new_file(tmp_path / "a.h5") as h5:
        pass
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        constants = read_constants(h5)
    assert constants.drive_omega == CONSTANTS["drive_omega"]
    assert constants.intruder_mass == CONSTANTS["intruder_mass"]
    lab = Units(constants, lab=True)
    assert lab.force == CONSTANTS["lab_force_unit"]
    assert lab.angvel == pytest.approx(1 / CONSTANTS["lab_time_unit"])
    assert lab.drive == pytest.approx(CONSTANTS["drive_omega"] / CONSTANTS["lab_time_unit"])
    assert Units(constants, lab=False).drive == CONSTANTS["drive_omega"]


def test_missing_constants_are_named_one_by_one(tmp_path):
    partial = {k: v for k, v in CONSTANTS.items() if k not in ("lab_force_unit", "drive_omega")}
    with new_file(tmp_path / "a.h5", constants=partial):
        pass
    with h5py.File(tmp_path / "a.h5", "r") as h5, pytest.raises(ArchiveError) as error:
        read_constants(h5)
    assert "/constants/drive_omega, /constants/lab_force_unit" in str(error.value)


def test_a_run_without_point_id_is_refused(tmp_path):
    with new_file(tmp_path / "a.h5") as h5:
        job_id = write_run(h5, job())
        del h5["runs"][job_id].attrs["point_id"]
    with h5py.File(tmp_path / "a.h5", "r") as h5, pytest.raises(ArchiveError) as error:
        read_runs(h5)
    assert f"/runs/{job_id} has no attribute point_id" in str(error.value)


def test_a_campaign_without_its_table_is_refused(tmp_path):
    h5 = campaign(tmp_path / "a.h5", [(job(), {})], [job()])
    h5.close()
    with h5py.File(tmp_path / "a.h5", "r+") as h5:
        del h5["campaign/table/force_pdf"]
    with h5py.File(tmp_path / "a.h5", "r") as h5, pytest.raises(ArchiveError) as error:
        read_points(h5, read_runs(h5))
    assert "has no /campaign/table/force_pdf" in str(error.value)


# --- Points --------------------------------------------------------------------------------

def test_points_are_all_job_keys_but_the_seed(tmp_path):
    a1, a2 = job(seed=1), job(seed=2)
    b1 = job(seed=1, velocity_iterations=10)          # same physics, another method
    pending = job(seed=1, phi=0.7)
    h5 = campaign(tmp_path / "a.h5", [(a1, analysed(10.0, [1, 0, 0, 0])),
                                      (a2, analysed(20.0, [0, 1, 0, 0])),
                                      (b1, analysed(30.0, [0, 0, 1, 0]))],
                  [a1, a2, b1, pending, job(seed=2, phi=0.7)])
    with h5:
        points = read_points(h5, read_runs(h5))
    assert [len(p.runs) for p in points] == [2, 1, 0]             # in sweep order
    assert [len(p.job_ids) for p in points] == [2, 1, 2]
    assert points[0].job_ids == [job_id_of(a1), job_id_of(a2)]
    assert "seed" not in points[0].job and points[1].job["velocity_iterations"] == 10
    assert points[0].table["mean_force"] == 15.0 and points[0].table["n_done"] == 2
    # Pooled over the seeds by the writer of the table; the pending point has none.
    np.testing.assert_allclose(points[0].pdfs["force_pdf"].density, [0.5, 0.5, 0, 0])
    assert points[2].table == {} and points[2].pdfs == {}


def test_pooled_pdfs_are_read_from_the_table_not_recomputed(tmp_path):
    x1, x2 = job(seed=1), job(seed=2)
    h5 = campaign(tmp_path / "a.h5", [(x1, analysed(10.0, [1, 0, 0, 0])),
                                      (x2, analysed(20.0, [0, 1, 0, 0]))], [x1, x2])
    h5.close()
    with h5py.File(tmp_path / "a.h5", "r+") as h5:
        h5["campaign/table/force_pdf_pooled"][0] = [0.0, 0.0, 0.0, 0.5]
        h5["campaign/table/force_pdf_pooled_outside"][0] = 0.25
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        (point,) = read_points(h5, read_runs(h5))
    np.testing.assert_array_equal(point.pdfs["force_pdf"].density, [0, 0, 0, 0.5])
    assert point.outside["force_pdf"] == 0.25
    # In the L1 comparisons' form: the share beyond the range as one more bin, as wide as the last.
    full = point_pdf(point, "force_pdf")
    assert full.edges.size == point.pdfs["force_pdf"].edges.size + 1
    assert full.density[-1] * np.diff(full.edges)[-1] == pytest.approx(0.25)


def test_a_table_pooled_before_the_one_rule_reads_its_in_range_pool_with_no_outside_share(tmp_path):
    x1, x2 = job(seed=1), job(seed=2)
    h5 = campaign(tmp_path / "a.h5", [(x1, analysed(10.0, [1, 0, 0, 0])),
                                      (x2, analysed(20.0, [0, 1, 0, 0]))], [x1, x2])
    h5.close()
    with h5py.File(tmp_path / "a.h5", "r+") as h5:
        for name in ("force_pdf_pooled", "force_pdf_pooled_outside"):
            del h5["campaign/table"][name]
        h5["campaign/table/force_pdf"][0] = [0.0, 0.0, 0.0, 1.0]
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        (point,) = read_points(h5, read_runs(h5))
    np.testing.assert_array_equal(point.pdfs["force_pdf"].density, [0, 0, 0, 1])
    assert math.isnan(point.outside["force_pdf"])


def test_a_runs_events_are_read_as_stored(tmp_path):
    x = job(seed=1)
    campaign(tmp_path / "a.h5", [(x, analysed(10.0, [1, 0, 0, 0]))], [x]).close()
    with h5py.File(tmp_path / "a.h5", "r+") as h5:
        h5["runs"][job_id_of(x)]["analysis"].create_dataset("stick_rise_ratio", data=[0.9, 0.8])
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        (run,) = read_runs(h5)
    np.testing.assert_array_equal(run.events["stick_rise_ratio"], [0.9, 0.8])
    assert "ringdown_time" not in run.events


def test_a_run_file_is_one_point_of_its_runs(tmp_path):
    with new_file(tmp_path / "a.h5") as h5:
        job_id = write_run(h5, job(), **analysed(10.0, [1, 0, 0, 0]))
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        (point,) = read_points(h5, read_runs(h5))
    assert point.job_ids == [job_id] and point.table == {}


# --- Statistics ----------------------------------------------------------------------------

def test_paired_deviation_uses_the_seeds_both_ran():
    reference = {1: 10.0, 2: 14.0, 3: 12.0}
    mean, floor, n = noise_floor(reference)
    assert (mean, n) == (12.0, 3) and floor == pytest.approx(2.0)
    # Seed 4 has no reference and seed 3 is NaN: the differences are +1 (seed 1) and +3 (seed 2).
    setting = {1: 11.0, 2: 17.0, 3: math.nan, 4: 100.0}
    deviation, error = paired_deviation(setting, reference, floor)
    assert deviation == pytest.approx(2.0 / 2.0)
    assert error == pytest.approx(np.std([1.0, 3.0], ddof=1) / math.sqrt(2) / 2.0)
    assert all(math.isnan(v) for v in paired_deviation({1: 11.0}, reference, floor))
    assert unpaired_deviation({7: 16.0, 8: 18.0}, mean, floor) == pytest.approx(2.5)


def test_l1_distance_and_its_seed_to_seed_spread():
    a = Pdf(EDGES, np.array([1.0, 0, 0, 0]))
    b = Pdf(EDGES, np.array([0, 1.0, 0, 0]))
    c = Pdf(EDGES, np.array([0.5, 0.5, 0, 0]))
    assert l1_distance(a, b) == 2.0
    assert mean_pairwise_l1([a, b, c]) == pytest.approx((2.0 + 1.0 + 1.0) / 3)
    with pytest.raises(ValueError):
        l1_distance(a, Pdf(np.linspace(0, 8, 5), a.density))


# --- Grouping ------------------------------------------------------------------------------

def test_a_curve_holds_points_sharing_every_other_key(tmp_path):
    jobs = [job(phi=phi, velocity_iterations=vi, n_large=int(phi * 100))
            for phi in (0.70, 0.75) for vi in (5, 100)] + [job(phi=0.80, velocity_iterations=5, steps=50000)]
    with new_file(tmp_path / "a.h5") as h5:
        for x in jobs:
            write_run(h5, x, **analysed(10.0, [1, 0, 0, 0]))
    with h5py.File(tmp_path / "a.h5", "r") as h5:
        points = read_points(h5, read_runs(h5))
    found = curves(points, "phi")
    # Two curves, one per method; neither the grain counts, which follow phi, nor a longer run
    # splits them.
    assert sorted(len(c.points) for c in found) == [2, 3]
    assert varying_keys(found) == ["velocity_iterations"]


def test_settings_are_named_by_what_differs_from_the_reference():
    class P:                                  # a point as make_settings sees it
        def __init__(self, **overrides):
            self.job = {k: v for k, v in job(**overrides).items() if k != "seed"}
            self.runs, self.job_ids = [], []
    points = [P(), P(velocity_iterations=10), P(dt=0.05, record_interval=2, steps=400),
              P(dt=0.05, record_interval=100, steps=400),
              P(intruder_hold="spring", radial_stiffness=3e9),
              P(sleeping=True, mu_d_pb=0.05)]
    settings = make_settings(points, PAPER_METHOD)
    reference = next(s for s in settings if s.reference)
    name_settings(settings, reference, PAPER_METHOD)
    assert [s.name for s in settings] == ["reference", "vi10", "dt0.05", "dt0.05 rec100",
                                          "spring k=3e9", "sleep"]


# --- A running campaign's archive ------------------------------------------------------------

def test_a_file_held_for_writing_is_waited_for_then_refused_by_name(tmp_path, monkeypatch):
    """The master of a running campaign holds the archive for writing while it copies a run in;
    HDF5's lock (an exclusive flock) then refuses readers. open_file waits it out, and names the
    file when the writer holds it longer than the reader waits."""
    import fcntl
    from stickslip_plots.read import archive
    path = tmp_path / "a.h5"
    with new_file(path):
        pass
    with open(path, "rb") as writer:
        fcntl.flock(writer, fcntl.LOCK_EX)
        with pytest.raises(ArchiveError) as error:
            archive.open_file(str(path), wait_seconds=0.2)
        assert "unable to lock file" in str(error.value) and str(path) in str(error.value)
        # The writer lets go while the reader waits (on its first pause).
        pauses = []
        # The reader's own pause only: subprocess also sleeps while it waits for the check.
        monkeypatch.setattr(archive, "sleep", lambda s: pauses.append(fcntl.flock(writer, fcntl.LOCK_UN)))
        with archive.open_file(str(path)) as h5:
            assert "constants" in h5
        assert len(pauses) == 1


# --- A damaged file ------------------------------------------------------------------------

def test_a_file_hdf5_cannot_read_whole_is_refused_as_damaged_and_left_as_it_was(tmp_path):
    """A zeroed compressed chunk opens but fails to read: refused by name before any reading."""
    from stickslip_plots.read import archive
    path = tmp_path / "a.h5"
    with new_file(path) as h5:
        h5.create_dataset("series", data=np.arange(4096.0), chunks=(4096,), compression="gzip")
    with h5py.File(path, "r") as h5:
        chunk = h5["series"].id.get_chunk_info(0)
    with open(path, "r+b") as f:
        f.seek(chunk.byte_offset)
        f.write(bytes(chunk.size))
    damaged = path.read_bytes()
    with pytest.raises(ArchiveError) as error:
        archive.open_file(str(path))
    assert f"{path} is damaged: HDF5 cannot read it whole" in str(error.value)
    assert path.read_bytes() == damaged


DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


@pytest.mark.parametrize("name", ["run_file_that_keeps_hdf5_busy.h5", "run_file_that_crashes_hdf5.h5"])
def test_a_file_that_stalls_or_crashes_hdf5_is_refused_by_the_one_checker(name, monkeypatch):
    """The check is the C++ one (`stickslip check`): its child, killed past the limit, takes the
    27 s that one file's flipped float type costs HDF5, and the crash the other's damaged heap
    causes (tests/data)."""
    from stickslip_plots.read import archive
    monkeypatch.setenv("STICKSLIP_CHECK_SECONDS", "1")
    path = os.path.join(DATA, name)
    with pytest.raises(ArchiveError) as error:
        archive.open_file(path)
    assert f"{path} is damaged: HDF5 cannot read it whole (it failed, crashed or took more than 1 s)" == str(error.value)


def test_the_check_limit_comes_from_the_checker_which_names_a_bad_value(tmp_path, monkeypatch, capsys):
    from stickslip_plots.read import archive
    path = tmp_path / "a.h5"
    with new_file(path):
        pass
    for bad in ("soon", "0", "-1", "inf", "nan"):
        monkeypatch.setenv("STICKSLIP_CHECK_SECONDS", bad)
        archive.open_file(str(path)).close()
        assert f"STICKSLIP_CHECK_SECONDS={bad} is no positive number of seconds: 20 used" in capsys.readouterr().err
    assert not hasattr(archive, "check_seconds") and not hasattr(archive, "CHECK_SECONDS")  # parsed once, in C++


# --- The format version ---------------------------------------------------------------------

@pytest.mark.parametrize("version", [2, 0, None])
def test_a_file_of_a_format_version_this_reader_does_not_know_is_refused_by_name(tmp_path, version):
    from stickslip_plots.read import archive
    path = tmp_path / "a.h5"
    with new_file(path) as h5:
        if version is None:
            del h5.attrs["format_version"]
        else:
            h5.attrs["format_version"] = version
    with pytest.raises(ArchiveError) as error:
        archive.open_file(str(path))
    found = "has no format_version" if version is None else f"has format_version {version}"
    assert str(error.value) == (f"{path} {found}; this stickslip reads format_version 1 "
                                "(campaign/format/layout.json): read it with the stickslip that wrote it")
