"""How the method chart writes numbers and wraps text."""

import math

import numpy as np


def short_number(x):
    """1e7 -> '1e7', 3e9 -> '3e9', 0.005 -> '0.005', 10 -> '10'."""
    x = float(x)
    if x != 0 and (abs(x) >= 1e5 or abs(x) < 1e-4):
        exponent = int(math.floor(math.log10(abs(x))))
        return f"{x / 10 ** exponent:.3g}e{exponent}"
    return f"{x:g}"


def fmt(x, digits=3):
    if x is None or not np.isfinite(x):
        return "—"
    if abs(x) < 1e-12:
        return "0"
    if abs(x) >= 1000 or abs(x) < 0.01:
        return f"{x:.{digits - 1}e}"
    return f"{x:.{digits}g}"


def fmt_dev(d):
    """A deviation in noise floors: two decimals (0 when it is round-off)."""
    if d is None or not np.isfinite(d):
        return "—"
    if abs(d) < 5e-3:
        return "0" if abs(d) < 1e-9 else "0.00"
    return f"{d:.2f}" if d < 100 else f"{d:.0f}"


def wrap(message, width):
    words, lines, line = message.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    if line:
        lines.append(line)
    return "\n".join(lines)
