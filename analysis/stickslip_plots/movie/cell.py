"""The cell's wall triangles, from the run's job_json `cell`, as core/scene.cpp builds them."""

import numpy as np


def ring_triangles(ring, apex_outward):
    """[count, 3, 2] vertices: each triangle's base midpoint (placement "base", the default) or
    its centre ("centre") lies on the ring's radius, and its apex points away from the centre
    (apex_outward) or towards it."""
    count, side = int(ring["count"]), float(ring["side"])
    height = side * np.sqrt(3.0) / 2.0
    offset = height / 3.0 if ring.get("placement", "base") == "centre" else 0.0
    inward = -1.0 if apex_outward else 1.0  # from the ring's radius to the base
    radius = float(ring["radius"]) + inward * offset
    apex = radius + height if apex_outward else radius - height
    a = 2.0 * np.pi * np.arange(count) / count
    radial = np.column_stack([np.cos(a), np.sin(a)])
    tangential = np.column_stack([-radial[:, 1], radial[:, 0]])
    half = 0.5 * side
    return np.stack([radius * radial - half * tangential, radius * radial + half * tangential,
                     apex * radial], axis=1)


def cell_triangles(cell):
    """Both rings, pointing into the channel: the inner ring outward, the outer ring inward."""
    return np.concatenate([ring_triangles(cell["inner"], apex_outward=True),
                           ring_triangles(cell["outer"], apex_outward=False)])


def on_circle(radius, angle):
    """(x, y) of an angle (rad, unwrapped or not) on a circle."""
    return radius * np.cos(angle), radius * np.sin(angle)


def spring_path(radius, theta_from, theta_to, coils=10, amplitude=0.35):
    """A zigzag along the arc from one angle to the other: the torsion spring, whose extension is
    the angle between its ends. Straight leads of a tenth at either end."""
    inner = np.linspace(0.1, 0.9, 2 * coils + 1)
    zigzag = amplitude * (-1.0) ** np.arange(inner.size)
    zigzag[0] = zigzag[-1] = 0.0
    s = np.concatenate([[0.0], inner, [1.0]])
    wiggle = np.concatenate([[0.0], zigzag, [0.0]])
    angle = theta_from + s * (theta_to - theta_from)
    return on_circle(radius + wiggle, angle)
