"""The physical constants a run was made with, from the file's /constants group."""

from dataclasses import dataclass, fields

from .archive import ArchiveError, REGENERATE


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
    group = h5.get("constants")
    names = [f.name for f in fields(Constants)]
    missing = names if group is None else [n for n in names if n not in group]
    if missing:
        where = "/constants" if group is None else "/constants/" + ", /constants/".join(missing)
        raise ArchiveError(f"{h5.filename} has no {where}: {REGENERATE}")
    return Constants(**{n: float(group[n][()]) for n in names})
