"""The physical constants a run was made with, from the file's /constants group."""

from dataclasses import dataclass, fields

from .archive import require


@dataclass(frozen=True)
class Constants:
    drive_omega: float          # rad per sqrt(d/g), the spring's far end
    spring_constant: float      # m g d / rad, torsion spring K
    intruder_mass: float        # m
    intruder_diameter: float    # d
    large_diameter: float       # d
    revolution_time: float      # sqrt(d/g) per drive revolution
    lab_small_diameter: float   # m, the experiment's d
    lab_time_unit: float        # s per sqrt(d/g)
    lab_force_unit: float       # N per m g
    lab_drive_omega: float      # rad/s


def read_constants(h5):
    """Constants from /constants; ArchiveError naming whatever is missing."""
    names = [f.name for f in fields(Constants)]
    require(h5, [f"constants/{n}" for n in names])
    return Constants(**{n: float(h5["constants"][n][()]) for n in names})
