"""The enduring-contact stress of N granular phases on their summed fraction (beyond the
paper and beyond OpenFOAM v1912).

The solvers' stock practice adds a Johnson & Jackson (1987) frictional stress to the
kinetic theory near packing. OpenFOAM's frictional models see one phase's own α, so in
a bed of two sizes (each α_k ≲ 0.3) they never act, and nothing limits the summed
fraction φ = Σ_j α_j before φc (tutorials/binaryFluidisedBed, docs/cpp.md). The N-phase
library's frictional model ``JohnsonJacksonSummed`` puts v1912's JohnsonJackson
formulas on φ and gives phase k the share w_k = α_k/φ of the pressure:

    p_f(φ)  = Fr max(φ − α_min, 0)^η / max(α_max − φ, δ)^p                    [Pa]
    p_f'(φ) = Fr [η max(φ − α_min, 0)^(η−1)(α_max − φ) + p max(φ − α_min, 0)^η]
              / max(α_max − φ, δ)^(p+1)                                        [Pa]
    p_f,k = w_k p_f(φ),  p_f,k' = p_f'(φ),  ν_f,k = ½ [s] (p_f,k/ρ_k) sin φ_f  [m²/s]

(α_min = alphaMinFriction, α_max = alphaMax, δ = alphaDeltaMin, φ_f the keyword
``phi`` in degrees). Then Σ_k p_f,k' ∇α_k = ∇p_f(φ) and Σ_k ρ_k ν_f,k is the one-phase
frictional viscosity at φ. This module is the NumPy reference of the C++
(tests/test_cpp_summed_friction.py compares them cell by cell).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _check(Fr: float, eta: float, p: float, alpha_delta_min: float) -> None:
    if not Fr > 0:
        raise ValueError(f"Fr = {Fr} must be > 0")
    if not eta >= 1:
        raise ValueError(f"eta = {eta} must be >= 1")
    if not p >= 0:
        raise ValueError(f"p = {p} must be >= 0")
    if not 0 < alpha_delta_min < 1:
        raise ValueError(f"alphaDeltaMin = {alpha_delta_min} must be in (0, 1)")


def p_f(phi: ArrayLike, alpha_min_friction: float, alpha_max: float, Fr: float, eta: float,
        p: float, alpha_delta_min: float) -> NDArray[np.float64]:
    """Johnson–Jackson frictional pressure of the solids at the summed fraction φ [Pa]
    (v1912's JohnsonJackson::frictionalPressure with α → φ)."""
    _check(Fr, eta, p, alpha_delta_min)
    x = np.asarray(phi, dtype=float)
    return Fr * np.maximum(x - alpha_min_friction, 0.0) ** eta \
        / np.maximum(alpha_max - x, alpha_delta_min) ** p


def p_f_prime(phi: ArrayLike, alpha_min_friction: float, alpha_max: float, Fr: float,
              eta: float, p: float, alpha_delta_min: float) -> NDArray[np.float64]:
    """v1912's JohnsonJackson::frictionalPressurePrime at φ [Pa] (the derivative of
    :func:`p_f` where α_max − φ > δ; the same formula on the floor, as in v1912)."""
    _check(Fr, eta, p, alpha_delta_min)
    x = np.asarray(phi, dtype=float)
    s = np.maximum(x - alpha_min_friction, 0.0)
    return Fr * (eta * s ** (eta - 1) * (alpha_max - x) + p * s ** eta) \
        / np.maximum(alpha_max - x, alpha_delta_min) ** (p + 1)


def share(alpha: ArrayLike, phi: ArrayLike) -> NDArray[np.float64]:
    """w_k = max(α_k, 0)/φ, 0 where φ = 0 (the C++ divides by max(φ, VSMALL))."""
    a = np.maximum(np.asarray(alpha, dtype=float), 0.0)
    ph = np.asarray(phi, dtype=float)
    return a / np.maximum(ph, np.finfo(float).tiny)


def nu_f(alpha: ArrayLike, phi: ArrayLike, rho: float, phi_f_degrees: float,
         alpha_min_friction: float, alpha_max: float, Fr: float, eta: float, p: float,
         alpha_delta_min: float) -> NDArray[np.float64]:
    """The frictional viscosity of phase k [m²/s]: ½ [s] w_k p_f(φ)/ρ_k sin φ_f
    (v1912's JohnsonJackson::nu of the phase's share)."""
    if not 0 < phi_f_degrees < 90:
        raise ValueError(f"phi = {phi_f_degrees} must be in (0, 90) degrees")
    pf = p_f(phi, alpha_min_friction, alpha_max, Fr, eta, p, alpha_delta_min)
    return 0.5 * share(alpha, phi) * pf / rho * np.sin(np.radians(phi_f_degrees))
