"""stats/stick_rise.py against ramps whose slope and linearity are known."""

import numpy as np
import pytest

from stickslip_plots.stats.stick_rise import stick_rises

K, OMEGA, R = 3591.98, 0.00432, 15.8
STUCK_RATE = K * OMEGA / R        # m g per sqrt(d/g), a fully stuck intruder


def test_a_stuck_intruder_loads_the_spring_at_k_omega_over_r():
    t = np.arange(0.0, 100.0, 0.1)
    force = 40.0 + STUCK_RATE * t
    ratios, r2 = stick_rises(t, force, [[10.0, 30.0], [50.0, 90.0]], STUCK_RATE)
    assert ratios == pytest.approx([1.0, 1.0], rel=1e-9)
    assert r2 == pytest.approx([1.0, 1.0], abs=1e-12)


def test_a_creeping_intruder_loads_it_slower_by_its_creep_over_omega():
    t = np.arange(0.0, 100.0, 0.1)
    creep = 1.25e-4
    force = K * (OMEGA - creep) * t / R
    ratios, _ = stick_rises(t, force, [[0.0, 99.0]], STUCK_RATE)
    assert ratios[0] == pytest.approx(1.0 - creep / OMEGA, rel=1e-9)


def test_a_stick_of_fewer_than_three_samples_is_left_out_and_a_wobble_lowers_r2():
    t = np.arange(0.0, 100.0, 0.1)
    force = STUCK_RATE * t + 5.0 * np.sin(t)
    ratios, r2 = stick_rises(t, force, [[10.0, 10.15], [20.0, 60.0]], STUCK_RATE)
    assert len(ratios) == 1
    assert 0.5 < r2[0] < 0.999
