"""Frictional (rough) spheres without shear: the translational and rotational cooling of a
gas of the calibration's particles, from their contact law (beyond the paper).

The paper's friction enters only through eeff = e − f(μ) (Eqs. 22–23), fitted in steady
simple shear.  In homogeneous cooling DEM cools 13–29 % slower than Garzó–Dufty with eeff
(docs/validation.md §1.6): friction's share of the dissipation depends on the rotational
temperature T_r, which shear and cooling set differently.  This module derives the
cooling of a frictional gas from the contact law alone — no constant fitted to any
cooling or shear data — in the mean-field (molecular-chaos) kinetic theory of rough
spheres (Huthmann & Zippelius, Phys. Rev. E 56, R6275 (1997); Luding, Huthmann,
McNamara & Zippelius, Phys. Rev. E 58, 3416 (1998)), with the tangential restitution of
each binary contact taken from the contact law itself rather than a constant.

Contact law (the calibration's, docs/dem.md §2): linear spring–dashpot normal force
Fn = kn δ + meff γn δ̇ (γn from e), tangential spring Ft = −kt ξ (kt/kn = 2/7, γt = 0)
with the Coulomb cap |Ft| ≤ μ|Fn|, solid spheres (I = m d²/10, q = 4I/(m d²) = 2/5).
Both forces are linear in the velocities, so one binary contact maps the contact
point's pre-collisional velocity (normal component g_n, tangential g_t) to

    g_n' = −e g_n,      g_t' = −β(ψ) g_t,     ψ = |g_t|/g_n,

with β(ψ) a function of ψ only (for given e, μ, kt/kn): :func:`beta_contact` integrates
the contact.  Limits: β = −cos(ω_t t_c) while the contact sticks throughout (ω_t² = (1 +
1/q) kt/meff), β = −1 + (1 + 1/q) μ (1 + e)/ψ while it slides throughout (Walton 1993),
β = −1 without friction.

Mean field: Maxwellian translational velocities of temperature T and angular velocities
of rotational temperature T_r = I⟨|ω|²⟩/(3m), uncorrelated before collision (molecular
chaos), collisions at the Enskog rate (the g0 and the collision frequency are those of
the smooth gas).  Averaging the energy changes of one collision over the collision
kernel gives, relative to a smooth gas of restitution e at the same T,

    dT/dt   = −ζ_GD(e) T · a_T(ρ),      ρ = T_r/T,
    dT_r/dt = −ζ_GD(e) T · a_R(ρ),

i.e. with Haff's law T^(−1/2) growing at s_GD (mkt.validation.cooling, model GD),
d(T^(−1/2))/dt = s_GD a_T(ρ) and dT_r/dt = −2 s_GD a_R(ρ) T^(3/2).  With η(ψ) = (1 +
β(ψ)) q/(2(1 + q)) and the variance s_t² = 2T + 5T_r (per unit mass, d = 1) of each
tangential component of g_t (translational part 2T, spin part 5T_r):

    a_T = 1 + [∫ ψ³ (η a − η²)/A³ dψ] / [2 (1 − e²) T² s_t²],   a = 2T/s_t²
    a_R =     [∫ ψ³ (η (1 − a) − η²/q)/A³ dψ] / [2 (1 − e²) T² s_t²]
    A(ψ) = 1/(4T) + ψ²/(2 s_t²),  integrals over ψ ∈ (0, ∞)

(the normal and tangential velocities integrated out in closed form; derivation in
docs/validation.md §1.8).  For a constant β these are Huthmann & Zippelius's
a_T = 1 + [η(1 − η) − (η²/q) ρ]/((1 − e²)/4), a_R = [(η/q)(1 − η/q) ρ − η²/q]/((1 −
e²)/4) (tests/test_rough_spheres.py checks the quadrature against them, and against a
Monte-Carlo sampling of collisions).

Units: ψ, β, a_T, a_R, ρ dimensionless; T, T_r per unit mass [m²/s²] where they appear.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
from numpy.typing import ArrayLike, NDArray

Array = NDArray[np.float64]

Q = 0.4                      # 4I/(m d²) of a solid sphere
KT_OVER_KN = 2.0 / 7.0       # the calibration's tangential/normal stiffness ratio
CONTACT_STEPS = 4000         # time steps per contact duration in beta_contact
LN_PSI = np.linspace(math.log(1e-5), math.log(1e6), 4401)   # quadrature nodes in ln ψ
PSI_GRID = np.exp(LN_PSI)


def _check(name: str, value: float, ok: bool, valid: str) -> None:
    if not (isinstance(value, (int, float)) and math.isfinite(value) and ok):
        raise ValueError(f"{name} = {value!r} is out of range: valid is {valid}")


def _rho(rho: ArrayLike) -> Array:
    """ρ = T_r/T as a float array, checked finite and ≥ 0 (ValueError otherwise)."""
    r = np.asarray(rho, dtype=float)
    if np.any(~np.isfinite(r)) or np.any(r < 0):
        raise ValueError(f"rho = T_r/T must be finite and >= 0, got {r!r}")
    return r


def _check_contact(e: float, mu: float, kt_over_kn: float) -> None:
    _check("e", e, 0.0 < e <= 1.0, "0 < e <= 1")
    _check("mu", mu, mu >= 0.0, "mu >= 0")
    _check("kt_over_kn", kt_over_kn, kt_over_kn >= 0.0, "kt_over_kn >= 0")


def beta_contact(psi: ArrayLike, e: float, mu: float, kt_over_kn: float = KT_OVER_KN,
                 steps: int = CONTACT_STEPS) -> Array:
    """Tangential restitution β(ψ) of one binary contact of the linear spring–dashpot law
    with a tangential spring and the Coulomb cap (module doc): g_t' = −β g_t.

    ψ = |g_t|/g_n before the contact (≥ 0).  Integrated in scaled units (meff = kn = 1,
    g_n = 1) with a symplectic Euler step of t_c/``steps``; the cap is applied to the spring
    as LIGGGHTS does (the spring is shortened to |kt ξ| = μ|Fn|, Fn including the dashpot).
    The normal direction is held fixed during the contact (overlaps ~1e-3 d).
    """
    _check_contact(e, mu, kt_over_kn)
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    if psi.size == 0 or np.any(~np.isfinite(psi)) or np.any(psi < 0):
        raise ValueError(f"psi = {psi!r} must be a non-empty array of finite values >= 0")
    one_q = 1.0 + 1.0 / Q                                  # 7/2: g_t per tangential impulse
    le = math.log(e)
    gamman = 2.0 * (-le) / math.sqrt(math.pi ** 2 + le ** 2)
    t_c = math.pi / math.sqrt(1.0 - 0.25 * gamman ** 2)
    dt = t_c / steps
    kt = kt_over_kn
    delta = np.zeros_like(psi)
    u = np.ones_like(psi)          # dδ/dt (the approach speed at first contact: 1)
    gt = psi.copy()                # tangential contact velocity (along its own direction)
    xi = np.zeros_like(psi)        # tangential spring
    for _ in range(2 * steps):
        fn = delta + gamman * u    # repulsive normal force (kn = meff = 1)
        xi = xi + gt * dt
        ft = -kt * xi
        cap = mu * abs(fn)
        over = np.abs(ft) > cap
        ft = np.where(over, np.sign(ft) * cap, ft)
        xi = np.where(over, -ft / kt if kt > 0 else 0.0, xi)
        gt = gt + one_q * ft * dt
        u = u - fn * dt
        delta = delta + u * dt
        if delta[0] <= 0.0:        # all contacts end together (the normal motion is common)
            break
    pos = psi > 0
    beta = np.empty_like(psi)
    beta[pos] = -gt[pos] / psi[pos]
    if not np.all(pos):            # ψ = 0 (no tangential motion: β undefined): ψ = 1e-9's
        beta[~pos] = beta_contact(np.array([1e-9]), e, mu, kt_over_kn, steps)[0]
    return beta


def beta_walton(psi: ArrayLike, e: float, mu: float, beta0: float = 1.0) -> Array:
    """Walton's three-parameter contact: β = min(β0, −1 + (1 + 1/q) μ (1 + e)/ψ)."""
    psi = np.asarray(psi, dtype=float)
    with np.errstate(divide="ignore"):
        slide = -1.0 + (1.0 + 1.0 / Q) * mu * (1.0 + e) / psi
    return np.minimum(beta0, np.where(psi > 0, slide, np.inf))


@dataclass(frozen=True)
class FrictionalGas:
    """β(ψ) on the quadrature nodes for one particle pair (e, μ, kt/kn)."""
    e: float
    mu: float
    beta: Array                    # on PSI_GRID

    @classmethod
    def contact(cls, e: float, mu: float, kt_over_kn: float = KT_OVER_KN) -> "FrictionalGas":
        """The spring–dashpot–Coulomb contact of the module doc (:func:`beta_contact`)."""
        return cls(e, mu, beta_contact(PSI_GRID, e, mu, kt_over_kn))

    @classmethod
    def constant_beta(cls, e: float, beta: float) -> "FrictionalGas":
        """Rough spheres of constant tangential restitution β (Huthmann & Zippelius)."""
        _check("beta", beta, -1.0 <= beta <= 1.0, "-1 <= beta <= 1")
        return cls(e, float("nan"), np.full_like(PSI_GRID, beta))

    def factors(self, rho: ArrayLike) -> tuple[Array, Array]:
        """(a_T, a_R) at ρ = T_r/T (module doc; dimensionless)."""
        rho = np.atleast_1d(_rho(rho))
        T = 1.0
        st2 = 2.0 * T + 5.0 * rho * T                        # (n,)
        a = 2.0 * T / st2
        eta = (1.0 + self.beta) * Q / (2.0 * (1.0 + Q))      # (m,)
        psi = PSI_GRID
        A = 1.0 / (4.0 * T) + psi[None, :] ** 2 / (2.0 * st2[:, None])
        w = psi[None, :] ** 4 / A ** 3           # ψ³ dψ = ψ⁴ d(ln ψ): trapezoid in ln ψ,
        norm = 2.0 * (1.0 - self.e ** 2) * T ** 2 * st2   # spectrally accurate for smooth β
        it = np.trapezoid(w * (eta * a[:, None] - eta ** 2), LN_PSI, axis=1)
        ir = np.trapezoid(w * (eta * (1.0 - a[:, None]) - eta ** 2 / Q), LN_PSI, axis=1)
        return 1.0 + it / norm, ir / norm

    def hcs_rho(self, rho_max: float = 1e3) -> float | None:
        """ρ* of the homogeneous cooling state (a_T = a_R/ρ: T and T_r decay alike), or
        None where the mean field has none below rho_max (T_r/T then grows for ever:
        weak Coulomb friction, where spin is lost more slowly than translation)."""
        grid = np.geomspace(1e-3, rho_max, 400)
        aT, aR = self.factors(grid)
        f = aT - aR / grid
        idx = np.nonzero(np.diff(np.sign(f)))[0]
        if idx.size == 0:
            return None
        lo, hi = grid[idx[0]], grid[idx[0] + 1]
        for _ in range(60):                               # bisection on the bracket
            mid = 0.5 * (lo + hi)
            aTm, aRm = self.factors(mid)
            if np.sign(aTm[0] - aRm[0] / mid) == np.sign(f[idx[0]]):
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def history(self, rho0: float, t: ArrayLike, s_gd: float = 1.0) -> tuple[Array, Array]:
        """(T, T_r) at times ``t`` (≥ 0) from T = 1, T_r = rho0 at t = 0:
        d(T^(−1/2))/dt = s_gd a_T(ρ), dT_r/dt = −2 s_gd a_R(ρ) T^(3/2)."""
        t = np.asarray(t, dtype=float)
        _check("rho0", rho0, rho0 >= 0, "rho0 >= 0")
        _check("s_gd", s_gd, s_gd > 0, "s_gd > 0")
        sol = self._solve(rho0, s_gd, float(np.max(t, initial=0.0)))
        y = sol.sol(t) if t.size else np.zeros((2, 0))
        return y[0] ** -2, y[1]

    def cooling(self, rho0: float, growth: tuple[float, float], s_gd: float = 1.0
                ) -> tuple[float, float, float]:
        """Two-temperature cooling from T = 1, T_r = rho0 at t = 0 (:meth:`history`): the
        least-squares slope of T^(−1/2) against t, sampled uniformly in t between the
        growths ``growth`` = (g0, g1) of T^(−1/2) (the DEM fit's window); and ρ at g0
        and g1."""
        g0, g1 = growth
        if not 1.0 <= g0 < g1:
            raise ValueError(f"growth = {growth!r}: valid is 1 <= g0 < g1")
        _check("rho0", rho0, rho0 >= 0, "rho0 >= 0")
        _check("s_gd", s_gd, s_gd > 0, "s_gd > 0")
        sol = self._solve(rho0, s_gd, None, events=(g0, g1))
        t0, t1 = sol.t_events[0][0], sol.t_events[1][0]
        t = np.linspace(t0, t1, 201)
        y = sol.sol(t)
        slope = float(np.polyfit(t, y[0], 1)[0])
        rho = y[1] * y[0] ** 2
        return slope, float(rho[0]), float(rho[-1])

    @cached_property
    def _table(self) -> tuple[Array, Array, Array]:
        """(ρ, a_T, a_R) on the grid the ODE interpolates (computed once per gas)."""
        return (RHO_GRID, *self.factors(RHO_GRID))

    def _solve(self, rho0: float, s_gd: float, t_end: float | None,
               events: tuple[float, float] | None = None):
        from scipy.integrate import solve_ivp
        grid, aT, aR = self._table

        def rhs(_t: float, y: Array) -> list[float]:
            u, tr = y                                     # u = T^(−1/2), T_r
            T = u ** -2
            r = min(max(tr / T, grid[0]), grid[-1])
            return [s_gd * float(np.interp(r, grid, aT)),
                    -2.0 * s_gd * float(np.interp(r, grid, aR)) * T ** 1.5]

        evs = []
        if events is not None:
            for k, g in enumerate(events):
                ev = (lambda g: lambda _t, y: y[0] - g)(g)
                ev.terminal = k == len(events) - 1
                evs.append(ev)
        sol = solve_ivp(rhs, (0.0, 1e9 if t_end is None else max(t_end, 1e-12)),
                        [1.0, rho0], events=evs or None, rtol=1e-10, atol=1e-13,
                        dense_output=True)
        if not sol.success:
            raise RuntimeError(f"two-temperature cooling failed: {sol.message}")
        return sol


@lru_cache(maxsize=64)
def gas(e: float, mu: float, kt_over_kn: float = KT_OVER_KN) -> FrictionalGas:
    """The calibration's particles (contact law of the module doc), cached."""
    return FrictionalGas.contact(e, mu, kt_over_kn)


@dataclass(frozen=True)
class RotationTable:
    """a_T(ρ) and a_R(ρ) of one particle pair, tabulated on the nodes ``rho`` (ρ = T_r/T,
    geometric from 1e-3 to 1e3): the form the closure reads them in
    (``shearCorrection shearRatioRoughSpheres`` of :func:`mkt.model.source_terms`,
    docs/model.md).  Between nodes linear in ρ, outside them the end node's value: the
    interpolation :meth:`FrictionalGas.history` integrates with, so the closure's cooling
    ODE and the two-temperature theory's are the same equations."""
    e: float
    mu: float
    kt_over_kn: float
    rho: Array
    a_T: Array
    a_R: Array

    def factors(self, rho: ArrayLike) -> tuple[Array, Array]:
        """(a_T, a_R) at ρ ≥ 0 by the table's interpolation (any shape)."""
        r = _rho(rho)
        return np.interp(r, self.rho, self.a_T), np.interp(r, self.rho, self.a_R)

    def segment(self, rho: ArrayLike) -> Array:
        """The index j of the table's segment ρ_j ≤ ρ < ρ_(j+1) (any shape), the end
        segment outside the table. Not checked: NaN gives the last segment (the verify
        harness's point sets without Θ_r pass NaN through)."""
        return np.clip(np.searchsorted(self.rho, rho, side="right") - 1, 0, self.rho.size - 2)

    def slope_R(self, rho: ArrayLike) -> Array:
        """d a_R/dρ at ρ ≥ 0 (any shape): the slope of the table's segment
        ρ_j ≤ ρ < ρ_(j+1), the end segment's outside the table (where a_R itself is the
        end value). The coefficient the Θ_r equation is linearised with (any ≥ 0 is
        consistent; ChialvoSundaresanClosures.H ``segmentSlope``, same operation order)."""
        r = _rho(rho)
        x, y, j = self.rho, self.a_R, self.segment(r)
        return (y[j + 1] - y[j]) / (x[j + 1] - x[j])

    @cached_property
    def root_R(self) -> float | None:
        """ρ0 with a_R(ρ0) = 0 on the table's interpolation, a_R rising through 0: Θ_r/Θ
        where collisions neither gain nor lose spin, the value the closure's Θ_r equation
        settles at in a steady flow without gas and without convection of Θ_r (the 1-D
        chute and Couette layers). The root in the first segment with
        a_R_j ≤ 0 < a_R_(j+1); None where there is none — without friction (μ = 0:
        a_R ≡ 0, any ρ; a_T = 1 whatever it is) or where a_R keeps one sign
        (ChialvoSundaresanClosures.H ``balanceRho``, same operation order)."""
        k = np.nonzero((self.a_R[:-1] <= 0.0) & (self.a_R[1:] > 0.0))[0]
        if k.size == 0:
            return None
        j = int(k[0])
        r0, r1, a0, a1 = self.rho[j], self.rho[j + 1], self.a_R[j], self.a_R[j + 1]
        return float(r0 - a0 * (r1 - r0) / (a1 - a0))

    @cached_property
    def steady_rho(self) -> float:
        """Θ_r/Θ that the closure's Θ_r equation without gas and convection settles at
        at fixed Θ (the default Θ_r of :func:`mkt.model.source_terms`):
        :attr:`root_R` where a_R changes sign; 1 without friction (a_R ≡ 0: any
        ratio, equipartition taken); where a_R keeps one sign over the table (weak
        friction), the table's end it drives the ratio to — the first node where
        a_R > 0 (spin decays), the last where a_R < 0 (spin grows) — beyond which the
        table's factors are constant. ValueError where a_R only falls through 0 (no
        stable balance)."""
        if not np.any(self.a_R != 0.0):
            return 1.0
        if np.all(self.a_R >= 0.0):
            return float(self.rho[0])
        if np.all(self.a_R <= 0.0):
            return float(self.rho[-1])
        if self.root_R is None:
            raise ValueError(f"rotationTable e = {self.e}, mu = {self.mu}: a_R falls through "
                             f"0 only, over rho {self.rho[0]:g}..{self.rho[-1]:g}: no stable "
                             f"spin balance")
        return self.root_R


RHO_GRID = np.geomspace(1e-3, 1e3, 240)
"""The ρ = T_r/T nodes of the rotation tables (RoughSpheresTable.H: the same nodes)."""


@lru_cache(maxsize=64)
def rotation_table(e: float, mu: float, kt_over_kn: float = KT_OVER_KN) -> RotationTable:
    """The :class:`RotationTable` of the calibration's contact law at (e, μ, kt/kn), from
    :func:`gas` (nothing fitted; cached)."""
    if mu == 0.0:
        # no tangential impulse: a_T = 1, a_R = 0 at every ρ, the quadrature's values
        # for e < 1, set directly so that e = 1 (norm 1 − e² = 0) is no 0/0
        # (RoughSpheresTable.H does the same)
        return RotationTable(float(e), 0.0, float(kt_over_kn), RHO_GRID,
                             np.ones_like(RHO_GRID), np.zeros_like(RHO_GRID))
    grid, aT, aR = gas(e, mu, kt_over_kn)._table
    return RotationTable(float(e), float(mu), float(kt_over_kn), grid, aT, aR)
