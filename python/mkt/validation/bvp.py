"""Steady 1-D boundary-value problems of plane Couette and inclined-chute flow.

The closures come from :mod:`mkt.model` (the dynamic model of Table I, regularised,
exactly what the C++ RAS model ``ChialvoSundaresan`` evaluates per cell) or, for the
``stock`` variant, from :mod:`mkt.stock` (OpenFOAM's stock ``kineticTheory`` with
Gidaspow viscosity and conductivity, Lun pressure, Carnahan–Starling g0, the
Gidaspow/Lun dissipation): nothing of the paper is re-typed here.

Variants: ``paper`` (Table I, :data:`mkt.params.DEFAULT`), ``refit`` (the DEM refit),
``stock``, and ``shearRatio`` / ``refit-shearRatio`` (the same constants with
``shearCorrection="shearRatio"``, the option beyond the paper of docs/model.md,
"Unsheared states"). With that option g0 — so H and p — and χ depend on the shear
ratio r = γ̇d/√(T/M): the pressure inverts for φ only together with the shear stress
for γ̇ (:func:`phi_gamma_dot_from_p_tau`). Where r ≥ 1 (every layer of the zero-flux
problems is in steady shear, r = 1) it is Table I exactly.

Equations (z across the gap or the depth, steady, fully developed, no gas):

* momentum along the flow: dτ/dz = 0 (Couette), dτ/dz = −ρs φ g sinθ (chute);
* momentum across: dp/dz = 0 (Couette), dp/dz = −ρs φ g cosθ (chute), p = ρs H(φ) Θ
  (Eq. 1) — the *full* particle-pressure gradient, which is what twoPhaseEulerFoam
  solves with ``ThetaPressureGradient on`` (pPrime ∇φ + ρs H ∇Θ).  ``balance="phi"``
  instead keeps only pPrime ∇φ = 0 (φ uniform across a Couette gap), which is what
  the solver does without the ρs H ∇Θ part (stock kineticTheory);
* fluctuation energy: 0 = d/dz(κ dΘ/dz) + Jvis − Γ, Jvis = τinertial γ̇ (Eq. 47),
  Γ of Eq. (50) (stock: Jvis = τ γ̇, Γ = (ρs/d) K Θ^{3/2}, Eq. 3 with K of Eq. 6).

Unknowns u(z), Θ(z), q = κ dΘ/dz and the solids content m; φ(z) follows from the
pressure, γ̇(z) = du/dz from the shear stress (for the modified model on the
increasing branch of η(I′), the branch of every steady homogeneous state; the
stress ratio η(I′) of Table I has a minimum below ηs(μ) at I′ ~ 0.04–1.5).

Boundary conditions (the same as the OpenFOAM 1-D cases of
``python/mkt/validation/cases``):

* Couette: walls at z = 0 and z = h move at −U and +U (no slip for the particles,
  ``fixedValue``); Θ at the walls either fixed (``fixedValue`` Θw) or zero flux
  (``zeroGradient``); the mean solids fraction φ̄ = (1/h)∫φ dz is given (the
  closed gap keeps its particles).
* Chute: base z = 0 no slip (u = 0), Θ fixed or zero flux; at the surface z = h zero
  Θ flux and a normal load p_top > 0 with the shear stress p_top tanθ (a heavy rough
  lid riding on the layer; p_top → 0 is the free surface, where Θ → 0 and the
  problem is singular — :func:`chute_local` gives that limit in closed form when
  both Θ conditions are zero flux).

Units SI: z, h, d m; u, U m/s; Θ m²/s²; p, τ Pa; q W/m²; φ dimensionless.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.integrate import solve_bvp

from .. import model, stock
from .. import params as params_mod
from ..params import DEFAULT, Parameters

Array = NDArray[np.float64]
Variant = Literal["paper", "refit", "stock", "shearRatio", "refit-shearRatio"]
VARIANTS: tuple[str, ...] = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio")

REPO = Path(__file__).resolve().parents[3]
REFIT_PATH = REPO / "dem_calibration" / "fit" / "params.json"

__all__ = ["Material", "material", "Local", "local", "phi_from_p", "gamma_dot_from_tau",
           "phi_gamma_dot_from_p_tau", "eta_min", "shear_ratio", "Profile", "couette",
           "couette_homogeneous", "chute", "chute_local", "phi_theta", "theta_stop",
           "NoSolution", "VARIANTS"]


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
        """True for the ``shearCorrection shearRatio`` variants (closures depend on r)."""
        return self.shearCorrection != "none"

    @property
    def table_I(self) -> "Material":
        """The same particles and constants with ``shearCorrection none`` (Table I)."""
        return replace(self, variant=self.variant.replace("-shearRatio", "").replace(
            "shearRatio", "paper"), shearCorrection="none")

    @property
    def phic(self) -> float:
        """Random close packing φc(μ) (modified model) or 1 (stock, CS g0)."""
        if self.variant == "stock":
            return 1.0
        return float(self.params.phic(self.mu))


def material(variant: str, e: float, mu: float, d: float = 1e-3, rho_s: float = 2500.0, *,
             params_path: str | Path | None = None,
             conductivityCorrection: str = "none") -> Material:
    """A :class:`Material` for ``variant`` in :data:`VARIANTS`.

    'paper' uses :data:`mkt.params.DEFAULT`, 'refit' the DEM refit
    ``dem_calibration/fit/params.json`` (or ``params_path``), 'stock' OpenFOAM's stock
    kineticTheory closures (μ only labels the particles there: the stock model has no
    friction in its kinetic part); 'shearRatio' and 'refit-shearRatio' are 'paper' and
    'refit' with ``shearCorrection="shearRatio"`` (docs/model.md, "Unsheared states").
    """
    if variant not in VARIANTS:
        raise ValueError(f"variant = {variant!r} must be one of {VARIANTS}")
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
    sc = "shearRatio" if variant.endswith("shearRatio") else "none"
    return Material(variant, float(e), float(mu), float(d), float(rho_s), p,
                    conductivityCorrection, sc)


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
    place the modified model's closures are evaluated (``shearCorrection`` included)."""
    return model.source_terms(phi, T, gamma_dot, mat.e, mat.mu, mat.d, mat.rho_s, mat.params,
                              conductivityCorrection=mat.conductivityCorrection,
                              shearCorrection=mat.shearCorrection)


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


# =============================================================================
# profiles
# =============================================================================

@dataclass
class Profile:
    """A steady 1-D profile: z (m) and the fields at z; ``info`` the set-up."""

    case: str
    variant: str
    z: Array
    u: Array
    Theta: Array
    phi: Array
    p: Array
    tau: Array
    gamma_dot: Array
    q: Array
    Jvis: Array
    Gamma: Array
    kappa: Array
    info: dict = field(default_factory=dict)

    def mean(self, a: Array) -> float:
        """Average over z (trapezoid)."""
        return float(np.trapezoid(a, self.z) / (self.z[-1] - self.z[0]))

    @property
    def bulk_phi(self) -> float:
        return self.mean(self.phi)

    @property
    def mean_u(self) -> float:
        """Depth-averaged velocity ū (chute: (1/h)∫u dz)."""
        return self.mean(self.u)

    def core(self, a: Array, frac: float = 0.5) -> float:
        """Average of ``a`` over the middle ``frac`` of the domain."""
        lo = self.z[0] + 0.5 * (1 - frac) * (self.z[-1] - self.z[0])
        hi = self.z[-1] - 0.5 * (1 - frac) * (self.z[-1] - self.z[0])
        zz = np.linspace(lo, hi, 201)
        return float(np.mean(np.interp(zz, self.z, a)))

    def at(self, z: ArrayLike) -> dict[str, Array]:
        """u, Θ, φ interpolated (linearly on the fine BVP mesh) at z."""
        z = np.asarray(z, dtype=float)
        return {k: np.interp(z, self.z, getattr(self, k)) for k in ("u", "Theta", "phi")}

    def to_dict(self) -> dict:
        out = {"case": self.case, "variant": self.variant, "info": self.info}
        for k in ("z", "u", "Theta", "phi", "p", "tau", "gamma_dot", "q"):
            out[k] = [float(x) for x in getattr(self, k)]
        return out


def _finish(case: str, mat: Material, z, u, T, phi, gd, q, info) -> Profile:
    lc = local(mat, phi, T, gd)
    return Profile(case, mat.variant, z, u, T, phi, lc.p, lc.tau, gd, q, lc.Jvis, lc.Gamma,
                   lc.kappa, info)


def _positive(name: str, v: float) -> float:
    if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
        raise ValueError(f"{name} = {v!r} is outside the valid range (0, inf)")
    return float(v)


def couette_homogeneous(mat: Material, h: float, U: float, phi_mean: float,
                        n: int = 201) -> Profile:
    """Closed form of the Couette gap with zero-flux walls: homogeneous simple shear.

    γ̇ = 2U/h, φ = φ̄, Θ = M(γ̇d)² (Eq. 29, :func:`mkt.model.steady_shear`, regularised)
    or, stock, the root of ρs ν γ̇² = Γ: Θ = (ν/√Θ) γ̇² d√π/(12(1−e²)φ²g0).
    ``shearRatio``: the same Θ (r = 1 there, so every closure is Table I's; the
    profile's p, τ, Jvis, Γ are evaluated with the option, and Jvis = Γ to round-off
    is checked in the tests, not assumed).
    """
    h, U = _positive("h", h), _positive("U", U)
    _check_phi_mean(mat, phi_mean)
    gd = 2.0 * U / h
    if mat.variant == "stock":
        g = stock.g0_CarnahanStarling(phi_mean)
        nu1 = stock.nu_Gidaspow(phi_mean, 1.0, g, mat.rho_s, mat.d, mat.e)
        T = float(nu1 * gd * gd * mat.d / model.K(phi_mean, mat.e, g))
    else:
        ss = model.steady_shear(phi_mean, mat.e, mat.mu, mat.params, gd, mat.d, mat.rho_s,
                                regularised=True, shearCorrection="none")
        T = float(ss.T)
    z = np.linspace(0.0, h, n)
    one = np.ones_like(z)
    return _finish("couette", mat, z, -U + gd * z, T * one, phi_mean * one, gd * one,
                   0.0 * one, {"h": h, "U": U, "phi_mean": phi_mean, "Theta_wall": None,
                               "method": "closed form (homogeneous shear)"})


def _check_phi_mean(mat: Material, phi_mean: float) -> None:
    top = mat.phic if mat.variant != "stock" else 0.64
    if not (isinstance(phi_mean, (int, float)) and 0.0 < phi_mean < top):
        raise ValueError(f"phi_mean = {phi_mean!r} is outside the valid range (0, {top})")


def couette(mat: Material, h: float, U: float, phi_mean: float,
            Theta_wall: float | None = None, *, balance: Literal["p", "phi"] = "p",
            acceleration: float = 0.0, n: int = 101, tol: float = 1e-9,
            max_nodes: int = 20000, table_I: Profile | None = None) -> Profile:
    """Plane Couette flow between walls at z = 0 (−U) and z = h (+U).

    ``acceleration`` a (m/s²): a body force ρs φ a along +x on the particles (the
    along-slope gravity g sinθ of a chute), so dτ/dz = −ρs φ a and
    τ(z) = τ(0) − ρs a ∫_0^z φ dz′ (τ must stay positive across the gap).

    ``Theta_wall`` None: zero-flux walls (the solution is homogeneous shear,
    :func:`couette_homogeneous`, which the BVP reproduces); a value (m²/s²): Θ fixed
    at both walls. ``balance``: 'p' (p uniform, the full pressure gradient) or 'phi'
    (φ uniform: the solver's pPrime ∇φ balance without ρs H ∇Θ).
    The closure of the solids inventory: (1/h)∫φ dz = φ̄.
    ``shearCorrection shearRatio`` variants start from the Table I twin's solution of
    the same problem (``table_I``, if already solved with the same arguments — the
    caller's responsibility —, otherwise solved here).
    """
    h, U = _positive("h", h), _positive("U", U)
    _check_phi_mean(mat, phi_mean)
    if balance not in ("p", "phi"):
        raise ValueError(f"balance = {balance!r} must be 'p' or 'phi'")
    if Theta_wall is not None:
        _positive("Theta_wall", Theta_wall)
    if not (isinstance(acceleration, (int, float)) and math.isfinite(acceleration)):
        raise ValueError(f"acceleration = {acceleration!r} must be a finite number (m/s^2)")
    hom = couette_homogeneous(mat, h, U, phi_mean)
    T0, P0, tau0 = float(hom.Theta[0]), float(hom.p[0]), float(hom.tau[0])
    k0 = float(hom.kappa[0])
    q0 = k0 * T0 / h            # flux scale
    s = np.linspace(0.0, 1.0, n)
    last: dict = {}             # shearRatio: the previous inversion per mesh size (a start)

    def fields(s, y, par):
        T = np.maximum(y[1], 1e-12) * T0
        # ∫_0^z φ = φ̄ h m (balance p) or φ̄ z (φ uniform)
        content = phi_mean * h * (y[3] if balance == "p" else s)
        tau = par[-1] * tau0 - mat.rho_s * acceleration * content
        if balance == "p":
            phi, gd = phi_gamma_dot_from_p_tau(mat, par[0] * P0, T, tau,
                                               start=last.get(np.shape(T)))
            if mat.sheared:
                last[np.shape(T)] = (phi, gd)
        else:
            phi = np.full_like(T, phi_mean)
            gd = gamma_dot_from_tau(mat, phi, T, tau)
        lc = local(mat, phi, T, gd)
        return T, phi, gd, lc

    def rhs(s, y, par):
        T, phi, gd, lc = fields(s, y, par)
        du = gd * h / U
        dT = (y[2] * q0) / lc.kappa * h / T0
        dq = (lc.Gamma - lc.Jvis) * h / q0
        out = [du, dT, dq]
        if balance == "p":
            out.append(phi / phi_mean)
        return np.vstack(out)

    def bc(ya, yb, par):
        r = [ya[0] + 1.0, yb[0] - 1.0]
        if Theta_wall is None:
            r += [ya[2], yb[2]]
        else:
            r += [ya[1] - Theta_wall / T0, yb[1] - Theta_wall / T0]
        if balance == "p":
            r += [ya[3], yb[3] - 1.0]
        return np.array(r)

    y0 = [2.0 * s - 1.0, np.ones_like(s), np.zeros_like(s)]
    par0 = [1.0]
    if balance == "p":
        y0.append(s.copy())
        par0 = [1.0, 1.0]
    if Theta_wall is not None:
        # a first guess with the wall value blended in near the walls
        w = np.exp(-np.minimum(s, 1 - s) * 10)
        y0[1] = (1 - w) + w * Theta_wall / T0
    if acceleration != 0.0:
        par0[-1] = 1.0 + 0.5 * mat.rho_s * acceleration * phi_mean * h / tau0
    y0 = np.vstack(y0)
    if mat.sheared:
        # continuation from Table I's solution (same scales: the homogeneous state is
        # the same, r = 1 there)
        ref = table_I or couette(mat.table_I, h, U, phi_mean, Theta_wall, balance=balance,
                                 acceleration=acceleration, n=n, tol=tol,
                                 max_nodes=max_nodes)
        s = ref.z / h
        y0 = [ref.u / U, ref.Theta / T0, ref.q / q0]
        par0 = [ref.tau[0] / tau0]
        if balance == "p":
            y0.append(np.concatenate([[0.0], np.cumsum(0.5 * (ref.phi[1:] + ref.phi[:-1])
                                                        * np.diff(ref.z))]) / (phi_mean * h))
            par0 = [ref.p[0] / P0, ref.tau[0] / tau0]
        y0 = np.vstack(y0)
    sol = solve_bvp(rhs, bc, s, y0, p=np.array(par0), tol=tol,
                    max_nodes=max_nodes)
    if not sol.success:
        raise NoSolution(f"couette BVP did not converge: {sol.message}")
    z = sol.x * h
    T, phi, gd, _ = fields(sol.x, sol.y, sol.p)
    info = {"h": h, "U": U, "phi_mean": phi_mean, "Theta_wall": Theta_wall,
            "balance": balance, "acceleration": acceleration, "method": "solve_bvp", "tol": tol, "nodes": int(z.size),
            "max_rms_residual": float(np.max(sol.rms_residuals)),
            "e": mat.e, "mu": mat.mu, "d": mat.d, "rho_s": mat.rho_s,
            "shearCorrection": mat.shearCorrection}
    return _finish("couette", mat, z, sol.y[0] * U, T, phi, gd, sol.y[2] * q0, info)


# =============================================================================
# chute
# =============================================================================

def _eta_ss(mat: Material, phi: Array) -> Array:
    """Steady homogeneous shear stress ratio η(φ): Eq. (42) (regularised) or stock's."""
    if mat.variant == "stock":
        g = stock.g0_CarnahanStarling(phi)
        H = stock.pressure_Lun(phi, g, 1.0, mat.e)
        nu1 = stock.nu_Gidaspow(phi, 1.0, g, 1.0, mat.d, mat.e)   # ν/√Θ
        # ρs ν1 √Θ γ̇² = (ρs/d) K Θ^{3/2}: Θ = ν1 γ̇² d/K, τ/p = ν1 γ̇/(H √Θ) = √(ν1 K/d)/H
        return np.sqrt(nu1 * model.K(phi, mat.e, g) / mat.d) / H
    ss = model.steady_shear(phi, mat.e, mat.mu, mat.params, 1.0, mat.d, mat.rho_s,
                            regularised=True, shearCorrection="none")
    if mat.sheared:
        # Table I's steady state evaluated with the option (r = 1: the same, checked
        # in the tests)
        st = _source_terms(mat, phi, ss.T, 1.0)
        return st.tau / st.p
    return ss.eta


def phi_theta(mat: Material, theta_deg: float) -> float | None:
    """The uniform solids fraction of steady chute flow at angle θ: η_ss(φ) = tanθ.

    The densest root (η_ss(φ) is not monotone for the modified model); None if tanθ
    is outside the range of η_ss on (0, φc): no steady uniform flow. Cached per
    (material, θ) (the material is immutable).
    """
    _angle(theta_deg)
    return _phi_theta(mat, float(theta_deg))


@functools.lru_cache(maxsize=4096)
def _phi_theta(mat: Material, theta_deg: float) -> float | None:
    t = math.tan(math.radians(theta_deg))
    top = mat.phic - 0.5 * mat.params.deltaPhiReg if mat.variant != "stock" else 0.6399
    grid = np.linspace(0.02, top, 2000)
    et = _eta_ss(mat, grid) - t
    idx = np.nonzero(np.sign(et[:-1]) != np.sign(et[1:]))[0]
    if idx.size == 0:
        return None
    k = idx[-1]
    a, b = grid[k], grid[k + 1]
    fa = et[k]
    for _ in range(60):
        m = 0.5 * (a + b)
        fm = float(_eta_ss(mat, np.array([m]))[0] - t)
        if np.sign(fm) == np.sign(fa):
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


@functools.lru_cache(maxsize=256)
def theta_stop(mat: Material) -> float:
    """Angle (degrees) below which the local model has no steady uniform chute flow.

    atan of the lowest steady-shear stress ratio over the dense branch, which for
    the modified model is ηs(μ) at φ → φc (Eq. 42); independent of the depth with
    zero-flux Θ conditions (the flow is locally homogeneous: no h_stop(θ) curve).
    """
    top = mat.phic - 0.5 * mat.params.deltaPhiReg if mat.variant != "stock" else 0.6399
    grid = np.linspace(0.02, top, 4000)
    return math.degrees(math.atan(float(np.min(_eta_ss(mat, grid)))))


def _angle(theta_deg: float) -> float:
    if not (isinstance(theta_deg, (int, float)) and 0.0 < theta_deg < 90.0):
        raise ValueError(f"theta = {theta_deg!r} degrees is outside the valid range (0, 90)")
    return math.radians(theta_deg)


def chute_local(mat: Material, h: float, theta_deg: float, g: float = 9.81,
                p_top: float = 0.0, n: int = 201) -> Profile:
    """Closed form of the chute with zero-flux Θ at base and surface (Bagnold profile).

    φ = φθ uniform (η_ss(φθ) = tanθ), p(z) = p_top + ρs g cosθ φθ (h − z), τ = p tanθ,
    every layer in steady homogeneous shear: γ̇ = √(p/(ρs H M))/d, Θ = M(γ̇d)²; u from
    u(0) = 0 (no slip).  Raises :class:`NoSolution` below :func:`theta_stop`.
    """
    h, g = _positive("h", h), _positive("g", g)
    th = _angle(theta_deg)
    if not (p_top >= 0 and math.isfinite(p_top)):
        raise ValueError(f"p_top = {p_top!r} is outside the valid range [0, inf)")
    ph = phi_theta(mat, theta_deg)
    if ph is None:
        raise NoSolution(f"theta = {theta_deg} deg: no steady uniform flow (theta_stop = "
                         f"{theta_stop(mat):.4g} deg)")
    z = np.linspace(0.0, h, n)
    p = p_top + mat.rho_s * g * math.cos(th) * ph * (h - z)
    # Θ/(γ̇d)² and p/(ρs Θ) at φθ
    if mat.variant == "stock":
        HM = _H(mat, np.array([ph]))[0]
        gg = stock.g0_CarnahanStarling(ph)
        nu1 = stock.nu_Gidaspow(ph, 1.0, gg, 1.0, mat.d, mat.e)
        Tstar = float(nu1 / (model.K(ph, mat.e, gg) * mat.d))   # Θ/(γ̇ d)²
    else:
        Tstar = float(model.steady_shear(ph, mat.e, mat.mu, mat.params, regularised=True,
                                         shearCorrection="none").T_star)
        # H at the steady state (with shearRatio evaluated with the option: r = 1 there)
        HM = float(_H(mat, np.array([ph]), np.array([Tstar * mat.d ** 2]), np.array([1.0]))[0])
    gd = np.sqrt(p / (mat.rho_s * HM * Tstar)) / mat.d
    T = Tstar * (gd * mat.d) ** 2
    # u = ∫0^z γ̇: γ̇ = A √(h + zt − z), zt = p_top/(ρs g cosθ φθ)
    A = math.sqrt(mat.rho_s * g * math.cos(th) * ph / (mat.rho_s * HM * Tstar)) / mat.d
    zt = p_top / (mat.rho_s * g * math.cos(th) * ph)
    u = (2.0 / 3.0) * A * ((h + zt) ** 1.5 - (h + zt - z) ** 1.5)
    return _finish("chute", mat, z, u, T, np.full_like(z, ph), gd, np.zeros_like(z),
                   {"h": h, "theta": theta_deg, "g": g, "p_top": p_top, "Theta_base": None,
                    "method": "closed form (Bagnold, zero-flux Theta)"})


def chute(mat: Material, h: float, theta_deg: float, g: float = 9.81, *,
          p_top: float, Theta_base: float | None = None, n: int = 101,
          tol: float = 1e-9, max_nodes: int = 20000) -> Profile:
    """Chute flow of depth h at angle θ with the BVP (see the module doc for the BCs).

    Base z = 0: u = 0, Θ = Θ_base (None: zero flux). Surface z = h: zero Θ flux,
    normal stress p_top > 0 (Pa) and shear stress p_top tanθ. Solids content
    m(z) = ∫_z^h φ dz′ + p_top/(ρs g cosθ): p = ρs g cosθ m, τ = ρs g sinθ m, so
    τ/p = tanθ at every depth (the momentum balance, exactly).
    """
    h, g = _positive("h", h), _positive("g", g)
    th = _angle(theta_deg)
    p_top = _positive("p_top", p_top)
    if Theta_base is not None:
        _positive("Theta_base", Theta_base)
    guess = chute_local(mat, h, theta_deg, g, p_top, n)
    c, sn = math.cos(th), math.sin(th)
    U0 = float(guess.u[-1])
    T0 = float(np.max(guess.Theta))
    k0 = float(np.max(guess.kappa))
    q0 = k0 * T0 / h
    ph0 = float(guess.phi[0])
    mt = p_top / (mat.rho_s * g * c)
    M0 = mt + ph0 * h
    s = guess.z / h
    last: dict = {}             # shearRatio: the previous inversion per mesh size (a start)

    def fields(y):
        T = np.maximum(y[1], 1e-12) * T0
        m = np.maximum(y[3], 1e-12) * M0
        p = mat.rho_s * g * c * m
        phi, gd = phi_gamma_dot_from_p_tau(mat, p, T, p * sn / c, start=last.get(np.shape(T)))
        if mat.sheared:
            last[np.shape(T)] = (phi, gd)
        return T, phi, gd, local(mat, phi, T, gd)

    def rhs(s, y):
        T, phi, gd, lc = fields(y)
        return np.vstack([gd * h / U0, (y[2] * q0) / lc.kappa * h / T0,
                          (lc.Gamma - lc.Jvis) * h / q0, -phi * h / M0])

    def bc(ya, yb):
        base = ya[2] if Theta_base is None else ya[1] - Theta_base / T0
        return np.array([ya[0], base, yb[2], yb[3] - mt / M0])

    y0 = np.vstack([guess.u / U0, guess.Theta / T0, np.zeros_like(s),
                    (mt + ph0 * (h - guess.z)) / M0])
    if mat.sheared:
        # continuation from Table I's solution (the same scales: chute_local is the same)
        ref = chute(mat.table_I, h, theta_deg, g, p_top=p_top, Theta_base=Theta_base, n=n,
                    tol=tol, max_nodes=max_nodes)
        s = ref.z / h
        m_ref = ref.p / (mat.rho_s * g * c)
        y0 = np.vstack([ref.u / U0, ref.Theta / T0, ref.q / q0, m_ref / M0])
    sol = solve_bvp(rhs, bc, s, y0, tol=tol, max_nodes=max_nodes)
    if not sol.success:
        raise NoSolution(f"chute BVP did not converge: {sol.message}")
    T, phi, gd, _ = fields(sol.y)
    info = {"h": h, "theta": theta_deg, "g": g, "p_top": p_top, "Theta_base": Theta_base,
            "method": "solve_bvp", "tol": tol, "nodes": int(sol.x.size),
            "max_rms_residual": float(np.max(sol.rms_residuals)),
            "e": mat.e, "mu": mat.mu, "d": mat.d, "rho_s": mat.rho_s,
            "shearCorrection": mat.shearCorrection}
    return _finish("chute", mat, sol.x * h, sol.y[0] * U0, T, phi, gd, sol.y[2] * q0, info)


def save_profile(profile: Profile, path: str | Path) -> None:
    """Write a profile as JSON (atomically)."""
    from ..fileio import atomic_write_text
    atomic_write_text(path, json.dumps(profile.to_dict(), indent=1) + "\n")
