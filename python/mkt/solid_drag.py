"""Momentum exchange between two granular phases of different sizes (beyond the paper).

Chialvo & Sundaresan (2013) is a theory of one monodisperse material: nothing in it
couples two solid phases. Without a coupling the two sizes of a binary bed pass through
each other freely (tutorials/binaryFluidisedBed, docs/cpp.md). The N-phase library
offers the particle–particle drag of Syamlal (1987) as the drag model
``SyamlalSolidSolid`` of a pair ``(small and large)``; this module is its NumPy
reference (the C++ is checked against it cell by cell in
tests/test_cpp_solid_drag.py):

    K_12 = 3 (1 + e)(π/2 + C_f π²/8) α1 ρ1 α2 ρ2 (d1 + d2)² g0_12 |U1 − U2|
           / (2π (ρ1 d1³ + ρ2 d2³))                                      [kg/(m³ s)]

with the binary contact value of Lebowitz (1964), as Syamlal uses it,

    g0_12 = 1/ε + 3 d1 d2 / ((d1 + d2) ε²) Σ_k α_k/d_k,     ε = 1 − φ,

φ = Σ_k α_k and the sum over every granular phase k. For equal sizes g0_12 is the
Percus–Yevick contact value (1 + φ/2)/(1 − φ)² (tested). ε is floored at
``EPS_MIN`` (a regularisation; the solver's packing limit keeps φ far below it).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

#: floor of the gas fraction ε = 1 − φ in g0_12 (C++: SyamlalSolidSolid::epsMin)
EPS_MIN = 1e-3


def _check_e_cf(e: float, Cf: float) -> None:
    if not 0.0 < e <= 1.0:
        raise ValueError(f"e = {e} must be in (0, 1]")
    if not Cf >= 0.0:
        raise ValueError(f"Cf = {Cf} must be >= 0")


def g0_12(phi: ArrayLike, sum_alpha_by_d: ArrayLike, d1: ArrayLike,
          d2: ArrayLike) -> NDArray[np.float64]:
    """Lebowitz's contact value of a pair of sizes d1, d2 [m] in a mixture of solids
    fraction ``phi`` with Σ_k α_k/d_k = ``sum_alpha_by_d`` [1/m]; dimensionless."""
    phi, s, d1, d2 = (np.asarray(x, dtype=float) for x in (phi, sum_alpha_by_d, d1, d2))
    eps = np.maximum(1.0 - phi, EPS_MIN)
    return 1.0 / eps + 3.0 * d1 * d2 / ((d1 + d2) * eps**2) * s


def K_12(alpha1: ArrayLike, alpha2: ArrayLike, rho1: ArrayLike, rho2: ArrayLike,
         d1: ArrayLike, d2: ArrayLike, mag_Ur: ArrayLike, g0: ArrayLike, e: float,
         Cf: float = 0.0) -> NDArray[np.float64]:
    """Syamlal's particle–particle drag coefficient [kg/(m³ s)] of two granular phases:
    the force per volume on phase 1 is K_12 (U2 − U1). ``alpha`` are floored at 0;
    ``rho`` [kg/m³], ``d`` [m], ``mag_Ur`` = |U1 − U2| [m/s], ``g0`` from
    :func:`g0_12`; ``e`` the restitution coefficient between the phases, in (0, 1];
    ``Cf`` the friction coefficient between them, >= 0 (default 0: frictionless contacts)."""
    _check_e_cf(e, Cf)
    a1, a2, r1, r2, d1, d2, u, g = (np.asarray(x, dtype=float) for x in
                                    (alpha1, alpha2, rho1, rho2, d1, d2, mag_Ur, g0))
    a1, a2 = np.maximum(a1, 0.0), np.maximum(a2, 0.0)
    c = 3.0 * (1.0 + e) * (np.pi / 2.0 + Cf * np.pi**2 / 8.0) / (2.0 * np.pi)
    return c * a1 * r1 * a2 * r2 * (d1 + d2)**2 * g * u / (r1 * d1**3 + r2 * d2**3)
