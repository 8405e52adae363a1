"""analysis/movie: the cell's geometry and the cycle's frames (unit), and the command end to
end on a short run of the demo's small cell made by the binary (integration)."""

import json
import math
import os
import subprocess

import h5py
import numpy as np
import pytest

from conftest import ROOT, launcher, run
from stickslip_fixtures import (SMALL_CELL, job, new_file,
                                png_ok, write_run)
from stickslip_plots.movie.cell import on_circle, ring_triangles, spring_path
from stickslip_plots.movie.cycle import choose, cycles, frames

MOVIE = launcher("movie")


# --- Unit ----------------------------------------------------------------------------------

@pytest.mark.parametrize("apex_outward", [True, False])
def test_triangles_sit_on_the_ring_and_point_into_the_channel(apex_outward):
    ring = SMALL_CELL["inner"]
    triangles = ring_triangles(ring, apex_outward)
    assert triangles.shape == (ring["count"], 3, 2)
    base_mid = 0.5 * (triangles[:, 0] + triangles[:, 1])
    np.testing.assert_allclose(np.hypot(*base_mid.T), ring["radius"])
    sides = np.linalg.norm(triangles - np.roll(triangles, 1, axis=1), axis=2)
    np.testing.assert_allclose(sides, ring["side"])
    apex = np.hypot(*triangles[:, 2].T)
    height = ring["side"] * math.sqrt(3) / 2
    np.testing.assert_allclose(apex, ring["radius"] + (height if apex_outward else -height))


@pytest.mark.parametrize("apex_outward", [True, False])
def test_a_ring_placed_by_its_centres_has_them_on_its_radius(apex_outward):
    ring = dict(SMALL_CELL["inner"], placement="centre")
    centres = ring_triangles(ring, apex_outward).mean(axis=1)
    np.testing.assert_allclose(np.hypot(*centres.T), ring["radius"])


def test_the_spring_joins_the_intruder_to_its_driven_end():
    x, y = spring_path(9.0, 0.2, 0.9)
    assert np.allclose((x[0], y[0]), on_circle(9.0, 0.2))
    assert np.allclose((x[-1], y[-1]), on_circle(9.0, 0.9))


def test_a_cycle_runs_from_a_stick_to_the_next_one_or_the_end():
    found = cycles([[1.0, 3.0], [5.0, 8.0]], run_end=10.0)
    assert [(c.start, c.stick_end, c.end, c.complete) for c in found] == \
        [(1.0, 3.0, 5.0, True), (5.0, 8.0, 10.0, False)]
    assert choose(found).number == 1 and choose(found, 2).number == 2
    assert choose(cycles([[5.0, 8.0]], 10.0)).end == 10.0
    with pytest.raises(ValueError, match="no cycle 3"):
        choose(found, 3)
    with pytest.raises(ValueError, match="no detected stick"):
        choose([])


def test_frames_are_the_snapshots_of_the_cycle_on_their_samples():
    steps = np.arange(0, 1001, 10)                  # a sample every 10 steps, dt 0.01
    time = steps * 0.01
    cycle = cycles([[1.0, 3.0], [5.0, 8.0]], run_end=10.0)[0]
    chosen, samples = frames(cycle, np.arange(0, 1001, 50), steps, time)
    np.testing.assert_array_equal(chosen, [2, 3, 4, 5, 6, 7, 8, 9, 10])   # t 1.0 to 5.0
    np.testing.assert_array_equal(steps[samples], np.arange(100, 501, 50))
    with pytest.raises(ValueError, match="no series sample at step 105"):
        frames(cycle, np.arange(5, 1001, 50), steps, time)


# --- Integration: a short run of the binary ------------------------------------------------

def binary():
    path = os.environ.get("STICKSLIP_BINARY", os.path.join(ROOT, "build", "stickslip"))
    assert os.access(path, os.X_OK), f"no stickslip binary at {path}: build it (.ci/setup)"
    return path


@pytest.fixture(scope="module")
def short_run(tmp_path_factory):
    """6 time units of the demo's small cell at a loose phi: the spring loads while the
    intruder sticks, then it slips; the sticks are detected by the binary's own analysis,
    shortened to what a short run holds, and its first time unit skipped so that the cycle is
    not the whole run."""
    work = tmp_path_factory.mktemp("movie")
    job_file = work / "job.json"
    job_file.write_text(json.dumps({"phi": 0.6998, "mu_d_pb": 0.36, "mu_s_pb": 1.0, "seed": 1,
                                    "steps": 6000, "record_interval": 20,
                                    "snapshot_interval": 100, "velocity_iterations": 10,
                                    "position_iterations": 10, "cell": SMALL_CELL}))
    path = str(work / "run.h5")
    for command in ([binary(), "run", str(job_file), "-o", path],
                    [binary(), "analyze", path, "--skip-revolutions", "0.0007",
                     "--min-stick-duration", "0.3"]):
        subprocess.run(command, check=True, capture_output=True, timeout=600)
    return path


def expected_frames(path):
    """Snapshots between the first cycle's stick start and its end, from the file alone."""
    with h5py.File(path, "r") as h5:
        (group,) = h5["runs"].values()
        sticks = group["analysis/sticks"][()]
        dt = json.loads(group.attrs["job_json"])["dt"]
        end = sticks[1, 0] if len(sticks) > 1 else group["series/time"][-1]
        times = group["snapshots/step"][()] * dt
    n = int(np.sum((times >= sticks[0, 0] - 1e-9) & (times <= end + 1e-9)))
    assert 10 < n < times.size, "the cycle is a part of the run"
    return n


def ffprobe_frames(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                          "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", path],
                         check=True, capture_output=True, text=True)
    return int(out.stdout.strip())


@pytest.mark.integration
def test_picture_and_mp4_of_one_cycle(short_run, tmp_path):
    proc = run([MOVIE, short_run, "-o", str(tmp_path)])
    assert proc.returncode == 0, proc.stderr
    picture, movie = tmp_path / "fig1_setup.png", tmp_path / "stick_slip_cycle.mp4"
    assert proc.stdout.split() == [str(picture), str(movie)]
    assert png_ok(picture)
    with open(movie, "rb") as f:
        assert f.read(12)[4:8] == b"ftyp"            # an MP4 container
    assert ffprobe_frames(str(movie)) == expected_frames(short_run)


@pytest.mark.integration
def test_gif_of_one_cycle(short_run, tmp_path):
    from PIL import Image
    proc = run([MOVIE, short_run, "-o", str(tmp_path), "--format", "gif", "--cycle", "1"])
    assert proc.returncode == 0, proc.stderr
    with Image.open(tmp_path / "stick_slip_cycle.gif") as gif:
        assert gif.format == "GIF" and gif.n_frames == expected_frames(short_run)


@pytest.mark.integration
def test_a_run_without_snapshots_is_a_clear_error(tmp_path):
    with new_file(tmp_path / "run.h5") as h5:
        write_run(h5, job(), analysis=dict(n_sticks=0))
    proc = run([MOVIE, str(tmp_path / "run.h5"), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "no snapshots" in proc.stderr
    assert "snapshot_interval > 0" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.integration
def test_a_run_reused_from_a_slim_copy_is_a_clear_error(tmp_path):
    with new_file(tmp_path / "run.h5") as h5:
        group = h5["runs"][write_run(h5, job(), analysis=dict(n_sticks=0))]
        del group["series"]
        group.attrs["series_dropped"] = "phi.h5"
    proc = run([MOVIE, str(tmp_path / "run.h5"), "-o", str(tmp_path / "out")])
    assert proc.returncode == 2 and "came from a slim copy" in proc.stderr
    assert "Traceback" not in proc.stderr
