"""Steady 1-D boundary-value problems of plane Couette and inclined-chute flow.

The closures come from :mod:`mkt.model` (the dynamic model of Table I, regularised,
exactly what the C++ RAS model ``ChialvoSundaresan`` evaluates per cell) or, for the
``stock`` variant, from :mod:`mkt.stock` (OpenFOAM's stock ``kineticTheory`` with
Gidaspow viscosity and conductivity, Lun pressure, Carnahan–Starling g0, the
Gidaspow/Lun dissipation): nothing of the paper is re-typed here.

Materials, closure variants and the local inversions live in
:mod:`mkt.validation.materials` (re-exported here).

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
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike
from scipy.integrate import solve_bvp

from .. import model, stock
from .materials import (  # noqa: F401  (re-exported: the BVP's materials and local closures)
    MODELS, RECORD_MODELS, REPO, SPIN_MODELS, VARIANTS, Array, Local, Material, NoSolution,
    Variant, _H, _source_terms, eta_min, gamma_dot_from_tau, local, material, phi_from_p,
    phi_gamma_dot_from_p_tau, shear_correction, shear_ratio)

__all__ = ["Material", "material", "Local", "local", "phi_from_p", "gamma_dot_from_tau",
           "phi_gamma_dot_from_p_tau", "eta_min", "shear_ratio", "Profile", "couette",
           "couette_homogeneous", "chute", "chute_local", "phi_theta", "theta_stop",
           "NoSolution", "VARIANTS"]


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
