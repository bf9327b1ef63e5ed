"""NumPy reference implementation of the Chialvo & Sundaresan (2013) model.

Every function is a pure, vectorised float64 function named after the paper's
symbol; inputs broadcast against each other. Equation numbers refer to

    S. Chialvo and S. Sundaresan, Phys. Fluids 25, 070603 (2013).

The specification, including every regularisation and every departure from the
printed paper, is ``docs/model.md``; the C++ library computes the same numbers.

Two layers:

* the paper's equations, exact, refusing input outside their range with a
  ``ValueError`` that names the parameter, its value and the valid range
  (``regularised=False``, the default of the steady-shear predictions);
* the regularised closures (``regularised=True``, always used by
  :func:`source_terms`, the per-cell quantities of the dynamic model): finite for any
  φ in [0, 1], T ≥ 0 and γ̇ ≥ 0, identical to the exact ones for
  phiMin ≤ φ ≤ φc − deltaPhiReg.

Units: φ, e, μ dimensionless; T (granular temperature per unit mass) m²/s²;
γ̇ 1/s; d m; ρs kg/m³; p, τ Pa; Γ, Jvis W/m³; κ kg/(m s); ν m²/s.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .params import DEFAULT, Parameters
from .params import PHIF_TORQUATO as _PHIF_TORQUATO

Array = NDArray[np.float64]

SQRT_PI = float(np.sqrt(np.pi))
VSMALL = 1.0e-300
"""OpenFOAM's double-precision VSMALL, used in the same guards as the C++ code."""

__all__ = [
    "g_CS", "g_CS_prime", "g0_Torquato", "g0_Torquato_prime", "g0", "g0_prime",
    "H", "H_prime", "eta_star_k", "eta_star_c", "eta_star_b", "eta_star", "J", "K",
    "f", "eeff", "K_prime", "psi", "M", "M_dense", "beta", "I", "I_prime", "chi", "B",
    "eta", "delta_tau", "delta_Gamma", "kappa_star", "kappa", "lambda_bulk",
    "SteadyShear", "steady_shear", "SourceTerms", "source_terms",
    "SHEAR_CORRECTIONS", "SHEAR_CORRECTION_DEFAULT", "SHEAR_CORRECTION_SPIN",
    "shear_ratio", "shear_ratio_weight",
]


# =============================================================================
# input checks
# =============================================================================

def _arr(x: ArrayLike) -> Array:
    return np.asarray(x, dtype=np.float64)


def _first(a: Array, mask: NDArray[np.bool_]) -> float:
    return float(np.broadcast_to(a, mask.shape)[mask].flat[0])


def _check(name: str, a: Array, bad: NDArray[np.bool_], valid: str) -> None:
    bad = bad | ~np.isfinite(a)
    if np.any(bad):
        raise ValueError(f"{name} = {_first(a, bad)!r} is outside the valid range {valid}")


def _check_e(e: ArrayLike) -> Array:
    a = _arr(e)
    _check("e", a, (a <= 0) | (a > 1), "(0, 1]")
    return a


def _check_e_mu(e: Array, mu: Array) -> None:
    """e = 1 with μ > 0 makes (1 − e²)^(−2/3) in ψ, Eq. (32), infinite."""
    bad = (e == 1.0) & (mu > 0.0)
    if np.any(bad):
        raise ValueError(
            f"e = 1 with mu = {_first(np.broadcast_to(mu, bad.shape), bad)!r}: psi, Eq. (32), "
            f"is infinite; valid range e in (0, 1) when mu > 0 (e = 1 needs mu = 0)"
        )


def _check_positive(name: str, x: ArrayLike) -> Array:
    a = _arr(x)
    _check(name, a, a <= 0, "(0, inf)")
    return a


def _check_nonnegative(name: str, x: ArrayLike) -> Array:
    a = _arr(x)
    _check(name, a, a < 0, "[0, inf)")
    return a


def _check_phi(phi: ArrayLike, phic: ArrayLike | None, regularised: bool,
               allow_zero: bool = True, what: str = "phi") -> Array:
    """Check φ: [0, 1] when regularised, [0, φc) (or (0, φc)) for the exact equations."""
    a = _arr(phi)
    if regularised:
        _check(what, a, (a < 0) | (a > 1), "[0, 1] (regularised closures)")
        return a
    low = (a < 0) if allow_zero else (a <= 0)
    lo_txt = "[0" if allow_zero else "(0"
    if phic is None:
        _check(what, a, low | (a >= 1), f"{lo_txt}, 1)")
        return a
    pc = _arr(phic)
    bad = low | (a >= pc)
    if np.any(bad):
        bad = np.broadcast_to(bad, np.broadcast_shapes(a.shape, pc.shape))
        raise ValueError(
            f"{what} = {_first(a, bad)!r} is outside the valid range {lo_txt}, phic = "
            f"{_first(pc, bad)!r}) of the paper's equations (use regularised=True for the "
            f"CFD closures, finite for any phi in [0, 1])"
        )
    return a


# =============================================================================
# radial distribution functions
# =============================================================================

def g_CS(phi: ArrayLike) -> Array:
    """Carnahan–Starling radial distribution function at contact, Eq. (11), φ < 1."""
    return _gcs(_check_phi(phi, None, regularised=False))


def g_CS_prime(phi: ArrayLike) -> Array:
    """dgCS/dφ = (5/2 − φ)/(1 − φ)⁴, φ < 1."""
    return _gcs_prime(_check_phi(phi, None, regularised=False))


def _gcs(p: Array) -> Array:
    """gCS of Eq. (11), unchecked."""
    return (1.0 - 0.5 * p) / (1.0 - p) ** 3


def _gcs_prime(p: Array) -> Array:
    """dgCS/dφ, unchecked."""
    return (2.5 - p) / (1.0 - p) ** 4


def _tangent(p: Array, pr: Array, value, slope) -> tuple[Array, Array]:
    """Evaluate a function below φr exactly and by its tangent at φr above.

    ``value(q)`` and ``slope(q)`` are the exact function and derivative. Returns the
    regularised value and derivative.
    """
    q = np.minimum(p, pr)
    v, s = value(q), slope(q)
    above = p > pr
    if np.any(above):
        v = np.where(above, v + s * (p - pr), v)
    return v, s


def _g0_CS2013(p: Array, phic: Array, alpha2: float, delta: float,
               regularised: bool) -> tuple[Array, Array]:
    """g0 of Eq. (31) and its exact derivative, with the dense tangent if asked."""
    def value(q: Array) -> Array:
        return _gcs(q) + alpha2 * q * q / (phic - q) ** 1.5

    def slope(q: Array) -> Array:
        s = phic - q
        return _gcs_prime(q) + alpha2 * (2.0 * q / s ** 1.5 + 1.5 * q * q / s ** 2.5)

    if not regularised:
        return value(p), slope(p)
    return _tangent(p, phic - delta, value, slope)


def g0(phi: ArrayLike, mu: ArrayLike, params: Parameters = DEFAULT, *,
       regularised: bool = False) -> Array:
    """New radial distribution function at contact, Eq. (31), dimensionless.

    g0 = gCS + alpha2 φ²/(φc(μ) − φ)^(3/2), φc(μ) from Table II (linear in μ).
    Exact for 0 ≤ φ < φc; with ``regularised=True`` the tangent at
    φc − deltaPhiReg continues it for any φ in [0, 1] (docs/model.md).
    """
    phic = params.phic(mu)
    p = _check_phi(phi, phic, regularised)
    return _g0_CS2013(p, phic, params.alpha2, params.deltaPhiReg, regularised)[0]


def g0_prime(phi: ArrayLike, mu: ArrayLike, params: Parameters = DEFAULT, *,
             regularised: bool = False) -> Array:
    """Exact derivative dg0/dφ of Eq. (31) (constant above φc − deltaPhiReg if regularised)."""
    phic = params.phic(mu)
    p = _check_phi(phi, phic, regularised)
    return _g0_CS2013(p, phic, params.alpha2, params.deltaPhiReg, regularised)[1]


def _g0_torquato(p: Array, phic: Array, phif: float, delta: float,
                 regularised: bool) -> tuple[Array, Array]:
    gf = _gcs(_arr(phif))

    def value(q: Array) -> Array:
        return np.where(q <= phif, _gcs(q), gf * (phic - phif) / (phic - np.maximum(q, phif)))

    def slope(q: Array) -> Array:
        return np.where(q <= phif, _gcs_prime(q),
                        gf * (phic - phif) / (phic - np.maximum(q, phif)) ** 2)

    if not regularised:
        return value(p), slope(p)
    return _tangent(p, phic - delta, value, slope)


def _check_torquato(phic: Array, phif: float, delta: float, regularised: bool) -> None:
    _check("phif", _arr(phif), (_arr(phif) <= 0) | (_arr(phif) >= 1), "(0, 1)")
    lim = phif + (delta if regularised else 0.0)
    _check("phic (Torquato)", phic, (phic <= lim) | (phic >= 1),
           f"({lim}, 1) (above phif{' + deltaPhiReg' if regularised else ''})")


def g0_Torquato(phi: ArrayLike, phic: ArrayLike = 0.636, phif: float = 0.49, *,
                regularised: bool = False, deltaPhiReg: float = DEFAULT.deltaPhiReg) -> Array:
    """Torquato's radial distribution function, Eq. (12), dimensionless.

    gCS(φ) for φ ≤ φf, gCS(φf)(φc − φf)/(φc − φ) above; φc = 0.636 and φf = 0.49
    as in the paper's Figs. 1, 2. Regularised like Eq. (31) above φc − deltaPhiReg.
    """
    pc = _arr(phic)
    _check_torquato(pc, phif, deltaPhiReg, regularised)
    p = _check_phi(phi, pc, regularised)
    return _g0_torquato(p, pc, phif, deltaPhiReg, regularised)[0]


def g0_Torquato_prime(phi: ArrayLike, phic: ArrayLike = 0.636, phif: float = 0.49, *,
                      regularised: bool = False,
                      deltaPhiReg: float = DEFAULT.deltaPhiReg) -> Array:
    """Derivative of Torquato's g0, Eq. (12) (one-sided, from below, at φ = φf)."""
    pc = _arr(phic)
    _check_torquato(pc, phif, deltaPhiReg, regularised)
    p = _check_phi(phi, pc, regularised)
    return _g0_torquato(p, pc, phif, deltaPhiReg, regularised)[1]


# =============================================================================
# Garzó–Dufty functions, Eqs. (4)–(10), for a given g0
# =============================================================================

def H(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """H = φ[1 + 2(1+e)φ g0], Eq. (4); p = ρs H T."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    return p * (1.0 + 2.0 * (1.0 + ee) * p * g)


def H_prime(phi: ArrayLike, e: ArrayLike, g0: ArrayLike, g0_prime: ArrayLike) -> Array:
    """dH/dφ = 1 + 4(1+e)φ g0 + 2(1+e)φ² g0′ (exact derivative of Eq. 4)."""
    p, ee, g, gp = _arr(phi), _arr(e), _arr(g0), _arr(g0_prime)
    return 1.0 + (1.0 + ee) * p * (4.0 * g + 2.0 * p * gp)


def eta_star_k(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """Scaled kinetic viscosity η*k, Eq. (8)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    num = 1.0 - 0.4 * (1.0 + ee) * (1.0 - 3.0 * ee) * p * g
    den = (1.0 - 0.25 * (1.0 - ee) ** 2 - (5.0 / 24.0) * (1.0 - ee * ee)) * g
    return num / den


def eta_star_c(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """Scaled collisional viscosity η*c = (4/5)(1+e)φ g0 η*k, Eq. (9)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    return 0.8 * (1.0 + ee) * p * g * eta_star_k(p, ee, g)


def eta_star_b(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """Scaled bulk contribution η*b = (384/(25π))(1+e)φ² g0, Eq. (10)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    return (384.0 / (25.0 * np.pi)) * (1.0 + ee) * p * p * g


def eta_star(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """η* = η*k + η*c + η*b, Eq. (7)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    k = eta_star_k(p, ee, g)
    return k * (1.0 + 0.8 * (1.0 + ee) * p * g) + eta_star_b(p, ee, g)


def J(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """J = (5√π/96) η*, Eq. (5); τGD = ρs d γ̇ J √T, Eq. (2)."""
    return (5.0 * SQRT_PI / 96.0) * eta_star(phi, e, g0)


def K(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """K = (12/√π) φ² g0 (1 − e²), Eq. (6); ΓGD = (ρs/d) K T^(3/2), Eq. (3)."""
    return _K(_arr(phi), _arr(g0), _arr(e))


def _K(p: Array, g: Array, e: Array) -> Array:
    """(12/√π) φ² g0 (1 − e²): K of Eq. (6) with e, K′ of Eq. (25) with eeff."""
    return (12.0 / SQRT_PI) * p * p * g * (1.0 - e) * (1.0 + e)


# =============================================================================
# modifications, Eqs. (22)–(43)
# =============================================================================

def f(mu: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Frictional part of the effective restitution, f(μ) = fA μ exp(−fB μ), Eq. (23)."""
    return _f(_check_nonnegative("mu", mu), params)


def _f(m: Array, params: Parameters) -> Array:
    """f(μ) of Eq. (23), unchecked."""
    return params.fA * m * np.exp(-params.fB * m)


def eeff(e: ArrayLike, mu: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Effective restitution coefficient eeff = e − f(μ), Eq. (22)."""
    return _check_e(e) - f(mu, params)


def _Kprime_ratio(e: Array, ef: Array, fm: Array) -> Array:
    """K′/K = (1 − eeff²)/(1 − e²), Eq. (26); exactly 1 where f(μ) = 0."""
    with np.errstate(divide="ignore", invalid="ignore"):
        r = (1.0 - ef) * (1.0 + ef) / ((1.0 - e) * (1.0 + e))
    return np.where(fm == 0.0, 1.0, r)


def K_prime(phi: ArrayLike, e: ArrayLike, mu: ArrayLike, g0: ArrayLike,
            params: Parameters = DEFAULT) -> Array:
    """K′ = (12/√π) φ² g0 (1 − eeff²), Eqs. (25), (26)."""
    return _K(_arr(phi), _arr(g0), eeff(e, mu, params))


def psi(e: ArrayLike, mu: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Dilute friction factor of the stress ratio, Eq. (32).

    ψ = 1 + psiA (1 − e²)^(−psiB) [1 − exp(−psiC μ)]; exactly 1 at μ = 0 (also at
    e = 1). e = 1 with μ > 0 is refused: the factor (1 − e²)^(−2/3) is infinite.
    """
    ee = _check_e(e)
    m = _check_nonnegative("mu", mu)
    _check_e_mu(ee, m)
    return _psi(ee, m, params)


def _psi(e: Array, mu: Array, params: Parameters) -> Array:
    sat = -np.expm1(-params.psiC * mu)
    with np.errstate(divide="ignore", invalid="ignore"):
        v = 1.0 + params.psiA * sat / ((1.0 - e) * (1.0 + e)) ** params.psiB
    return np.where(mu == 0.0, 1.0, v)


def _dense(p: Array, phic: Array, alpha1: float, delta: float,
           regularised: bool) -> Array:
    """alpha1 (φc − φ)^(−1/2), Eq. (27)/(30), with the dense tangent if asked."""
    def value(q: Array) -> Array:
        return alpha1 / np.sqrt(phic - q)

    def slope(q: Array) -> Array:
        return 0.5 * alpha1 / (phic - q) ** 1.5

    if not regularised:
        return value(p)
    return _tangent(p, phic - delta, value, slope)[0]


def M_dense(phi: ArrayLike, mu: ArrayLike, params: Parameters = DEFAULT, *,
            regularised: bool = False) -> Array:
    """Dense branch of the steady temperature, alpha1/(φc − φ)^(1/2), Eqs. (27), (30)."""
    phic = params.phic(mu)
    p = _check_phi(phi, phic, regularised)
    return _dense(p, phic, params.alpha1, params.deltaPhiReg, regularised)


def M(phi: ArrayLike, e: ArrayLike, mu: ArrayLike, g0: ArrayLike,
      params: Parameters = DEFAULT, *, regularised: bool = False) -> Array:
    """M = max(J/K′, alpha1 (φc − φ)^(−1/2)), Eq. (30); T = M (γ̇d)², Eq. (29).

    Infinite where K′ = 0 (φ = 0, or e = 1 with μ = 0: no dissipation).
    """
    ee = _check_e(e)
    phic = params.phic(mu)
    p = _check_phi(phi, phic, regularised)
    Kp = K_prime(p, ee, mu, g0, params)
    return _M(J(p, ee, g0), Kp, _dense(p, phic, params.alpha1, params.deltaPhiReg,
                                        regularised))[0]


def _M(Jv: Array, Kp: Array, dense: Array) -> tuple[Array, Array]:
    """M = max(J/K′, dense) of Eq. (30) and the product K′M = max(J, K′ dense).

    K′M stays finite where K′ = 0 (M is then infinite).
    """
    with np.errstate(divide="ignore"):
        Ms = np.maximum(Jv / Kp, dense)
    return Ms, np.maximum(Jv, Kp * dense)


def beta(phi: ArrayLike, e: ArrayLike, mu: ArrayLike, g0: ArrayLike,
         params: Parameters = DEFAULT) -> Array:
    """β = φ ψ J √(K/(K′H)), Eq. (38), dimensionless.

    Evaluated as ψ J √((K/K′) φ/(1 + 2(1+e)φ g0)), which equals Eq. (38) for φ > 0
    and is 0 (not 0/0) at φ = 0.
    """
    ee = _check_e(e)
    m = _check_nonnegative("mu", mu)
    _check_e_mu(ee, m)
    return _beta(_arr(phi), ee, m, _arr(g0), _f(m, params), params)


def _beta(p: Array, e: Array, mu: Array, g: Array, fm: Array, params: Parameters,
          Jv: Array | None = None) -> Array:
    """β of Eq. (38) as in :func:`beta`, unchecked; ``fm`` = f(μ), ``Jv`` = J if known."""
    if Jv is None:
        Jv = J(p, e, g)
    h = 1.0 + 2.0 * (1.0 + e) * p * g
    ratio = 1.0 / _Kprime_ratio(e, e - fm, fm)
    return _psi(e, mu, params) * Jv * np.sqrt(ratio * p / h)


def I(gamma_dot: ArrayLike, d: ArrayLike, p: ArrayLike, rho_s: ArrayLike) -> Array:
    """Inertial number I = γ̇d/√(p/ρs), Eq. (34)."""
    return _arr(gamma_dot) * _arr(d) / np.sqrt(_arr(p) / _arr(rho_s))


def I_prime(gamma_dot: ArrayLike, d: ArrayLike, p: ArrayLike, rho_s: ArrayLike,
            phi: ArrayLike) -> Array:
    """Modified inertial number I′ = I/φ, Eq. (35)."""
    return I(gamma_dot, d, p, rho_s) / _arr(phi)


def chi(I_prime: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Blending function χ = 1/((I0/I′)^1.5 + 1), Eq. (41) (χs = 1 − χ, Eq. 43)."""
    ip = _check_nonnegative("I_prime", I_prime)
    return _chi(ip, params)


def _chi(ip: Array, params: Parameters) -> Array:
    """χ of Eq. (41), unchecked (1 at I′ = ∞, 0 at I′ = 0)."""
    with np.errstate(divide="ignore"):
        x = params.I0 / ip
    return 1.0 / (x ** params.chiExponent + 1.0)


def B(beta: ArrayLike, chi: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Blended slope B(α, β) = α + (β − α)χ, Eq. (40)."""
    return _B(_arr(beta), _arr(chi), params)


def _B(bt: Array, ch: Array, params: Parameters) -> Array:
    """B of Eq. (40), unchecked."""
    return params.alpha + (bt - params.alpha) * ch


def eta(I_prime: ArrayLike, chi: ArrayLike, B: ArrayLike, etas: ArrayLike) -> Array:
    """Steady shear stress ratio η = ηs(μ) χs + B I′, Eqs. (42), (43)."""
    return _arr(etas) * (1.0 - _arr(chi)) + _arr(B) * _arr(I_prime)


def delta_tau(beta: ArrayLike, chi: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Shear-stress correction δτ = α/β + (1 − α/β)χ, Eq. (49) (= B/β)."""
    b, c = _arr(beta), _arr(chi)
    r = params.alpha / b
    return r + (1.0 - r) * c


def delta_Gamma(phi: ArrayLike, H: ArrayLike, B: ArrayLike, Kprime_M: ArrayLike) -> Array:
    """Dissipation correction δΓ = β√H δτ/(φ K′ M) = B√H/(φ K′M), Eq. (51) corrected.

    The printed Eq. (51) lacks the factor 1/φ; docs/model.md derives the form used
    here from the paper's own requirement (steady shear reproduces Eqs. 29 and 42).
    ``Kprime_M`` is the product K′M = max(J, K′ alpha1 (φc − φ)^(−1/2)), finite
    even where K′ = 0.
    """
    return _arr(B) * np.sqrt(_arr(H)) / (_arr(phi) * _arr(Kprime_M))


# =============================================================================
# beyond the paper: unsheared states (shearCorrection shearRatio, docs/model.md)
# =============================================================================

SHEAR_CORRECTIONS = ("none", "shearRatio", "shearRatioRoughSpheres")
"""Values of ``shearCorrection`` (C++ and NumPy): Table I as printed; weighted by the
shear ratio; and that with the unsheared dissipation of rough spheres at a transported
rotational temperature Θ_r (docs/model.md, "Unsheared states with spin")."""

ShearCorrection = Literal["none", "shearRatio", "shearRatioRoughSpheres"]

SHEAR_CORRECTION_SPIN: ShearCorrection = "shearRatioRoughSpheres"
"""The ``shearCorrection`` that carries the rotational temperature Θ_r (the one value
that reads ``Theta_r`` and ``rotation`` of :func:`source_terms`)."""

SHEAR_CORRECTION_DEFAULT: ShearCorrection = SHEAR_CORRECTION_SPIN
"""The default of ``shearCorrection`` in :func:`source_terms` and :func:`steady_shear`
(the C++ default is the same word, ChialvoSundaresanCoeffs; docs/model.md): Table I
exactly in steady simple shear, and the one the homogeneous-cooling validation
supports (within 15 % of DEM at all 36 points; docs/validation.md). ``"none"`` is the
paper as printed."""


def _check_shear_correction(shearCorrection: str) -> None:
    if shearCorrection not in SHEAR_CORRECTIONS:
        raise ValueError(f"shearCorrection = {shearCorrection!r} must be one of "
                         f"{', '.join(SHEAR_CORRECTIONS)}")

PHIF_TORQUATO = _PHIF_TORQUATO
"""φf of Torquato's g0, Eq. (12): the unsheared (isotropic) limit of g0 under shearRatio
(defined in :mod:`mkt.params`, which refuses a phicTable node at or below it)."""


def shear_ratio_weight(r: ArrayLike) -> Array:
    """Weight w(r) = 1 − (1 − min(r, 1)²)² of the shear-induced parts of Table I.

    r = γ̇d/√(T/M) is the local shear rate over the steady-shear rate that would
    hold the local T at the local φ (T = M(γ̇d)², Eq. 29), so r = 1 in steady simple
    shear. w is even in γ̇ with w ≈ 2r² for r → 0 (isotropic quantities of a sheared
    structure change at second order in the shear rate), w = 1 for r ≥ 1, and C¹
    at r = 1 (w′(1) = 0). Not in the paper (docs/model.md, "Unsheared states").
    """
    q = np.minimum(_check_nonnegative("r", r), 1.0) ** 2
    return 1.0 - (1.0 - q) ** 2


def shear_ratio(phi: ArrayLike, T: ArrayLike, gamma_dot: ArrayLike, e: ArrayLike,
                mu: ArrayLike, d: ArrayLike, params: Parameters = DEFAULT) -> Array:
    """Shear ratio r = γ̇d/√(T/M) of a local state (M of Eq. 30 with the g0 of Eq. 31,
    regularised, at φe = max(φ, phiMin)): r = 1 in steady simple shear, 0 without shear,
    ∞ where T = 0 or M = ∞ (e = 1, μ = 0) with γ̇ > 0. The argument of
    :func:`shear_ratio_weight` (``shearCorrection shearRatio``, docs/model.md)."""
    ee = _check_e(e)
    m = params.check_mu(mu)
    Tv = _check_nonnegative("T", T)
    gd = _check_nonnegative("gamma_dot", gamma_dot)
    dd = _check_positive("d", d)
    pe = np.maximum(_check_phi(phi, None, regularised=True), params.phiMin)
    phic = params.interpolate(params.phicTable, m)
    g = _g0_CS2013(pe, phic, params.alpha2, params.deltaPhiReg, True)[0]
    Ms = _M_table_I(pe, ee, ee - _f(m, params), g, phic, params)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(gd * dd == 0.0, 0.0, gd * dd / np.sqrt(Tv / Ms))


def _shear_ratio_weight(p: Array, T: Array, gdd: Array, e: Array, ef: Array,
                        g: Array, phic: Array, params: Parameters) -> tuple[Array, Array]:
    """w(r) and the steady-shear γ̇d = √(T/M) of the local (φ, T), M of Eq. (30) with
    the g0 of Eq. (31) (Table I's steady state). Where M = ∞ (e = 1, μ = 0) or T = 0,
    r = ∞ for γ̇ > 0 and w = 1; at γ̇ = 0 and T = 0 (a cold, static packing) w = 1 too.
    """
    return _weight_at(gdd, T, _M_table_I(p, e, ef, g, phic, params))


def _M_table_I(p: Array, e: Array, ef: Array, g: Array, phic: Array,
               params: Parameters) -> Array:
    """M of Eq. (30), regularised, with the g0 ``g`` of Eq. (31): Table I's steady state."""
    return _M(J(p, e, g), _K(p, g, ef),
              _dense(p, phic, params.alpha1, params.deltaPhiReg, True))[0]


def _weight_at(gdd: Array, T: Array, Ms: Array) -> tuple[Array, Array]:
    """w(r) with r = γ̇d/√(T/M) for a given M, and the steady-shear γ̇d = √(T/M)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        gdd_ss = np.sqrt(T / Ms)               # 0 where M = ∞
        q = np.where(gdd >= gdd_ss, 1.0, (gdd / gdd_ss) ** 2)
    return 1.0 - (1.0 - q) ** 2, gdd_ss


# =============================================================================
# Garzó–Dufty pseudothermal conductivity (c* = 0) and bulk viscosity
# =============================================================================

def kappa_star(phi: ArrayLike, e: ArrayLike, g0: ArrayLike) -> Array:
    """Scaled GD conductivity κ* = κ*k[1 + (6/5)φg0(1+e)] + (256/(25π))φ²g0(1+e)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    kk = 32.0 * (1.0 + 0.6 * p * g * (1.0 + ee) ** 2 * (2.0 * ee - 1.0)) / (
        g * (1.0 + ee) * (9.0 + 7.0 * ee))
    return kk * (1.0 + 1.2 * p * g * (1.0 + ee)) + (256.0 / (25.0 * np.pi)) * p * p * g * (1.0 + ee)


def kappa(phi: ArrayLike, e: ArrayLike, g0: ArrayLike, T: ArrayLike, d: ArrayLike,
          rho_s: ArrayLike) -> Array:
    """GD pseudothermal conductivity κ = (25√π/128) ρs d √T κ*, kg/(m s).

    Heat flux q = −κ∇T (T per unit mass), the form of the OpenFOAM Θ equation.
    """
    return (25.0 * SQRT_PI / 128.0) * _arr(rho_s) * _arr(d) * np.sqrt(_arr(T)) * kappa_star(phi, e, g0)


def lambda_bulk(phi: ArrayLike, e: ArrayLike, g0: ArrayLike, T: ArrayLike,
                d: ArrayLike) -> Array:
    """Bulk viscosity over ρs, (4/(3√π)) φ² g0 (1+e) d √T, m²/s (GD, c* = 0 = Lun et al.)."""
    p, ee, g = _arr(phi), _arr(e), _arr(g0)
    return (4.0 / (3.0 * SQRT_PI)) * p * p * g * (1.0 + ee) * _arr(d) * np.sqrt(_arr(T))


# =============================================================================
# steady homogeneous simple shear
# =============================================================================

Model = Literal["modified", "GD"]
Radial = Literal["ChialvoSundaresan", "Torquato", "CarnahanStarling"]


@dataclass(frozen=True)
class SteadyShear:
    """Steady homogeneous simple shear, dimensional and scaled.

    Dimensional: T (m²/s²), p, tau, tau_s, tau_inertial (Pa). Scaled:
    T_star = T/(γ̇d)², p_star = p/(ρs(γ̇d)²), tau_star = τ/(ρs(γ̇d)²). The others are
    dimensionless. For the original GD model the modification-only fields are NaN.
    """

    phi: Array
    T: Array
    p: Array
    tau: Array
    tau_s: Array
    tau_inertial: Array
    eta: Array
    I: Array
    Iprime: Array
    chi: Array
    delta_tau: Array
    delta_Gamma: Array
    T_star: Array
    p_star: Array
    tau_star: Array
    g0: Array
    H: Array
    J: Array
    K: Array
    Kprime: Array
    eeff: Array
    psi: Array
    beta: Array
    B: Array
    M: Array
    phic: Array
    etas: Array

    @property
    def chain_length(self) -> Array:
        """Chain length L/d = 1/δΓ (Jenkins & Berzi), Sec. IV D."""
        return 1.0 / self.delta_Gamma

    def as_dict(self) -> dict[str, Array]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def steady_shear(phi: ArrayLike, e: ArrayLike, mu: ArrayLike = 0.0,
                 params: Parameters = DEFAULT, gamma_dot: ArrayLike = 1.0,
                 d: ArrayLike = 1.0, rho_s: ArrayLike = 1.0, *,
                 model: Model = "modified", radial: Radial | None = None,
                 regularised: bool = False, phic_Torquato: float = 0.636,
                 phif: float = 0.49,
                 shearCorrection: ShearCorrection = SHEAR_CORRECTION_DEFAULT) -> SteadyShear:
    """Steady homogeneous simple-shear predictions.

    ``model="modified"`` (Chialvo & Sundaresan): T = M(γ̇d)², Eq. (29); p = ρs H T,
    Eq. (1) with g0 of Eq. (31); τ/p = η of Eq. (42); τ = τs + τinertial,
    Eqs. (44)–(46). ``model="GD"``: Eqs. (15)–(18) with the chosen g0 (default
    Torquato with φc = 0.636, φf = 0.49 as in Figs. 1, 2).

    ``radial`` chooses g0 ('ChialvoSundaresan' Eq. 31, 'Torquato' Eq. 12,
    'CarnahanStarling' Eq. 11); the default is Eq. (31) for the modified model and
    Torquato for GD. All of φ, e, μ, γ̇, d, ρs broadcast.

    The exact equations need 0 < φ < φc; ``regularised=True`` evaluates the
    regularised closures (what the CFD model's steady state is) for any φ in (0, 1].

    ``shearCorrection`` (modified model only; beyond the paper, docs/model.md): the
    steady state has the shear ratio r = γ̇d/√(T/M) = 1, where ``"shearRatio"`` is
    Table I exactly; the weight w(r) is evaluated at the steady state and required to be
    exactly 1, so both values return the same state (the fixed point Jvis = Γ of
    :func:`source_terms` with either value is unique: tests/test_model_shear_correction.py).
    """
    _check_shear_correction(shearCorrection)
    if model not in ("modified", "GD"):
        raise ValueError(f"model = {model!r} must be 'modified' or 'GD'")
    if radial is None:
        radial = "ChialvoSundaresan" if model == "modified" else "Torquato"
    if radial not in ("ChialvoSundaresan", "Torquato", "CarnahanStarling"):
        raise ValueError(
            f"radial = {radial!r} must be 'ChialvoSundaresan', 'Torquato' or 'CarnahanStarling'")

    ee = _check_e(e)
    m = params.check_mu(mu)
    gd = _check_nonnegative("gamma_dot", gamma_dot)
    dd = _check_positive("d", d)
    rs = _check_positive("rho_s", rho_s)
    p0 = _arr(phi)
    p0, ee, m, gd, dd, rs = np.broadcast_arrays(p0, ee, m, gd, dd, rs)

    phic = params.interpolate(params.phicTable, m)
    etas = params.interpolate(params.etasTable, m)
    delta = params.deltaPhiReg

    if radial == "ChialvoSundaresan":
        pc_r = phic
    elif radial == "Torquato":
        pc_r = np.full_like(phic, phic_Torquato)
        _check_torquato(pc_r, phif, delta, regularised)
    else:
        pc_r = np.ones_like(phic)
    # the steady state needs φ > 0 (K′ ∝ φ²) and, exactly, φ < φc of the chosen g0
    # and of the dense temperature branch
    limit = np.minimum(phic, pc_r) if model == "modified" else pc_r
    if regularised:
        _check("phi", p0, (p0 <= 0) | (p0 > 1), "(0, 1] (regularised steady shear)")
        p = np.maximum(p0, params.phiMin)
    else:
        p = _check_phi(p0, limit, regularised=False, allow_zero=False)

    if radial == "ChialvoSundaresan":
        g = _g0_CS2013(p, phic, params.alpha2, delta, regularised)[0]
    elif radial == "Torquato":
        g = _g0_torquato(p, pc_r, phif, delta, regularised)[0]
    else:
        if regularised:
            g = _tangent(p, np.full_like(p, 1.0 - delta), _gcs, _gcs_prime)[0]
        else:
            g = _gcs(p)

    Hv = H(p, ee, g)
    Jv = J(p, ee, g)
    Kv = K(p, ee, g)
    g2 = (gd * dd) ** 2
    nan = np.full_like(p, np.nan)

    if model == "GD":
        bad = Kv == 0
        if np.any(bad):
            raise ValueError("e = 1: the GD model has no dissipation and no steady state; "
                             "valid range e in (0, 1)")
        Ms = Jv / Kv
        T = Ms * g2
        pr = rs * Hv * T
        etav = np.sqrt(Jv * Kv) / Hv
        tau = etav * pr
        with np.errstate(divide="ignore", invalid="ignore"):
            Iv = I(gd, dd, pr, rs)
        return SteadyShear(
            phi=p0, T=T, p=pr, tau=tau, tau_s=np.zeros_like(p), tau_inertial=tau, eta=etav,
            I=Iv, Iprime=Iv / p, chi=nan, delta_tau=nan, delta_Gamma=np.ones_like(p),
            T_star=Ms, p_star=Hv * Ms, tau_star=etav * Hv * Ms, g0=g, H=Hv, J=Jv, K=Kv,
            Kprime=Kv, eeff=ee, psi=np.ones_like(p), beta=p * Jv / np.sqrt(Hv), B=nan, M=Ms,
            phic=pc_r, etas=nan)

    _check_e_mu(ee, m)
    bad = (ee == 1.0) & (m == 0.0)
    if np.any(bad):
        raise ValueError("e = 1 with mu = 0: no dissipation and no steady state; "
                         "valid range e in (0, 1) or mu > 0")
    fm = _f(m, params)
    ef = ee - fm
    Kp = _K(p, g, ef)
    Ms, KpM = _M(Jv, Kp, _dense(p, phic, params.alpha1, delta, regularised))
    bt = _beta(p, ee, m, g, fm, params, Jv)
    Ip = 1.0 / (p * np.sqrt(Hv * Ms))      # I′ of Eq. (35) at T = M(γ̇d)², p = ρs H T
    ch = _chi(Ip, params)
    Bv = _B(bt, ch, params)
    dtau = Bv / bt
    dGam = delta_Gamma(p, Hv, Bv, KpM)
    etav = eta(Ip, ch, Bv, etas)
    T = Ms * g2
    if shearCorrection != "none":
        w = _weight_at(gd * dd, T, Ms)[0]
        if not np.all(w == 1.0):
            raise AssertionError(f"shearCorrection {shearCorrection}: the steady-shear state must "
                                 f"have w = 1, got min w = {np.min(w)!r}")
    pr = rs * Hv * T
    p_star = Hv * Ms
    return SteadyShear(
        phi=p0, T=T, p=pr, tau=etav * pr, tau_s=etas * (1.0 - ch) * pr,
        tau_inertial=Bv * Ip * pr, eta=etav, I=Ip * p, Iprime=Ip, chi=ch, delta_tau=dtau,
        delta_Gamma=dGam, T_star=Ms, p_star=p_star, tau_star=etav * p_star, g0=g, H=Hv,
        J=Jv, K=Kv, Kprime=Kp, eeff=ef, psi=_psi(ee, m, params), beta=bt, B=Bv, M=Ms,
        phic=phic, etas=etas)


# =============================================================================
# the dynamic model's per-cell quantities (what the C++ RAS model computes)
# =============================================================================

@dataclass(frozen=True)
class SourceTerms:
    """Per-cell closures of the dynamic model (Table I), regularised.

    p, pPrime·dφ, tau, tau_s, tau_inertial in Pa; Jvis, Gamma, Gamma_r in W/m³;
    nuInertial, nuYield, lambda_ in m²/s (divided by ρs, OpenFOAM's convention: stress
    ρs ν 2 dev(D)); kappa in kg/(m s) (already multiplied by δλ); the rest
    dimensionless. ``phi_e`` is the floored volume fraction the closures used.
    ``Gamma_r`` is the rotational temperature's loss (shearRatioRoughSpheres; 0
    otherwise), ``Gamma_rCoeff`` (kg/(m³ s)) the coefficient of Θ_r with which the Θ_r
    equation takes Γ_r implicitly: (ρs/d) K a′ T^½, a′ the larger of the table's segment
    slope d a_R/dρ (the end segment's beyond the table) and the secant a_R/(ρ − ρ0) to
    the spin balance ρ0 (0 otherwise); ``delta_Gamma`` is shearRatio's δΓ whatever the
    option (with shearRatioRoughSpheres Γ ≠ (ρs/d) K′ δΓ T^(3/2) where w < 1).
    """

    phi_e: Array
    g0: Array
    g0prime: Array
    H: Array
    p: Array
    pPrime: Array
    tau_s: Array
    tau_inertial: Array
    tau: Array
    nuInertial: Array
    nuYield: Array
    lambda_: Array
    kappa: Array
    Jvis: Array
    Gamma: Array
    gammaCoeff: Array
    delta_tau: Array
    delta_Gamma: Array
    chi: Array
    Iprime: Array
    beta: Array
    B: Array
    M: Array
    KprimeM: Array
    Kprime: Array
    J: Array
    psi: Array
    eeff: Array
    phic: Array
    etas: Array
    Gamma_r: Array
    Gamma_rCoeff: Array

    def as_dict(self) -> dict[str, Array]:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _check_rotation(rotation: Any, Theta_r: ArrayLike | None, e: Array,
                    mu: Array) -> Array | None:
    """The inputs of ``shearCorrection shearRatioRoughSpheres``: a given ``rotation``
    is a RotationTable made for the particles' e and μ (one pair); a given ``Theta_r``
    is ≥ 0 (returned as an array; None stays None)."""
    from .rough_spheres import RotationTable
    if rotation is not None:
        if not isinstance(rotation, RotationTable):
            raise ValueError(f"rotation = {rotation!r} must be a "
                             "mkt.rough_spheres.RotationTable with shearCorrection "
                             "shearRatioRoughSpheres (mkt.rough_spheres.rotation_table(e, "
                             "mu)), or None for the table of each state's (e, mu)")
        for name, v, t in (("e", e, rotation.e), ("mu", mu, rotation.mu)):
            if np.any(v != t):
                raise ValueError(f"{name} = {_first(v, v != t)!r} differs from the rotation "
                                 f"table's {name} = {t!r}: valid is the table's particle pair")
    return None if Theta_r is None else _check_nonnegative("Theta_r", Theta_r)


def _spin_factors(rotation: Any, Tr: Array | None, T: Array, e: Array,
                  mu: Array) -> tuple[Array, Array, Array]:
    """(a_T, a_R, a′) at ρ = Θ_r/T of every state (broadcast arrays); a′ is the larger
    of the table's segment slope and the secant a_R/(ρ − ρ0) to its spin balance (the
    Θ_r equation's implicit coefficient, :class:`SourceTerms` ``Gamma_rCoeff``).

    The table is ``rotation``, or for ``rotation`` None the cached
    :func:`mkt.rough_spheres.rotation_table` of each state's (e, μ) pair (~0.4 s per new
    pair; none needed at μ = 0, where a_T ≡ 1 and a_R ≡ 0 exactly). Θ_r None is ρ0 T
    with ρ0 of :meth:`~mkt.rough_spheres.RotationTable.steady_rho`: the spin balance
    a_R(ρ0) = 0 where the pair has one (1 without friction; a table end for very weak
    friction), the value Θ_r settles at in a steady flow without gas and convection.
    """
    from .rough_spheres import rotation_table
    aT = np.empty_like(T)
    aR = np.empty_like(T)
    dR = np.empty_like(T)
    pairs = {(float(ei), float(mi)) for ei, mi in zip(e.ravel(), mu.ravel())}
    for ep, mp in pairs:
        sel = (e == ep) & (mu == mp)
        if rotation is None and mp == 0.0:
            aT[sel], aR[sel], dR[sel] = 1.0, 0.0, 0.0   # the table without friction
            continue
        tab = rotation if rotation is not None else rotation_table(ep, mp)
        if Tr is None:
            ratio = np.full(int(np.count_nonzero(sel)), tab.steady_rho)
        else:
            ratio = Tr[sel] / np.maximum(T[sel], VSMALL)
        a_T, a_R = tab.factors(ratio)
        slope = tab.slope_R(ratio)
        rho0 = tab.root_R
        if rho0 is not None and rho0 > 0:
            with np.errstate(divide="ignore", invalid="ignore"):
                slope = np.where(ratio != rho0,
                                 np.maximum(slope, a_R / (ratio - rho0)), slope)
        aT[sel], aR[sel], dR[sel] = a_T, a_R, slope
    return aT, aR, dR


def source_terms(phi: ArrayLike, T: ArrayLike, gamma_dot: ArrayLike, e: ArrayLike,
                 mu: ArrayLike, d: ArrayLike, rho_s: ArrayLike,
                 params: Parameters = DEFAULT, *,
                 conductivityCorrection: Literal["none", "deltaTau"] = "none",
                 shearCorrection: ShearCorrection = SHEAR_CORRECTION_DEFAULT,
                 Theta_r: ArrayLike | None = None, rotation: Any = None) -> SourceTerms:
    """Per-cell quantities of the dynamic model, Table I, regularised (docs/model.md).

    Inputs: φ in [0, 1], T ≥ 0 (m²/s²), γ̇ ≥ 0 (1/s), e in (0, 1], μ ≥ 0, d > 0 (m),
    ρs > 0 (kg/m³); all broadcast (``Theta_r`` too). Returns pressure p = ρs H T (Eq. 1, g0 of Eq. 31),
    yield and inertial shear stresses (Eqs. 44–46), Jvis = τinertial γ̇ (Eq. 47),
    Γ = (ρs/d) K′ T^(3/2) δΓ (Eq. 50, δΓ corrected as in docs/model.md), the
    viscosities, GD conductivity (times δλ = 1 or δτ) and the intermediate factors.

    ``gammaCoeff`` = Γ/T is the implicit dissipation coefficient of the Θ equation.

    ``shearCorrection``: ``"none"`` is Table I as printed; ``"shearRatio"`` is the
    extension beyond the paper of docs/model.md ("Unsheared states"): the
    shear-induced parts of Table I (the α2 term of g0, δΓ − 1, the quasi-static χ)
    are weighted by the shear ratio r = γ̇d/√(T/M), so that the model is Table I
    exactly wherever r ≥ 1 (steady simple shear has r = 1) and Garzó–Dufty with
    eeff and Torquato's g0 at r = 0 (:func:`shear_ratio_weight`).
    ``"shearRatioRoughSpheres"`` (docs/model.md, "Unsheared states with spin") is
    shearRatio with the isotropic part of the dissipation taken from the
    two-temperature theory of rough spheres instead of eeff,

        Γ = (ρs/d) T^(3/2) [w K′ δΓ(Eq. 51) + (1 − w) K(e) a_T(Θ_r/T)],

    K of Eq. (6) with the real e and the blended g0, and the rotational temperature
    Θ_r (``Theta_r``, m²/s²) obeying (3/2) φ ρs DΘ_r/Dt = −Gamma_r with
    Gamma_r = (ρs/d) K(e) a_R(Θ_r/T) T^(3/2) (W/m³; negative where spin is gained).
    a_T, a_R come from ``rotation`` (:func:`mkt.rough_spheres.rotation_table` of the
    particles' e and μ; None: that table of each state's (e, μ) pair, cached, ~0.4 s per
    new pair). ``Theta_r`` None is the spin balance ρ0 T, a_R(ρ0) = 0 (ρ0 = 1 at
    μ = 0; :meth:`mkt.rough_spheres.RotationTable.steady_rho`), where Θ_r settles in a
    steady flow without gas. w = 1, hence steady simple shear, is Table I exactly; at w = 0
    it is the theory of docs/validation.md §1.8 with Torquato's g0. Other values
    return Gamma_r = 0.
    """
    if conductivityCorrection not in ("none", "deltaTau"):
        raise ValueError(f"conductivityCorrection = {conductivityCorrection!r} must be "
                         f"'none' or 'deltaTau'")
    _check_shear_correction(shearCorrection)
    ee = _check_e(e)
    m = params.check_mu(mu)
    _check_e_mu(ee, m)
    spin = shearCorrection == SHEAR_CORRECTION_SPIN
    Tr = _check_rotation(rotation, Theta_r, ee, m) if spin else None
    Tv = _check_nonnegative("T", T)
    gd = _check_nonnegative("gamma_dot", gamma_dot)
    dd = _check_positive("d", d)
    rs = _check_positive("rho_s", rho_s)
    p0 = _check_phi(phi, None, regularised=True)
    p0, Tv, gd, ee, m, dd, rs, Trb = np.broadcast_arrays(
        p0, Tv, gd, ee, m, dd, rs, np.zeros(()) if Tr is None else Tr)
    Tr = None if Tr is None else Trb

    pe = np.maximum(p0, params.phiMin)
    phic = params.interpolate(params.phicTable, m)
    etas = params.interpolate(params.etasTable, m)
    delta = params.deltaPhiReg
    g, gp = _g0_CS2013(pe, phic, params.alpha2, delta, True)
    fm = _f(m, params)
    ef = ee - fm
    gdd = gd * dd
    gdd_chi = gdd                     # the γ̇d entering χ, Eq. (41)
    w = None
    if shearCorrection != "none":
        w, gdd_ss = _shear_ratio_weight(pe, Tv, gdd, ee, ef, g, phic, params)
        gT, gTp = _g0_torquato(pe, phic, PHIF_TORQUATO, delta, True)
        g = g - (1.0 - w) * (g - gT)  # = g0 of Eq. (31) exactly where w = 1
        gp = gp - (1.0 - w) * (gp - gTp)
        gdd_chi = np.maximum(gdd, gdd_ss)

    Hv = H(pe, ee, g)
    Jv = J(pe, ee, g)
    Kp = _K(pe, g, ef)
    Ms, KpM = _M(Jv, Kp, _dense(pe, phic, params.alpha1, delta, True))
    bt = _beta(pe, ee, m, g, fm, params, Jv)
    ps = _psi(ee, m, params)

    n = params.chiExponent
    sqrtHT = np.sqrt(Hv * Tv)
    a = (params.I0 * pe * sqrtHT) ** n
    gn = gdd_chi ** n
    ch = gn / np.maximum(a + gn, VSMALL)      # Eq. (41) in the C++ form, finite at T = 0
    Ip = gdd / np.maximum(pe * sqrtHT, VSMALL)
    Bv = _B(bt, ch, params)
    dtau = Bv / bt
    dGam = delta_Gamma(pe, Hv, Bv, KpM)
    if w is not None:
        dGam = dGam - (1.0 - w) * (dGam - 1.0)   # δΓ of Eq. (51) where w = 1, 1 at w = 0

    pr = rs * Hv * Tv
    tau_s = etas * (1.0 - ch) * pr
    nuI = dd * Bv * sqrtHT / pe
    tau_i = rs * gd * nuI
    nuY = etas * (1.0 - ch) * Hv * Tv / np.maximum(gd, params.gammaDotMin)
    sqrtT = np.sqrt(Tv)
    gammaCoeff = (rs / dd) * Kp * dGam * sqrtT
    Gamma_r = np.zeros_like(Tv)
    Gamma_rCoeff = np.zeros_like(Tv)
    if spin:
        assert w is not None
        aT, aR, dR = _spin_factors(rotation, Tr, Tv, ee, m)
        Ks = _K(pe, g, ee)                     # K of Eq. (6): the real e, the blended g0
        Km = Kp * dGam - (1.0 - w) * (Kp - Ks * aT)
        gammaCoeff = np.where(w < 1.0, (rs / dd) * Km * sqrtT, gammaCoeff)  # Table I at w = 1
        Gamma_r = (rs / dd) * Ks * aR * Tv * sqrtT
        Gamma_rCoeff = (rs / dd) * Ks * dR * sqrtT       # Θ_r equation's implicit part
    dlam = dtau if conductivityCorrection == "deltaTau" else 1.0
    kap = kappa(pe, ee, g, Tv, dd, rs) * dlam
    return SourceTerms(
        phi_e=pe, g0=g, g0prime=gp, H=Hv, p=pr,
        pPrime=rs * Tv * H_prime(pe, ee, g, gp),
        tau_s=tau_s, tau_inertial=tau_i, tau=tau_s + tau_i, nuInertial=nuI, nuYield=nuY,
        lambda_=lambda_bulk(pe, ee, g, Tv, dd), kappa=kap, Jvis=tau_i * gd,
        Gamma=gammaCoeff * Tv, gammaCoeff=gammaCoeff, delta_tau=dtau, delta_Gamma=dGam,
        chi=ch, Iprime=Ip, beta=bt, B=Bv, M=Ms, KprimeM=KpM, Kprime=Kp, J=Jv, psi=ps,
        eeff=ef, phic=phic, etas=etas, Gamma_r=Gamma_r, Gamma_rCoeff=Gamma_rCoeff)
