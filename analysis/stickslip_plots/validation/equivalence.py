"""Equivalence of a method with the reference, statistic by statistic, with its uncertainty.

A statistic of a run (mean force, stuck fraction, ...) is compared seed by seed: the same seed is
the same packing under both methods. For the seeds both ran,
  d_s = (x_method,s - x_reference,s) / floor,
where the floor is the reference's seed-to-seed standard deviation (ddof 1): the noise a
campaign's error bar already carries. The deviation is the mean of d_s, its standard error
sd(d_s) / sqrt(n), and the two-sided 90% interval mean +- t(0.95, n-1) se. The upper bound of
|deviation| is the larger end of that interval in absolute value.

A PDF is compared through its seed-pooled form: D = L1(pooled method, pooled reference) over the
floor, the mean pairwise L1 between the reference's seeds. Its standard error is the jackknife
over the seeds both ran (each seed left out of both pools in turn), its interval D +- t se. Two
methods that agree still differ by the seeds' noise, about half a floor for 4 seeds against 4.

Verdicts against a margin M (in floors):
  equivalent       the upper bound of |deviation| is below M: noise cannot make it exceed M;
  different        the lower bound of |deviation| is above M: noise cannot bring it within M;
  inconclusive     otherwise; seeds_to_decide says how many paired seeds would decide it if the
                   per-seed spread stayed what it is.
The floor itself comes from few seeds and is taken as exact; that is stated with the results.
Below MIN_SEEDS paired seeds there is no verdict but inconclusive: the floor and the spread of
d_s then rest on one or two degrees of freedom. At 2 seeds phi 0.648's free intruder spin read
different (mean F -2.02 [-2.74, -1.31] floors), at 4 it did not (-0.98 [-2.00, +0.05])."""

import math
from dataclasses import dataclass

import numpy as np

from ..stats.pdf import l1_distance, mean_pairwise_l1, pooled

MIN_SEEDS = 4  # paired seeds a verdict needs: the seeds issue 10 asks of each point

# One-sided 95% quantiles of Student's t, by degrees of freedom (two-sided 90% intervals).
_T95 = {1: 6.314, 2: 2.920, 3: 2.353, 4: 2.132, 5: 2.015, 6: 1.943, 7: 1.895, 8: 1.860, 9: 1.833,
        10: 1.812, 12: 1.782, 15: 1.753, 20: 1.725, 30: 1.697, 60: 1.671}


def t95(df):
    """t(0.95, df); between tabulated df, and beyond 60, the next smaller one (conservative)."""
    if df < 1:
        return math.nan
    return _T95[max(k for k in _T95 if k <= df)]


@dataclass
class Deviation:
    value: float = math.nan       # in floors; signed for scalars, >= 0 for PDFs
    se: float = math.nan          # its standard error, in floors
    n: int = 0                    # paired seeds behind it
    lower: float = math.nan       # the 90% interval of the deviation
    upper: float = math.nan

    @property
    def bound(self):
        """The upper 90% bound of |deviation|."""
        return max(abs(self.lower), abs(self.upper)) if self.n else math.nan

    @property
    def least(self):
        """The lower 90% bound of |deviation| (0 when the interval holds 0)."""
        if not self.n:
            return math.nan
        return 0.0 if self.lower <= 0.0 <= self.upper else min(abs(self.lower), abs(self.upper))

    def verdict(self, margin):
        if not np.isfinite(self.bound):
            return "n/a"
        if self.n < MIN_SEEDS:
            return "inconclusive"
        if self.bound < margin:
            return "equivalent"
        if self.least > margin:
            return "different"
        return "inconclusive"

    def seeds_to_decide(self, margin):
        """Paired seeds for the bound to fall below the margin, at this mean and spread; None
        when the mean itself is at or past the margin (more seeds would show it different)."""
        gap = margin - abs(self.value)
        if not (self.n >= 2 and np.isfinite(self.se) and gap > 0):
            return None
        spread = self.se * math.sqrt(self.n)
        n = max(self.n, MIN_SEEDS)
        while n < 10000 and t95(n - 1) * spread / math.sqrt(n) >= gap:
            n += 1
        return n


def interval(value, se, n):
    t = t95(n - 1)
    return Deviation(value, se, n, value - t * se, value + t * se)


def paired_scalar(values, reference, floor):
    """values, reference: {seed: value}. NaNs (no sticks) are left out; n < 2 gives no interval.
    Without a floor (the reference the same on every seed) there is no scale, so no interval,
    except where the method equals the reference on every paired seed: that deviation is 0."""
    seeds = [s for s in sorted(values) if s in reference
             and np.isfinite(values[s]) and np.isfinite(reference[s])]
    if len(seeds) >= 2 and floor == 0 and all(values[s] == reference[s] for s in seeds):
        return Deviation(0.0, 0.0, len(seeds), 0.0, 0.0)
    if len(seeds) < 2 or not (np.isfinite(floor) and floor > 0):
        return Deviation(n=len(seeds))
    d = np.array([(values[s] - reference[s]) / floor for s in seeds])
    return interval(float(d.mean()), float(d.std(ddof=1) / math.sqrt(d.size)), d.size)


def pooled_pdf_distance(pdfs, reference):
    """pdfs, reference: {seed: Pdf}. The pooled L1 distance over the reference's seed-to-seed
    L1, with its jackknife standard error over the shared seeds."""
    seeds = [s for s in sorted(pdfs) if s in reference]
    floor = mean_pairwise_l1([reference[s] for s in sorted(reference)])
    if len(seeds) < 2 or not (np.isfinite(floor) and floor > 0):
        return Deviation(n=len(seeds))

    def distance(use):
        return l1_distance(pooled([pdfs[s] for s in use]), pooled([reference[s] for s in use])) / floor

    value = distance(seeds)
    leave_one_out = np.array([distance([s for s in seeds if s != out]) for out in seeds])
    n = len(seeds)
    se = math.sqrt((n - 1) / n * float(np.sum((leave_one_out - leave_one_out.mean()) ** 2)))
    return interval(value, se, n)
