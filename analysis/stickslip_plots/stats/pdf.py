"""A binned probability density and the L1 distance between two."""

from dataclasses import dataclass

import numpy as np


@dataclass
class Pdf:
    edges: np.ndarray      # bin edges, simulation units
    density: np.ndarray    # per unit of the binned quantity

    @property
    def centres(self):
        return 0.5 * (self.edges[1:] + self.edges[:-1])


def l1_distance(a, b):
    """Sum |p - q| dx. Both must share their bins: one campaign bins every run alike."""
    if a.edges.shape != b.edges.shape or not np.allclose(a.edges, b.edges):
        raise ValueError("PDFs binned differently cannot be compared bin by bin")
    return float(np.sum(np.abs(a.density - b.density) * np.diff(a.edges)))


def mean_pairwise_l1(pdfs):
    """The mean L1 distance over all pairs: the seed-to-seed spread of a set of PDFs."""
    pairs = [l1_distance(a, b) for i, a in enumerate(pdfs) for b in pdfs[i + 1:]]
    return float(np.mean(pairs)) if pairs else float("nan")
