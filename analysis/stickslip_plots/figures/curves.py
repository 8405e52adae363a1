"""Which points make a curve: those sharing every job key but the swept one.

The grain counts n_large, n_small follow phi, and steps is how long a point was measured, not
what (the densest phi runs longer to count its sticks), so none of them is held fixed."""

import json
from dataclasses import dataclass

from ..read.points import GRAIN_COUNTS, REGIME_AXES
from . import note

PHYSICS = REGIME_AXES  # what a figure sweeps, and names on its curves
NOT_FIXED = GRAIN_COUNTS + ("steps",)
SYMBOL = {"phi": r"$\phi$", "mu_d_pb": r"$\mu_{\rm d}^{\rm pb}$",
          "mu_s_pb": r"$\mu_{\rm s}^{\rm pb}$"}
FILE_NAME = {"phi": "phi", "mu_d_pb": "mu_d", "mu_s_pb": "mu_s"}


@dataclass
class Curve:
    fixed: dict      # the job keys all its points share
    points: list     # sorted by the swept value

    def size(self, swept):
        return len({p.value(swept) for p in self.points})


def fmt(value):
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def curves(points, swept):
    """Groups of points sharing everything but `swept`, each with >= 2 values of it."""
    groups = {}
    for point in points:
        fixed = {k: v for k, v in point.job.items() if k != swept and k not in NOT_FIXED}
        key = json.dumps(fixed, sort_keys=True)
        groups.setdefault(key, Curve(fixed, [])).points.append(point)
    out = []
    for curve in groups.values():
        curve.points.sort(key=lambda p: p.value(swept))
        if curve.size(swept) >= 2:
            out.append(curve)
    out.sort(key=lambda c: tuple(c.fixed[k] for k in PHYSICS if k != swept)
             + (json.dumps(c.fixed, sort_keys=True),))
    return out


def drawn_curves(points, swept, figure, cap):
    """The curves a figure draws. Where some curve holds three or more values of `swept`, the
    two-value ones are left out: they are the ends of another sweep (a phi sweep run on a
    frictional and a frictionless base gives a two-value mu_d "sweep" at every phi) and would
    bury the real sweep under a dozen two-point curves. At most `cap` curves, richest first."""
    found = curves(points, swept)
    if any(c.size(swept) >= 3 for c in found):
        pairs = [c for c in found if c.size(swept) == 2]
        if pairs:
            note(f"{figure}: {len(pairs)} group(s) with only two values of {swept} left out "
                 f"(e.g. {plain_label(pairs[0].fixed, swept)})")
        found = [c for c in found if c.size(swept) >= 3]
    if len(found) > cap:
        keep = {id(c) for c in sorted(found, key=lambda c: -c.size(swept))[:cap]}
        note(f"{figure}: {len(found) - cap} of {len(found)} groups left out (at most {cap})")
        found = [c for c in found if id(c) in keep]
    return found


def varying_keys(curves_drawn):
    """Keys other than the physics that differ between the curves: the label must name them."""
    keys = set().union(*(c.fixed for c in curves_drawn)) - set(PHYSICS) if curves_drawn else set()
    return sorted(k for k in keys
                  if len({json.dumps(c.fixed.get(k), sort_keys=True) for c in curves_drawn}) > 1)


def label(curve, swept, others=()):
    parts = [f"{SYMBOL[k]} = {fmt(curve.fixed[k])}" for k in PHYSICS if k != swept]
    return ", ".join(parts + [f"{k} = {fmt(curve.fixed.get(k))}" for k in others])


def plain_label(fixed, swept):
    return ", ".join(f"{k} = {fmt(fixed[k])}" for k in PHYSICS if k != swept)


def base_name(mu_d):
    return "frictional base" if mu_d > 0 else "frictionless base"
