"""Placing text labels beside markers so that they overlap neither each other nor a marker."""

import math

import matplotlib


def place_labels(fig, ax, items):
    """Annotates each (x, y, text, colour) at the first nearby spot that overlaps neither an
    earlier label nor a marker, and stays inside the axes (display coordinates)."""
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    scale = fig.dpi / 72.0
    markers = [ax.transData.transform((x, y)) for x, y, _, _ in items]
    boxes = [matplotlib.transforms.Bbox.from_bounds(mx - 7 * scale, my - 7 * scale,
                                                    14 * scale, 14 * scale)
             for mx, my in markers]
    # Beside the marker first, then further up or down (with a leader line), nearest first.
    candidates = []
    for ring in range(9):
        for dy in ((3 + 10 * ring, -12 - 10 * ring) if ring else (3, -12)):
            for dx, ha in ((6, "left"), (-6, "right")):
                candidates.append((dx, dy, ha))
        if ring:
            candidates += [(0, 8 + 10 * ring, "center"), (0, -17 - 10 * ring, "center")]
    order = sorted(range(len(items)), key=lambda i: (markers[i][1], markers[i][0]))
    placed = []
    for i in order:
        x, y, label, colour = items[i]
        best, best_score = None, math.inf
        for dx, dy, ha in candidates:
            far = abs(dy) > 14 or dx == 0
            annotation = ax.annotate(label, (x, y), xytext=(dx, dy), textcoords="offset points",
                                     fontsize=7, color=colour, ha=ha, va="bottom", zorder=5,
                                     arrowprops=dict(arrowstyle="-", lw=0.5, color=colour,
                                                     alpha=0.6, shrinkA=0, shrinkB=5)
                                     if far else None)
            box = annotation.get_window_extent(renderer)
            score = sum(overlap(box, b) for b in placed)
            score += sum(overlap(box, b) for j, b in enumerate(boxes) if j != i)
            outside = (max(0, frame.x0 - box.x0) + max(0, box.x1 - frame.x1)
                       + max(0, frame.y0 - box.y0) + max(0, box.y1 - frame.y1))
            score += outside * box.height
            if score < best_score:
                if best is not None:
                    best[0].remove()
                best, best_score = (annotation, box), score
            else:
                annotation.remove()
            if score == 0:
                break
        placed.append(best[1])


def overlap(a, b):
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w * h if w > 0 and h > 0 else 0.0
