"""Refit the model's constants from steady simple-shear data (DEM or synthetic).

The paper's functional forms are kept; their constants are refitted in the order
in which the paper constitutes them (Sec. IV C), each by weighted least squares
(scipy.optimize.least_squares) with the data's standard errors as weights:

1. **g0, Eq. (31):** g0 is measured directly, g0 = (p*/(φT*) − 1)/(2(1+e)φ)
   (Eqs. 1, 4: p/(ρs φ T) = 1 + 2(1+e)φ g0, which the paper's Fig. 6 shows is
   independent of μ); fitted: alpha2 (common) and φc at every μ node that has dense
   data (φ ≥ 0.5).
2. **f(μ), Eq. (23):** the dilute temperature T* = J/K′(eeff) (Eq. 24) for frictional
   points with 0.15 ≤ φ ≤ 0.45 (the paper weights φ ≈ 0.2–0.4); fitted: fA, fB
   (fB fixed when only one μ > 0 is measured).
3. **alpha1, Eq. (30):** T* = max(J/K′, alpha1 (φc − φ)^(−1/2)) for φ ≥ 0.45.
4. **η(I′), Eqs. (32), (38)–(43):** η = ηs(μ)χs + B I′ with the measured
   I′ = 1/(φ√p*) (Eqs. 34, 35); fitted: I0, alpha, ηs at every μ node in the data,
   and the ψ constants psiA and psiC (psiB fixed at 2/3 unless data at ≥ 3
   restitution coefficients are present).

Uncertainties are the square roots of the diagonal of (JᵀJ)⁻¹ scaled by the reduced
χ² when it exceeds 1. The dense-temperature slope (the exponent −1/2 of Eq. 27) is
measured separately by a log–log fit where the dense branch dominates.
Points whose status is not "done" never enter a fit, and one fit pools one system size
(data with different particle numbers N are refused). :func:`with_size_systematic` adds a
measured finite-size systematic error in quadrature to the standard errors before a fit.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from . import model
from .params import DEFAULT, Parameters, save

__all__ = ["Data", "load_dem", "fit", "FitResult", "dense_slope", "synthetic",
           "with_size_systematic", "size_systematic_rel", "load_size_systematic"]


@dataclass
class Data:
    """Steady-shear state points: arrays of equal length (scaled quantities)."""

    phi: np.ndarray
    e: np.ndarray
    mu: np.ndarray
    T_star: np.ndarray
    T_star_err: np.ndarray
    p_star: np.ndarray
    p_star_err: np.ndarray
    eta: np.ndarray
    eta_err: np.ndarray
    source: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.phi)

    def subset(self, mask: np.ndarray) -> "Data":
        kw = {k: getattr(self, k)[mask] for k in
              ("phi", "e", "mu", "T_star", "T_star_err", "p_star", "p_star_err", "eta", "eta_err")}
        return Data(**kw, source=[s for s, m in zip(self.source, mask) if m])

    def records(self) -> list[dict[str, float]]:
        """One dict per point (the format of :func:`mkt.plots.rheology`'s ``dem``)."""
        return [dict(phi=float(a), e=float(b), mu=float(c), T_star=float(d), T_star_err=float(f),
                     p_star=float(g), p_star_err=float(h), eta=float(i), eta_err=float(j))
                for a, b, c, d, f, g, h, i, j in zip(self.phi, self.e, self.mu, self.T_star,
                                                     self.T_star_err, self.p_star, self.p_star_err,
                                                     self.eta, self.eta_err)]


def load_dem(paths: str | os.PathLike[str] | Iterable[str | os.PathLike[str]], *,
             include_unsettled: bool = False) -> Data:
    """Read DEM state points (``mkt.dem.point/1`` JSON files) from files or folders.

    Only points with status "done" are kept (failed runs never enter a fit), and,
    unless ``include_unsettled``, only those whose steady state was detected
    (``steady.settled``). Points of different system sizes (``metadata.N``) are refused:
    a fit pools one N (the finite-size data under ``dem_calibration/data/finite_size``
    would otherwise enter ``mkt dem fit dem_calibration/data`` beside the production
    N = 2048 points).
    """
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    files: list[Path] = []
    for p in map(Path, paths):
        if p.is_dir():
            files += sorted(p.rglob("*.json"))
        elif p.is_file():
            files.append(p)
        else:
            raise ValueError(f"DATA = {str(p)!r} is neither a file nor a folder")
    rows = []
    sizes: dict[int, int] = {}
    for f in files:
        try:
            d = json.loads(f.read_text())
        except json.JSONDecodeError as exc:
            raise ValueError(f"{f}: not valid JSON ({exc})") from None
        if not isinstance(d, dict) or d.get("schema") != "mkt.dem.point/1":
            continue
        if d.get("status") != "done":
            continue
        if not include_unsettled and not d.get("steady", {}).get("settled", True):
            continue
        r, s = d["results"], d["state"]
        n = d.get("metadata", {}).get("N")
        if n is not None:
            sizes[int(n)] = sizes.get(int(n), 0) + 1
        rows.append((s["phi"], s["e"], s["mu"], r["T_star"]["mean"], r["T_star"]["sem"],
                     r["p_star"]["mean"], r["p_star"]["sem"], r["eta"]["mean"], r["eta"]["sem"],
                     str(f)))
    if not rows:
        raise ValueError(f"no finished DEM state points found in {[str(p) for p in paths]}")
    if len(sizes) > 1:
        counts = ", ".join(f"{c} points at N = {n}" for n, c in sorted(sizes.items()))
        raise ValueError(f"DATA mixes system sizes ({counts}); a fit pools one particle "
                         f"number N: name the folders of one size (e.g. "
                         f"dem_calibration/data/mu* dem_calibration/data/dense_*)")
    cols = list(zip(*rows))
    arr = [np.asarray(c, dtype=float) for c in cols[:9]]
    return Data(*arr, source=list(cols[9]))


# =============================================================================
# helpers
# =============================================================================

def _g0_data(d: Data) -> tuple[np.ndarray, np.ndarray]:
    """Measured g0 = (p*/(φT*) − 1)/(2(1+e)φ) and its standard error."""
    ratio = d.p_star / (d.phi * d.T_star)
    rel = np.hypot(d.p_star_err / d.p_star, d.T_star_err / d.T_star)
    g = (ratio - 1.0) / (2.0 * (1.0 + d.e) * d.phi)
    err = ratio * rel / (2.0 * (1.0 + d.e) * d.phi)
    return g, err


def _solve(fun, x0, lower, upper) -> tuple[np.ndarray, np.ndarray, float, int]:
    res = least_squares(fun, x0, bounds=(lower, upper), x_scale="jac", method="trf")
    J = res.jac
    dof = max(1, len(res.fun) - len(x0))
    chi2 = float(res.fun @ res.fun) / dof
    try:
        cov = np.linalg.inv(J.T @ J) * max(1.0, chi2)
        err = np.sqrt(np.clip(np.diag(cov), 0, None))
    except np.linalg.LinAlgError:
        err = np.full(len(x0), np.nan)
    return res.x, err, chi2, len(res.fun)


def _set_nodes(params: Parameters, key: str, mus: Sequence[float], values: Sequence[float]) -> Parameters:
    table = list(getattr(params, key))
    nodes = list(params.muTable)
    for m, v in zip(mus, values):
        table[nodes.index(m)] = float(v)
    return params.replace(**{key: tuple(table)})


def _nodes_in(params: Parameters, mus: np.ndarray) -> list[float]:
    present = sorted(set(float(m) for m in mus))
    missing = [m for m in present if m not in params.muTable]
    if missing:
        raise ValueError(f"data at mu = {missing} are not on the table nodes muTable = "
                         f"{list(params.muTable)}; add the nodes to the starting parameters")
    return present


@dataclass
class FitResult:
    params: Parameters
    uncertainty: dict[str, float]
    steps: dict[str, dict[str, Any]]
    dense_slope: dict[str, float]

    def summary(self) -> str:
        lines = []
        for step, info in self.steps.items():
            vals = ", ".join(
                f"{k} = {v:.4g} ± {self.uncertainty[k]:.2g}" if math.isfinite(self.uncertainty.get(k, math.nan))
                else f"{k} = {v:.4g} (not determined by these data: start value kept)"
                for k, v in info["values"].items())
            lines.append(f"{step:10s} ({info['points']} points, reduced chi2 {info['chi2']:.2f}): {vals}")
        ds = self.dense_slope
        if ds:
            lines.append(f"dense T* slope against (phic - phi): {ds['slope']:.3f} ± {ds['err']:.3f} "
                         f"({ds['points']} points; Eq. 27: -1/2)")
        return "\n".join(lines)


# =============================================================================
# the fit
# =============================================================================

def fit(data: Data, start: Parameters = DEFAULT) -> FitResult:
    """Refit the paper's constants from ``data`` (steps in the module docstring)."""
    if len(data) < 5:
        raise ValueError(f"DATA has {len(data)} points; at least 5 are needed")
    for name in ("phi", "e", "mu"):
        v = getattr(data, name)
        if not np.all(np.isfinite(v)):
            raise ValueError(f"DATA: non-finite {name}")
    p = start
    unc: dict[str, float] = {}
    steps: dict[str, dict[str, Any]] = {}
    mus = _nodes_in(p, data.mu)

    # ---- 1. g0: alpha2 and phic(mu) ------------------------------------------------
    g, gerr = _g0_data(data)
    sel = (data.phi >= 0.3) & np.isfinite(g) & (gerr > 0)
    dense_mus = [m for m in mus if np.any(sel & (data.mu == m) & (data.phi >= 0.5))]
    if dense_mus and np.count_nonzero(sel) > len(dense_mus) + 1:
        ds = data.subset(sel)
        gs, ge = g[sel], gerr[sel]
        idx = np.array([dense_mus.index(m) if m in dense_mus else -1 for m in ds.mu])
        pc0 = np.array([float(p.phic(m)) for m in dense_mus])

        def r1(x):
            a2, pcs = x[0], x[1:]
            pc = np.where(idx >= 0, pcs[np.maximum(idx, 0)], p.phic(ds.mu))
            s = np.maximum(pc - ds.phi, 1e-6)
            gm = (1 - ds.phi / 2) / (1 - ds.phi) ** 3 + a2 * ds.phi ** 2 / s ** 1.5
            return (gm - gs) / ge

        lo = [0.0] + [float(np.max(ds.phi[ds.mu == m])) + 1e-4 for m in dense_mus]
        hi = [10.0] + [0.74] * len(dense_mus)
        x0 = np.clip(np.r_[p.alpha2, pc0], np.array(lo) + 1e-6, np.array(hi) - 1e-6)
        x, err, chi2, n = _solve(r1, x0, lo, hi)
        p = p.replace(alpha2=float(x[0]))
        p = _set_nodes(p, "phicTable", dense_mus, x[1:])
        unc["alpha2"] = float(err[0])
        vals = {"alpha2": float(x[0])}
        for m, v, ev in zip(dense_mus, x[1:], err[1:]):
            unc[f"phic(mu={m:g})"] = float(ev)
            vals[f"phic(mu={m:g})"] = float(v)
        steps["g0"] = dict(values=vals, chi2=chi2, points=n)

    # ---- 2. f(mu): fA, fB from the dilute temperature --------------------------------
    sel = (data.mu > 0) & (data.phi >= 0.15) & (data.phi <= 0.45)
    if np.count_nonzero(sel) >= 2:
        ds = data.subset(sel)
        g0d = model.g0(ds.phi, ds.mu, p)
        Jd = model.J(ds.phi, ds.e, g0d)
        n_mu = len(set(ds.mu.tolist()))
        free_b = n_mu >= 2

        def r2(x):
            trial = p.replace(fA=float(x[0]), fB=float(x[1]) if free_b else p.fB)
            Kp = model.K_prime(ds.phi, ds.e, ds.mu, g0d, trial)        # Eqs. (23), (25)
            return (np.log(Jd / Kp) - np.log(ds.T_star)) / (ds.T_star_err / ds.T_star)

        x0 = [p.fA, p.fB] if free_b else [p.fA]
        x, err, chi2, n = _solve(r2, x0, [0.0] * len(x0), [20.0] * len(x0))
        p = p.replace(fA=float(x[0]), **({"fB": float(x[1])} if free_b else {}))
        unc["fA"] = float(err[0])
        vals = {"fA": float(x[0])}
        if free_b:
            unc["fB"] = float(err[1])
            vals["fB"] = float(x[1])
        steps["f(mu)"] = dict(values=vals, chi2=chi2, points=n)

    # ---- 3. alpha1 from the dense temperature -----------------------------------------
    sel = (data.phi >= 0.45) & (data.phi < p.phic(np.clip(data.mu, p.muTable[0], p.muTable[-1])))
    if np.count_nonzero(sel) >= 2:
        ds = data.subset(sel)
        g0d = model.g0(ds.phi, ds.mu, p)
        dil = model.J(ds.phi, ds.e, g0d) / model.K_prime(ds.phi, ds.e, ds.mu, g0d, p)
        s = p.phic(ds.mu) - ds.phi

        def r3(x):
            Tm = np.maximum(dil, x[0] / np.sqrt(s))
            return (np.log(Tm) - np.log(ds.T_star)) / (ds.T_star_err / ds.T_star)

        x, err, chi2, n = _solve(r3, [p.alpha1], [1e-4], [2.0])
        p = p.replace(alpha1=float(x[0]))
        unc["alpha1"] = float(err[0])
        steps["alpha1"] = dict(values={"alpha1": float(x[0])}, chi2=chi2, points=n)

    # ---- 4. eta(I'): I0, alpha, etas(mu), psiA, psiC (psiB) ---------------------------
    sel = data.phi < p.phic(np.clip(data.mu, p.muTable[0], p.muTable[-1]))
    ds = data.subset(sel)
    Ip = 1.0 / (ds.phi * np.sqrt(ds.p_star))
    g0d = model.g0(ds.phi, ds.mu, p)
    idx = np.array([mus.index(m) for m in ds.mu])
    frictional = bool(np.any(ds.mu > 0))
    free_psiB = frictional and len(set(ds.e[ds.mu > 0].tolist())) >= 3
    names = ["I0", "alpha"] + [f"etas(mu={m:g})" for m in mus]
    x0 = [p.I0, p.alpha] + [float(p.etas(m)) for m in mus]
    if frictional:
        names += ["psiA", "psiC"] + (["psiB"] if free_psiB else [])
        x0 += [p.psiA, p.psiC] + ([p.psiB] if free_psiB else [])

    def r4(x):
        trial = p.replace(I0=float(x[0]), alpha=float(x[1]))
        etas = x[2:2 + len(mus)][idx]
        if frictional:
            trial = trial.replace(psiA=float(x[2 + len(mus)]), psiC=float(x[3 + len(mus)]),
                                  psiB=float(x[4 + len(mus)]) if free_psiB else p.psiB)
        beta = model.beta(ds.phi, ds.e, ds.mu, g0d, trial)           # Eqs. (32), (38)
        chi = model.chi(Ip, trial)                                    # Eq. (41)
        eta = model.eta(Ip, chi, model.B(beta, chi, trial), etas)     # Eqs. (40), (42)
        return (eta - ds.eta) / ds.eta_err

    lo = [1e-3, 0.0] + [0.0] * len(mus) + ([0.0, 0.0] + ([0.0] if free_psiB else []) if frictional else [])
    hi = [5.0, 5.0] + [2.0] * len(mus) + ([5.0, 100.0] + ([3.0] if free_psiB else []) if frictional else [])
    x, err, chi2, n = _solve(r4, np.clip(x0, np.array(lo) + 1e-9, np.array(hi) - 1e-9), lo, hi)
    vals = dict(zip(names, map(float, x)))
    p = p.replace(I0=vals["I0"], alpha=vals["alpha"])
    p = _set_nodes(p, "etasTable", mus, [vals[f"etas(mu={m:g})"] for m in mus])
    if frictional:
        p = p.replace(psiA=vals["psiA"], psiC=vals["psiC"],
                      **({"psiB": vals["psiB"]} if free_psiB else {}))
    unc.update(dict(zip(names, map(float, err))))
    steps["eta(I')"] = dict(values=vals, chi2=chi2, points=n)

    return FitResult(params=p, uncertainty=unc, steps=steps, dense_slope=dense_slope(data, p))


def dense_slope(data: Data, params: Parameters = DEFAULT) -> dict[str, float]:
    """Log–log slope of T* against (φc − φ) where the dense branch of M dominates.

    Points with alpha1 (φc − φ)^(−1/2) > 1.2 J/K′ (model with ``params``) are used;
    returns slope, its standard error and the number of points ({} if < 3 points).
    """
    ok = data.phi < params.phic(np.clip(data.mu, params.muTable[0], params.muTable[-1]))
    d = data.subset(ok)
    if len(d) == 0:
        return {}
    g0d = model.g0(d.phi, d.mu, params)
    dil = model.J(d.phi, d.e, g0d) / model.K_prime(d.phi, d.e, d.mu, g0d, params)
    s = params.phic(d.mu) - d.phi
    dense = params.alpha1 / np.sqrt(s) > 1.2 * dil
    if np.count_nonzero(dense) < 3:
        return {}
    x, y = np.log(s[dense]), np.log(d.T_star[dense])
    w = 1.0 / (d.T_star_err[dense] / d.T_star[dense]) ** 2
    A = np.column_stack([np.ones_like(x), x])
    W = np.diag(w)
    cov = np.linalg.inv(A.T @ W @ A)
    coef = cov @ A.T @ W @ y
    resid = y - A @ coef
    dof = max(1, len(x) - 2)
    chi2 = float(resid @ W @ resid) / dof
    err = math.sqrt(cov[1, 1] * max(1.0, chi2))
    return {"slope": float(coef[1]), "err": err, "points": int(np.count_nonzero(dense))}


def synthetic(params: Parameters, phis: Sequence[float], es: Sequence[float], mus: Sequence[float],
              rel_noise: float = 0.01, seed: int = 1) -> Data:
    """Data generated by the model with ``params`` plus Gaussian relative noise."""
    rng = np.random.default_rng(seed)
    P, E, MU = np.meshgrid(np.asarray(phis, float), np.asarray(es, float), np.asarray(mus, float),
                           indexing="ij")
    P, E, MU = P.ravel(), E.ravel(), MU.ravel()
    ok = P < params.phic(MU) - 2e-3
    P, E, MU = P[ok], E[ok], MU[ok]
    s = model.steady_shear(P, E, MU, params)

    def noisy(v):
        return v * (1 + rel_noise * rng.standard_normal(v.shape)), np.abs(v) * rel_noise

    T, Te = noisy(s.T_star)
    p, pe = noisy(s.p_star)
    eta, etae = noisy(s.eta)
    return Data(P, E, MU, T, Te, p, pe, eta, etae, source=["synthetic"] * len(P))


# =============================================================================
# finite-size systematic error
# =============================================================================

_QUANTITY_ERRORS = {"T_star": "T_star_err", "p_star": "p_star_err", "eta": "eta_err"}


def size_systematic_rel(table: Sequence[dict[str, Any]], quantity: str, phi: np.ndarray,
                        mu: np.ndarray) -> np.ndarray:
    """Relative finite-size systematic error of ``quantity`` at (φ, μ), from a table of
    measured size effects (records with keys ``mu``, ``phi``, ``quantity``, ``effect_rel``,
    ``effect_se_rel``: the effect of the fitted data's size, relative to the large-N value,
    and its standard error, e.g. ``dem_calibration/data/finite_size/size_effect.json``).

    At a table point the systematic is √(effect² + se²): the size effect, bounded below
    by its own uncertainty (an effect measured as 0 ± 1 % counts as 1 %). Between table
    points it is interpolated linearly in φ at each tabulated μ, then linearly in μ;
    beyond the end points it is held constant (no extrapolation). Dimensionless."""
    rows = [r for r in table if r["quantity"] == quantity]
    if not rows:
        known = sorted({r["quantity"] for r in table})
        raise ValueError(f"size systematic: no entries for quantity = {quantity!r} "
                         f"(the table has {known})")
    phi, mu = np.broadcast_arrays(np.atleast_1d(np.asarray(phi, dtype=float)),
                                  np.atleast_1d(np.asarray(mu, dtype=float)))
    mus = np.array(sorted({float(r["mu"]) for r in rows}))
    per_mu = []                                   # (n_mu, n_points): interpolated in phi
    for m in mus:
        pts = sorted((float(r["phi"]), math.hypot(r["effect_rel"], r["effect_se_rel"]))
                     for r in rows if float(r["mu"]) == m)
        x, y = (np.array(c) for c in zip(*pts))
        per_mu.append(np.interp(phi, x, y))
    per_mu = np.array(per_mu)
    if mus.size == 1:
        return per_mu[0]
    mc = np.clip(mu, mus[0], mus[-1])
    j = np.clip(np.searchsorted(mus, mc) - 1, 0, mus.size - 2)
    w = (mc - mus[j]) / (mus[j + 1] - mus[j])
    k = np.arange(phi.size)
    return (1.0 - w) * per_mu[j, k] + w * per_mu[j + 1, k]


def with_size_systematic(data: Data, table: Sequence[dict[str, Any]]) -> Data:
    """``data`` with each standard error combined in quadrature with the finite-size
    systematic |q|·:func:`size_systematic_rel` of its quantity (T*, p*, τ/p) at its φ and μ
    (the same at every e: the size study has one e). Values are unchanged."""
    kw = {k: getattr(data, k) for k in
          ("phi", "e", "mu", "T_star", "T_star_err", "p_star", "p_star_err", "eta", "eta_err")}
    for q, qe in _QUANTITY_ERRORS.items():
        rel = size_systematic_rel(table, q, data.phi, data.mu)
        kw[qe] = np.hypot(kw[qe], np.abs(kw[q]) * rel)
    return Data(**kw, source=list(data.source))


def load_size_systematic(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Read a size-effect table (schema ``mkt.dem.size_effect/1``, written by
    ``dem_calibration/finite_size.py --json``)."""
    try:
        d = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ValueError(f"--size-systematic = {str(path)!r}: no such file") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"--size-systematic = {str(path)!r}: not valid JSON ({exc})") from None
    if not isinstance(d, dict) or d.get("schema") != "mkt.dem.size_effect/1":
        raise ValueError(f"--size-systematic = {str(path)!r}: not a size-effect table "
                         f"(schema mkt.dem.size_effect/1)")
    return d["records"]


def write(result: FitResult, path: str | os.PathLike[str], data_source: str) -> None:
    """Write the refitted parameter file (with uncertainties and provenance)."""
    save(result.params, path, source=f"mkt fit of {data_source}",
         uncertainty=result.uncertainty,
         metadata={"steps": result.steps, "dense_slope": result.dense_slope})
