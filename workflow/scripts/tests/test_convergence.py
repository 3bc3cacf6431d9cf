"""Observed orders on synthetic series with a known slope."""

import math

import pytest

from convergence import fitted_order, pairwise_orders


def test_fit_recovers_a_known_slope():
    h = [0.1, 0.05, 0.025, 0.0125]
    errors = [3.0 * size ** 1.7 for size in h]
    assert fitted_order(h, errors) == pytest.approx(1.7, abs=1e-12)
    assert pairwise_orders(h, errors) == pytest.approx([1.7, 1.7, 1.7], abs=1e-12)


def test_fit_uses_only_the_finest_points():
    # Pre-asymptotic coarse points with slope 0.5, then slope 2 on the finest three.
    h = [0.4, 0.2, 0.1, 0.05, 0.025]
    errors = [0.2 * (size / 0.1) ** 0.5 for size in h[:3]] + [0.2 * (size / 0.1) ** 2 for size in h[3:]]
    assert fitted_order(h, errors, finest=3) == pytest.approx(2.0, abs=1e-12)
    # Over all five (log h equally spaced): sum(x y) / sum(x^2) = 12.5 / 10.
    assert fitted_order(h, errors, finest=5) == pytest.approx(1.25, abs=1e-12)
    assert pairwise_orders(h, errors) == pytest.approx([0.5, 0.5, 2.0, 2.0], abs=1e-12)


def test_order_of_noisy_points_is_the_least_squares_slope():
    h = [0.2, 0.1, 0.05]
    errors = [1.0, 0.4, 0.25]
    # slope of the least-squares line through (log h, log e), by hand
    x = [math.log(v) for v in h]
    y = [math.log(v) for v in errors]
    mean_x, mean_y = sum(x) / 3, sum(y) / 3
    slope = sum((a - mean_x) * (b - mean_y) for a, b in zip(x, y)) / sum((a - mean_x) ** 2 for a in x)
    assert fitted_order(h, errors) == pytest.approx(slope, rel=1e-12)
    assert slope == pytest.approx(1.0, abs=0.05)


def test_order_of_unsorted_input_is_the_same():
    h = [0.025, 0.1, 0.05]
    errors = [size ** 2 for size in h]
    assert fitted_order(h, errors) == pytest.approx(2.0, abs=1e-12)
    assert pairwise_orders(h, errors) == pytest.approx([2.0, 2.0], abs=1e-12)


def test_failed_and_zero_points_are_skipped():
    h = [0.1, 0.05, 0.025, 0.0125]
    errors = [0.1, float("nan"), None, 0.1 / 64]
    assert fitted_order(h, errors) == pytest.approx(2.0, abs=1e-12)
    assert fitted_order([0.1, 0.05], [1e-3, 0.0]) is None
    assert fitted_order([0.1], [1e-3]) is None
    assert fitted_order([0.1, 0.1], [1e-3, 2e-3]) is None
    assert pairwise_orders([0.1], [1e-3]) == []
