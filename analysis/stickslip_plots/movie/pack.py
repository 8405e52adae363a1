"""Drawing the pack as the paper's Fig. 2 shows it: light blue grains, the static triangle
rings, the blue intruder, a red dot at the driven end of the torsion spring, the spring."""

import numpy as np
from matplotlib.collections import EllipseCollection, PolyCollection
from matplotlib.patches import Circle

from .cell import cell_triangles, on_circle, spring_path

GRAIN = "#a6d8f0"          # light blue
WALL = "0.45"
INTRUDER = "#1f4fbf"       # blue
DRIVE = "#d62728"          # red
SPRING = "0.15"


class PackDrawing:
    """The artists of one pack picture; update() moves them to another snapshot."""

    def __init__(self, ax, cell, radius, intruder_diameter):
        self.orbit = float(cell["intruder_orbit_radius"])
        outer = float(cell["outer"]["radius"]) + float(cell["outer"]["side"])
        ax.set_xlim(-outer, outer)
        ax.set_ylim(-outer, outer)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.add_collection(PolyCollection(cell_triangles(cell), facecolors=WALL, edgecolors=WALL,
                                         linewidths=0.3))
        diameters = 2.0 * np.asarray(radius, dtype=float)
        self.grains = EllipseCollection(diameters, diameters, np.zeros_like(diameters),
                                        units="xy", offsets=np.zeros((diameters.size, 2)),
                                        offset_transform=ax.transData, facecolors=GRAIN,
                                        edgecolors="#5b9bc4", linewidths=0.3)
        ax.add_collection(self.grains)
        self.intruder = Circle((self.orbit, 0.0), 0.5 * intruder_diameter, facecolor=INTRUDER,
                               edgecolor="black", linewidth=0.6, zorder=4)
        ax.add_patch(self.intruder)
        (self.spring,) = ax.plot([], [], color=SPRING, lw=1.0, zorder=5)
        (self.drive,) = ax.plot([], [], "o", color=DRIVE, ms=6, mec="black", mew=0.5, zorder=6)

    def update(self, xy, theta_intruder, theta_drive):
        self.grains.set_offsets(np.asarray(xy, dtype=float))
        self.intruder.center = on_circle(self.orbit, theta_intruder)
        self.spring.set_data(*spring_path(self.orbit, theta_intruder, theta_drive))
        # The spring only pulls: slack (intruder ahead of its driven end) it is drawn grey.
        self.spring.set_color(SPRING if theta_drive >= theta_intruder else "0.6")
        x, y = on_circle(self.orbit, theta_drive)
        self.drive.set_data([x], [y])
        return self.grains, self.intruder, self.spring, self.drive
