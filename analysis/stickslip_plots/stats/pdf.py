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


def merge_band(pdf, half_width):
    """The same PDF with the bins whose centre lies within +-half_width merged into one bin
    (their probability kept), the other bins as they were."""
    inside = np.flatnonzero(np.abs(pdf.centres) < half_width)
    if inside.size < 2:
        return pdf
    first, last = inside[0], inside[-1]
    mass = pdf.density * np.diff(pdf.edges)
    edges = np.concatenate([pdf.edges[:first + 1], pdf.edges[last + 1:]])
    merged = np.concatenate([mass[:first], [mass[first:last + 1].sum()], mass[last + 1:]])
    return Pdf(edges, merged / np.diff(edges))


def with_outside_bin(pdf, outside_fraction):
    """The PDF of all samples: its bins' mass scaled by the share inside the range, and one more
    bin, as wide as the last, holding the share outside it (a jammed run's forces beyond the
    range). A share not stored (NaN) counts as none, so that every run's PDF has the same bins."""
    share = outside_fraction if np.isfinite(outside_fraction) else 0.0
    width = np.diff(pdf.edges)
    mass = np.append(pdf.density * width * (1.0 - share), share)
    edges = np.append(pdf.edges, pdf.edges[-1] + width[-1])
    return Pdf(edges, mass / np.diff(edges))


def run_pdf(run, name):
    """A run's stored PDF `name` ("force_pdf", "velocity_pdf") over all its samples, with the
    share outside the stored range (its analysis' "force_outside_fraction", ...) as one more bin;
    None if the run has none, or one of no samples. The force PDF's range, 0-400 m g by default,
    holds less than a jammed run's forces: compared inside it alone, such a run looks like a free
    one."""
    pdf = run.pdfs.get(name)
    if pdf is None:
        return None
    pdf = with_outside_bin(pdf, run.stats.get(name.replace("_pdf", "_outside_fraction"), float("nan")))
    return pdf if np.any(pdf.density > 0) else None


def with_outside_share(pdf, share):
    """A PDF of all samples (its bins integrating to the share in range) with one more bin, as wide
    as the last, holding `share`, the share beyond the range: the form with_outside_bin gives a
    run's PDF. A share not stored (NaN: a table pooled before the one rule) counts as none."""
    width = np.diff(pdf.edges)
    share = share if np.isfinite(share) else 0.0
    return Pdf(np.append(pdf.edges, pdf.edges[-1] + width[-1]), np.append(pdf.density, share / width[-1]))


def point_pdf(point, name):
    """The point's seed-pooled PDF `name` as the archive's table holds it (pooled by C++, every run
    weighing alike, analysis/seed_aggregate.h PoolAllSamples), its share beyond the range as one
    more bin; None if the table has none."""
    pdf = point.pdfs.get(name)
    return None if pdf is None else with_outside_share(pdf, point.outside.get(name, float("nan")))


def pooled(pdfs):
    """The pool of a subset of seeds (the validation's shared seeds and its jackknife), by the
    archive's rule: the mean of the runs' PDFs over all their samples (run_pdf), the same bins.
    A point's pool over all its seeds is stored: point_pdf."""
    return Pdf(pdfs[0].edges, np.mean([p.density for p in pdfs], axis=0))


def l1_distance(a, b):
    """Sum |p - q| dx. Both must share their bins: one campaign bins every run alike."""
    if a.edges.shape != b.edges.shape or not np.allclose(a.edges, b.edges):
        raise ValueError("PDFs binned differently cannot be compared bin by bin")
    return float(np.sum(np.abs(a.density - b.density) * np.diff(a.edges)))


def mean_pairwise_l1(pdfs):
    """The mean L1 distance over all pairs: the seed-to-seed spread of a set of PDFs."""
    pairs = [l1_distance(a, b) for i, a in enumerate(pdfs) for b in pdfs[i + 1:]]
    return float(np.mean(pairs)) if pairs else float("nan")
