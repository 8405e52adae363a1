"""Deviations of a statistic from a reference, in the reference's seed-to-seed noise floor.

A seed is a packing. The same packing under two methods gives strongly correlated statistics, so
a deviation is the mean of per-seed differences on the seeds both ran, and its standard error
comes from the spread of those differences, which is far below the spread of the seeds."""

import math

import numpy as np


def finite_values(by_seed):
    """The finite values of {seed: value}, in seed order."""
    return np.array([v for _, v in sorted(by_seed.items()) if np.isfinite(v)], dtype=float)


def noise_floor(by_seed):
    """(mean, seed-to-seed standard deviation with ddof 1, n) over the finite values."""
    values = finite_values(by_seed)
    if values.size == 0:
        return math.nan, math.nan, 0
    spread = float(values.std(ddof=1)) if values.size >= 2 else math.nan
    return float(values.mean()), spread, int(values.size)


def paired_deviation(by_seed, reference_by_seed, floor):
    """(|mean difference| / floor, its standard error / floor) over the seeds both have finite;
    (NaN, NaN) below 2 shared seeds."""
    differences = [v - reference_by_seed[s] for s, v in sorted(by_seed.items())
                   if s in reference_by_seed and np.isfinite(v) and np.isfinite(reference_by_seed[s])]
    if len(differences) < 2:
        return math.nan, math.nan
    return (abs(float(np.mean(differences))) / floor,
            float(np.std(differences, ddof=1) / math.sqrt(len(differences)) / floor))


def unpaired_deviation(by_seed, reference_mean, floor):
    """|mean of the finite values - reference mean| / floor: for fewer than 2 shared seeds."""
    values = finite_values(by_seed)
    return abs(float(values.mean()) - reference_mean) / floor if values.size else math.nan
