"""Homogeneous cooling: DEM (mkt.validation.dem_cooling) against the model's cooling ODE.

Without shear (γ̇ = 0) and gradients the Θ balance of the model reduces to

    (3/2) φ ρs dT/dt = −Γ(φ, T),

and every model here has Γ = (ρs/d) K_m T^(3/2) with a T-independent K_m, so the
solution is Haff's law

    T^(−1/2)(t) = T0^(−1/2) + s t,   s = K_m/(3 φ d),   s* = s d = K_m/(3 φ)

(s in 1/m, s* dimensionless; T per unit mass in m²/s²).  The models:

* ``paper``  Table I with the paper's constants: Γ = (ρs/d) K′ T^(3/2) δΓ (Eq. 50),
             K′ with eeff of Eqs. (22)–(26), δΓ at γ̇ = 0 (χ = 0, B = α: the
             dense-regime correction, whatever φ) — from mkt.model.source_terms;
* ``refit``  the same with the DEM refit (dem_calibration/fit/params.json);
* ``stock``  OpenFOAM v1912's stock kineticTheory as the stock bed
             (tutorials/fluidisedBedKineticTheory) has it: the Lun et al. (1984)
             dissipation 12(1 − e²) φ² ρs g0 Θ^(3/2)/(d√π) = (ρs/d) K T^(3/2) with the
             real e (friction ignored) and the SinclairJackson g0 (alphaMax 0.62);
* ``GD``     Garzó–Dufty, Eq. (3): K of Eq. (6) with the Carnahan–Starling g0 and the real
             e (the engine-sanity reference for frictionless DEM; equal to stock with
             radialModel CarnahanStarling);
* ``shearRatio`` Table I with the paper's constants and ``shearCorrection shearRatio``
             (docs/model.md, "Unsheared states", beyond the paper): at γ̇ = 0 the shear
             ratio r is 0, so Γ = (ρs/d) K′ T^(3/2) with eeff, δΓ = 1 and Torquato's g0
             (φf = 0.49, φc(μ)) — from mkt.model.source_terms;
* ``GD_eeff`` Garzó–Dufty with the effective restitution eeff = e − f(μ) of Eq. (22)
             (paper's fA, fB) and the CS g0: K′/(3φ) with δΓ = 1 — the limit an unsheared,
             dilute gas should approach if eeff captures friction (not a model of the
             paper; a reference for corrections of Table I at γ̇ = 0).
* ``roughSpheres`` the two-temperature mean-field theory of frictional spheres with the
             DEM's contact law (mkt.rough_spheres, beyond the paper, nothing fitted):
             GD's rate times a_T(T_r/T), T_r evolved with a_R, from the DEM's initial
             T_r0/T0 and fitted over each replica's own window — so, unlike the others,
             its s* depends on the run (:func:`rough_prediction`); its T_r/T at the window's
             end is a second record (quantity ``Tr_over_T_end``).
* ``shearRatioRoughSpheres`` the closure of that name (mkt.model.source_terms; beyond the
             paper; docs/model.md "Unsheared states with spin"): at
             γ̇ = 0, w = 0 and Γ = (ρs/d) K(e) a_T(Θ_r/T) T^(3/2) with Torquato's g0,
             Θ_r carried by its own equation — integrated through source_terms from the
             run's T_r0/T0 and fitted over each replica's window like ``roughSpheres``
             (:func:`spin_prediction`); records s_star and Tr_over_T_end.

:func:`solve_ode` integrates the ODE numerically with Γ from the model (a check on the
closed form, tests/test_validation_cooling.py).
"""
from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import Any

import numpy as np

from .. import model, stock
from ..dem.inputs import REPO_ROOT
from ..params import DEFAULT, Parameters
from ..params import load as load_params
from .records import Record

CASE = "cooling"
MODELS = ("paper", "refit", "stock", "GD", "GD_eeff", "shearRatio")   # closures: s*(φ, e, μ)
ROUGH = "roughSpheres"          # the two-temperature theory: s* of a run (its window)
SPIN = model.SHEAR_CORRECTION_SPIN  # the closure with a transported Θ_r: s* of a run
SPIN_RTOL = 1e-8                 # its ODE's rtol: s* within 8e-6 of rtol 1e-11 on the grid, 5x faster
ALL_MODELS = (*MODELS, ROUGH, SPIN)
REFIT_FILE = REPO_ROOT / "dem_calibration" / "fit" / "params.json"
DATA_DIR = REPO_ROOT / "dem_calibration" / "data" / "validation" / "cooling"
FIGURE_DIR = REPO_ROOT / "docs" / "figures" / "validation"
STOCK_ALPHA_MAX = 0.62  # the stock bed's SinclairJackson alphaMax


def params_for(name: str) -> Parameters:
    """Parameter set of model ``name`` ('paper' or 'refit')."""
    if name == "paper":
        return DEFAULT
    if name == "refit":
        return load_params(REFIT_FILE)
    raise ValueError(f"model = {name!r} has no parameter set: valid are 'paper', 'refit'")


def Gamma(name: str, phi: float, T: float, e: float, mu: float, d: float = 1.0,
          rho_s: float = 1.0) -> float:
    """Dissipation rate Γ [W/m³] of model ``name`` at γ̇ = 0 (module doc)."""
    if name in ("paper", "refit"):          # Table I as printed, whatever the default
        st = model.source_terms(phi, T, 0.0, e, mu, d, rho_s, params_for(name),
                                shearCorrection="none")
        return float(st.Gamma)
    if name == "shearRatio":
        st = model.source_terms(phi, T, 0.0, e, mu, d, rho_s, DEFAULT,
                                shearCorrection="shearRatio")
        return float(st.Gamma)
    if name == "GD":
        return float(rho_s / d * model.K(phi, e, model.g_CS(phi)) * T ** 1.5)
    if name == "GD_eeff":
        return float(rho_s / d * model.K_prime(phi, e, mu, model.g_CS(phi)) * T ** 1.5)
    if name == "stock":
        g = stock.g0_SinclairJackson(phi, STOCK_ALPHA_MAX)
        return float(rho_s / d * model.K(phi, e, g) * T ** 1.5)
    raise ValueError(f"model = {name!r} is unknown: valid models are {', '.join(MODELS)}")


def s_star(name: str, phi: float, e: float, mu: float) -> float:
    """Scaled cooling rate s* = s d = Γ d/(3 φ ρs T^(3/2)) of model ``name`` (Haff's law)."""
    return Gamma(name, phi, 1.0, e, mu) / (3.0 * phi)


def haff_T(t: np.ndarray, T0: float, s: float) -> np.ndarray:
    """Closed form T(t) = (T0^(−1/2) + s t)^(−2) [m²/s²], s in 1/m, t in s."""
    return (T0 ** -0.5 + s * np.asarray(t, dtype=float)) ** -2


def solve_ode(name: str, phi: float, e: float, mu: float, T0: float, t_end: float, *,
              d: float = 1.0, rho_s: float = 1.0, rtol: float = 1e-10,
              t_eval: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Integrate (3/2) φ ρs dT/dt = −Γ(T) with scipy's solve_ivp (LSODA... here DOP853).

    Returns (t [s], T [m²/s²]).  Γ is evaluated by the model at every step (no closed form
    used).
    """
    from scipy.integrate import solve_ivp

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        return [-Gamma(name, phi, max(y[0], 0.0), e, mu, d, rho_s) / (1.5 * phi * rho_s)]

    sol = solve_ivp(rhs, (0.0, t_end), [T0], method="DOP853", rtol=rtol, atol=1e-14 * T0,
                    t_eval=t_eval, dense_output=False)
    if not sol.success:
        raise RuntimeError(f"cooling ODE failed: {sol.message}")
    return sol.t, sol.y[0]


def _windows(point: dict[str, Any]) -> tuple[tuple[float, float], ...]:
    """The fit windows (growth_start, growth_end) of a DEM point's fitted replicas."""
    return tuple((float(r["fit"]["growth_start"]), float(r["fit"]["growth_end"]))
                 for r in point["replicas"] if r.get("fit"))


def rough_prediction(point: dict[str, Any]) -> dict[str, float]:
    """The ``roughSpheres`` model for one DEM point: s* (mean over the replicas of the
    least-squares slope over each replica's fit window) and T_r/T at the windows' start
    and end (means), from T_r0/T0 = the run's rot_ratio.  Frictionless points: GD exactly
    (a_T = 1, a_R = 0)."""
    st = point["state"]
    windows = _windows(point)
    return dict(_rough_prediction(float(st["phi"]), float(st["e"]), float(st["mu"]),
                                  float(point["metadata"]["settings"]["rot_ratio"]), windows))


@functools.lru_cache(maxsize=256)
def _rough_prediction(phi: float, e: float, mu: float, rho0: float,
                      windows: tuple[tuple[float, float], ...]) -> tuple[tuple[str, float], ...]:
    """:func:`rough_prediction` of a run's state and fit windows (cached: the records, the
    figures and the docs' table all ask for it)."""
    from ..rough_spheres import gas
    s_gd = s_star("GD", phi, e, mu)
    out = [gas(e, mu).cooling(rho0, w, s_gd) for w in windows]
    return (("s_star", float(np.mean([o[0] for o in out]))),
            ("Tr_over_T_start", float(np.mean([o[1] for o in out]))),
            ("Tr_over_T_end", float(np.mean([o[2] for o in out]))))


def spin_prediction(point: dict[str, Any]) -> dict[str, float]:
    """The ``shearRatioRoughSpheres`` closure for one DEM point, as :func:`rough_prediction`
    (s* and T_r/T at the windows' start and end, means over the replicas), from the
    closure's own source terms (:func:`closure_cooling`)."""
    st = point["state"]
    windows = _windows(point)
    key = (float(st["phi"]), float(st["e"]), float(st["mu"]),
           float(point["metadata"]["settings"]["rot_ratio"]))
    out = closure_cooling(key[0], key[1], key[2], key[3], windows)
    return {"s_star": float(np.mean([o[0] for o in out])),
            "Tr_over_T_start": float(np.mean([o[1] for o in out])),
            "Tr_over_T_end": float(np.mean([o[2] for o in out]))}


def closure_cooling(phi: float, e: float, mu: float, rho0: float,
                    windows: tuple[tuple[float, float], ...], *, rtol: float = SPIN_RTOL
                    ) -> list[tuple[float, float, float]]:
    """Homogeneous cooling of the ``shearRatioRoughSpheres`` closure from T = 1,
    Θ_r = rho0 (m²/s²; d = ρs = 1): (3/2) φ ρs dT/dt = −Γ, (3/2) φ ρs dΘ_r/dt = −Gamma_r,
    both from :func:`mkt.model.source_terms` at γ̇ = 0, integrated in u = T^(−1/2) with
    solve_ivp (DOP853). For each window (g0, g1) of growths of u (the DEM fit's): the
    least-squares slope s* = d · du/dt over 201 points uniform in t between them, and
    Θ_r/T at g0 and g1. Cached: the state points of one (e, μ, rho0) are integrated
    together, one vectorised source_terms call per right-hand side, the first time any
    of them is asked for (the records, the figures and the docs' table all ask)."""
    for g0, g1 in windows:
        if not 1.0 <= g0 < g1:
            raise ValueError(f"window = {(g0, g1)!r}: valid is 1 <= g0 < g1")
    _PENDING.setdefault((e, mu, rho0, rtol), set()).add((phi, windows))
    key = (phi, e, mu, rho0, windows, rtol)
    if key not in _CLOSURE_COOLING:
        _integrate_group(e, mu, rho0, rtol)
    return _CLOSURE_COOLING[key]


_PENDING: dict[tuple, set] = {}
_CLOSURE_COOLING: dict[tuple, list[tuple[float, float, float]]] = {}


def register_spin_points(points: list[dict[str, Any]]) -> None:
    """Queue every point for :func:`closure_cooling`, so that the first request integrates
    each (e, μ, T_r0/T0) group once for all its φ (a speed-up: s* then differs from a
    one-point integration by ~1e-6, the ODE tolerance, measured)."""
    for p in points:
        st = p["state"]
        windows = _windows(p)
        if windows:
            _PENDING.setdefault((float(st["e"]), float(st["mu"]),
                                 float(p["metadata"]["settings"]["rot_ratio"]), SPIN_RTOL),
                                set()).add((float(st["phi"]), windows))


def _integrate_group(e: float, mu: float, rho0: float, rtol: float) -> None:
    from scipy.integrate import solve_ivp
    from scipy.optimize import brentq

    from ..rough_spheres import rotation_table
    items = sorted(_PENDING.pop((e, mu, rho0, rtol)))
    phis = np.array([it[0] for it in items])
    g_end = np.array([max(w[1] for w in it[1]) for it in items])
    n = len(items)
    tab = rotation_table(e, mu)
    c = 1.5 * phis

    def rhs(_t: float, y: np.ndarray) -> np.ndarray:
        u, tr = y[:n], y[n:]
        T = u ** -2
        st = model.source_terms(phis, T, 0.0, e, mu, 1.0, 1.0, DEFAULT,
                                shearCorrection=SPIN, Theta_r=np.maximum(tr, 0.0),
                                rotation=tab)
        return np.concatenate([st.Gamma / (2.0 * c * T ** 1.5), -st.Gamma_r / c])

    def done(_t: float, y: np.ndarray) -> float:
        return float(np.min(y[:n] - g_end)) - 1e-6   # every window ends before t_end
    done.terminal = True
    done.direction = 1
    sol = solve_ivp(rhs, (0.0, 1e9), np.concatenate([np.ones(n), np.full(n, rho0)]),
                    method="DOP853", events=done, rtol=rtol, atol=1e-13, dense_output=True)
    if not sol.success or not len(sol.t_events[0]):
        raise RuntimeError(f"closure cooling ODE failed (e = {e}, mu = {mu}): {sol.message}")
    t_end = sol.t_events[0][0]
    for i, (phi, windows) in enumerate(items):
        res = []
        for g0, g1 in windows:
            ta, tb = (brentq(lambda t, g=g: sol.sol(t)[i] - g, 0.0, t_end, xtol=1e-14,
                             rtol=1e-14) for g in (g0, g1))
            t = np.linspace(ta, tb, 201)
            y = sol.sol(t)
            rho = y[n + i] * y[i] ** 2
            res.append((float(np.polyfit(t, y[i], 1)[0]), float(rho[0]), float(rho[-1])))
        _CLOSURE_COOLING[(phi, e, mu, rho0, windows, rtol)] = res


def dem_rotation(point: dict[str, Any]) -> tuple[float, float | None]:
    """DEM's T_r/T at the end of the fit windows: mean over replicas and its standard
    error (None with one replica)."""
    v = [r["fit"]["Tr_over_T_end"] for r in point["replicas"] if r.get("fit")]
    se = float(np.std(v, ddof=1) / math.sqrt(len(v))) if len(v) > 1 else None
    return float(np.mean(v)), se


# ---------------------------------------------------------------------------- DEM data
def load_dem(data_dir: Path = DATA_DIR) -> list[dict[str, Any]]:
    """The committed DEM points (status done), sorted by (e, μ, φ)."""
    from .dem_cooling import load_results
    pts = load_results(data_dir)
    return sorted(pts, key=lambda d: (d["state"]["e"], d["state"]["mu"], d["state"]["phi"]))


def records(points: list[dict[str, Any]], models: tuple[str, ...] = ALL_MODELS
            ) -> list[Record]:
    """One record per DEM point and model: quantity s_star (and for roughSpheres also
    Tr_over_T_end)."""
    out = []
    if SPIN in models:
        register_spin_points(points)
    for p in points:
        st = p["state"]
        state = {"phi": st["phi"], "e": st["e"], "mu": st["mu"],
                 "N": p["box"]["N"], "L_over_d": round(p["box"]["L_over_d"], 2)}
        for m in models:
            if m in (ROUGH, SPIN):
                r = rough_prediction(p) if m == ROUGH else spin_prediction(p)
                out.append(Record.compare(CASE, m, "s_star", state, p["s_star"],
                                          p["s_star_se"], r["s_star"]))
                dem, se = dem_rotation(p)
                out.append(Record.compare(CASE, m, "Tr_over_T_end", state, dem, se,
                                          r["Tr_over_T_end"]))
                continue
            out.append(Record.compare(CASE, m, "s_star", state, p["s_star"], p["s_star_se"],
                                      s_star(m, st["phi"], st["e"], st["mu"])))
    return out


def haff_gd_check(recs: list[Record], phi_max: float = 0.3, tol: float = 0.05
                  ) -> tuple[bool, list[Record]]:
    """Engine sanity: frictionless DEM against GD (CS g0) for φ ≤ phi_max: (all within tol,
    the records concerned)."""
    sel = [r for r in recs if r.model == "GD" and r.state["mu"] == 0.0
           and r.state["phi"] <= phi_max + 1e-12]
    ok = bool(sel) and all(r.rel_error is not None and abs(r.rel_error) <= tol for r in sel)
    return ok, sel


# ---------------------------------------------------------------------------- figures
_COLORS = {"paper": "C3", "refit": "C1", "stock": "C2", "GD": "C0", "GD_eeff": "C4",
           "shearRatio": "C5", ROUGH: "C9", SPIN: "C8"}


def plot_rates(points: list[dict[str, Any]], path: Path) -> Path:
    """s* against φ per (e, μ): DEM ± 2 se beside the models."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..fileio import save_figure

    es = sorted({p["state"]["e"] for p in points}) or [0.7, 0.9]
    mus = sorted({p["state"]["mu"] for p in points}) or [0.0, 0.1, 0.5]
    fig, axes = plt.subplots(len(es), len(mus), figsize=(4 * len(mus), 3.3 * len(es)),
                             squeeze=False, sharex=True)
    phis = np.linspace(0.02, 0.55, 80)
    for i, e in enumerate(es):
        for j, mu in enumerate(mus):
            ax = axes[i][j]
            for m in MODELS:
                ax.plot(phis, [s_star(m, f, e, mu) for f in phis], color=_COLORS[m], label=m)
            sel = [p for p in points if p["state"]["e"] == e and p["state"]["mu"] == mu]
            if sel:
                ax.plot([p["state"]["phi"] for p in sel],
                        [rough_prediction(p)["s_star"] for p in sel], "D", mfc="none",
                        color=_COLORS[ROUGH], label=f"{ROUGH} (run's window)")
                ax.plot([p["state"]["phi"] for p in sel],
                        [spin_prediction(p)["s_star"] for p in sel], "s", mfc="none",
                        color=_COLORS[SPIN], label=f"{SPIN} (run's window)")
                ax.errorbar([p["state"]["phi"] for p in sel], [p["s_star"] for p in sel],
                            yerr=[2 * p["s_star_se"] for p in sel], fmt="ko", ms=4,
                            capsize=2, label="DEM (±2 se)")
            ax.set_yscale("log")
            ax.set_title(f"e = {e}, μ = {mu}")
            if i == len(es) - 1:
                ax.set_xlabel("φ")
            if j == 0:
                ax.set_ylabel("s* = d · dT^(−1/2)/dt")
            ax.grid(alpha=0.3, which="both")
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Homogeneous cooling rate: DEM against the models (γ̇ = 0)")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return path


def plot_curves(points: list[dict[str, Any]], e: float, mu: float, path: Path) -> Path:
    """T^(−1/2)/T0^(−1/2) against t* for every φ at (e, μ): DEM replicas, the fitted
    line over the fit window, the models' Haff lines from the window start, the onset."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..fileio import save_figure

    sel = [p for p in points if p["state"]["e"] == e and p["state"]["mu"] == mu]
    n = max(len(sel), 1)
    cols = min(3, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, p in zip(axes.flat, sel):
        phi = p["state"]["phi"]
        for k, rep in enumerate(p["replicas"]):
            t = np.array(rep["series"]["t_star"])
            y = 1.0 / np.sqrt(np.array(rep["series"]["T_star"]))
            ax.plot(t, y, ".", ms=2, color="0.5", label="DEM" if k == 0 else None)
            f = rep["fit"]
            if f:
                tt = np.array([f["t_start_star"], f["t_end_star"]])
                ax.plot(tt, f["intercept_star"] + f["s_star"] * tt, "k-", lw=1.2,
                        label="DEM fit" if k == 0 else None)
            if rep["onset_time_star"] is not None:
                ax.axvline(rep["onset_time_star"], color="m", ls=":", lw=1,
                           label="onset" if k == 0 else None)
        f0 = p["replicas"][0]["fit"]
        if f0:
            t0 = f0["t_start_star"]
            y0 = f0["intercept_star"] + f0["s_star"] * t0
            tmax = max(max(r["series"]["t_star"]) for r in p["replicas"])
            tt = np.array([t0, tmax])
            for m in MODELS:
                ax.plot(tt, y0 + s_star(m, phi, e, mu) * (tt - t0), color=_COLORS[m], lw=1,
                        label=m)
            ax.plot(tt, y0 + rough_prediction(p)["s_star"] * (tt - t0), color=_COLORS[ROUGH],
                    lw=1, ls="--", label=ROUGH)
        ax.set_title(f"φ = {phi}, N = {p['box']['N']}, L = {p['box']['L_over_d']:.1f} d",
                     fontsize=9)
        ax.set_xlabel("t √T0 / d")
        ax.set_ylabel("(T/T0)^(−1/2)")
        top = max(max(1.0 / np.sqrt(np.array(r["series"]["T_star"]))) for r in p["replicas"])
        ax.set_ylim(0.9, 1.15 * top)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(sel):]:
        ax.axis("off")
    if sel:
        axes.flat[0].legend(fontsize=7)
    fig.suptitle(f"Homogeneous cooling, e = {e}, μ = {mu}: DEM, fit and Haff lines of the models")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return path


def plot_rotation(points: list[dict[str, Any]], path: Path) -> Path:
    """T_r/T against the growth of T^(−1/2) for every frictional (e, μ): DEM (each φ, first
    replica) and the two-temperature theory (``roughSpheres``; its T_r/T against the
    growth depends on φ only through time's scale, so one curve per (e, μ))."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..fileio import save_figure
    from ..rough_spheres import gas

    pairs = sorted({(p["state"]["e"], p["state"]["mu"]) for p in points if p["state"]["mu"] > 0})
    cols = min(2, max(len(pairs), 1))
    rows = math.ceil(max(len(pairs), 1) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.4 * rows), squeeze=False)
    for ax, (e, mu) in zip(axes.flat, pairs):
        sel = [p for p in points if p["state"]["e"] == e and p["state"]["mu"] == mu]
        for k, p in enumerate(sel):
            ser = p["replicas"][0]["series"]
            T = np.array(ser["T_star"])
            ax.plot(T ** -0.5, np.array(ser["Tr_star"]) / T, ".", ms=1.5,
                    color=plt.cm.viridis(k / max(len(sel) - 1, 1)),
                    label=f"DEM φ = {p['state']['phi']}")
        rho0 = float(sel[0]["metadata"]["settings"]["rot_ratio"])
        g = gas(float(e), float(mu))
        T, Tr = g.history(rho0, np.linspace(0.0, 4.0, 400))
        ax.plot(T ** -0.5, Tr / T, "k-", lw=1.5, label=ROUGH)
        hcs = g.hcs_rho()
        if hcs is not None:
            ax.axhline(hcs, color="k", ls=":", lw=1, label="its HCS")
        ax.set_xlim(1.0, 4.0)
        ax.set_title(f"e = {e}, μ = {mu}", fontsize=9)
        ax.set_xlabel("(T/T0)^(−1/2)")
        ax.set_ylabel("T_r/T")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=6)
    fig.suptitle("Homogeneous cooling: rotational/translational temperature, DEM and the "
                 "two-temperature theory (nothing fitted)", fontsize=9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return path


# ---------------------------------------------------------------------------- entry points
def report(*, figures: Path | None = FIGURE_DIR, data_dir: Path = DATA_DIR) -> list[Record]:
    """Records from the committed DEM data (and the committed OpenFOAM 0-D results, if
    any); figures into ``figures`` (None: none)."""
    pts = load_dem(data_dir)
    recs = records(pts)
    from . import foam_cooling
    recs += foam_cooling.load_records()
    if figures is not None:
        figures = Path(figures)
        plot_rates(pts, figures / "cooling_rates.png")
        plot_rotation(pts, figures / "cooling_rotation.png")
        for e in sorted({p["state"]["e"] for p in pts}):
            for mu in sorted({p["state"]["mu"] for p in pts}):
                plot_curves(pts, e, mu, figures / f"cooling_curves_e{e}_mu{mu}.png")
    return recs


def run(*, progress: bool = True, figures: Path | None = FIGURE_DIR) -> list[Record]:
    """Run (resume) the DEM campaign, then the OpenFOAM 0-D runs; the records and figures."""
    from . import dem_cooling, foam_cooling
    c = dem_cooling.load_campaign()
    counts = dem_cooling.run_campaign(c, progress=progress)
    if counts["interrupted"]:
        raise KeyboardInterrupt
    foam_cooling.run_all(progress=progress)
    return report(figures=figures)


def summary(recs: list[Record]) -> str:
    """Text summary: the Haff/GD engine check and the models' error ranges."""
    ok, sel = haff_gd_check(recs)
    lines = []
    if sel:
        errs = [r.rel_error for r in sel if r.rel_error is not None]
        lines.append(f"engine sanity (frictionless DEM vs GD, CS g0, phi <= 0.3): "
                     f"{'PASS' if ok else 'FAIL'} (5 %): rel. error "
                     f"{100 * min(errs):+.1f} % ... {100 * max(errs):+.1f} % "
                     f"over {len(sel)} points")
    for m in ALL_MODELS:
        errs = [r.rel_error for r in recs if r.model == m and r.quantity == "s_star"
                and r.rel_error is not None]
        if errs:
            worst = max(errs, key=abs)
            lines.append(f"{m:6s}: s* rel. error {100 * min(errs):+.1f} % ... "
                         f"{100 * max(errs):+.1f} % (worst {100 * worst:+.1f} %, "
                         f"median |err| {100 * float(np.median(np.abs(errs))):.1f} %)")
    for m in (ROUGH, SPIN):
        rot = [r.rel_error for r in recs if r.model == m and r.quantity == "Tr_over_T_end"
               and r.state.get("mu", 0) > 0 and r.rel_error is not None]
        if rot:
            lines.append(f"{m}: T_r/T at the window's end, rel. error {100 * min(rot):+.1f} % "
                         f"... {100 * max(rot):+.1f} % over {len(rot)} frictional points")
    return "\n".join(lines) + ("\n" if lines else "")


def markdown_table(points: list[dict[str, Any]]) -> str:
    """The docs' table: DEM s* ± se, onset, box, and every model's s* with its error."""
    head = ("| φ | e | μ | N | L/d | DEM s* ± se | onset t* (replicas) | window T^-1/2 growth | "
            + " | ".join(MODELS) + f" | {ROUGH} | {SPIN} | T_r/T end: DEM | "
            f"T_r/T end: {ROUGH} |")
    lines = [head, "|" + "---|" * (10 + len(ALL_MODELS))]
    for p in points:
        st = p["state"]
        reps = p["replicas"]
        on = [r["onset_time_star"] for r in reps if r["onset_time_star"] is not None]
        onset = f"{min(on):.3g} ({len(on)}/{len(reps)})" if on else "none"
        g0 = min(r["fit"]["growth_start"] for r in reps)
        g1 = min(r["fit"]["growth_end"] for r in reps)
        cells = []
        for m in MODELS:
            v = s_star(m, st["phi"], st["e"], st["mu"])
            cells.append(f"{v:.3g} ({100 * (v / p['s_star'] - 1):+.0f} %)")
        r = rough_prediction(p)
        cells.append(f"{r['s_star']:.3g} ({100 * (r['s_star'] / p['s_star'] - 1):+.0f} %)")
        c = spin_prediction(p)["s_star"]
        cells.append(f"{c:.3g} ({100 * (c / p['s_star'] - 1):+.0f} %)")
        dem_r, _ = dem_rotation(p)
        cells += [f"{dem_r:.2f}", f"{r['Tr_over_T_end']:.2f}"]
        lines.append(f"| {st['phi']} | {st['e']} | {st['mu']} | {p['box']['N']} | "
                     f"{p['box']['L_over_d']:.1f} | {p['s_star']:.4g} ± {p['s_star_se']:.2g} | "
                     f"{onset} | {g0:.2f}–{g1:.2f} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
