"""The self-affine surface generator: requested RMS, spectral slope
-(1 + 2H) of 1D profiles (and of the cuts through 2D surfaces, -2(1 + H) for
the isotropic 2D spectrum), reproducible by seed, periodic, bad input named.

Slopes are fitted over 5/xi <= q <= q_Nyquist / 4, above the roll-off;
tolerance 0.02 for 1D profiles (their periodogram is the target spectrum,
measured within 0.003 of -(1 + 2H)) and 0.1 for 2D surfaces (the cut through
a 2D spectrum integrates it over the other wavenumber up to the grid's
Nyquist limit, which bends the slope: measured within 0.07)."""

import numpy as np
import pytest

import rough_surface as rs

LENGTH = 0.1
XI = 5e-3
RMS = 1e-4


@pytest.mark.parametrize("hurst", [0.3, 0.5, 0.8])
def test_profile_has_the_requested_rms_and_spectral_slope(hurst):
    roughness = rs.Roughness(hurst, RMS, XI)
    x, heights = rs.profile(LENGTH, 4096, roughness, seed=7)
    assert x[1] - x[0] == pytest.approx(LENGTH / 4096)
    assert abs(heights.mean()) < 1e-12 * RMS
    assert np.sqrt(np.mean(heights**2)) == pytest.approx(RMS, rel=1e-12)
    q, power = rs.periodogram(heights, LENGTH)
    slope = rs.spectrum_slope(q, power, 5 / XI, q.max() / 4)
    assert slope == pytest.approx(-(1 + 2 * hurst), abs=0.02)


@pytest.mark.parametrize("hurst", [0.3, 0.8])
def test_surface_has_the_requested_rms_and_spectral_slopes(hurst):
    roughness = rs.Roughness(hurst, RMS, XI)
    x, y, heights = rs.surface((LENGTH, LENGTH), (256, 256), roughness, seed=3)
    assert heights.shape == (256, 256) and x.size == 256 and y.size == 256
    assert np.sqrt(np.mean(heights**2)) == pytest.approx(RMS, rel=1e-12)
    q_max = np.pi * 256 / LENGTH / 4
    for cuts in (heights, heights.T):  # profiles along y, then along x
        q, power = rs.periodogram(cuts, LENGTH)
        assert rs.spectrum_slope(q, power, 5 / XI, q_max) == pytest.approx(-(1 + 2 * hurst), abs=0.1)
    q, power = rs.isotropic_spectrum(heights, (LENGTH, LENGTH))
    assert rs.spectrum_slope(q, power, 5 / XI, q_max) == pytest.approx(-2 * (1 + hurst), abs=0.1)


def test_same_seed_same_surface_other_seed_other_surface():
    roughness = rs.Roughness(0.6, RMS, XI)
    _, first = rs.profile(LENGTH, 512, roughness, seed=11)
    _, again = rs.profile(LENGTH, 512, roughness, seed=11)
    _, other = rs.profile(LENGTH, 512, roughness, seed=12)
    assert np.array_equal(first, again)
    assert np.abs(first - other).max() > 0.1 * RMS
    _, _, surface_first = rs.surface((LENGTH, LENGTH), (32, 64), roughness, seed=11)
    _, _, surface_again = rs.surface((LENGTH, LENGTH), (32, 64), roughness, seed=11)
    assert np.array_equal(surface_first, surface_again)


def test_a_larger_hurst_exponent_makes_a_smoother_profile_from_the_same_seed():
    """Same phases, steeper spectrum: less of the RMS sits at short
    wavelengths, so the RMS slope (gradient) is smaller."""
    gradients = []
    for hurst in (0.2, 0.9):
        _, heights = rs.profile(LENGTH, 2048, rs.Roughness(hurst, RMS, XI), seed=5)
        gradients.append(np.sqrt(np.mean(np.diff(np.append(heights, heights[0])) ** 2)))
    assert gradients[1] < 0.5 * gradients[0]


def test_profile_is_periodic_in_the_spectral_sense():
    """The profile is a trigonometric polynomial on [0, length): evaluating
    its Fourier series at x = length gives the first height again."""
    _, heights = rs.profile(LENGTH, 256, rs.Roughness(0.5, RMS, XI), seed=1)
    coefficients = np.fft.rfft(heights)
    k = np.arange(coefficients.size)
    weights = np.where((k == 0) | (k == 128), 1.0, 2.0)
    at_length = np.sum(weights * np.real(coefficients * np.exp(2j * np.pi * k))) / 256
    assert at_length == pytest.approx(heights[0], abs=1e-12 * RMS)


@pytest.mark.parametrize(
    "arguments, message",
    [
        ((1.2, RMS, XI), "hurst exponent 1.2"),
        ((0.5, -1.0, XI), "rms roughness -1.0"),
        ((0.5, RMS, 0.0), "correlation length 0.0"),
    ],
)
def test_bad_statistics_are_named(arguments, message):
    with pytest.raises(ValueError, match=message):
        rs.Roughness(*arguments)


def test_bad_grid_is_named():
    with pytest.raises(ValueError, match="profile points 7"):
        rs.profile(LENGTH, 7, rs.Roughness(0.5, RMS, XI), seed=0)
    with pytest.raises(ValueError, match="surface y length -1"):
        rs.surface((LENGTH, -1), (16, 16), rs.Roughness(0.5, RMS, XI), seed=0)
