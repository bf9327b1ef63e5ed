"""OpenFOAM 1-D inclined chute (twoPhaseEulerFoam) against the BVP :func:`bvp.chute`.

The formulation both solve exactly alike: a layer of depth h on a rough base under a
heavy rough lid (the lid-loaded chute of :func:`mkt.validation.bvp.chute`).

* Base z = 0: a wall, particles no slip (u = 0), Θ fixed at Θ_base (a bumpy base that
  sets the granular temperature: the flow is not locally homogeneous, the conduction
  of Θ matters).
* Lid z = h: an impermeable wall moving along the slope at U_lid, zero Θ flux. In the
  BVP the lid carries the normal load p_top and the shear stress p_top tanθ (it rides
  on the layer); U_lid = u_BVP(h) is the speed at which that lid moves. OpenFOAM has
  no particle shear-stress boundary condition, so the case prescribes the lid's speed
  U_lid and the solids inventory ∫φ dz of the BVP (the closed column keeps its
  particles) and p_top, τ_top come out of the run: the BVP profile satisfies every
  condition of the OpenFOAM problem (u(0) = 0, u(h) = U_lid, Θ(0) = Θ_base, Θ′(h) = 0,
  ∫φ dz), and the OpenFOAM lid stresses are checked against p_top and p_top tanθ.
* Gravity: the normal part g cosθ in ``constant/g`` (both phases), the along-slope part
  g sinθ on the particles only (``phaseAcceleration`` fvOption of platform/lib, as in
  tutorials/inclinedChute: a tilted g does not drive a periodic column). Along the
  slope dτ/dz = −ρs φ g sinθ.
* Across: with ``ThetaPressureGradient on`` the solver applies the full gradient of
  p = ρs H(φ) Θ (Eq. 1), dp/dz = −ρs φ g cosθ, the BVP :func:`bvp.chute` (τ/p = tanθ at
  every depth). With ``off`` it applies pPrime ∇φ only (pPrime = ρs Θ dH/dφ, what stock
  kineticTheory always does), and the BVP of the column is :func:`chute_pprime`
  (ρs Θ H′(φ) dφ/dz = −ρs φ g cosθ; same lid speed and inventory).

Why not a free surface or a slip lid above a dilute atmosphere: at a free surface
Θ → 0 and φ → 0 (the BVP is singular); the isothermal atmosphere above a flowing layer
has the scale height Θ/(g cosθ) (≈ 0.02 d here: no finite-φ atmosphere can be resolved);
and under a frictionless (slip) lid τ → 0 while p stays finite, so τ/p falls below the
modified model's minimum stress ratio (η_min ≈ ηs(μ), Eqs. 40–43): the top of the column
is an unsheared yield region, where the OpenFOAM solution is set by the regularisation
(gammaDotMin, maxNut) rather than by the paper's equations.

The gas does not matter (:func:`gas_terms`, recorded per run): a light perfect gas
(molar mass 0.289 kg/kmol: 0.0116 kg/m³ at 10⁵ Pa, 300 K, Cp = 1e9 J/(kg K) so that its
temperature and density stay constant), μg = 1e-6 Pa s, Schiller–Naumann drag, started
with the particles' velocity profile (the slip stays small). Its buoyancy ρg/ρs =
4.6e-6 of the particles' weight is left in (not corrected in the BVP). An inviscid gas
(μg = 1e-12, as the Couette case) left the column unsteady (a residual normal particle
velocity of ~1 mm/s and φ off by 4.5e-3 on N = 25 and 50, not falling with the mesh).

Result (docs/validation.md, "The 1-D chute in OpenFOAM against the BVP"): at 30° (φ 0.48–0.555)
the differences converge at second order to u 3.8e-5, Θ 4.6e-4, φ 1.4e-5 on N = 200; at 25°
(φ 0.56–0.58, near φc) they converge only with a quarter of that time step (Δt0 = 5e-4 s:
u 3.8e-5, Θ 3.3e-4, φ 1.5e-6 on N = 200, Θ at order 2.0); with Δt0 = 2e-3 s they come near
1e-3 on N = 100–200 but do not converge — the settled
column keeps a spurious cell velocity normal to the slope (face fluxes zero), and the
normal balance pPrime ∇φ against the weight, steep near φc, is what does not converge
(the compression work of that velocity in the Θ equation was tested and is not the
cause; nor is the face value of pPrime: with ``phase_pressure="secant"`` the differences
fall by 1–23 % and Θ still does not converge, ``cases/chute1D/convergence_secant.json``).
``ThetaPressureGradient on`` is worse (a mode of period four cells in φ).

Variants (:data:`VARIANTS`): ``paper`` and ``refit`` (the ChialvoSundaresan RAS model of
platform/lib with Table I or the DEM refit; each its own lid-loaded column and Θ_base) and
``stock`` (twoPhaseEulerFoam's own ``kineticTheory``, no mkt library, alphaMinFriction above
every φ of the column: no friction), which always applies pPrime ∇φ only. Stock kinetic
theory has steady uniform chute flow only at 15.7°–18.7° (e = 0.9), so it has no lid-loaded
column of its own at 30°: the stock run is the paper's column (its lid speed, inventory and
Θ_base, :func:`column_variant`) with the stock closures, and its BVP :func:`chute_pprime`
with those closures (:mod:`mkt.stock`). At 30° on N = 200 (phase mean; order 1.4–2.0
from N = 100): refit u 3.7e-5, Θ 4.2e-4, φ 5.1e-5; stock u 1.8e-4, Θ 1.26e-3 (order 1.95,
just above 1e-3), φ 1.4e-4, and on N = 400 u 6.5e-5, Θ 3.2e-4, φ 6.3e-5.

Units SI: d = 1 mm, ρs = 2500 kg/m³.
"""
from __future__ import annotations

import functools
import math
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from scipy.integrate import solve_bvp

from ..fileio import save_figure
from ..foam import write_foam_dict
from . import bvp, foam1d
from .records import Record

TEMPLATE = Path(__file__).resolve().parent / "cases" / "chute1D"
CONVERGENCE = TEMPLATE / "convergence.json"
REPO = bvp.REPO
RHO_GAS = 1e5 * 0.289 / (8314.47 * 300.0)
"""Gas density (kg/m³) of ``cases/chute1D/constant/thermophysicalProperties.air``."""
MU_GAS = 1e-6
"""Gas viscosity (Pa s) of ``cases/chute1D/constant/thermophysicalProperties.air``."""
CASE = "chute"

CHUTE_SET = {"h": 0.01, "theta": 25.0, "g": 9.81, "p_top": 25.0, "e": 0.9, "mu": 0.5,
             "theta_base_factor": 0.5}
"""The verification state: depth 10 d (d = 1 mm, ρs = 2500 kg/m³) at 25°, lid load
p_top = 25 Pa (the weight of ≈ 2 d of the layer), e = 0.9, μ = 0.5; Θ at the base half
the local (zero-flux, Bagnold) value there: a colder base, Θ boundary layer."""

DELTA_T0 = 2e-3
"""The time step Δt0 [s] of the verification runs (Δt = Δt0 min(1, 50/N)) unless a series
gives its own (:data:`SERIES`)."""
PHASE_PRESSURE = ("linear", "secant")
"""The face value of pPrime in the phase-pressure term (:attr:`ChuteCase.phase_pressure`)."""

SECANT_SCHEME = ('    "interpolate\\(.*pPrime\\.particles.*\\)" phasePressureSecant particles;\n')
"""fvSchemes entry of the ``secant`` phase pressure: twoPhaseEulerFoam (pUf) interpolates
D + pPrime.particles, named by the expression, so the key is a regular expression."""

VARIANTS = ("paper", "refit", "stock")
"""Closures of the OpenFOAM column: the ChialvoSundaresan RAS model with the paper's
constants or the DEM refit, or OpenFOAM's stock ``kineticTheory`` (Gidaspow viscosity and
conductivity, Lun pressure, Carnahan–Starling g0; :mod:`mkt.stock`)."""

_NOTE = "mkt: 1-D chute (python/mkt/validation/chute_foam.py)"


def _write(path: Path, body: str, cls: str = "dictionary") -> None:
    write_foam_dict(path, body, cls, note=_NOTE)


@dataclass(frozen=True)
class ChuteCase:
    """Set-up of one 1-D chute run (SI units; ``theta`` in degrees)."""

    n: int
    h: float = 0.01
    theta: float = 25.0
    g: float = 9.81
    p_top: float = 25.0
    Theta_base: float = 2e-4
    e: float = 0.9
    mu: float = 0.5
    variant: str = "paper"
    end_time: float = 2.0
    delta_t: float = 5e-4
    write_interval: float = 0.25
    n_correctors: int = 1
    theta_pressure_gradient: bool = False
    """``ThetaPressureGradient on``: the full gradient of p = ρs H Θ (BVP :func:`bvp.chute`);
    off: pPrime ∇φ only (BVP :func:`chute_pprime`)."""
    n_outer: int = 2
    """PIMPLE nOuterCorrectors: with 1 the solution alternates between two states from one
    time step to the next (1e-3 of Θ next to the base on N = 25); 2 removes it."""
    face_momentum: bool = True
    """PIMPLE ``faceMomentum yes`` (twoPhaseEulerFoam's face-based momentum, pUf): the
    cell-based form (pU) leaves spurious normal cell velocities of ~0.5 mm/s in the
    steady column (0.2 mm/s with faceMomentum)."""
    phase_pressure: str = "linear"
    """The face value of pPrime in the solver's phase-pressure term: ``linear``
    (interpolate(pPrime), v1912's) or ``secant`` (the library's ``phasePressureSecant``
    interpolation scheme: the secant of p at the face's Θ and γ̇ between the face's two
    cells, so that pPrime_f snGrad(φ) = snGrad(p) at those; needs the library and
    ``face_momentum``)."""

    def check(self) -> None:
        foam1d.check_cells_and_positive(
            self, ("h", "g", "p_top", "Theta_base", "end_time", "delta_t", "write_interval"))
        if not (isinstance(self.n_outer, int) and 1 <= self.n_outer <= 100):
            raise ValueError(f"n_outer = {self.n_outer!r} is outside the valid range [1, 100]")
        if not (isinstance(self.theta, (int, float)) and 0 < self.theta < 90):
            raise ValueError(f"theta = {self.theta!r} degrees is outside the valid range (0, 90)")
        if self.variant not in VARIANTS:
            raise ValueError(f"variant = {self.variant!r} must be one of {VARIANTS}")
        if self.phase_pressure not in PHASE_PRESSURE:
            raise ValueError(f"phase_pressure = {self.phase_pressure!r} must be one of "
                             f"{PHASE_PRESSURE}")
        if self.phase_pressure == "secant" and (self.variant == "stock"
                                                or not self.face_momentum):
            raise ValueError(f"phase_pressure = 'secant' needs the library's model and "
                             f"face_momentum = True (variant = {self.variant!r}, "
                             f"face_momentum = {self.face_momentum!r})")
        if self.variant == "stock" and self.theta_pressure_gradient:
            raise ValueError("theta_pressure_gradient = True with variant = 'stock': stock "
                             "kineticTheory applies pPrime grad(phi) only (valid: False)")


STOCK_GUESS_THETA = 3.0
"""The stock BVP's first guess: an isothermal column at Θ = 3 Θ_base (:func:`isothermal_guess`;
at 30° guesses of 2e-3, 3e-3 and 5e-3 m²/s² give the same solution to 3e-6, tol 1e-8)."""


def column_variant(variant: str) -> str:
    """The variant whose lid-loaded chute :func:`bvp.chute` fixes the column (lid speed,
    solids inventory, Θ_base): the variant itself, or 'paper' for 'stock' (stock kinetic
    theory has steady uniform chute flow only at 15.7°–18.7° for e = 0.9, so no Bagnold
    state, no lid-loaded chute of its own at the verified angles: the stock run is the
    paper's column — same walls, lid speed, inventory and base Θ — with stock closures)."""
    return "paper" if variant == "stock" else variant


def reference(c: ChuteCase, tol: float = 1e-10) -> bvp.Profile:
    """The BVP of ``c``: :func:`bvp.chute` (lid load p_top, lid shear p_top tanθ, Θ_base)
    for ``ThetaPressureGradient on``; for ``off`` :func:`chute_pprime` with the lid speed
    and the solids inventory of that chute. Stock: :func:`chute_pprime` with the stock
    closures (:mod:`mkt.stock`, as :func:`bvp.local` evaluates them; pPrime = ρs Θ H′(φ),
    Lun's H with Carnahan–Starling g0) and the lid speed and inventory of the paper's
    chute (:func:`column_variant`), from :func:`isothermal_guess`."""
    c.check()
    prof = _column(column_variant(c.variant), c.e, c.mu, c.h, c.theta, c.g, c.p_top,
                   c.Theta_base, tol)
    if c.theta_pressure_gradient:
        return prof
    mat = bvp.material(c.variant, c.e, c.mu)
    U_lid, inv = float(prof.u[-1]), inventory(prof)
    guess = prof if c.variant != "stock" else isothermal_guess(
        mat, c.h, c.theta, c.g, U_lid, inv, STOCK_GUESS_THETA * c.Theta_base)
    return chute_pprime(mat, c.h, c.theta, c.g, U_lid=U_lid, inventory_m=inv,
                        Theta_base=c.Theta_base, guess=guess, tol=tol)


@functools.lru_cache(maxsize=16)
def _column(variant: str, e: float, mu: float, h: float, theta: float, g: float, p_top: float,
            Theta_base: float, tol: float) -> bvp.Profile:
    """:func:`bvp.chute` of the column (cached: stock and the paper share it; read-only)."""
    return bvp.chute(bvp.material(variant, e, mu), h, theta, g, p_top=p_top,
                     Theta_base=Theta_base, tol=tol)


def isothermal_guess(mat: bvp.Material, h: float, theta_deg: float, g: float, U_lid: float,
                     inventory_m: float, Theta0: float, n: int = 201) -> bvp.Profile:
    """A first guess for :func:`chute_pprime` that owes nothing to another model: Θ = Θ0
    (m²/s²) uniform, φ(z) of the pPrime balance Θ0 H′(φ) dφ/dz = −φ g cosθ with the
    inventory ``inventory_m`` (m; shooting on φ(0) in (φ̄, 0.95)), u linear from 0 to U_lid."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq
    gc = g * math.cos(math.radians(theta_deg))
    z = np.linspace(0.0, h, n)

    def column(phi0: float) -> np.ndarray:
        r = solve_ivp(lambda _, y: -y * gc / (Theta0 * dH_dphi(mat, y)), (0.0, h), [phi0],
                      t_eval=z, rtol=1e-10, atol=1e-12)
        return r.y[0]

    phi0 = brentq(lambda p0: float(np.trapezoid(column(p0), z)) - inventory_m,
                  inventory_m / h, 0.95)
    phi = column(phi0)
    return bvp._finish("chute", mat, z, U_lid * z / h, np.full_like(z, Theta0), phi,
                       np.full_like(z, U_lid / h), np.zeros_like(z), {"guess": "isothermal"})


def inventory(prof: bvp.Profile) -> float:
    """∫_0^h φ dz (m) of a chute profile: the one prescribed (:func:`chute_pprime`) or, for
    :func:`bvp.chute`, from the base pressure (p(0) − p_top)/(ρs g cosθ) (exact for the
    BVP's momentum balance; the trapezoid rule on the BVP's nodes agrees to ~1e-7)."""
    i = prof.info
    if "inventory" in i:
        return float(i["inventory"])
    c = math.cos(math.radians(i["theta"]))
    return float((prof.p[0] - i["p_top"]) / (i["rho_s"] * i["g"] * c))



def dH_dphi(mat: bvp.Material, phi: np.ndarray) -> np.ndarray:
    """dH/dφ of the regularised H(φ) = p/(ρs Θ) (Eq. 1), by a central difference
    (step 1e-6 φ: relative error ~1e-9); pPrime = ρs Θ dH/dφ is the C++ model's."""
    phi = np.asarray(phi, dtype=float)
    dp = 1e-6 * phi
    return (bvp._H(mat, phi + dp) - bvp._H(mat, phi - dp)) / (2.0 * dp)


def chute_pprime(mat: bvp.Material, h: float, theta_deg: float, g: float, *,
                 U_lid: float, inventory_m: float, Theta_base: float,
                 guess: bvp.Profile, tol: float = 1e-10, max_nodes: int = 20000) -> bvp.Profile:
    """The chute of the column as twoPhaseEulerFoam solves it with ``ThetaPressureGradient
    off`` (and as stock kineticTheory always does): the normal balance carries the weight
    with pPrime ∇φ alone,

        ρs Θ H′(φ) dφ/dz = −ρs φ g cosθ   (pPrime = ρs Θ dH/dφ; no ρs H dΘ/dz),

    along the slope dτ/dz = −ρs φ g sinθ, τ(z) = τ_lid + ρs g sinθ ∫_z^h φ, τ(φ, Θ, γ̇) of
    Eqs. (44)–(46) inverted for γ̇ (:func:`bvp.gamma_dot_from_tau`), and the Θ balance
    0 = d/dz(κ dΘ/dz) + Jvis − Γ (Eqs. 47, 50).  Conditions (the OpenFOAM column's):
    u(0) = 0, Θ(0) = Θ_base, Θ′(h) = 0, u(h) = U_lid (the lid's speed), ∫_0^h φ dz =
    ``inventory_m`` (m); the lid's shear stress τ_lid is an unknown of the problem.
    ``guess``: a chute profile to start from (e.g. :func:`bvp.chute`'s).
    """
    th = math.radians(theta_deg)
    cth, sth = math.cos(th), math.sin(th)
    U0 = max(abs(U_lid), 1e-12)
    T0 = float(np.max(guess.Theta))
    q0 = float(np.max(guess.kappa)) * T0 / h
    M0 = inventory_m
    tau0 = float(guess.tau[-1])

    def fields(y, par):
        T = np.maximum(y[1], 1e-12) * T0
        phi = y[4]
        tau = par[0] * tau0 + mat.rho_s * g * sth * y[3] * M0
        gd = bvp.gamma_dot_from_tau(mat, phi, T, tau)
        return T, phi, gd, bvp.local(mat, phi, T, gd)

    def rhs(s, y, par):
        T, phi, gd, lc = fields(y, par)
        return np.vstack([gd * h / U0, (y[2] * q0) / lc.kappa * h / T0,
                          (lc.Gamma - lc.Jvis) * h / q0, -phi * h / M0,
                          -phi * g * cth * h / (T * dH_dphi(mat, phi))])

    def bc(ya, yb, par):
        return np.array([ya[0], ya[1] - Theta_base / T0, yb[2], yb[0] - U_lid / U0,
                         yb[3], ya[3] - 1.0])

    s = guess.z / h
    m = np.concatenate([[0.0], np.cumsum(0.5 * (guess.phi[1:] + guess.phi[:-1])
                                         * np.diff(guess.z))])
    m = (m[-1] - m) / M0
    y0 = np.vstack([guess.u / U0, guess.Theta / T0, guess.q / q0, m, guess.phi])
    sol = solve_bvp(rhs, bc, s, y0, p=np.array([1.0]), tol=tol, max_nodes=max_nodes)
    if not sol.success:
        raise bvp.NoSolution(f"chute (pPrime balance) BVP did not converge: {sol.message}")
    T, phi, gd, _ = fields(sol.y, sol.p)
    info = {"h": h, "theta": theta_deg, "g": g, "U_lid": U_lid, "inventory": inventory_m,
            "Theta_base": Theta_base, "tau_lid": float(sol.p[0] * tau0),
            "balance": "pPrime", "method": "solve_bvp", "tol": tol,
            "nodes": int(sol.x.size), "max_rms_residual": float(np.max(sol.rms_residuals)),
            "e": mat.e, "mu": mat.mu, "d": mat.d, "rho_s": mat.rho_s}
    return bvp._finish("chute", mat, sol.x * h, sol.y[0] * U0, T, phi, gd, sol.y[2] * q0, info)

def write_case(case: Path, c: ChuteCase, prof: bvp.Profile,
               initial: dict[str, np.ndarray] | None = None) -> None:
    """Write the case folder ``case`` (removed first if it exists) for the BVP ``prof``.

    Lid speed U_lid = u_BVP(h); initial fields the BVP profile at the cell centres (or
    ``initial`` = {"z", "u", "Theta", "phi"}: a coarser mesh's steady state), φ scaled to
    the BVP's inventory; the gas starts with the particles' velocity.
    """
    c.check()
    mat = bvp.material(c.variant, c.e, c.mu)
    th = math.radians(c.theta)
    if case.exists():
        shutil.rmtree(case)
    (case / "constant").mkdir(parents=True)
    for f in (TEMPLATE / "constant").iterdir():
        shutil.copy(f, case / "constant" / f.name)
    gn, gs = c.g * math.cos(th), c.g * math.sin(th)
    _write(case / "constant" / "g", f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 {-gn!r});",
           "uniformDimensionedVectorField")
    _write(case / "constant" / "turbulenceProperties.particles",
           foam1d._turbulence(c, mat.params))
    _write(case / "constant" / "fvOptions", f"""\
slopeGravity
{{
    type            phaseAcceleration;
    active          yes;
    selectionMode   all;
    phaseAccelerationCoeffs
    {{
        fields          (U.particles);
        acceleration    ({gs!r} 0 0);
    }}
}}
""")
    plat = REPO / "platform" / "lib"
    names = ("libmktPhaseAcceleration.so",) if c.variant == "stock" else (
        "libmktKineticTheoryModels.so", "libmktPhaseAcceleration.so")
    libs = " ".join(f'"{plat / x}"' for x in names)
    _write(case / "system" / "controlDict", f"""\
application     twoPhaseEulerFoam;
libs ({libs});
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {c.end_time!r};
deltaT          {c.delta_t!r};
writeControl    runTime;
writeInterval   {c.write_interval!r};
purgeWrite      2;
writeFormat     ascii;
writePrecision  17;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  no;
""")
    foam1d.write_numerics(case, c.n_correctors)
    f = case / "system" / "fvSolution"
    f.write_text(f.read_text().replace(
        "nOuterCorrectors 1;", f"nOuterCorrectors {c.n_outer};"
        + ("\n    faceMomentum     yes;" if c.face_momentum else "")))
    if c.phase_pressure == "secant":
        f = case / "system" / "fvSchemes"
        f.write_text(f.read_text().replace(
            "interpolationSchemes { default linear; }",
            "interpolationSchemes\n{\n    default linear;\n" + SECANT_SCHEME + "}"))
    foam1d.write_block_mesh(case, c.n, c.h)
    zc = (np.arange(c.n) + 0.5) * c.h / c.n
    src = initial if initial is not None else {"z": prof.z, "u": prof.u, "Theta": prof.Theta,
                                               "phi": prof.phi}
    zi = np.asarray(src["z"], dtype=float)
    u0 = np.interp(zc, zi, src["u"])
    ph = np.interp(zc, zi, src["phi"])
    ph *= inventory(prof) / (ph.sum() * c.h / c.n)     # the column's exact solids inventory
    T0 = np.interp(zc, zi, src["Theta"])
    U_lid = float(prof.u[-1])
    zg = "    \"(bottom|top)\" { type zeroGradient; }\n"
    zero = case / "0"
    nu = foam1d._nonuniform
    foam1d._scalar(zero / "alpha.particles", "[0 0 0 0 0 0 0]", nu(ph), zg)
    foam1d._scalar(zero / "alpha.air", "[0 0 0 0 0 0 0]", nu(1.0 - ph), zg)
    foam1d._scalar(zero / "Theta.particles", "[0 2 -2 0 0 0 0]", nu(T0),
                   f"    bottom {{ type fixedValue; value uniform {c.Theta_base!r}; }}\n"
                   "    top { type zeroGradient; }\n")
    vec = "\n".join(f"({float(x)!r} 0 0)" for x in u0)
    walls = {"particles": ("    bottom { type fixedValue; value uniform (0 0 0); }\n"
                           f"    top {{ type fixedValue; value uniform ({U_lid!r} 0 0); }}\n"),
             "air": "    \"(bottom|top)\" { type slip; }\n"}
    for phase in ("particles", "air"):
        foam1d._scalar(zero / f"T.{phase}", "[0 0 0 1 0 0 0]", "uniform 300", zg)
        calc = "    \"(bottom|top)\" { type calculated; value uniform 0; }\n"
        foam1d._scalar(zero / f"nut.{phase}", "[0 2 -1 0 0 0 0]", "uniform 0", calc)
        foam1d._scalar(zero / f"alphat.{phase}", "[1 -1 -1 0 0 0 0]", "uniform 0", calc)
        _write(zero / f"U.{phase}", f"dimensions [0 1 -1 0 0 0 0];\n"
               f"internalField nonuniform List<vector> {c.n}\n(\n{vec}\n);\n"
               + foam1d._patches(walls[phase]), "volVectorField")
    foam1d._scalar(zero / "p", "[1 -1 -2 0 0 0 0]", "uniform 1e5",
                   "    \"(bottom|top)\" { type calculated; value uniform 1e5; }\n")
    foam1d._scalar(zero / "p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 1e5",
                   "    \"(bottom|top)\" { type fixedFluxPressure; value uniform 1e5; }\n")


def gas_terms(state: dict[str, np.ndarray], prof: bvp.Profile, c: ChuteCase,
              d: float = 1e-3) -> dict[str, float]:
    """Size of the gas's terms relative to the particle terms of the chute.

    Schiller–Naumann drag (as :func:`foam1d.gas_terms`) with the run's slip: the drag
    force K|u − u_gas| over the driving weight ρs φ g sinθ, the drag damping 3KΘ of the
    Θ equation over Γ, the gas shear stress μg |du_gas/dz| over the smallest particle
    shear stress (at the lid, p_top tanθ) and the buoyancy ρg/ρs (the gas's hydrostatic
    pressure gradient acting on the particles, relative to their weight).
    """
    rho_s = bvp.material(c.variant, c.e, c.mu).rho_s
    K, slip = foam1d.drag_coefficient(state, d, RHO_GAS, MU_GAS)
    n = slip.size
    zc = (np.arange(n) + 0.5) * c.h / n
    Gamma = np.interp(zc, prof.z, prof.Gamma)
    drive = rho_s * state["phi"] * c.g * math.sin(math.radians(c.theta))
    dug = np.abs(np.diff(state["u_air"])) / (c.h / n)
    # the smallest particle shear stress; where τ changes sign across the depth (stock: the
    # lid holds the layer back) the largest |τ| instead
    tau_min = float(np.min(prof.tau)) if np.all(prof.tau > 0) else float(np.max(np.abs(prof.tau)))
    return {"drag_force_over_weight": float(np.max(K * slip / drive)),
            "drag_damping_over_dissipation": float(np.max(3 * K * state["Theta"] / Gamma)),
            "gas_stress_over_tau": float(MU_GAS * np.max(dug, initial=0.0) / tau_min),
            "buoyancy_over_weight": RHO_GAS / rho_s,
            "max_slip_m_per_s": float(np.max(slip)), "K_max": float(np.max(K))}



def compare_phase_mean(case: Path, prof: bvp.Profile, h: float) -> dict[str, float]:
    """:func:`foam1d.compare` of the mean of the last two written states against ``prof``."""
    ts = foam1d.times(case)
    a, b = foam1d.read_state(case, ts[-2]), foam1d.read_state(case, ts[-1])
    mean = {k: 0.5 * (a[k] + b[k]) for k in ("u", "Theta", "phi")}
    return foam1d.compare(mean, prof, h)

def verify_foam(ns=(25, 50, 100, 200), variant: str = "paper",
                theta_pressure_gradient: bool = False,
                end_time: float | dict[int, float] = 4.0, delta_t: float = DELTA_T0,
                workdir: Path | None = None, progress: bool = True,
                n_outer: int = 2, tol: float = 1e-10,
                theta: float | None = None, nice: int = 10,
                phase_pressure: str = "linear") -> dict[str, Any]:
    """Run the 1-D OpenFOAM chute of :data:`CHUTE_SET` on meshes ``ns``; errors against
    the BVP (max over cells |f_OpenFOAM − f_BVP| / max |f_BVP|, f = u, Θ, φ).

    nCorrectors = max(1, N // 12) (twoPhaseEulerFoam has no momentum predictor, see
    :func:`mkt.validation.couette.verify_foam`); Δt = ``delta_t`` min(1, 50/N) (with
    2e-3 s on N = 100 the column drifted away, φ difference 3.6e-3 and rising; 1e-3 s
    settles); ``end_time`` (s) the same for every mesh or per N. The first mesh starts
    from the BVP profile, each further mesh from the previous one's end state (grid
    sequencing). Results are written every odd number of steps (≈ 0.25 s): the solution
    alternates between two states from one step to the next (amplitude ~1e-3 in Θ next
    to the base on N = 25), so the last two written states are of opposite phases; the
    steadiness is their difference, ``err_phase_mean`` the difference of their mean.
    ``variant`` 'stock': stock kineticTheory on the paper's column (:func:`column_variant`:
    its lid speed, inventory and Θ_base; BVP :func:`chute_pprime` with the stock closures).
    ``nice``: the niceness the OpenFOAM programs run at.
    """
    s = CHUTE_SET if theta is None else dict(CHUTE_SET, theta=float(theta))
    mat = bvp.material(column_variant(variant), s["e"], s["mu"])
    loc = bvp.chute_local(mat, s["h"], s["theta"], s["g"], s["p_top"])
    Tb = s["theta_base_factor"] * float(loc.Theta[0])
    workdir = Path(workdir or REPO / "runs" / "validation" / f"chute1D_theta{s['theta']:g}")
    rows: list[dict[str, Any]] = []
    prof = None
    initial = None
    for n in ns:
        dt_n = delta_t * min(1.0, 50.0 / int(n))
        wi = dt_n * (2 * round(0.125 / dt_n) + 1)
        t_end = end_time[n] if isinstance(end_time, dict) else end_time
        t_end = wi * math.ceil(t_end / wi - 1e-9)     # end on a write time
        c = ChuteCase(n=int(n), h=s["h"], theta=s["theta"], g=s["g"], p_top=s["p_top"],
                      Theta_base=Tb, e=s["e"], mu=s["mu"], variant=variant,
                      end_time=t_end, delta_t=dt_n, write_interval=wi,
                      n_correctors=max(1, int(n) // 12),
                      theta_pressure_gradient=theta_pressure_gradient, n_outer=n_outer,
                      phase_pressure=phase_pressure)
        if prof is None:
            prof = reference(c, tol=tol)
        case = (workdir / f"{variant}_{'tpg' if theta_pressure_gradient else 'notpg'}"
                          f"_outer{n_outer}{'_secant' if phase_pressure == 'secant' else ''}"
                          f"{'' if delta_t == DELTA_T0 else f'_dt{delta_t:g}'}_n{n}")
        t0 = time.monotonic()
        write_case(case, c, prof, initial)
        wall = foam1d.run_case(case, nice=nice)
        st = foam1d.read_state(case)
        zc = (np.arange(int(n)) + 0.5) * s["h"] / int(n)
        initial = {"z": zc, "u": st["u"], "Theta": st["Theta"], "phi": st["phi"]}
        rows.append({"n": int(n), "n_correctors": c.n_correctors, "delta_t": c.delta_t,
                     "end_time": c.end_time, "n_outer": c.n_outer,
                     "err": foam1d.compare(st, prof, s["h"]),
                     "err_phase_mean": compare_phase_mean(case, prof, s["h"]),
                     "steadiness": foam1d.steadiness(case),
                     "steadiness_by": foam1d.steadiness(case, per_quantity=True),
                     "wall_s": round(wall, 1), "cpu_s": foam1d.execution_time(case),
                     "gas": gas_terms(st, prof, c), "time": st["time"],
                     "profile": {k: [float(x) for x in st[k]] for k in ("u", "Theta", "phi")}})
        if progress:
            print(f"chute1D {variant} n={n}: {rows[-1]['err']} steadiness "
                  f"{rows[-1]['steadiness']:.1e} ({time.monotonic() - t0:.0f} s)", flush=True)
    for q in ("u", "Theta", "phi"):
        orders = foam1d.convergence([r["err"][q] for r in rows], [r["n"] for r in rows])
        for r, o in zip(rows, orders):
            r.setdefault("order", {})[q] = o
    tpg = "on" if theta_pressure_gradient else "off"
    label = (f"{variant}, ThetaPressureGradient {tpg} (BVP "
             f"{'bvp.chute' if theta_pressure_gradient else 'chute_pprime'}), "
             f"nOuterCorrectors {rows[0]['n_outer'] if rows else '?'}")
    if variant == "stock":
        label = (f"stock kineticTheory (BVP chute_pprime, mkt.stock closures; the paper's "
                 f"column), nOuterCorrectors {rows[0]['n_outer'] if rows else '?'}")
    if theta is not None:
        label += f", theta {s['theta']:g} deg"
    if phase_pressure != "linear":
        label += f", phase pressure {phase_pressure}"
    if delta_t != DELTA_T0:
        label += f", dt0 {delta_t:g} s"
    return {"label": label, "column": column_variant(variant),
            "variant": variant, "theta_pressure_gradient": theta_pressure_gradient,
            "phase_pressure": phase_pressure,
            "set": s, "Theta_base": Tb, "U_lid": float(prof.u[-1]),
            "inventory": inventory(prof), "end_time": end_time, "delta_t": delta_t,
            "initial": "the BVP profile on the first mesh, then the previous mesh's end state",
            "bvp": {k: [float(x) for x in getattr(prof, k)] for k in ("z", "u", "Theta", "phi")},
            "rows": rows}


def load_convergence(path: Path = CONVERGENCE) -> dict[str, Any]:
    """The committed convergence table (:func:`foam1d.read_convergence`)."""
    return foam1d.read_convergence(path)


def save_convergence(series: list[dict[str, Any]], path: Path = CONVERGENCE) -> None:
    """Write the series (:func:`foam1d.write_convergence`)."""
    foam1d.write_convergence(series, path)


def _series_key(s: dict[str, Any]) -> tuple:
    return (s["variant"], s["set"]["theta"], s["rows"][0].get("n_outer", 1) if s["rows"] else None,
            s["theta_pressure_gradient"], s.get("phase_pressure", "linear"),
            s.get("delta_t", DELTA_T0))


def merge_series(new: list[dict[str, Any]], path: Path = CONVERGENCE) -> dict[str, Any]:
    """Put ``new`` into the committed table: a series of the same variant, angle,
    nOuterCorrectors and normal balance is replaced in place, others are appended; every
    other series is kept as it is. Each new series gets its ``created`` time."""
    from datetime import datetime, timezone
    conv = load_convergence(path)
    series = list(conv.get("series", []))
    for s in new:
        s = dict(s, created=datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"))
        keys = [_series_key(x) for x in series]
        if _series_key(s) in keys:
            series[keys.index(_series_key(s))] = s
        else:
            series.append(s)
    save_convergence(series, path)
    return load_convergence(path)


def convergence_records(conv: dict[str, Any]) -> list[Record]:
    """The OpenFOAM-vs-BVP errors as records (case 'chute', model 'openfoam-<variant>'
    with <variant> paper, refit or stock (state 'column' 'paper': the column it runs),
    quantities 'u_vs_bvp', 'Theta_vs_bvp', 'phi_vs_bvp'; dem = None, prediction =
    rel_error = the difference of the mean of the last two written states where recorded
    (state 'phase_mean' true), else of the last one)."""
    recs = []
    for s in conv.get("series", []):
        st = s["set"]
        for r in s["rows"]:
            for q in ("u", "Theta", "phi"):
                state = {"N": r["n"], "theta": st["theta"], "h": st["h"] / 1e-3,
                         "p_top": st["p_top"], "e": st["e"], "mu": st["mu"],
                         "Theta_base": s["Theta_base"],
                         "ThetaPressureGradient": "on" if s["theta_pressure_gradient"] else "off",
                         "nOuterCorrectors": r.get("n_outer", 1),
                         "delta_t": r["delta_t"],
                         "phase_mean": "err_phase_mean" in r}
                if s.get("column", s["variant"]) != s["variant"]:
                    state["column"] = s["column"]       # stock: the paper's column
                e = r.get("err_phase_mean", r["err"])[q]
                recs.append(Record(CASE, f"openfoam-{s['variant']}", f"{q}_vs_bvp", state,
                                   None, None, e, e))
    return recs


def plot_convergence(conv: dict[str, Any], path: Path) -> Path:
    """Left: the differences against N of every series (of the mean of the last two
    written states where recorded, log–log, slope −2 for reference; colour per series,
    marker per quantity). Right, one row per variant: the profiles of the coarsest and
    finest mesh of that variant's last series over its BVP's (profiles as the last
    written state)."""
    from matplotlib.lines import Line2D
    from . import flow_data
    plt = flow_data.pyplot()
    series = conv.get("series", [])
    last = {}                           # variant -> its last series (the profile rows)
    for s in series:
        if s["rows"]:
            last[s["variant"]] = s
    rows = [last[v] for v in VARIANTS if v in last] or [None]
    fig = plt.figure(figsize=(14, 3.2 * len(rows) + 0.8))
    gs = fig.add_gridspec(len(rows), 4, wspace=0.35, hspace=0.45)
    ax0 = fig.add_subplot(gs[:, 0])
    marks = {"u": "o", "Theta": "s", "phi": "^"}
    handles = []
    for k, s in enumerate(series):
        if not s["rows"]:
            continue
        col = f"C{k}"
        ns = [r["n"] for r in s["rows"]]
        for q, mk in marks.items():
            ax0.loglog(ns, [r.get("err_phase_mean", r["err"])[q] for r in s["rows"]],
                       mk + "-", color=col, ms=4, lw=1)
        handles.append(Line2D([], [], color=col, label=f"{s['variant']} {s['set']['theta']:g}°, "
                              f"nOuter {s['rows'][0].get('n_outer', 1)}, "
                              f"Δt {s['rows'][0]['delta_t']:g} s on N = {s['rows'][0]['n']}"))
    handles += [Line2D([], [], color="k", marker=mk, ls="none", label=q) for q, mk in marks.items()]
    if series and series[-1]["rows"]:
        s = series[-1]
        ns = [r["n"] for r in s["rows"]]
        n0 = np.array([ns[0], ns[-1]], dtype=float)
        ax0.loglog(n0, s["rows"][0]["err"]["Theta"] * (n0 / n0[0]) ** -2, "k:")
        handles.append(Line2D([], [], color="k", ls=":", label="slope −2"))
    foam1d.mesh_refinement_axis(ax0, sorted({r["n"] for s in series for r in s["rows"]}))
    ax0.set_xlabel("cells across the depth N")
    ax0.set_ylabel("max |OpenFOAM − BVP| / max |BVP| (phase mean)")
    ax0.legend(handles=handles, fontsize=6)
    for i, s in enumerate(rows):
        if s is None:
            break
        ax = [fig.add_subplot(gs[i, j]) for j in (1, 2, 3)]
        b = s["bvp"]
        z = np.array(b["z"]) / 1e-3
        name = "stock kineticTheory" if s["variant"] == "stock" else s["variant"]
        for a, q, xl in zip(ax, ("u", "Theta", "phi"), ("u (m/s)", "Θ (m²/s²)", "φ")):
            a.plot(b[q], z, "-", color="k", lw=1, label=f"BVP chute_pprime ({name})")
            for r in (s["rows"][0], s["rows"][-1]):
                n = r["n"]
                zc = (np.arange(n) + 0.5) * s["set"]["h"] / n / 1e-3
                a.plot(r["profile"][q], zc, "." if n > 60 else "o", ms=2 if n > 60 else 3,
                       label=f"OpenFOAM N = {n} (nOuter {r.get('n_outer', 1)})")
            a.set_xlabel(xl)
        ax[0].set_ylabel("z / d")
        ax[0].legend(fontsize=6)
        ax[1].set_title(f"{name}, θ = {s['set']['theta']:g}°", fontsize=8)
    st = rows[0]["set"] if rows[0] is not None else CHUTE_SET
    fig.suptitle(f"1-D chute under a rough lid (h = {st['h'] / 1e-3:g} d, "
                 f"p_top = {st['p_top']:g} Pa, e = {st['e']:g}, μ = {st['mu']:g}, fixed Θ base; "
                 "stock: the paper's column): OpenFOAM vs the mkt.model BVP", fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


SERIES = (
    {"theta": 25.0, "n_outer": 1, "ns": (25, 50, 100, 200),
     "end_time": {25: 3.0, 50: 3.0, 100: 2.0, 200: 1.5}, "tol": 1e-10},
    {"theta": 25.0, "n_outer": 2, "ns": (25, 50, 100, 200),
     "end_time": {25: 3.0, 50: 3.0, 100: 2.5, 200: 2.5}, "tol": 1e-10},
    {"theta": 30.0, "n_outer": 1, "ns": (25, 50, 100, 200),
     "end_time": {25: 3.0, 50: 3.0, 100: 2.0, 200: 1.5}, "tol": 1e-8},
    {"theta": 25.0, "n_outer": 2, "ns": (25, 50, 100, 200),
     "end_time": {25: 3.0, 50: 3.0, 100: 2.5, 200: 2.5}, "tol": 1e-10, "delta_t": 5e-4},
)
"""The committed series of the paper's constants: angle, nOuterCorrectors, meshes, simulated
time per mesh (s), the BVP tolerance (bvp.chute at 30° exceeds 20 000 nodes with 1e-10) and
the time step Δt0 (Δt = Δt0 min(1, 50/N); :data:`DELTA_T0` where not given). The last one is the 25°
series with a quarter of that step: the settled 25° states depend on Δt, and only there do
they converge to the BVP (docs/validation.md)."""

VARIANT_SERIES = {"paper": SERIES, "refit": (dict(SERIES[2], tol=1e-7),),
                  "stock": (dict(SERIES[2], ns=(25, 50, 100, 200, 400),
                                 end_time={**SERIES[2]["end_time"], 400: 1.5}),)}
"""The series per variant: refit and stock at 30° only (the angle verified with the paper's
constants), with the same meshes and times; BVP tolerance 1e-8, refit 1e-7 (with 1e-8 its
:func:`chute_pprime` exceeds 100 000 nodes; 1e-6 and 1e-7 differ by 1.2e-5 in Θ, 7e-7 in u,
3e-7 in φ); stock also on N = 400 (its Θ difference on N = 200 is 1.26e-3)."""


def run_series(progress: bool = True, variants: tuple[str, ...] = VARIANTS,
               workdir: Path | None = None, nice: int = 10) -> dict[str, Any]:
    """Run :func:`verify_foam` for ``variants`` and their entries of :data:`VARIANT_SERIES`,
    merging each finished series into :data:`CONVERGENCE` (:func:`merge_series`;
    ``mkt validate run chute``; ~80 min on two loaded cores for the three variants, 30 min
    of it the 25° series with Δt0 = 5e-4 s). Every committed series was written every odd
    number of steps (the last two writes are the two alternating states); the first 25°
    nOuterCorrectors 2 one (steady, not alternating) predates the record of their mean's
    difference."""
    for v in variants:
        if v not in VARIANT_SERIES:
            raise ValueError(f"variants: {v!r} must be one of {tuple(VARIANT_SERIES)}")
    for v in variants:
        for cfg in VARIANT_SERIES[v]:
            wd = None if workdir is None else Path(workdir) / f"chute1D_theta{cfg['theta']:g}"
            merge_series([verify_foam(ns=cfg["ns"], variant=v, end_time=cfg["end_time"],
                                      progress=progress, n_outer=cfg["n_outer"],
                                      tol=cfg["tol"], theta=cfg["theta"], workdir=wd,
                                      nice=nice, delta_t=cfg.get("delta_t", DELTA_T0))])
    return load_convergence()
