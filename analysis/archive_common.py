"""What analysis/figures.py and analysis/method_chart.py share: reading HDF5 attributes and
PDFs the way the archive stores them, pooling seeds' PDFs, and saving a figure."""

import math
import os
import sys
from dataclasses import dataclass

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def text(value):
    """An HDF5 string attribute as str, whether stored variable-length (str) or fixed (bytes)."""
    if isinstance(value, np.ndarray) and value.size == 1:
        value = value.reshape(()).item()
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8", "replace").rstrip("\0")
    return str(value)


def number(attrs, name, default=math.nan):
    if name not in attrs:
        return default
    try:
        value = np.asarray(attrs[name]).reshape(-1)
        return float(value[0]) if value.size else default
    except (TypeError, ValueError):
        return default


@dataclass
class Pdf:
    edges: np.ndarray      # bin edges, simulation units
    density: np.ndarray    # per unit of the binned quantity

    @property
    def centres(self):
        return 0.5 * (self.edges[1:] + self.edges[:-1])


def pooled_pdf(pdfs):
    """Mean of the seeds' densities; seeds binned differently are interpolated onto the first."""
    pdfs = [p for p in pdfs if p is not None]
    if not pdfs:
        return None
    reference = pdfs[0]
    stacked = []
    for pdf in pdfs:
        if pdf.edges.shape == reference.edges.shape and np.allclose(pdf.edges, reference.edges):
            stacked.append(pdf.density)
        else:
            stacked.append(np.interp(reference.centres, pdf.centres, pdf.density, left=0, right=0))
    return Pdf(reference.edges, np.mean(stacked, axis=0))


def save(fig, outdir, name, written):
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    written.append(path)
    try:
        print(path, flush=True)
    except BrokenPipeError:          # `figures ... | head`: keep drawing, stop printing
        sys.stdout = open(os.devnull, "w")
