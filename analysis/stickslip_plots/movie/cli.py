"""stickslip-movie RUN.h5 -o OUTDIR [--run JOB_ID] [--cycle N] [--format mp4|gif] [--fps F]

From a run's grain snapshots (a job with snapshot_interval > 0, a multiple of its
record_interval) and its detected sticks:
  fig1_setup.png          the pack at the end of the cycle's stick, when the spring is most
                          loaded: grains, wall triangles, the intruder, the spring's driven end
                          (red) and the spring between them (the paper's Fig. 1 / Fig. 2)
  stick_slip_cycle.mp4    one stick-slip cycle, a frame per snapshot, the spring force beside
                          it (.gif where ffmpeg is missing, or with --format gif)
The cycle runs from a detected stick's start through the slip to the next stick's start (or the
end of the run). Default: the first cycle that a next stick ends.
"""

import argparse
import os
import sys

import numpy as np
from matplotlib import animation

from ..plotting import announce
from ..read.archive import ArchiveError, open_file
from ..read.constants import read_constants
from ..read.runs import read_run
from . import note
from .cycle import choose, cycles, frames
from .drawing import Scene, cycle_movie, setup_picture


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="movie", description="The paper's Fig. 1 and a movie of one stick-slip cycle from "
                                  "a stickslip run's snapshots. Prints each file written.")
    parser.add_argument("file", help="run file or archive holding the run")
    parser.add_argument("-o", "--outdir", default=".", help="output folder (default: .)")
    parser.add_argument("--run", metavar="JOB_ID", help="the run (needed when the file holds "
                                                        "several)")
    parser.add_argument("--cycle", type=int, metavar="N",
                        help="the N-th detected stick's cycle (1 = the first); default: the "
                             "first that a next stick ends")
    parser.add_argument("--format", choices=("mp4", "gif"),
                        help="default: mp4 where ffmpeg is installed, else gif")
    parser.add_argument("--fps", type=float, default=20.0, help="frames per second (default 20)")
    return parser.parse_args(argv)


def pick_run(h5, wanted):
    ids = sorted(h5["runs"]) if "runs" in h5 else []
    if wanted is None and len(ids) != 1:
        raise ArchiveError(f"{h5.filename} holds {len(ids)} runs: name one with --run JOB_ID")
    job_id = wanted if wanted is not None else ids[0]
    if job_id not in ids:
        raise ArchiveError(f"no run {job_id} in {h5.filename}")
    return job_id


def series_of(group, names):
    return {n: np.asarray(group["series"][n][()]) for n in names}


def make(args):
    with open_file(args.file) as h5:
        constants = read_constants(h5)
        job_id = pick_run(h5, args.run)
        group = h5["runs"][job_id]
        run = read_run(job_id, group)
        if "series_dropped" in group.attrs or "slim_of" in h5.attrs:
            raise ArchiveError(f"run {job_id} came from a slim copy, without its series and "
                               f"snapshots: run the job again for a movie")
        if "snapshots" not in group:
            raise ArchiveError(f"run {job_id} has no snapshots: run the job with "
                               f"snapshot_interval > 0")
        if run.sticks is None:
            raise ArchiveError(f"run {job_id} has no analysis/sticks: `stickslip analyze` it")
        s = series_of(group, ("step", "time", "spring_force", "theta_intruder", "theta_drive"))
        snapshots = group["snapshots"]
        cycle = choose(cycles(run.sticks, s["time"][-1]), args.cycle)
        chosen, samples = frames(cycle, snapshots["step"][()], s["step"], s["time"])
        xy = snapshots["xy"][chosen]       # only the cycle's frames are read
        job = run.job
        scene = Scene(f"run {job_id}: phi {job['phi']:g}, mu_d_pb {job['mu_d_pb']:g}, "
                      f"mu_s_pb {job['mu_s_pb']:g}, seed {run.seed}", job["cell"],
                      snapshots["radius"][()], constants.intruder_diameter, s["time"],
                      s["spring_force"], s["theta_intruder"], s["theta_drive"])
    if not cycle.complete:
        note(f"cycle {cycle.number} is the run's last stick: it ends with the run")
    os.makedirs(args.outdir, exist_ok=True)
    # The picture: the last frame of the stick, when the spring is most loaded.
    in_stick = np.flatnonzero(scene.time[samples] <= cycle.stick_end)
    last = in_stick[-1] if in_stick.size else 0
    picture = os.path.join(args.outdir, "fig1_setup.png")
    setup_picture(scene, xy[last], samples[last], picture)
    announce(picture)
    kind = args.format or ("mp4" if animation.writers.is_available("ffmpeg") else "gif")
    if args.format is None and kind == "gif":
        note("ffmpeg not found: writing a GIF (Debian: apt-get install ffmpeg)")
    movie = os.path.join(args.outdir, f"stick_slip_cycle.{kind}")
    cycle_movie(scene, cycle, xy, samples, movie, kind, args.fps)
    announce(movie)
    note(f"cycle {cycle.number}: t {cycle.start:g} to {cycle.end:g}, stick until "
         f"{cycle.stick_end:g}; {len(samples)} frames")


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        make(args)
    except (ArchiveError, ValueError) as error:
        print(f"movie: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
