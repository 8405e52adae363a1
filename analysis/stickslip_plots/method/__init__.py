"""Speed against accuracy of the simulation method, from a method campaign's archive."""

import sys


def note(message):
    print(f"method_chart: note: {message}", file=sys.stderr)
