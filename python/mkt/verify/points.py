"""Point sets covering the model's whole range.

A point is a local state (φ, T, γ̇, e, μ, d, ρs) plus the g0, g0' handed to the
pressure, viscosity and conductivity sub-models (which take g0 as an input), and a
tag naming the region of the model it probes.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from .. import model
from ..params import Parameters

__all__ = ["PointSet", "model_point_set", "stock_point_set", "steady_shear_set",
           "spin_point_set", "SPIN_PAIRS"]


@dataclass
class PointSet:
    phi: np.ndarray
    T: np.ndarray
    gamma_dot: np.ndarray
    e: np.ndarray
    mu: np.ndarray
    d: np.ndarray
    rho_s: np.ndarray
    g0: np.ndarray
    g0prime: np.ndarray
    tag: np.ndarray
    Theta_r: np.ndarray | None = None     # rotational temperature (shearRatioRoughSpheres)

    def __len__(self) -> int:
        return self.phi.size

    def states(self) -> dict[str, np.ndarray]:
        """The state columns in the names of the C++ application."""
        out = {"alpha": self.phi, "Theta": self.T, "gammaDot": self.gamma_dot, "e": self.e,
               "mu": self.mu, "d": self.d, "rho": self.rho_s, "g0": self.g0,
               "g0prime": self.g0prime}
        if self.Theta_r is not None:
            out["Theta_r"] = self.Theta_r
        return out

    def subset(self, mask: np.ndarray) -> "PointSet":
        return PointSet(**{k: (None if getattr(self, k) is None else getattr(self, k)[mask])
                           for k in self.__dataclass_fields__})


SPIN_PAIRS = ((0.7, 0.3), (0.99, 1.0))
"""(e, μ) of the shearCorrection shearRatioRoughSpheres checks: in the full and the reduced
set, one rotation table each (the table is for one particle pair)."""

SPIN_RATIOS = (0.0, 0.05, 0.9, 3.0, 50.0, 1e4)
"""Θ_r/Θ of the spin states: 0, inside the table (1e-3 … 1e3) and beyond its end."""


def spin_point_set(pts: PointSet, e: float, mu: float) -> PointSet:
    """The states of ``pts`` with (e, μ) and a rotational temperature Θ_r = ρ Θ, ρ cycling
    through :data:`SPIN_RATIOS`; every seventh state Θ_r = 0.02 m²/s² whatever Θ (so
    Θ = 0 with Θ_r > 0 is covered)."""
    sub = pts.subset((pts.e == e) & (pts.mu == mu))
    if len(sub) == 0:
        raise ValueError(f"(e, mu) = ({e}, {mu}) is not in the point set")
    k = np.arange(len(sub))
    ratio = np.array(SPIN_RATIOS)[k % len(SPIN_RATIOS)]
    sub.Theta_r = np.where(k % 7 == 3, 0.02, ratio * sub.T)
    return sub


def _phi_values(phic: float, delta: float, phi_min: float, reduced: bool) -> list[tuple[float, str]]:
    """φ over the whole range for one φc: tags name the region."""
    pr = phic - delta          # the same double as the C++ phiR = phic - deltaPhiReg
    out: list[tuple[float, str]] = [
        (0.0, "phi=0"), (1e-9, "dilute<phiMin"), (phi_min, "phi=phiMin"),
        (1e-5, "dilute"), (1e-3, "dilute"), (0.01, "dilute"), (0.05, "dilute"),
    ]
    mid = np.arange(0.1, 0.551, 0.05 if not reduced else 0.15)
    out += [(float(p), "moderate") for p in mid]
    near = [(phic - 1e-2, "near phic"), (phic - 3e-3, "near phic"),
            (pr - 1e-9, "phiR-"), (pr, "phiR"), (pr + 1e-9, "phiR+"),
            (phic - 5e-4, "regularised"), (phic - 1e-6, "regularised"),
            (phic, "phi=phic"), (phic + 1e-3, "beyond phic"), (0.7, "beyond phic"),
            (0.9, "beyond phic"), (1.0, "phi=1")]
    if reduced:
        near = [near[i] for i in (0, 3, 4, 6, 7, 9, 11)]
    out += near
    return out


SHEAR_RATIOS = (0.0, 0.3, 0.9, 1.0 - 1e-9, 1.0, 1.5)
"""Shear ratios r = γ̇d/√(T/M) of the added states (shearCorrection shearRatio):
r < 1, just below 1, r = 1 (steady simple shear, T = M(γ̇d)², Eq. 29), r > 1; r = 0
is γ̇ = 0 at the steady temperature of γ̇ = 1 1/s."""


def model_point_set(params: Parameters, reduced: bool = False) -> PointSet:
    """States covering the regularised closures of docs/model.md.

    φ: 0, below/at phiMin, dilute, moderate, near φc(μ), both sides of the tangent
    point φc − deltaPhiReg, at and beyond φc up to 1; μ on and between the Table II
    nodes; e from 0.5 to 0.99 and e = 1 with μ = 0; T from 0 to 100 m²/s² (Θ → 0);
    γ̇ from 0 (zero shear, χ = 0) to 100 1/s, including γ̇ below gammaDotMin.
    Added: states of prescribed shear ratio r = γ̇d/√(T/M) (:data:`SHEAR_RATIOS`,
    M of Eq. 30 with Table I's g0; tags "r=..."), for shearCorrection shearRatio,
    whose weight changes at r = 1 (steady simple shear is r = 1).
    """
    nodes = list(params.muTable)
    between = [0.5 * (a + b) for a, b in zip(nodes[:-1], nodes[1:])]
    between += [nodes[0] + 0.123 * (nodes[1] - nodes[0]), nodes[-2] + 0.77 * (nodes[-1] - nodes[-2])]
    if reduced:
        mus = [nodes[0], nodes[2], between[1], between[2], nodes[-1]]
        es = [0.7, 0.99]
        Ts = [0.0, 1e-4, 1.0]
        gds = [0.0, 1e-7, 10.0]
    else:
        mus = nodes + between
        es = [0.5, 0.7, 0.9, 0.99]
        Ts = [0.0, 1e-10, 1e-4, 0.01, 1.0, 100.0]
        gds = [0.0, 1e-7, 1e-3, 1.0, 100.0]
    dr = [(1e-4, 1000.0), (3e-3, 2600.0)]

    rows: list[tuple] = []
    for mu in mus:
        phic = float(params.phic(mu))
        phis = _phi_values(phic, params.deltaPhiReg, params.phiMin, reduced)
        combos = [(e, mu) for e in es] + ([(1.0, mu)] if mu == 0.0 else [])
        for (e, m), (phi, tag), T, gd in itertools.product(combos, phis, Ts, gds):
            k = len(rows)
            d, rho = dr[k % 2]
            rows.append((phi, T, gd, e, m, d, rho, tag if e < 1 else tag + ", e=1"))
        rows += _shear_ratio_rows(params, phis, es, mu, dr, reduced, len(rows))
    phi, T, gd, e, mu, d, rho, tag = (np.array(c) for c in zip(*rows))
    phi, T, gd, e, mu, d, rho = (np.asarray(a, dtype=np.float64) for a in (phi, T, gd, e, mu, d, rho))
    pe = np.maximum(phi, params.phiMin)
    g0 = model.g0(pe, mu, params, regularised=True)
    g0p = model.g0_prime(pe, mu, params, regularised=True)
    return PointSet(phi, T, gd, e, mu, d, rho, g0, g0p, tag.astype(str))


def _shear_ratio_rows(params: Parameters, phis, es, mu: float, dr, reduced: bool,
                      k0: int) -> list[tuple]:
    """States (φ, T, γ̇, e, μ, d, ρs, tag) at the shear ratios of SHEAR_RATIOS: the
    steady temperature T = M (γ̇₁d)² of a reference shear rate γ̇₁ (Eq. 29, M of
    Eq. 30 with Table I's g0) and the shear rate γ̇ = r γ̇₁. φ = 0 is left out
    (the closures see phiMin, already covered)."""
    ratios = (0.0, 0.3, 1.0, 1.5) if reduced else SHEAR_RATIOS
    gd1s = (10.0,) if reduced else (1.0, 100.0)
    keys = []
    for e, (phi, tag) in itertools.product(es, phis):
        if phi <= 0.0:
            continue
        for gd1, r in itertools.product(gd1s, ratios):
            d, rho = dr[(k0 + len(keys)) % 2]
            keys.append((phi, gd1, r, e, d, rho, tag))
    if not keys:
        return []
    phi, gd1, r, e, d, rho = (np.array([k[i] for k in keys], dtype=np.float64)
                              for i in range(6))
    M = model.source_terms(phi, 0.0, 0.0, e, mu, d, rho, params,
                           shearCorrection="shearRatio").M
    T = M * (gd1 * d) ** 2
    return [(k[0], float(Ti), k[2] * k[1], k[3], mu, k[4], k[5], f"{k[6]}, r={k[2]:g}")
            for k, Ti in zip(keys, T)]


def stock_point_set(alpha_max: float, reduced: bool = False) -> PointSet:
    """States for the stock sub-models, inside their range 0 < φ < alphaMax.

    g0 handed to the pressure/viscosity/conductivity models: Carnahan–Starling's
    (any positive value would do; these models take g0 as an input).
    """
    phis = [1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6,
            alpha_max - 1e-2, alpha_max - 1e-3, alpha_max - 1e-5]
    es = [0.5, 0.7, 0.9, 0.99, 1.0]
    Ts = [1e-6, 1e-2, 1.0, 100.0]
    if reduced:
        phis = phis[::2] + [alpha_max - 1e-3]
        es = [0.7, 0.99]
        Ts = [1e-2, 1.0]
    dr = [(1e-4, 1000.0), (3e-3, 2600.0)]
    rows = []
    for e, phi, T in itertools.product(es, phis, Ts):
        d, rho = dr[len(rows) % 2]
        tag = "near alphaMax" if phi > alpha_max - 0.02 else ("dilute" if phi < 0.05 else "moderate")
        rows.append((phi, T, 1.0, e, 0.0, d, rho, tag))
    phi, T, gd, e, mu, d, rho, tag = (np.array(c) for c in zip(*rows))
    phi, T, gd, e, mu, d, rho = (np.asarray(a, dtype=np.float64) for a in (phi, T, gd, e, mu, d, rho))
    g0 = (1.0 - 0.5 * phi) / (1.0 - phi) ** 3
    g0p = (2.5 - phi) / (1.0 - phi) ** 4
    return PointSet(phi, T, gd, e, mu, d, rho, g0, g0p, tag.astype(str))


def steady_shear_set(reduced: bool = False) -> tuple[list[float], list[float], list[float]]:
    """(φ values, e values, μ values) of the dynamic homogeneous-shear check."""
    if reduced:
        return [0.05, 0.3, 0.58], [0.9], [0.0, 0.5]
    phis = [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.58]
    return phis, [0.7, 0.9, 0.99], [0.0, 0.1, 0.3, 0.5, 1.0]
