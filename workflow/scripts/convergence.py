"""Observed convergence orders from (mesh size, error) series."""

import math

import numpy as np


def _usable(h: list[float], error: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """Points with a finite positive h and error, sorted coarse to fine."""
    points = sorted(
        ((hh, ee) for hh, ee in zip(h, error)
         if hh is not None and ee is not None
         and math.isfinite(hh) and math.isfinite(ee) and hh > 0 and ee > 0),
        key=lambda point: -point[0],
    )
    return np.array([p[0] for p in points]), np.array([p[1] for p in points])


def fitted_order(h: list[float], error: list[float], finest: int = 3) -> float | None:
    """Least-squares slope of log(error) against log(h) over the `finest`
    smallest h; None when fewer than two usable points (failed cases, zero
    errors) or the h do not differ."""
    sizes, errors = _usable(h, error)
    sizes, errors = sizes[-finest:], errors[-finest:]
    if len(sizes) < 2 or np.ptp(np.log(sizes)) == 0:
        return None
    slope, _ = np.polyfit(np.log(sizes), np.log(errors), 1)
    return float(slope)


def pairwise_orders(h: list[float], error: list[float]) -> list[float]:
    """log(e_i / e_{i+1}) / log(h_i / h_{i+1}) for consecutive usable points,
    coarse to fine."""
    sizes, errors = _usable(h, error)
    orders = []
    for i in range(len(sizes) - 1):
        ratio = math.log(sizes[i] / sizes[i + 1])
        if ratio != 0:
            orders.append(math.log(errors[i] / errors[i + 1]) / ratio)
    return orders
