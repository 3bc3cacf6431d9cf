"""The Graetz eigenproblem with axial conduction: its large-Pe limit is the
tabulated developed Nusselt number 7.5407 (to 1e-3; the finite differences
are second order, measured 7.5404 at the default 150 points), its small-Pe limit the
conduction decay lambda H = pi, and the decay rate falls monotonically
between them."""

import numpy as np
import pytest

import heated_channel_analytic as hc


def test_large_peclet_limit_is_the_developed_nusselt_number():
    assert hc.decay_nusselt(1e4) == pytest.approx(hc.NUSSELT_DEVELOPED, abs=1e-3)


def test_small_peclet_limit_is_conduction_across_the_gap():
    assert hc.decay_rate(1e-3, spacing=2.0) * 2.0 == pytest.approx(np.pi, rel=1e-3)


def test_transition_between_the_limits():
    pe = np.geomspace(0.1, 1000, 9)
    rates = np.array([hc.decay_rate(p) for p in pe])
    assert np.all(np.diff(rates) < 0)
    assert np.all(rates < np.pi) and np.all(rates > 0)
    # Convective limit 2 Nu / Pe approached from below at large Pe... within 2 % at Pe = 1000.
    assert rates[-1] == pytest.approx(2 * hc.NUSSELT_DEVELOPED / pe[-1], rel=0.02)


def test_effectiveness_and_peclet_number():
    assert hc.outlet_effectiveness(1e9, 1.0, 1.0) == pytest.approx(0.0, abs=1e-6)
    assert hc.outlet_effectiveness(1e-3, 1.0, 1.0) == pytest.approx(1.0)
    assert hc.peclet(2.0, 0.5, 0.1) == pytest.approx(20.0)


def test_bad_peclet_is_named():
    with pytest.raises(ValueError, match="Peclet number -1"):
        hc.decay_rate(-1)
