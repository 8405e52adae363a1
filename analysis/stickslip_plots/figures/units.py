"""What the axes show: simulation units, or the experiment's through the file's /constants."""


class Units:
    """Factors from simulation values to displayed ones, and the unit names.

    Simulation units: length d, mass m, g = 1, time sqrt(d/g). With lab=True the axes show the
    experiment's s, rad/s, N and cm, by the calibration the run stored (/constants lab_*)."""

    def __init__(self, constants, lab):
        self.lab = lab
        self.revolution_time = constants.revolution_time                # sqrt(d/g), always
        self.time = constants.lab_time_unit if lab else 1.0            # per sqrt(d/g)
        self.angvel = 1.0 / constants.lab_time_unit if lab else 1.0    # per rad/sqrt(d/g)
        self.force = constants.lab_force_unit if lab else 1.0          # per m g
        self.length = 100.0 * constants.lab_small_diameter if lab else 1.0   # cm per d
        self.drive = constants.drive_omega * self.angvel
        self.time_unit = "s" if lab else r"$\sqrt{d/g}$"
        self.angvel_unit = "rad/s" if lab else r"rad/$\sqrt{d/g}$"
        self.force_unit = "N" if lab else r"$mg$"
        self.length_unit = "cm" if lab else r"$d$"

    def for_unit(self, unit):
        """(factor, label) for a dataset's `unit` attribute (every dataset carries one)."""
        table = {
            "sqrt(d/g)": (self.time, self.time_unit),
            "rad/sqrt(d/g)": (self.angvel, self.angvel_unit),
            "m g": (self.force, self.force_unit),
            "d": (self.length, self.length_unit),
            "rad": (1.0, "rad"),
        }
        return table.get(unit, (1.0, unit))

    def angvel_label(self, what):
        return f"{what} ({self.angvel_unit})"

    def force_label(self, what="spring force $F$"):
        return f"{what} ({self.force_unit})"

    def time_label(self, what):
        return f"{what} ({self.time_unit})"

    def velocity_pdf_label(self):
        return "PDF (s/rad)" if self.lab else r"PDF ($\sqrt{d/g}$/rad)"

    def force_pdf_label(self):
        return f"PDF (1/{self.force_unit})"
