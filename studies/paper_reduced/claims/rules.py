"""The paper's claims, each as a rule on the sweeps' points: what is measured, and the verdict.

Verdicts: "reproduced", "not reproduced", "inconclusive" (noise could flip it, or the points
are too few), "no data". A difference counts only beyond 1.645 of its error (one-sided 95%); the
errors are those of claims/points.py (a point's own, or the packing-to-packing spread the
validation measured over the root of its seeds, whichever is larger). A claim of no effect
(claims 8 and 15) needs more than no difference: the effect's 90% interval must stay under a
factor of 2 (`flatness`). The PDFs' shapes have no error bar: a shape claim is read from the
mode (the bin of highest density), and is reproduced only where the mode is unambiguous: at
zero (below a third of the drive speed) or at the drive speed (within half of it either side),
and for the force, near zero meaning the first two bins."""

import math
from dataclasses import dataclass

import numpy as np

from stickslip_plots.figures.point_table import number as fmt, with_error

Z = 1.645
FRICTIONAL, FRICTIONLESS = 0.36, 0.0
# Claims 3 and 5 set the PDFs' shapes at low phi against high phi: a verdict needs a stored
# phi at or below the first and one at or above the second (the paper's "below 0.67" of
# claim 10, and its high packing fraction 0.7724), not just the ends of what is stored so far.
LOW_PHI, HIGH_PHI = 0.67, 0.7724


@dataclass
class Claim:
    number: int
    title: str
    measured: str
    verdict: str
    why: str


def separation(a, ea, b, eb):
    """How many combined errors a lies above b; NaN without an error."""
    e = math.hypot(ea, eb)
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(e) and e > 0):
        return math.nan
    return (a - b) / e


def compare(a, ea, b, eb):
    """+1 when a > b beyond Z combined errors, -1 when below, 0 otherwise (or no error)."""
    z = separation(a, ea, b, eb)
    return 1 if z > Z else (-1 if z < -Z else 0)


def velocity_mode(point, drive):
    """The velocity PDF's mode over the drive speed, and 'zero', 'drive' or 'between'."""
    pdf = point.velocity_pdf
    if pdf is None or not np.any(pdf.density > 0):
        return math.nan, "none"
    mode = float(pdf.centres[int(np.argmax(pdf.density))]) / drive
    return mode, "zero" if abs(mode) < 1 / 3 else ("drive" if 0.5 <= mode <= 1.5 else "between")


def force_mode(point):
    """The force PDF's mode (m g), and whether it lies in the first two bins."""
    pdf = point.force_pdf
    if pdf is None or not np.any(pdf.density > 0):
        return math.nan, False
    i = int(np.argmax(pdf.density))
    return float(pdf.centres[i]), i <= 1


def weighted_slope(x, y, e):
    """Least-squares slope of y on x weighted by 1/e^2, and its standard error."""
    x, y, e = (np.asarray(v, dtype=float) for v in (x, y, e))
    ok = np.isfinite(x) & np.isfinite(y) & np.isfinite(e) & (e > 0)
    if ok.sum() < 3:
        return math.nan, math.nan
    w = 1.0 / e[ok] ** 2
    xm = np.sum(w * x[ok]) / w.sum()
    sxx = np.sum(w * (x[ok] - xm) ** 2)
    slope = float(np.sum(w * (x[ok] - xm) * y[ok]) / sxx)
    return slope, float(1.0 / math.sqrt(sxx))


def trend_sign(slope, se):
    """+1 for a slope above zero beyond Z of its error, -1 below, 0 otherwise."""
    return 1 if slope > Z * se else (-1 if slope < -Z * se else 0)


def modes_text(points, drive, key="phi"):
    return ", ".join(f"{getattr(p, key):g}: {fmt(velocity_mode(p, drive)[0], 2)}" for p in points)


def claim_stick_slip(s):
    p = s.points.get((0.7724, FRICTIONAL, 1.0))
    if p is None:
        return "no data", "", "phi 0.7724 on the frictional base not stored"
    per_rev = p.sticks / p.revolutions if p.revolutions > 0 else math.nan
    stuck = p.values["stuck_fraction"]
    measured = f"stuck fraction {with_error(stuck, p.errors['stuck_fraction'])}, {fmt(per_rev)} sticks per analysed revolution"
    ok = stuck > 0.5 and per_rev >= 2
    return ("reproduced" if ok else "not reproduced"), measured, "stuck most of the time, in repeated sticks"


def claim_frictionless_flow(s):
    points = s.curve(mu_d=FRICTIONLESS, mu_s=1.0)
    if not points:
        return "no data", "", "no frictionless point stored"
    classes = [velocity_mode(p, s.drive_omega)[1] for p in points]
    stuck = ", ".join(f"{p.phi:g}: {fmt(p.values['stuck_fraction'], 2)}" for p in points)
    measured = f"velocity mode / drive: {modes_text(points, s.drive_omega)}; stuck fraction {stuck}"
    flowing = [c == "drive" and p.values["stuck_fraction"] < 0.5 for c, p in zip(classes, points)]
    verdict = "reproduced" if all(flowing) else ("not reproduced" if not any(flowing) else "inconclusive")
    return verdict, measured, f"{sum(flowing)} of {len(points)} phi flow at the drive speed, stuck under half the time"


def low_and_high_phi_missing(points):
    """Why the frictional points cannot judge a low-phi against high-phi claim, or ''."""
    if len(points) < 2:
        return "fewer than 2 frictional phi stored"
    if points[0].phi > LOW_PHI + 1e-9 or points[-1].phi < HIGH_PHI - 1e-9:
        return (f"frictional phi {points[0].phi:g}-{points[-1].phi:g} stored; the claim needs one at or "
                f"below {LOW_PHI:g} and one at or above {HIGH_PHI:g}")
    return ""


def claim_velocity_pdf_frictional(s):
    points = s.curve(mu_d=FRICTIONAL, mu_s=1.0)
    if missing := low_and_high_phi_missing(points):
        return "no data", "", missing
    low, high = velocity_mode(points[0], s.drive_omega)[1], velocity_mode(points[-1], s.drive_omega)[1]
    measured = f"velocity mode / drive: {modes_text(points, s.drive_omega)}"
    if low == "drive" and high == "zero":
        return "reproduced", measured, f"the lowest phi peaks at the drive speed, the highest at zero"
    if high != "zero" or low == "zero":
        return "not reproduced", measured, f"lowest phi: {low}, highest: {high}"
    return "inconclusive", measured, f"lowest phi: {low}, highest: {high}"


def claim_velocity_pdf_frictionless(s):
    points = s.curve(mu_d=FRICTIONLESS, mu_s=1.0)
    if not points:
        return "no data", "", "no frictionless point stored"
    classes = [velocity_mode(p, s.drive_omega)[1] for p in points]
    measured = f"velocity mode / drive: {modes_text(points, s.drive_omega)}"
    n = classes.count("drive")
    verdict = "reproduced" if n == len(points) else ("not reproduced" if "zero" in classes else "inconclusive")
    return verdict, measured, f"{n} of {len(points)} phi peak at the drive speed"


def claim_force_pdf_frictional(s):
    points = s.curve(mu_d=FRICTIONAL, mu_s=1.0)
    if missing := low_and_high_phi_missing(points):
        return "no data", "", missing
    modes = [force_mode(p) for p in points]
    measured = "force mode (m g): " + ", ".join(f"{p.phi:g}: {fmt(m[0])}" for p, m in zip(points, modes))
    low_zero, high_zero = modes[0][1], modes[-1][1]
    if low_zero and not high_zero:
        return "reproduced", measured, "near zero at the lowest phi, away from it at the highest"
    return "not reproduced", measured, f"lowest phi near zero: {low_zero}; highest phi near zero: {high_zero}"


def claim_force_pdf_frictionless(s):
    points = s.curve(mu_d=FRICTIONLESS, mu_s=1.0)
    if not points:
        return "no data", "", "no frictionless point stored"
    modes = [force_mode(p) for p in points]
    p90 = ", ".join(f"{p.phi:g}: {fmt(p.values['force_p90'])}" for p in points)
    measured = ("force mode (m g): " + ", ".join(f"{p.phi:g}: {fmt(m[0])}" for p, m in zip(points, modes))
                + f"; p90 (m g): {p90}")
    n = sum(m[1] for m in modes)
    verdict = "reproduced" if n == len(points) else ("not reproduced" if n == 0 else "inconclusive")
    return verdict, measured, f"{n} of {len(points)} phi peak in the first two force bins"


def log_trend(points, name, key="phi"):
    """The weighted slope of ln(value) against key, and its error. In logs, because a point's
    error is mostly relative (the packing spread): a linear fit would weigh the small values
    most, and one jammed run would set the trend."""
    points = [p for p in points if p.values[name] > 0]
    v = np.array([p.values[name] for p in points])
    return weighted_slope([getattr(p, key) for p in points], np.log(v),
                          np.array([p.errors[name] for p in points]) / v)


# A claim of no effect ("independent of phi", "a marginal role") is reproduced only where the
# data bound the effect, not merely where they fail to show one: the change of ln(value) over
# the range, plus Z of its error (the 90% interval's far end), stays under a factor FLAT_FACTOR.
FLAT_FACTOR = 2.0


def flatness(slope, se, span):
    """'changes' (beyond Z errors), 'flat' (bounded under FLAT_FACTOR), 'unbounded' (within its
    errors, which reach past FLAT_FACTOR), or 'unknown' (no trend)."""
    change, error = abs(slope * span), se * span
    if not (math.isfinite(change) and math.isfinite(error)):
        return "unknown"
    if change > Z * error:
        return "changes"
    return "flat" if change + Z * error < math.log(FLAT_FACTOR) else "unbounded"


def claim_mean_force(s):
    fr, fl = s.curve(mu_d=FRICTIONAL, mu_s=1.0), s.curve(mu_d=FRICTIONLESS, mu_s=1.0)
    if len(fr) < 3:
        return "no data", "", f"{len(fr)} frictional phi stored; 3 needed"
    a, ea = log_trend(fr, "mean_force")
    if len(fl) < 3:
        # One base's trend already says something: a frictional force that falls with phi is
        # against the paper whatever the other base does.
        measured = f"slope of ln F against phi: frictional {with_error(a, ea)}"
        if a < -Z * ea:
            return "not reproduced", measured, "falls with phi on the frictional base"
        return "inconclusive", measured, f"{len(fl)} frictionless phi stored; 3 needed"
    b, eb = log_trend(fl, "mean_force")
    shared = [(p, q) for p in fr for q in fl if math.isclose(p.phi, q.phi)]
    higher = [compare(p.values["mean_force"], p.errors["mean_force"], q.values["mean_force"], q.errors["mean_force"])
              for p, q in shared]
    ratio = ", ".join(f"{p.phi:g}: {fmt(p.values['mean_force'] / q.values['mean_force'], 2)}" for p, q in shared)
    measured = (f"slope of ln F against phi: frictional {with_error(a, ea)}, frictionless {with_error(b, eb)}; "
                f"frictional / frictionless: {ratio}")
    grows = a > Z * ea and b > Z * eb
    if grows and shared and all(h == 1 for h in higher):
        return "reproduced", measured, "grows with phi on both bases; higher on the frictional one at every phi"
    if a < -Z * ea or b < -Z * eb or any(h == -1 for h in higher):
        return "not reproduced", measured, "falls with phi on a base, or lower on the frictional one"
    return "inconclusive", measured, "a trend or a difference within its errors"


def with_sticks(points):
    return [p for p in points if not p.few_sticks and p.sticks > 0]


def claim_creep(s):
    fr = with_sticks(s.curve(mu_d=FRICTIONAL, mu_s=1.0))
    fl = [p for p in s.curve(mu_d=FRICTIONLESS, mu_s=1.0) if p.sticks > 0]
    if len(fr) < 3:
        return "no data", "", f"{len(fr)} frictional phi with 20 sticks or more; 3 needed"
    slope, se = log_trend(fr, "creep_velocity")
    span = fr[-1].phi - fr[0].phi
    shared = [(q, p) for q in fl for p in fr if math.isclose(p.phi, q.phi)]
    larger = [compare(q.values["creep_velocity"], q.errors["creep_velocity"],
                      p.values["creep_velocity"], p.errors["creep_velocity"]) for q, p in shared]
    measured = (f"frictional: ln creep changes by {with_error(slope * span, se * span)} over phi {fmt(fr[0].phi)}-{fmt(fr[-1].phi)}; "
                f"frictionless / frictional at "
                + (", ".join(f"{q.phi:g}: {fmt(q.values['creep_velocity'] / p.values['creep_velocity'], 2)}"
                             for q, p in shared) or "no phi with sticks on both"))
    flat = flatness(slope, se, span)
    if flat == "changes":
        return "not reproduced", measured, "the frictional creep changes with phi beyond its error"
    if flat != "flat":
        return "inconclusive", measured, (f"the frictional creep is flat within its error, which does not bound "
                                          f"the change under a factor {FLAT_FACTOR:g}")
    if shared and all(l == 1 for l in larger):
        return "reproduced", measured, "flat within its error on the frictional base; larger on the frictionless one"
    return "inconclusive", measured, "flat within its error; the frictionless comparison is missing or within errors"


def claim_waiting_ratio(s):
    fr = {p.key[0]: p for p in s.curve(mu_d=FRICTIONAL, mu_s=1.0) if p.sticks >= 2}
    fl = [p for p in s.curve(mu_d=FRICTIONLESS, mu_s=1.0) if p.sticks >= 2 and p.key[0] in fr]
    if not fl:
        return "no data", "", "no phi with 2 sticks or more on both bases"
    q = fl[-1]
    p = fr[q.key[0]]
    r = q.values["waiting_time"] / p.values["waiting_time"]
    e = r * math.hypot(q.errors["waiting_time"] / q.values["waiting_time"],
                       p.errors["waiting_time"] / p.values["waiting_time"])
    measured = f"at phi {q.phi:g}: frictionless / frictional waiting time {with_error(r, e)} ({q.sticks} and {p.sticks} sticks)"
    if not math.isfinite(e):
        return "inconclusive", measured, "no error bar"
    if r + Z * e < 5 or r - Z * e > 20:
        return "not reproduced", measured, "its 90% interval lies outside 5-20 (\"about ten times\")"
    if 5 <= r <= 20 and r - Z * e > 1:
        return "reproduced", measured, "within 5-20 and above 1 beyond its error"
    return "inconclusive", measured, "its interval reaches both inside and outside 5-20"


def claim_waiting_low_phi(s):
    fr = s.curve(mu_d=FRICTIONAL, mu_s=1.0)
    low = next((p for p in fr if math.isclose(p.phi, 0.648)), None)
    mid = [p for p in fr if 0.66 < p.phi < 0.72 and p.sticks > 0]
    if low is None or low.sticks == 0 or not mid:
        return "no data", "", "phi 0.648 or 0.67-0.71 missing or without sticks"
    m = float(np.mean([p.values["waiting_time"] for p in mid]))
    em = math.sqrt(sum(p.errors["waiting_time"] ** 2 for p in mid)) / len(mid)
    c = compare(low.values["waiting_time"], low.errors["waiting_time"], m, em)
    measured = f"waiting time at 0.648 {with_error(low.values['waiting_time'], low.errors['waiting_time'])}, at 0.67-0.71 {with_error(m, em)}"
    return {1: "reproduced", -1: "not reproduced", 0: "inconclusive"}[c], measured, "the difference against its error"


def mu_d_curve(s):
    return s.curve(phi=0.7724, mu_s=1.0)


def claim_large_forces_mu_d(s):
    # A trend over every point in 0.1-0.36, not its two ends: the slope of ln p90 against
    # mu_d_pb (positive where large forces grow less likely as mu_d_pb falls).
    points = [p for p in mu_d_curve(s) if p.mu_d >= 0.1 - 1e-9 and p.values["force_p90"] > 0]
    slope, se = log_trend(points, "force_p90", key="mu_d")
    if not math.isfinite(slope):
        return "no data", "", "fewer than 3 mu_d_pb in 0.1-0.36 with an error on their p90"
    measured = ("p90 of the force (m g): "
                + ", ".join(f"{p.mu_d:g}: {with_error(p.values['force_p90'], p.errors['force_p90'])}" for p in points)
                + f"; slope of ln p90 {with_error(slope, se)} per unit mu_d_pb")
    c = trend_sign(slope, se)
    return {1: "reproduced", -1: "not reproduced", 0: "inconclusive"}[c], measured, \
        f"the slope over {len(points)} points, beyond {Z} of its error"


def claim_zero_force_peak(s):
    points = mu_d_curve(s)
    below = [p for p in points if p.mu_d < 0.1 - 1e-9]
    above = [p for p in points if p.mu_d >= 0.1 - 1e-9]
    if len(below) < 2 or not above:
        return "no data", "", "2 mu_d_pb below 0.1 and one above needed"
    measured = "force mode (m g): " + ", ".join(f"{p.mu_d:g}: {fmt(force_mode(p)[0])}" for p in points)
    n = sum(force_mode(p)[1] for p in below)
    verdict = "reproduced" if n == len(below) else ("not reproduced" if n == 0 else "inconclusive")
    return verdict, measured, f"{n} of {len(below)} mu_d_pb below 0.1 peak in the first two force bins"


def claim_velocity_pdf_mu_d(s):
    points = mu_d_curve(s)
    if sum(p.mu_d < 0.1 - 1e-9 for p in points) < 2 or sum(p.mu_d > 0.1 + 1e-9 for p in points) < 2:
        return "no data", "", "2 mu_d_pb on each side of 0.1 needed"
    measured = "velocity mode / drive: " + modes_text(points, s.drive_omega, "mu_d")
    right = [(velocity_mode(p, s.drive_omega)[1] == ("zero" if p.mu_d > 0.1 + 1e-9 else "drive"))
             for p in points if not math.isclose(p.mu_d, 0.1)]
    verdict = "reproduced" if all(right) else ("not reproduced" if not any(right) else "inconclusive")
    return verdict, measured, f"{sum(right)} of {len(right)} mu_d_pb (0.1 aside) peak where the paper says"


def claim_transition(s):
    points = {p.mu_d: p for p in mu_d_curve(s)}  # exact: physics_of's values, as the sweeps spell them
    a, b, c = (points.get(k) for k in (0.36, 0.1, 0.02))
    if not (a and b and c):
        return "no data", "", "mu_d_pb 0.36, 0.1 and 0.02 needed"
    parts, steep = [], []
    for name in ("creep_velocity", "waiting_time"):
        steps = [(x.values[name] / y.values[name] if y.values[name] else math.nan,
                  separation(x.values[name], x.errors[name], y.values[name], y.errors[name]))
                 for x, y in ((b, a), (c, b))]
        parts.append(f"{name.replace('_', ' ')}: x{fmt(steps[0][0], 2)} from 0.36 to 0.1 ({fmt(steps[0][1], 2)} combined "
                     f"errors), x{fmt(steps[1][0], 2)} from 0.1 to 0.02 ({fmt(steps[1][1], 2)})")
        # compare's rule on the separations just taken: a rise beyond Z below 0.1, none above
        # (NaN, no error, counts as none, as in compare).
        steep.append(steps[1][1] > Z and not abs(steps[0][1]) > Z)
    verdict = "reproduced" if all(steep) else "inconclusive"
    return verdict, "; ".join(parts), "little change above 0.1, a rise beyond the errors below it"


def mu_s_curves(s):
    return {mu_d: s.curve(phi=0.7724, mu_d=mu_d) for mu_d in (FRICTIONLESS, FRICTIONAL)}


def claim_mu_s_marginal(s):
    # The trend of ln(value) over every stored mu_s_pb, not its two ends; creep and waiting time
    # only from points with the paper's 20 sticks (at mu_d_pb 0 the paper's own have fewer).
    parts, kinds = [], []
    for mu_d, points in mu_s_curves(s).items():
        for name in ("mean_force", "creep_velocity", "waiting_time"):
            used = points if name == "mean_force" else with_sticks(points)
            slope, se = log_trend(used, name, key="mu_s")
            if not math.isfinite(slope):
                continue
            span = used[-1].mu_s - used[0].mu_s
            kinds.append(flatness(slope, se, span))
            parts.append(f"mu_d {mu_d:g} {name.replace('_', ' ')}: ln changes by {with_error(slope * span, se * span)} "
                         f"over mu_s_pb {used[0].mu_s:g}-{used[-1].mu_s:g} ({len(used)} points)")
    if not kinds:
        return "no data", "", "fewer than 3 mu_s_pb with a value and an error at either mu_d_pb"
    changed = kinds.count("changes")
    why = (f"{changed} of {len(kinds)} trends change beyond their errors, {kinds.count('flat')} are bounded under "
           f"a factor {FLAT_FACTOR:g} over the range")
    if changed:
        return "not reproduced", "; ".join(parts), why
    return ("reproduced" if all(k == "flat" for k in kinds) else "inconclusive"), "; ".join(parts), why


def claim_force_spread_mu_s(s):
    points = mu_s_curves(s)[FRICTIONAL]
    if len(points) < 2:
        return "no data", "", "fewer than 2 mu_s_pb at mu_d_pb 0.36"
    lo, hi = points[0], points[-1]
    width = lambda p: p.values["force_p90"] - p.values["force_p10"]  # noqa: E731
    werr = lambda p: math.hypot(p.errors["force_p90"], p.errors["force_p10"])  # noqa: E731
    drop = compare(width(hi), werr(hi), width(lo), werr(lo))
    same_mean = compare(hi.values["mean_force"], hi.errors["mean_force"], lo.values["mean_force"], lo.errors["mean_force"])
    measured = (f"10-90% width (m g) at mu_s_pb {lo.mu_s:g}: {with_error(width(lo), werr(lo))}, at {hi.mu_s:g}: "
                f"{with_error(width(hi), werr(hi))}; mean force {with_error(lo.values['mean_force'], lo.errors['mean_force'])} and "
                f"{with_error(hi.values['mean_force'], hi.errors['mean_force'])}")
    if drop == 1 and same_mean == 0:
        return "reproduced", measured, "narrower at the lower mu_s_pb beyond its error, the mean within its"
    if drop == -1:
        return "not reproduced", measured, "wider at the lower mu_s_pb"
    return "inconclusive", measured, "the widths, or the means, within or beyond their errors against the claim"


def claim_strong_forces_mu_s(s):
    # Both halves of the paper's sentence: strong forces grow with mu_s_pb on both bases, and
    # "the main peaks in the force and velocity distributions remain unaltered" (each base keeps
    # one velocity-mode class, zero or the drive speed, over its mu_s_pb).
    parts, verdicts, kept = [], [], []
    for mu_d, points in mu_s_curves(s).items():
        slope, se = log_trend(points, "force_p90", key="mu_s")
        if not math.isfinite(slope):
            continue
        verdicts.append(trend_sign(slope, se))
        kept.append(len({velocity_mode(p, s.drive_omega)[1] for p in points}) == 1)
        parts.append(f"mu_d {mu_d:g}: p90 " + ", ".join(f"{p.mu_s:g}: {fmt(p.values['force_p90'])}" for p in points)
                     + f", slope of ln p90 {with_error(slope, se)} per unit mu_s_pb"
                     + "; velocity mode / drive " + modes_text(points, s.drive_omega, "mu_s"))
    if not verdicts:
        return "no data", "", "fewer than 3 mu_s_pb with a p90 error at either mu_d_pb"
    why = (f"the slope of ln p90 over mu_s_pb on {len(verdicts)} of 2 bases, beyond {Z} of its error; "
           f"the velocity mode's class kept on {sum(kept)} of {len(kept)}")
    if any(v == -1 for v in verdicts) or not all(kept):
        return "not reproduced", "; ".join(parts), why
    return ("reproduced" if len(verdicts) == 2 and all(v == 1 for v in verdicts) else "inconclusive"), "; ".join(parts), why


def claim_events(s):
    points = list({p.key: p for p in mu_d_curve(s) + mu_s_curves(s)[FRICTIONLESS]}.values())
    if not points:
        return "no data", "", "no mu_d or mu_s point stored"
    measured = ", ".join(f"(mu_d {p.mu_d:g}, mu_s {p.mu_s:g}): {p.sticks}" for p in points)
    zero = [p for p in points if p.mu_d == 0]
    few = all(p.sticks < 20 for p in zero)
    return ("reproduced" if zero and few else "not reproduced" if zero else "no data"), measured, \
        "every mu_d_pb = 0 point rests on fewer than 20 sticks, as in the paper"


def frictionless_reading(s):
    """Which reading of the frictionless base matches claims 2, 4 and 6 and the creep half of 8,
    phi by phi where both readings ran: mu_s_pb 1.0 (the paper's Table II) or 0 (no base at all).
    Both readings take the same checks at a phi: the creep one only where both have sticks (a
    reading whose intruder never stuck has no creep, and must not lose a check for it)."""
    base = {p.key[0]: p for p in s.curve(mu_d=FRICTIONAL, mu_s=1.0)}
    held, parts = {1.0: 0, 0.0: 0}, []
    zero = {p.key[0]: p for p in s.curve(mu_d=FRICTIONLESS, mu_s=0.0)}
    one = {p.key[0]: p for p in s.curve(mu_d=FRICTIONLESS, mu_s=1.0)}
    phis = sorted(set(zero) & set(one))
    if not phis:
        return "no data", "", "no phi run under both readings"
    for phi in phis:
        creep_checked = phi in base and base[phi].sticks > 0 and one[phi].sticks > 0 and zero[phi].sticks > 0
        for mu_s, p in ((1.0, one[phi]), (0.0, zero[phi])):
            mode, kind = velocity_mode(p, s.drive_omega)
            checks = [kind == "drive" and p.values["stuck_fraction"] < 0.5, force_mode(p)[1]]
            if creep_checked:
                checks.append(compare(p.values["creep_velocity"], p.errors["creep_velocity"],
                                      base[phi].values["creep_velocity"], base[phi].errors["creep_velocity"]) == 1)
            held[mu_s] += sum(checks)
            parts.append(f"phi {phi:g}, mu_s {mu_s:g}: velocity mode / drive {fmt(mode, 2)}, stuck "
                         f"{fmt(p.values['stuck_fraction'], 2)}, {p.sticks} sticks")
    measured = "; ".join(parts)
    why = f"of the checks at {len(phis)} phi, mu_s_pb 1.0 passes {held[1.0]}, mu_s_pb 0 passes {held[0.0]}"
    if held[1.0] == held[0.0]:
        return "both alike", measured, why
    return ("mu_s_pb 1.0 matches better" if held[1.0] > held[0.0] else "mu_s_pb 0 matches better"), measured, why


RULES = [
    (1, "stick-slip on the frictional base", claim_stick_slip),
    (2, "intermittent flow on the frictionless base", claim_frictionless_flow),
    (3, "velocity PDF against phi, frictional", claim_velocity_pdf_frictional),
    (4, "velocity PDF, frictionless", claim_velocity_pdf_frictionless),
    (5, "force PDF, frictional", claim_force_pdf_frictional),
    (6, "force PDF, frictionless", claim_force_pdf_frictionless),
    (7, "mean force against phi", claim_mean_force),
    (8, "creep velocity against phi", claim_creep),
    (9, "waiting-time ratio of the bases", claim_waiting_ratio),
    (10, "waiting time at low phi, frictional", claim_waiting_low_phi),
    (11, "large forces against mu_d", claim_large_forces_mu_d),
    (12, "zero-force peak below mu_d 0.1", claim_zero_force_peak),
    (13, "velocity PDF against mu_d", claim_velocity_pdf_mu_d),
    (14, "the transition near mu_d 0.1", claim_transition),
    (15, "mu_s plays a marginal role", claim_mu_s_marginal),
    (16, "the force spread and mu_s", claim_force_spread_mu_s),
    (17, "mu_s and strong forces", claim_strong_forces_mu_s),
    (18, "how many events", claim_events),
    (19, "the frictionless base's reading (mu_s_pb 1.0 or 0)", frictionless_reading),
]


def evaluate(sweeps):
    claims = []
    for number, title, rule in RULES:
        verdict, measured, why = rule(sweeps)
        claims.append(Claim(number, title, measured, verdict, why))
    return claims
