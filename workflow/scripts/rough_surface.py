"""Seeded self-affine rough surfaces by Fourier (spectral) synthesis.

A self-affine surface of Hurst exponent H has a power spectrum that falls as
a power of the wavenumber q above the roll-off 1/xi (xi: correlation length):

    1D profile        C1(q) ~ (1 + (q xi)^2)^(-(1 + 2H) / 2)
    2D surface        C2(q) ~ (1 + (|q| xi)^2)^(-(1 + H)),    |q| = sqrt(qx^2 + qy^2)

so a 1D profile has the slope -(1 + 2H) in log C1 against log q, a 2D
surface the slope -2(1 + H) in its isotropic spectrum, and every straight
1D cut through a 2D surface again -(1 + 2H). Below the roll-off the spectrum
is flat: the surface is not self-affine on scales larger than xi.

Synthesis: every Fourier mode of the periodic grid gets the amplitude
sqrt(C(q)) and a phase drawn from the seeded generator (numpy's PCG64), the
inverse real FFT makes the heights, and the result is shifted to zero mean
and scaled to the requested RMS exactly. Fixed amplitudes with random phases
("random-phase" synthesis) make the periodogram of every realisation equal
the target spectrum, so the spectrum a test measures is the one asked for,
not a noisy sample of it. The surfaces are periodic on the box, which a
periodic fluid domain needs.

The contact studies reuse this module: `profile` and `surface` are the API;
`spectrum_slope` and `isotropic_spectrum` measure what they make.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Roughness:
    """The statistics of a self-affine surface, SI units."""

    hurst: float  # 0 < H < 1
    rms: float  # RMS height [m], > 0
    correlation_length: float  # roll-off length xi [m], > 0

    def __post_init__(self):
        if not 0.0 < self.hurst < 1.0:
            raise ValueError(f"hurst exponent {self.hurst} is not in (0, 1)")
        if not self.rms > 0.0:
            raise ValueError(f"rms roughness {self.rms} is not positive")
        if not self.correlation_length > 0.0:
            raise ValueError(f"correlation length {self.correlation_length} is not positive")


def _check_grid(length: float, points: int, name: str) -> None:
    if not length > 0.0:
        raise ValueError(f"{name} length {length} is not positive")
    if points < 8 or points % 2:
        raise ValueError(f"{name} points {points}: need an even number, at least 8")


def _normalised(heights: np.ndarray, rms: float) -> np.ndarray:
    heights = heights - heights.mean()
    return heights * (rms / np.sqrt(np.mean(heights**2)))


def profile(length: float, points: int, roughness: Roughness, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A periodic self-affine profile on [0, length): positions x_i = i length /
    points and heights with zero mean and RMS roughness.rms."""
    _check_grid(length, points, "profile")
    rng = np.random.default_rng(seed)
    q = 2.0 * np.pi * np.fft.rfftfreq(points, d=length / points)
    power = (1.0 + (q * roughness.correlation_length) ** 2) ** (-(1.0 + 2.0 * roughness.hurst) / 2.0)
    coefficients = np.sqrt(power) * np.exp(2j * np.pi * rng.random(q.size))
    coefficients[0] = 0.0  # zero mean
    coefficients[-1] = abs(coefficients[-1])  # the Nyquist mode of a real signal is real
    heights = np.fft.irfft(coefficients, n=points)
    return np.arange(points) * (length / points), _normalised(heights, roughness.rms)


def surface(
    lengths: tuple[float, float], points: tuple[int, int], roughness: Roughness, seed: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A doubly periodic self-affine surface: x (points[0]), y (points[1]) and
    heights[i, j] at (x[i], y[j]), zero mean, RMS roughness.rms."""
    for length, count, name in zip(lengths, points, ("surface x", "surface y")):
        _check_grid(length, count, name)
    rng = np.random.default_rng(seed)
    qx = 2.0 * np.pi * np.fft.fftfreq(points[0], d=lengths[0] / points[0])
    qy = 2.0 * np.pi * np.fft.rfftfreq(points[1], d=lengths[1] / points[1])
    q = np.hypot(qx[:, None], qy[None, :])
    power = (1.0 + (q * roughness.correlation_length) ** 2) ** (-(1.0 + roughness.hurst))
    coefficients = np.sqrt(power) * np.exp(2j * np.pi * rng.random(q.shape))
    coefficients[0, 0] = 0.0
    # irfftn keeps the real part of the self-conjugate modes: the spectrum is
    # still the target one up to those few modes.
    heights = np.fft.irfftn(coefficients, s=points, axes=(0, 1))
    x = np.arange(points[0]) * (lengths[0] / points[0])
    y = np.arange(points[1]) * (lengths[1] / points[1])
    return x, y, _normalised(heights, roughness.rms)


def periodogram(heights: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Wavenumbers q > 0 and the one-sided power |h_q|^2 of a periodic 1D
    profile (a 2D array: the mean over its rows, profiles along the last axis)."""
    heights = np.atleast_2d(heights)
    points = heights.shape[-1]
    q = 2.0 * np.pi * np.fft.rfftfreq(points, d=length / points)
    power = np.mean(np.abs(np.fft.rfft(heights, axis=-1)) ** 2, axis=0)
    return q[1:], power[1:]


def isotropic_spectrum(heights: np.ndarray, lengths: tuple[float, float], bins: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """The 2D power |h_q|^2 averaged over rings of |q| (log-spaced bins); the
    bins without modes are dropped."""
    qx = 2.0 * np.pi * np.fft.fftfreq(heights.shape[0], d=lengths[0] / heights.shape[0])
    qy = 2.0 * np.pi * np.fft.fftfreq(heights.shape[1], d=lengths[1] / heights.shape[1])
    q = np.hypot(qx[:, None], qy[None, :]).ravel()
    power = (np.abs(np.fft.fft2(heights)) ** 2).ravel()
    keep = q > 0
    q, power = q[keep], power[keep]
    edges = np.geomspace(q.min(), q.max() * (1 + 1e-12), bins + 1)
    index = np.digitize(q, edges) - 1
    centres, means = [], []
    for b in range(bins):
        members = index == b
        if members.any():
            centres.append(np.exp(np.mean(np.log(q[members]))))
            means.append(power[members].mean())
    return np.array(centres), np.array(means)


def spectrum_slope(q: np.ndarray, power: np.ndarray, q_min: float, q_max: float) -> float:
    """Least-squares slope of log(power) against log(q) over q_min <= q <= q_max."""
    window = (q >= q_min) & (q <= q_max)
    if window.sum() < 3:
        raise ValueError(f"fewer than 3 wavenumbers in [{q_min}, {q_max}]")
    slope, _ = np.polyfit(np.log(q[window]), np.log(power[window]), 1)
    return float(slope)
