"""stability_map.png: which methods went unstable, by the runs' reason codes: dt against velocity
iterations, and the explicit spring's stiffness against its limit sqrt(k/M) dt < 2."""

import math

import numpy as np
from matplotlib.lines import Line2D
from matplotlib.transforms import offset_copy

from ..plotting import plt, save
from .labels import place_labels
from .formatting import short_number, wrap

# An explicit spring integrated with step dt oscillates at sqrt(k/M) and is stable only while
# sqrt(k/M) dt < 2 (the leapfrog bound).
EXPLICIT_SPRING_LIMIT = 2.0


def outcome(setting):
    runs = setting.runs()
    total = max(setting.planned(), len(runs))
    unstable = [r for r in runs if r.status == "unstable"]
    done = [r for r in runs if r.status == "done"]
    if unstable:
        return "unstable", done, unstable, total
    if not runs:
        return "pending", done, unstable, total
    if len(done) < total:
        return "partial", done, unstable, total
    return "done", done, unstable, total


STYLE = {"done": ("tab:green", "tab:green"), "partial": ("tab:green", "white"),
         "unstable": ("tab:red", "tab:red"), "pending": ("0.6", "white")}


def hold_marker(method, markers):
    if method["intruder_hold"] != "spring":
        label = "joint"
    else:
        label = f"spring k={short_number(method['radial_stiffness'])}"
    if label not in markers:
        shapes = ["o", "s", "D", "^", "v", "P", "X", "<", ">"]
        markers[label] = shapes[len(markers) % len(shapes)]
    return label, markers[label]


def stability_figure(settings, intruder_mass, outdir, written):
    fig, (ax, ax_key, ax_k) = plt.subplots(1, 3, figsize=(18.0, 7.0),
                                           gridspec_kw=dict(width_ratios=[2.2, 1.25, 1.45]))
    ax_key.axis("off")
    markers = {"joint": "o"}
    cells = {}
    resolved = {id(s): s.method for s in settings}
    for s in settings:
        m = resolved[id(s)]
        cells.setdefault((m["dt"], m["velocity_iterations"]), []).append(s)
    dts = sorted({c[0] for c in cells})
    vis = sorted({c[1] for c in cells})
    # Numbered along the dt axis, the reference first, so the key reads like the map.
    ordered = sorted(settings, key=lambda s: (not s.reference, resolved[id(s)]["dt"],
                                              resolved[id(s)]["velocity_iterations"], s.name))
    number_of = {id(s): i + 1 for i, s in enumerate(ordered)}
    key_lines = []
    per_row, step = 3, 15
    for (dt, vi), members in sorted(cells.items()):
        members.sort(key=lambda s: number_of[id(s)])
        rows = math.ceil(len(members) / per_row)
        reasons = set()
        for i, s in enumerate(members):
            col, row = i % per_row, i // per_row
            width = min(len(members) - row * per_row, per_row)
            dx, dy = (col - (width - 1) / 2) * step, -row * step
            transform = offset_copy(ax.transData, fig=fig, x=dx, y=dy, units="points")
            state, done, unstable, total = outcome(s)
            edge, face = STYLE[state]
            _, marker = hold_marker(s.method, markers)
            ax.plot(dt, vi, ls="none", marker=marker, ms=11, mec=edge, mfc=face, mew=1.6,
                    transform=transform, zorder=4)
            ax.annotate(str(number_of[id(s)]), (dt, vi), xytext=(dx, dy),
                        textcoords="offset points", ha="center", va="center", fontsize=6.5,
                        color="white" if face != "white" else edge, zorder=5, fontweight="bold")
            reasons |= {r.reason_code for r in unstable}
            counts = f"{len(done)}/{total} done"
            if unstable:
                counts += f", {len(unstable)} unstable: " + "; ".join(
                    sorted({r.reason_code for r in unstable}))
            key_lines.append((number_of[id(s)], f"{s.name}: {counts}",
                              "tab:red" if unstable else "0.1"))
        if reasons:
            # The reasons once per cell, under its markers.
            ax.annotate("\n".join(sorted(reasons)), (dt, vi), xytext=(0, -(rows - 1) * step - 9),
                        textcoords="offset points", ha="center", va="top", fontsize=6.5,
                        color="tab:red", zorder=5)
    if dts:
        ax.set_xscale("log")
        ax.set_xlim(min(dts) / 1.8, max(dts) * 1.8)
        ax.set_xticks(dts)
        ax.set_xticklabels([f"{d:g}" for d in dts], fontsize=8)
        ax.minorticks_off()
    if vis:
        ax.set_yscale("log")
        ax.set_ylim(min(vis) / 1.9, max(vis) * 1.6)
        ax.set_yticks(vis)
        ax.set_yticklabels([f"{v:g}" for v in vis])
    ax.set_xlabel(r"time step dt ($\sqrt{d/g}$)")
    ax.set_ylabel("velocity iterations")
    ax.grid(alpha=0.3, lw=0.5)
    ax.set_title("where the methods fail (each setting over all its runs, both regimes)",
                 fontsize=10)
    key_lines.sort()
    if not key_lines:
        ax_key.text(0.0, 1.0, "no settings", transform=ax_key.transAxes, fontsize=8, va="top")
    handles = [Line2D([], [], ls="none", marker=mk, ms=8, mec="0.2", mfc="0.7", label=lab)
               for lab, mk in markers.items()]
    handles += [Line2D([], [], ls="none", marker="o", ms=8, mec=e, mfc=f, mew=1.5, label=lab)
                for lab, (e, f) in (("all done", STYLE["done"]), ("done so far", STYLE["partial"]),
                                    ("unstable", STYLE["unstable"]),
                                    ("not run yet", STYLE["pending"]))]
    ax.legend(handles=handles, loc="lower right", fontsize=7.5, framealpha=0.9, ncol=2)

    # The explicit spring's limit.
    springs = [s for s in settings if resolved[id(s)].get("intruder_hold") == "spring"]
    ks = [resolved[id(s)]["radial_stiffness"] for s in springs]
    ratios = [math.sqrt(k / intruder_mass) * resolved[id(s)]["dt"] for s, k in zip(springs, ks)]
    spring_labels = []
    for s, k, ratio in zip(springs, ks, ratios):
        state, done, unstable, total = outcome(s)
        edge, face = STYLE[state]
        _, marker = hold_marker(s.method, markers)
        ax_k.plot(k, ratio, ls="none", marker=marker, ms=10, mec=edge, mfc=face, mew=1.6,
                  zorder=4)
        counts = f"{len(done)}/{total} done" + (f", {len(unstable)} unstable" if unstable else "")
        spring_labels.append((k, ratio, f"{number_of[id(s)]}: dt {resolved[id(s)]['dt']:g}, "
                              f"k={short_number(k)}; {counts}", edge))
    ax_k.axhline(EXPLICIT_SPRING_LIMIT, color="tab:red", ls="--", lw=1.2)
    guide_dts = sorted({resolved[id(s)]["dt"] for s in springs})
    lo, hi = (min(ks) / 10, max(ks) * 30) if ks else (1e6, 1e11)
    ax_k.set_xlim(lo, hi)
    ax_k.set_xscale("log")
    ax_k.set_yscale("log")
    y_lo = min(ratios + [math.sqrt(lo / intruder_mass) * dt for dt in guide_dts] or [1.0]) / 2
    y_hi = max(ratios + [EXPLICIT_SPRING_LIMIT]) * 4
    ax_k.set_ylim(min(y_lo, 0.5), y_hi)
    grid = np.geomspace(lo, hi, 50)
    for dt in guide_dts:
        ax_k.plot(grid, np.sqrt(grid / intruder_mass) * dt, color="0.6", lw=0.8, ls=":")
        # The line's name where it is at a quarter of the limit, inside the axes.
        k_at = min(max(intruder_mass * (EXPLICIT_SPRING_LIMIT / 4 / dt) ** 2, lo * 1.5), hi / 3)
        ax_k.annotate(f"dt {dt:g}", (k_at, math.sqrt(k_at / intruder_mass) * dt), fontsize=7,
                      color="0.45", xytext=(4, -8), textcoords="offset points")
    ax_k.axhspan(EXPLICIT_SPRING_LIMIT, y_hi, color="tab:red", alpha=0.07, lw=0)
    if not ks:
        ax_k.text(0.5, 0.5, "no spring-held settings", transform=ax_k.transAxes, ha="center",
                  color="0.4")
    ax_k.text(0.03, 0.97, r"explicit spring stable while $\sqrt{k/M}\,dt < 2$" + "\n"
              + f"(M = {intruder_mass:g} m); dotted: one dt", transform=ax_k.transAxes,
              fontsize=8, va="top")
    ax_k.set_xlabel(r"radial stiffness $k$ ($mg/d$)")
    ax_k.set_ylabel(r"$\sqrt{k/M}\,dt$")
    ax_k.grid(alpha=0.3, lw=0.5, which="both")
    ax_k.set_title("explicit radial spring against its limit", fontsize=10)
    fig.tight_layout()
    fig.canvas.draw()
    place_labels(fig, ax_k, spring_labels)
    # The key, entry under entry, each as tall as it draws.
    renderer = fig.canvas.get_renderer()
    frame = ax_key.get_window_extent(renderer)
    y, fontsize = 1.0, (6.8 if len(key_lines) <= 32 else 5.8)
    for n, t, colour in key_lines:
        entry = ax_key.text(0.0, y, f"{n:2d}  " + wrap(t, 62).replace("\n", "\n    "),
                            transform=ax_key.transAxes, fontsize=fontsize, va="top",
                            family="monospace", color=colour)
        y -= entry.get_window_extent(renderer).height / frame.height + 0.006
    save(fig, outdir, "stability_map.png", written)

