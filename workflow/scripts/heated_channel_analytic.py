"""Heat transfer in laminar flow between parallel plates at constant wall
temperature T_w (plate spacing H, hydraulic diameter D_h = 2H, fully
developed parabolic flow of mean velocity u_m, thermal diffusivity
alpha = k / (rho c), Peclet number Pe = u_m D_h / alpha).

Downstream of the entrance the temperature approaches T_w as
    T_w - T(x, y) = phi(y) exp(-lambda x),
where lambda and phi solve the Graetz eigenproblem with axial conduction,
    alpha (phi'' + lambda^2 phi) + lambda u(y) phi = 0,  phi = 0 at the walls,
so the bulk (mixing-cup) temperature T_b decays with the same lambda. This
module solves it (second-order finite differences, the quadratic eigenproblem
linearised) and reports lambda as the decay Nusselt number
    Nu = lambda u_m H^2 / alpha = -(u_m H^2 / alpha) d ln(T_w - T_b) / dx,
which is the Nusselt number h D_h / k of the energy balance rho c u_m H dT_b/dx
= 2 h (T_w - T_b) when axial conduction is negligible: it tends to 7.5407
(Shah & London 1978, plates, constant wall temperature) for Pe -> infinity.
The two limits of the transition from diffusive to convective transfer:
    diffusive  (Pe -> 0):   lambda H -> pi            (conduction across the gap sets the decay)
    convective (Pe -> oo):  lambda H -> 2 Nu_oo / Pe  (the flow carries the heat; Nu_oo = 7.5407)
"""

from functools import lru_cache

import numpy as np

NUSSELT_DEVELOPED = 7.5407  # plates, constant wall temperature, D_h = 2H


def peclet(mean_velocity: float, spacing: float, diffusivity: float) -> float:
    return mean_velocity * 2.0 * spacing / diffusivity


@lru_cache(maxsize=256)
def decay_rate(peclet_number: float, spacing: float = 1.0, points: int = 150) -> float:
    """lambda (1/m) of the slowest downstream mode for plates `spacing` apart."""
    if not peclet_number > 0:
        raise ValueError(f"Peclet number {peclet_number} is not positive")
    # Units: H = 1, alpha = 1, u_m = Pe / 2; then lambda scales as 1/H.
    y = np.linspace(0.0, 1.0, points + 2)[1:-1]
    dy = y[1] - y[0]
    mean_velocity = peclet_number / 2.0
    u = 6.0 * mean_velocity * y * (1.0 - y)
    second = (np.diag(np.full(points, -2.0)) + np.diag(np.ones(points - 1), 1)
              + np.diag(np.ones(points - 1), -1)) / dy**2
    # (second + lambda diag(u) + lambda^2 I) phi = 0  ->  companion form in (phi, lambda phi).
    identity = np.eye(points)
    companion = np.block([[np.zeros((points, points)), identity], [-second, -np.diag(u)]])
    eigenvalues = np.linalg.eigvals(companion)
    real = eigenvalues[(np.abs(eigenvalues.imag) < 1e-9 * np.abs(eigenvalues)) & (eigenvalues.real > 0)].real
    return float(real.min()) / spacing


def decay_nusselt(peclet_number: float, points: int = 150) -> float:
    """Nu = lambda u_m H^2 / alpha = lambda H Pe / 2."""
    return decay_rate(peclet_number, 1.0, points) * peclet_number / 2.0


def outlet_effectiveness(peclet_number: float, length: float, spacing: float, nusselt: float = NUSSELT_DEVELOPED) -> float:
    """(T_b,out - T_in) / (T_w - T_in) of a channel of `length` whose bulk
    temperature decays at the developed rate from the inlet:
    1 - exp(-2 Nu L / (Pe H)). A convective (large-Pe) estimate; the entrance
    region transfers more, axial conduction at small Pe too."""
    return float(1.0 - np.exp(-2.0 * nusselt * length / (peclet_number * spacing)))
