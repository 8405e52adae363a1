"""Settings (methods) and regimes (physics): how a method campaign's points are grouped.

A point is every job key but the seed. Its job keys split in two: the physics (phi, mu_d_pb,
mu_s_pb and the grain counts that follow phi: read.points.REGIME_KEYS), which makes the regime,
and the rest, which is the method, the setting. One setting in one regime is exactly one point."""

import json
from dataclasses import dataclass, field

from ..read.points import REGIME_KEYS, regime_of
from .formatting import short_number

# The reference every setting is compared with: the paper's method (Sec. II: dt 0.001, "typically
# 100" iterations, the intruder held on its circle, no sleeping, restitution 0.05 applied at every
# speed). It is the chart's choice of what to compare against, matched on these keys.
PAPER_METHOD = {"dt": 0.001, "velocity_iterations": 100, "position_iterations": 100,
                "intruder_hold": "joint", "sleeping": False, "restitution_threshold": 0.0}


def described(reference_def):
    """"dt 0.001, velocity_iterations 100, ...": the reference's definition, for messages."""
    return ", ".join(f"{k} {json.dumps(v)}" for k, v in reference_def.items())


def method_of(job):
    return {k: v for k, v in job.items() if k not in REGIME_KEYS and k != "seed"}


def key_of(values):
    return json.dumps(values, sort_keys=True)


@dataclass
class Setting:
    key: str
    method: dict                                   # the point's job keys that are not physics
    name: str = ""
    points: dict = field(default_factory=dict)     # regime key -> Point
    reference: bool = False

    def runs(self):
        return [r for p in self.points.values() for r in p.runs]

    def planned(self):
        return sum(len(p.job_ids) for p in self.points.values())


def make_settings(points, reference_def):
    """Points grouped by their method, in the order the points come (sweep order)."""
    settings = {}
    for point in points:
        method = method_of(point.job)
        setting = settings.setdefault(key_of(method), Setting(key_of(method), method))
        setting.points[key_of(regime_of(point.job))] = point
    settings = list(settings.values())
    for s in settings:
        s.reference = all(s.method.get(k) == v for k, v in reference_def.items())
    return settings


def pick_reference(settings, note):
    candidates = sorted((s for s in settings if s.reference),
                        key=lambda s: -sum(r.done for r in s.runs()))
    if len(candidates) > 1:
        note(f"{len(candidates)} settings match the reference's attributes; taking the one with "
             f"most done runs")
        for s in candidates[1:]:
            s.reference = False
    return candidates[0] if candidates else None


def duration(method):
    return method["steps"] * method["dt"]


def sampling_time(method):
    return method["record_interval"] * method["dt"]


def same_sampling(method, want):
    """True when a run samples every `want` time units, to within half a step, or every step
    where its step is longer than that."""
    dt = method["dt"]
    return (abs(method["record_interval"] * dt - want) <= 0.5 * dt * (1 + 1e-9)
            or (method["record_interval"] == 1 and dt >= want))


ORDER = ["dt", "velocity_iterations", "position_iterations", "intruder_hold", "radial_stiffness",
         "sleeping", "restitution_threshold", "continuous"]
ABBREV = {"dt": "dt", "velocity_iterations": "vi", "position_iterations": "pi",
          "restitution_threshold": "rt", "record_interval": "rec"}


def setting_name(method, base, sampling):
    """What differs from the base, shortly: "dt0.005 vi10", "spring k=1e7", "sleep"."""
    spring = method.get("intruder_hold") == "spring"
    parts = []
    for k in ORDER + sorted(k for k in method if k not in ORDER and k != "steps"):
        if k not in method:
            continue
        v = method[k]
        if k == "record_interval":       # named when the sampling in time differs, not the steps
            if not same_sampling(method, sampling):
                parts.append(f"rec{v}")
        elif v == base.get(k):
            continue
        elif k == "intruder_hold":
            parts.append(f"spring k={short_number(method['radial_stiffness'])}" if spring else v)
        elif k == "radial_stiffness":
            if spring and base.get("intruder_hold") == "spring":   # else named with the hold
                parts.append(f"k={short_number(v)}")
        elif k == "sleeping":
            parts.append("sleep" if v else "no sleep")
        elif k == "continuous":
            parts.append("ccd" if v else "no ccd")
        elif k in ABBREV:
            parts.append(f"{ABBREV[k]}{short_number(v)}")
        elif k == "cell":
            parts.append("cell*")
        else:
            parts.append(f"{k}={short_number(v) if isinstance(v, float) else v}")
    if "steps" in base and abs(duration(method) / duration(base) - 1) > 0.01:
        parts.append(f"T={duration(method):.4g}")
    return " ".join(parts) or "same as reference"


def name_settings(settings, reference, reference_def):
    """Names each setting by how it differs from the reference; keys every setting shares are
    never named. Without a reference in the data, from the reference's definition."""
    shared = {}
    for k in set().union(*(s.method for s in settings)) if settings else ():
        values = {key_of(s.method.get(k)) for s in settings}
        if len(values) == 1:
            shared[k] = settings[0].method.get(k)
    base = reference.method if reference else dict(shared, **reference_def)
    # Runs sampled alike in time are not told apart by their record_interval: the reference's
    # sampling, else the one most settings share.
    times = [round(sampling_time(s.method), 9) for s in settings]
    sampling = (sampling_time(reference.method) if reference
                else max(set(times), key=times.count) if times else 0.0)
    seen = {}
    for s in settings:
        s.name = "reference" if s is reference else setting_name(s.method, base, sampling)
        count = seen.get(s.name, 0)
        seen[s.name] = count + 1
        if count:
            s.name = f"{s.name} #{count + 1}"
