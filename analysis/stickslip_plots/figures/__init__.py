"""The paper's Figs. 3-10 from a run file or a campaign archive (Carlevaro et al. 2020)."""

import sys


def note(message):
    """One line on stderr saying what was skipped and why; stdout carries only written paths."""
    print(f"figures: note: {message}", file=sys.stderr)
