"""Materials and local closures of the 1-D flows: the closure variants and their inversions.

A :class:`Material` is particles (e, μ, d, ρs) and a closure variant — ``paper`` (Table I,
:data:`mkt.params.DEFAULT`), ``refit`` (the DEM refit), ``stock`` (OpenFOAM's stock
``kineticTheory``, :mod:`mkt.stock`), ``shearRatio`` / ``refit-shearRatio`` (the same
constants with ``shearCorrection="shearRatio"``, docs/model.md "Unsheared states") and
``shearRatioRoughSpheres`` / ``refit-shearRatioRoughSpheres`` (with
``shearCorrection="shearRatioRoughSpheres"``, docs/model.md "Unsheared states with spin";
in the steady 1-D flows of :mod:`mkt.validation.bvp` its Θ_r equation has neither
convection nor a gas, so Θ_r sits at the spin balance a_R(Θ_r/Θ) = 0 everywhere,
:attr:`Material.rho_r`); the Table I variants pass ``shearCorrection="none"``
explicitly). :func:`local` gives the
closures at a local state (φ, Θ, γ̇); :func:`phi_from_p`, :func:`gamma_dot_from_tau`
and :func:`phi_gamma_dot_from_p_tau` invert them for the unknowns of the
boundary-value problems of :mod:`mkt.validation.bvp`. Units SI.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import model, rough_spheres, stock
from .. import params as params_mod
from ..params import DEFAULT, Parameters

Array = NDArray[np.float64]
Variant = Literal["paper", "refit", "stock", "shearRatio", "refit-shearRatio",
                  "shearRatioRoughSpheres", "refit-shearRatioRoughSpheres"]
VARIANTS: tuple[str, ...] = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio",
                             "shearRatioRoughSpheres", "refit-shearRatioRoughSpheres")
SPIN = model.SHEAR_CORRECTION_SPIN
MODELS: tuple[str, ...] = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio")
"""The variants drawn in the chute and Couette figures."""
SPIN_MODELS: tuple[str, ...] = (SPIN, f"refit-{SPIN}")
"""``shearCorrection shearRatioRoughSpheres`` (Θ_r at its spin balance in steady 1-D
layers, :attr:`Material.rho_r`): in the chute and Couette records and checks, not drawn
(where r = 1 they are Table I, so their curves are the shearRatio ones)."""
RECORD_MODELS: tuple[str, ...] = MODELS + SPIN_MODELS
"""The variants of the chute and Couette records (``mkt validate report --json``)."""

REPO = Path(__file__).resolve().parents[3]
REFIT_PATH = REPO / "dem_calibration" / "fit" / "params.json"

__all__ = ["NoSolution", "Material", "material", "Local", "local", "phi_from_p",
           "gamma_dot_from_tau", "phi_gamma_dot_from_p_tau", "eta_min", "shear_ratio",
           "VARIANTS", "Variant", "SPIN", "MODELS", "SPIN_MODELS", "RECORD_MODELS",
           "shear_correction"]


class NoSolution(ValueError):
    """The BVP has no steady flowing solution (e.g. τ/p below the model's minimum)."""


# =============================================================================
# materials and local closures
# =============================================================================

@dataclass(frozen=True)
class Material:
    """Particles and the closure variant: e, μ, d (m), ρs (kg/m³)."""

    variant: str
    e: float
    mu: float
    d: float = 1e-3
    rho_s: float = 2500.0
    params: Parameters = DEFAULT
    conductivityCorrection: str = "none"
    shearCorrection: str = "none"

    @property
    def sheared(self) -> bool:
        """True for the ``shearCorrection shearRatio`` and ``shearRatioRoughSpheres``
        variants (closures depend on r)."""
        return self.shearCorrection != "none"

    @property
    def table_I(self) -> "Material":
        """The same particles and constants with ``shearCorrection none`` (Table I)."""
        base = "refit" if self.variant.startswith("refit") else \
            "stock" if self.variant == "stock" else "paper"
        return replace(self, variant=base, shearCorrection="none")

    @property
    def rho_r(self) -> float:
        """Θ_r/Θ of the ``shearRatioRoughSpheres`` variants in a steady 1-D flow: the spin
        balance a_R = 0 of the particles' rotation table
        (:meth:`mkt.rough_spheres.RotationTable.steady_rho`; 1 without friction, where
        a_R ≡ 0 and a_T = 1 at every ratio), as :func:`mkt.model.source_terms` takes by
        default."""
        return _steady_rho(self.e, self.mu)

    @property
    def phic(self) -> float:
        """Random close packing φc(μ) (modified model) or 1 (stock, CS g0)."""
        if self.variant == "stock":
            return 1.0
        return float(self.params.phic(self.mu))


@functools.lru_cache(maxsize=64)
def _steady_rho(e: float, mu: float) -> float:
    """:attr:`Material.rho_r` of the particles (e, μ), computed once per pair."""
    return rough_spheres.rotation_table(e, mu).steady_rho


def shear_correction(variant: str) -> str:
    """The ``shearCorrection`` of ``variant`` (:data:`VARIANTS`): its suffix, else
    ``"none"`` (paper, refit: Table I; stock has no such keyword)."""
    if variant not in VARIANTS:
        raise ValueError(f"variant = {variant!r} must be one of {VARIANTS}")
    return SPIN if variant.endswith(SPIN) else \
        "shearRatio" if variant.endswith("shearRatio") else "none"


def material(variant: str, e: float, mu: float, d: float = 1e-3, rho_s: float = 2500.0, *,
             params_path: str | Path | None = None,
             conductivityCorrection: str = "none") -> Material:
    """A :class:`Material` for ``variant`` in :data:`VARIANTS`.

    'paper' uses :data:`mkt.params.DEFAULT`, 'refit' the DEM refit
    ``dem_calibration/fit/params.json`` (or ``params_path``), 'stock' OpenFOAM's stock
    kineticTheory closures (μ only labels the particles there: the stock model has no
    friction in its kinetic part); 'shearRatio' and 'refit-shearRatio' are 'paper' and
    'refit' with ``shearCorrection="shearRatio"`` (docs/model.md, "Unsheared states");
    'shearRatioRoughSpheres' and 'refit-shearRatioRoughSpheres' with
    ``shearCorrection="shearRatioRoughSpheres"`` ("Unsheared states with spin").
    """
    shear = shear_correction(variant)                  # refuses an unknown variant
    if not (0.0 < e < 1.0):
        raise ValueError(f"e = {e!r} is outside the valid range (0, 1) (a steady flow needs "
                         f"dissipation)")
    if not (mu >= 0.0 and math.isfinite(mu)):
        raise ValueError(f"mu = {mu!r} is outside the valid range [0, inf)")
    if not (d > 0.0 and math.isfinite(d)):
        raise ValueError(f"d = {d!r} is outside the valid range (0, inf)")
    if not (rho_s > 0.0 and math.isfinite(rho_s)):
        raise ValueError(f"rho_s = {rho_s!r} is outside the valid range (0, inf)")
    if conductivityCorrection not in ("none", "deltaTau"):
        raise ValueError(f"conductivityCorrection = {conductivityCorrection!r} must be "
                         f"'none' or 'deltaTau'")
    p = DEFAULT
    if variant.startswith("refit"):
        p = params_mod.load(params_path or REFIT_PATH)
    if variant != "stock":
        p.check_mu(mu)
    return Material(variant, float(e), float(mu), float(d), float(rho_s), p,
                    conductivityCorrection, shear)


@dataclass(frozen=True)
class Local:
    """Local closures at (φ, Θ, γ̇): p, τ (Pa), Jvis, Γ (W/m³), κ (kg/(m s))."""

    p: Array
    tau: Array
    Jvis: Array
    Gamma: Array
    kappa: Array


def _stock_parts(mat: Material, phi: Array, T: Array) -> tuple[Array, Array, Array, Array]:
    """Stock kineticTheory: H = p/(ρs Θ), ν/√Θ... returns (H, nu, kappa, gammaCoeff)."""
    g = stock.g0_CarnahanStarling(phi)
    H = stock.pressure_Lun(phi, g, 1.0, mat.e)
    nu = stock.nu_Gidaspow(phi, T, g, mat.rho_s, mat.d, mat.e)
    kap = stock.kappa_Gidaspow(phi, T, g, mat.rho_s, mat.d, mat.e)
    gam = (mat.rho_s / mat.d) * model.K(phi, mat.e, g) * np.sqrt(T)
    return H, nu, kap, gam


def _source_terms(mat: Material, phi: ArrayLike, T: ArrayLike,
                  gamma_dot: ArrayLike) -> model.SourceTerms:
    """:func:`mkt.model.source_terms` with the material's constants and keywords: the one
    place the modified model's closures are evaluated (``shearCorrection`` included; for
    ``shearRatioRoughSpheres`` with Θ_r = :attr:`Material.rho_r` Θ)."""
    spin = {}
    if mat.shearCorrection == SPIN:
        spin = {"Theta_r": mat.rho_r * np.asarray(T, dtype=float),
                "rotation": rough_spheres.rotation_table(mat.e, mat.mu)}
    return model.source_terms(phi, T, gamma_dot, mat.e, mat.mu, mat.d, mat.rho_s, mat.params,
                              conductivityCorrection=mat.conductivityCorrection,
                              shearCorrection=mat.shearCorrection, **spin)


def shear_ratio(mat: Material, phi: ArrayLike, T: ArrayLike, gamma_dot: ArrayLike) -> Array:
    """r = γ̇d/√(T/M) (docs/model.md, "Unsheared states"; M of Eq. 30 with the g0 of
    Eq. 31, i.e. Table I's): 1 in steady simple shear; the option acts where r < 1."""
    if mat.variant == "stock":
        raise ValueError("shear_ratio: variant = 'stock' has no M (Table I only)")
    st = model.source_terms(phi, T, gamma_dot, mat.e, mat.mu, mat.d, mat.rho_s, mat.params,
                            shearCorrection="none")
    gd, Tv = np.asarray(gamma_dot, dtype=float), np.asarray(T, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return gd * mat.d * np.sqrt(st.M / Tv)


def local(mat: Material, phi: ArrayLike, T: ArrayLike, gamma_dot: ArrayLike) -> Local:
    """The closures of ``mat`` at (φ, Θ, γ̇).

    Modified model: :func:`mkt.model.source_terms` (Table I, regularised, with the
    material's ``shearCorrection``): p (Eq. 1),
    τ = τs + τinertial (Eqs. 44–46), Jvis (Eq. 47), Γ (Eq. 50), κ (GD, times δλ).
    Stock: p = ρs φ[1 + 2(1+e)φ g0]Θ (Lun), τ = ρs ν γ̇ (Gidaspow), Jvis = τγ̇,
    Γ = (ρs/d) K Θ^{3/2}, κ (Gidaspow), g0 Carnahan–Starling.
    """
    phi = np.asarray(phi, dtype=float)
    T = np.asarray(T, dtype=float)
    gd = np.asarray(gamma_dot, dtype=float)
    if mat.variant == "stock":
        H, nu, kap, gam = _stock_parts(mat, phi, T)
        tau = mat.rho_s * nu * gd
        return Local(mat.rho_s * H * T, tau, tau * gd, gam * T, kap)
    st = _source_terms(mat, phi, T, gd)
    return Local(st.p, st.tau, st.Jvis, st.Gamma, st.kappa)


def _H(mat: Material, phi: Array, T: Array | None = None,
       gamma_dot: Array | None = None) -> Array:
    """p/(ρs Θ) as a function of φ (the regularised H of the model, or Lun's); with
    ``shearCorrection shearRatio`` it depends on (Θ, γ̇) too (g0 through r)."""
    if mat.variant == "stock":
        return stock.pressure_Lun(phi, stock.g0_CarnahanStarling(phi), 1.0, mat.e)
    if mat.sheared:
        return _source_terms(mat, phi, T, gamma_dot).H
    pe = np.maximum(phi, mat.params.phiMin)      # the floor of source_terms
    return model.H(pe, mat.e, model.g0(pe, mat.mu, mat.params, regularised=True))


def phi_from_p(mat: Material, p: ArrayLike, T: ArrayLike,
               gamma_dot: ArrayLike | None = None, *, iterations: int = 60) -> Array:
    """Solids fraction with ρs H(φ) Θ = p (H increasing in φ), by bisection.

    The modified model's regularised H is defined on [0, 1]; stock (CS g0) on [0, 1).
    With ``shearCorrection shearRatio`` H depends on γ̇ through r, so ``gamma_dot``
    (1/s) is required there. Raises :class:`NoSolution` where p/(ρs Θ) is above H at
    the upper end. ``iterations`` bisection steps (60: φ to ~1e-18).
    """
    target = np.asarray(p, dtype=float) / (mat.rho_s * np.asarray(T, dtype=float))
    target = np.atleast_1d(target)
    args: tuple = ()
    if mat.sheared:
        if gamma_dot is None:
            raise ValueError(f"gamma_dot = None: variant {mat.variant!r} (shearCorrection "
                             f"shearRatio) needs the shear rate to invert the pressure")
        T = np.broadcast_to(np.asarray(T, dtype=float), target.shape)
        args = (T, np.broadcast_to(np.asarray(gamma_dot, dtype=float), target.shape))
    lo = np.full(target.shape, mat.params.phiMin if mat.variant != "stock" else 1e-12)
    hi = np.full(target.shape, 1.0 if mat.variant != "stock" else 1.0 - 1e-9)
    if np.any(target > _H(mat, hi, *args)):
        raise NoSolution(f"p/(rho_s Theta) = {float(np.max(target))!r} is above H(phi = "
                         f"{hi[0]}): no solids fraction carries that pressure")
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        up = _H(mat, mid, *args) > target
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
    return 0.5 * (lo + hi)


def _eta_Ip(mat: Material, beta: Array, etas: Array, Ip: Array) -> Array:
    ch = model.chi(Ip, mat.params)
    return model.eta(Ip, ch, model.B(beta, ch, mat.params), etas)


def eta_min(mat: Material, phi: ArrayLike) -> tuple[Array, Array]:
    """Minimum over I′ of the modified model's stress ratio η(I′) at fixed φ, and its I′.

    η(I′) = ηs χs + B I′ (Eqs. 40–43) with β(φ) of Eq. (38); below this ratio the
    dynamic model has no shearing state at that φ. Table I only: with
    ``shearCorrection shearRatio`` η depends on Θ and γ̇ through r, not on I′ alone
    (:func:`gamma_dot_from_tau` handles that variant without it).
    """
    if mat.sheared:
        raise ValueError(f"eta_min: variant = {mat.variant!r} (shearCorrection shearRatio) "
                         f"has no stress ratio eta(I') at fixed phi; valid: Table I variants")
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    st = model.source_terms(phi, 1.0, 0.0, mat.e, mat.mu, mat.d, mat.rho_s, mat.params,
                            shearCorrection="none")
    grid = np.logspace(-6, 3, 91)
    et = _eta_Ip(mat, st.beta[:, None], st.etas[:, None], grid[None, :])
    k = np.argmin(et, axis=1)
    lo = grid[np.maximum(k - 1, 0)]
    hi = grid[np.minimum(k + 1, grid.size - 1)]
    a, b = np.log(lo), np.log(hi)
    gr = 0.5 * (math.sqrt(5.0) - 1.0)
    for _ in range(45):     # golden section in log I′
        c, dd = b - gr * (b - a), a + gr * (b - a)
        fc = _eta_Ip(mat, st.beta, st.etas, np.exp(c))
        fd = _eta_Ip(mat, st.beta, st.etas, np.exp(dd))
        left = fc < fd
        b = np.where(left, dd, b)
        a = np.where(left, a, c)
    Ip = np.exp(0.5 * (a + b))
    return _eta_Ip(mat, st.beta, st.etas, Ip), Ip


def gamma_dot_from_tau(mat: Material, phi: ArrayLike, T: ArrayLike, tau: ArrayLike) -> Array:
    """Shear rate with τ(φ, Θ, γ̇) = τ (the increasing branch of η(I′), see module doc).

    Raises :class:`NoSolution` where τ/p is below the minimum of η(I′).
    """
    phi = np.atleast_1d(np.asarray(phi, dtype=float))
    T = np.broadcast_to(np.asarray(T, dtype=float), phi.shape)
    tau = np.broadcast_to(np.asarray(tau, dtype=float), phi.shape)
    if mat.variant == "stock":
        _, nu, _, _ = _stock_parts(mat, phi, T)
        return tau / (mat.rho_s * nu)
    if mat.sheared:
        return _gamma_dot_sheared(mat, phi, T, tau)
    st = model.source_terms(phi, T, 0.0, mat.e, mat.mu, mat.d, mat.rho_s, mat.params,
                            shearCorrection="none")
    r = tau / np.maximum(st.p, 1e-300)
    emin, Imin = eta_min(mat, phi)
    if np.any(r < emin):
        k = int(np.argmax(emin - r))
        raise NoSolution(f"tau/p = {float(r[k])!r} at phi = {float(phi[k])!r} is below the "
                         f"model's minimum stress ratio {float(emin[k])!r}: no shearing state")
    a = np.log(Imin)
    b = np.log(np.maximum(1e3, 10.0 * r / st.beta + Imin))
    for _ in range(80):
        mid = 0.5 * (a + b)
        up = _eta_Ip(mat, st.beta, st.etas, np.exp(mid)) > r
        b = np.where(up, mid, b)
        a = np.where(up, a, mid)
    Ip = np.exp(0.5 * (a + b))
    return Ip * st.phi_e * np.sqrt(st.H * T) / mat.d


def _gamma_dot_sheared(mat: Material, phi: Array, T: Array, tau: Array) -> Array:
    """γ̇ with τ(φ, Θ, γ̇) = τ for ``shearCorrection shearRatio``, by bisection in γ̇.

    At fixed (φ, Θ) this τ increases with γ̇ from γ̇ = 0: for r < 1, χ is frozen at
    I′ss (docs/model.md) while g0 and hence p, τs and τinertial grow with w(r); for
    r ≥ 1 it is Table I at I′ ≥ I′ss, on the increasing branch of η(I′) (the steady
    state I′ss lies above the minimum of η). So the root is unique; below τ(γ̇ = 0),
    the yield stress of the unsheared state, there is none (:class:`NoSolution`).
    """
    def tau_of(gd):
        return _source_terms(mat, phi, T, gd).tau

    t0 = tau_of(np.zeros_like(phi))
    if np.any(tau < t0):
        k = int(np.argmax(t0 - tau))
        raise NoSolution(f"tau = {float(tau[k])!r} at phi = {float(phi[k])!r} is below the "
                         f"yield stress {float(t0[k])!r} of the unsheared state (shearRatio): "
                         f"no shearing state")
    gss = np.sqrt(T / model.source_terms(phi, T, 0.0, mat.e, mat.mu, mat.d, mat.rho_s,
                                         mat.params, shearCorrection="none").M) / mat.d
    hi = np.maximum(gss, 1e-300)
    for _ in range(200):
        low = tau_of(hi) < tau
        if not np.any(low):
            break
        hi = np.where(low, 2.0 * hi, hi)
    else:
        raise NoSolution("shearRatio: no shear rate reaches the shear stress (bracket)")
    lo = np.zeros_like(hi)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        up = tau_of(mid) > tau
        hi = np.where(up, mid, hi)
        lo = np.where(up, lo, mid)
        if np.all(hi - lo <= 1e-15 * hi):
            break
    return 0.5 * (lo + hi)


def phi_gamma_dot_from_p_tau(mat: Material, p: ArrayLike, T: ArrayLike, tau: ArrayLike,
                             *, tol: float = 1e-13, max_iter: int = 200,
                             start: tuple[Array, Array] | None = None
                             ) -> tuple[Array, Array]:
    """(φ, γ̇) with p(φ, Θ, γ̇) = p and τ(φ, Θ, γ̇) = τ.

    Table I: φ from p alone (:func:`phi_from_p`), then γ̇ (:func:`gamma_dot_from_tau`).
    ``shearCorrection shearRatio``: p depends on γ̇ (g0 through r), so the pair is
    solved together: Newton on (ln p, ln τ) per node from Table I's φ and the
    steady-shear γ̇ of that φ, and for any node Newton does not settle the two monotone
    inversions alternate (φ from p at fixed γ̇, γ̇ from τ at fixed φ) until φ changes by
    < ``tol`` and γ̇ by < ``tol`` relative. ``start``: a (φ, γ̇) first guess of the
    same shape (e.g. the previous call's answer at nearby states); the answer does not
    depend on it beyond ``tol``.
    """
    p, T, tau = (np.atleast_1d(x) for x in np.broadcast_arrays(
        np.asarray(p, dtype=float), np.asarray(T, dtype=float), np.asarray(tau, dtype=float)))
    if not mat.sheared:
        phi = phi_from_p(mat, p, T)
        return phi, gamma_dot_from_tau(mat, phi, T, tau)
    if start is not None and np.shape(start[0]) == p.shape:
        phi, gd = np.array(start[0], dtype=float), np.array(start[1], dtype=float)
    else:
        # Table I's φ from p and the steady-shear γ̇ = √(Θ/M)/d (r = 1) of that φ
        phi = phi_from_p(mat.table_I, p, T, iterations=30)     # to ~1e-9: a start only
        gd = np.sqrt(T / model.source_terms(phi, T, 0.0, mat.e, mat.mu, mat.d, mat.rho_s,
                                            mat.params, shearCorrection="none").M) / mat.d
    phi, gd, ok = _newton_p_tau(mat, p, T, tau, phi, gd, tol)
    if np.all(ok):
        return phi, gd
    # the nodes Newton did not settle: alternate the two monotone inversions
    sub = ~ok
    ph_s, gd_s = _alternate(mat, p[sub], T[sub], tau[sub], phi[sub], gd[sub], tol, max_iter)
    phi, gd = phi.copy(), gd.copy()
    phi[sub], gd[sub] = ph_s, gd_s
    return phi, gd


def _newton_p_tau(mat: Material, p: Array, T: Array, tau: Array, phi: Array, gd: Array,
                  tol: float, iters: int = 30) -> tuple[Array, Array, Array]:
    """Newton in (φ, ln γ̇) on (ln p, ln τ) per node, finite-difference Jacobian;
    returns (φ, γ̇, converged) — converged means |Δφ| < tol and |Δ ln γ̇| < tol and
    the residuals below 1e3 tol (the kink of χ at r = 1 can stall it: then the caller
    falls back to bisection)."""
    lp, lt = np.log(p), np.log(tau)
    x, y = phi.copy(), np.log(np.maximum(gd, 1e-300))
    ok = np.zeros(p.shape, dtype=bool)
    top = 1.0 - 1e-9

    def F(x, y):
        st = _source_terms(mat, x, T, np.exp(y))
        return np.log(st.p) - lp, np.log(st.tau) - lt

    for _ in range(iters):
        f1, f2 = F(x, y)
        hx = 1e-7 * np.maximum(x, 1e-3)
        a1, a2 = F(x + hx, y)
        b1, b2 = F(x, y + 1e-7)
        j11, j21 = (a1 - f1) / hx, (a2 - f2) / hx
        j12, j22 = (b1 - f1) / 1e-7, (b2 - f2) / 1e-7
        det = j11 * j22 - j12 * j21
        with np.errstate(divide="ignore", invalid="ignore"):
            dx = -(j22 * f1 - j12 * f2) / det
            dy = -(-j21 * f1 + j11 * f2) / det
        bad = ~np.isfinite(dx) | ~np.isfinite(dy)
        dx, dy = np.where(bad, 0.0, dx), np.where(bad, 0.0, dy)
        dx = np.clip(dx, -0.5 * x, 0.5 * (top - x))      # stay inside (0, 1)
        dy = np.clip(dy, -2.0, 2.0)
        x, y = x + dx, y + dy
        ok = (~bad) & (np.abs(dx) < tol) & (np.abs(dy) < tol) & \
            (np.abs(f1) < 1e3 * tol) & (np.abs(f2) < 1e3 * tol)
        if np.all(ok):
            break
    return x, np.exp(y), ok


def _alternate(mat: Material, p: Array, T: Array, tau: Array, phi: Array, gd: Array,
               tol: float, max_iter: int) -> tuple[Array, Array]:
    """φ from p at fixed γ̇, then γ̇ from τ at fixed φ, repeated (both bisections)."""
    for _ in range(max_iter):
        phi_new = phi_from_p(mat, p, T, gd)
        gd_new = _gamma_dot_sheared(mat, phi_new, T, tau)
        done = (np.max(np.abs(phi_new - phi)) < tol and
                np.max(np.abs(gd_new - gd) / np.maximum(np.abs(gd_new), 1e-300)) < tol)
        phi, gd = phi_new, gd_new
        if done:
            return phi, gd
    raise NoSolution(f"shearRatio: the (phi, gamma_dot) inversion did not converge in "
                     f"{max_iter} iterations")
