"""matplotlib without a display, and saving a figure the way every command does."""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, outdir, name, written, dpi=120):
    """Writes OUTDIR/name, closes the figure, prints the path (stdout carries only paths)."""
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    written.append(path)
    announce(path)
    return path


def notes_of(program):
    """A note function: one line on stderr saying what was skipped and why."""
    return lambda message: print(f"{program}: note: {message}", file=sys.stderr)


def announce(path):
    try:
        print(path, flush=True)
    except BrokenPipeError:          # `figures ... | head`: keep drawing, stop printing
        sys.stdout = open(os.devnull, "w")
