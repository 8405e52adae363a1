"""stats/slip_ringdown.py against kinetic energies whose decay is known."""

import math

import numpy as np
import pytest

from stickslip_plots.stats.slip_ringdown import slip_ringdowns


def test_an_exponential_decay_rings_down_in_its_time_constant_times_ln_10():
    t = np.arange(0.0, 100.0, 0.01)
    tau = 2.0
    # Sticks [0, 10] and [60, 70]: the slip at 10 peaks at 20 and decays with time constant tau.
    energy = np.where(t < 20.0, (t - 10.0).clip(0.0) / 10.0, np.exp(-(t - 20.0) / tau))
    # The intruder moves at the drive speed for the gap's first 30 time units, then at twice it.
    omega = np.where(t < 40.0, 1.0, 2.0)
    rows = slip_ringdowns(t, 5.0 * energy, omega, 1.0, [[0.0, 10.0], [60.0, 70.0]])
    ringdown, gap, peak, near_drive = rows[0]
    assert len(rows) == 1
    assert ringdown == pytest.approx(tau * math.log(10.0), abs=0.02)
    assert gap == pytest.approx(50.0)
    assert peak == pytest.approx(5.0, rel=1e-3)
    assert near_drive == pytest.approx(30.0 / 50.0, abs=1e-3)


def test_energy_that_never_falls_to_a_tenth_rings_down_until_the_next_stick():
    t = np.arange(0.0, 100.0, 0.1)
    energy = np.where(t < 30.0, 1.0, 0.5)
    rows = slip_ringdowns(t, energy, np.zeros_like(t), 1.0, [[0.0, 10.0], [40.0, 50.0], [50.05, 60.0]])
    # The peak is the gap's first sample; the second gap holds under 2 samples and is left out.
    assert rows.shape == (1, 4)
    assert rows[0, 0] == pytest.approx(30.0, abs=0.11)
