"""The picture (Fig. 1) and the animation of one cycle, from arrays: no file is read here."""

from dataclasses import dataclass

import numpy as np
from matplotlib import animation

from ..plotting import plt
from .pack import PackDrawing


@dataclass
class Scene:
    """What the picture and the movie show of one run."""
    title: str
    cell: dict                  # the job's cell
    radius: np.ndarray          # per grain, d
    intruder_diameter: float    # d
    time: np.ndarray            # the series, sqrt(d/g)
    force: np.ndarray           # spring force, m g
    theta_intruder: np.ndarray  # rad
    theta_drive: np.ndarray     # rad


def setup_picture(scene, xy, sample, path):
    """The pack at one snapshot (xy [n_grains, 2]) and its series sample index."""
    fig, ax = plt.subplots(figsize=(6.4, 6.6))
    pack = PackDrawing(ax, scene.cell, scene.radius, scene.intruder_diameter)
    pack.update(xy, scene.theta_intruder[sample], scene.theta_drive[sample])
    ax.set_title(f"{scene.title}\nt = {scene.time[sample]:.1f} " + r"$\sqrt{d/g}$"
                 + f", spring force {scene.force[sample]:.0f} " + r"$mg$", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def writer(kind, fps):
    if kind == "mp4":
        # yuv420p: the pixel format every player reads; crf 28 keeps a cycle within a few MB.
        return animation.FFMpegWriter(fps=fps, codec="libx264",
                                      extra_args=["-pix_fmt", "yuv420p", "-crf", "28"])
    return animation.PillowWriter(fps=fps)


def cycle_movie(scene, cycle, frames_xy, samples, path, kind, fps):
    """One frame per snapshot of the cycle; the force trace beside it with a moving marker."""
    fig, (ax_pack, ax_force) = plt.subplots(1, 2, figsize=(11.0, 5.2),
                                            gridspec_kw=dict(width_ratios=[1.0, 1.05]))
    pack = PackDrawing(ax_pack, scene.cell, scene.radius, scene.intruder_diameter)
    margin = 0.05 * (cycle.end - cycle.start)
    shown = (scene.time >= cycle.start - margin) & (scene.time <= cycle.end + margin)
    ax_force.plot(scene.time[shown], scene.force[shown], color="tab:red", lw=1.0)
    ax_force.axvspan(cycle.start, cycle.stick_end, color="0.88", lw=0, label="detected stick")
    ax_force.set_xlabel(r"time ($\sqrt{d/g}$)")
    ax_force.set_ylabel(r"spring force ($mg$)")
    ax_force.set_xlim(cycle.start - margin, cycle.end + margin)
    ax_force.set_ylim(bottom=0)
    ax_force.grid(alpha=0.3, lw=0.5)
    ax_force.legend(loc="lower right", fontsize=9)
    (marker,) = ax_force.plot([], [], "o", color="black", ms=6, zorder=5)
    cursor = ax_force.axvline(cycle.start, color="0.3", lw=0.8)
    fig.suptitle(f"{scene.title}: cycle {cycle.number}, a stick and the slip that follows",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))

    def draw(i):
        s = samples[i]
        t = scene.time[s]
        marker.set_data([t], [scene.force[s]])
        cursor.set_xdata([t, t])
        phase = "stick" if t <= cycle.stick_end else "slip"
        ax_pack.set_title(f"t = {t:.1f} " + r"$\sqrt{d/g}$" + f" ({phase})", fontsize=10)
        return pack.update(frames_xy[i], scene.theta_intruder[s], scene.theta_drive[s])

    movie = animation.FuncAnimation(fig, draw, frames=len(samples), blit=False)
    movie.save(path, writer=writer(kind, fps), dpi=100)
    plt.close(fig)
