"""Bounded plane shear (Couette): DEM against the 1-D model, and the OpenFOAM check.

DEM (``dem_calibration/data/validation/couette/*.json``, written by the DEM engineer's
``mkt.dem.flows``): two bumpy walls at ±U, gap H (between the rough layers' centre
planes, in d), mean solids fraction φ̄, no gravity; units d = ρs = 1, γ̄ = 2U/H = 1,
so T is in (γ̄d)² and stresses in ρs(γ̄d)². A result file is used when it has
``"kind": "couette"`` and ``"status": "done"``; its ``profiles`` (z, phi, ux, T, p,
tau, each ``{"mean": [...], "sem": [...]}``) give the core values (middle half of
the gap).

Model (:mod:`mkt.validation.bvp`, variants paper, refit, stock, shearRatio and
refit-shearRatio — paper and refit with ``shearCorrection shearRatio`` —, and
shearRatioRoughSpheres, refit-shearRatioRoughSpheres — with ``shearRatioRoughSpheres``,
Θ_r at its spin balance, :attr:`materials.Material.rho_r`), three ways:

* ``<variant>``: the BVP of the gap with the OpenFOAM cases' walls (no slip,
  zero Θ flux). It is homogeneous simple shear at φ̄, γ̇ = γ̄ — so everything the
  DEM shows across the gap (wall slip, layering, the Θ boundary layers) is what
  these walls leave out;
* ``<variant>-local``: the model's steady shear at the DEM core's own φ and shear
  rate (what the closure predicts when the walls are taken out of the comparison);
* ``<variant>-demwalls``: the BVP of the flowing part of the DEM gap (between the
  centres of the bins next to the rough layers, ±(H/2 − 1) d about the mid-plane)
  with the DEM's own conditions there: the wall velocities ±U_s (the DEM's slip),
  Θ fixed to the DEM's T in those bins (mean of both sides) and the DEM's mean φ over
  that range, balance 'p' (p uniform). The walls' slip and heating come from DEM; the
  model supplies the bulk (conduction, production, dissipation). Here conduction
  moves T off the local steady-shear value, so r = γ̇d/√(T/M) ≠ 1 and the shearRatio
  option can act; the records ``shear_ratio_min`` and ``shear_ratio_core``
  (prediction only) give r.

Quantities: ``phi_core``, ``gamma_dot_core`` (/γ̄), ``T_core`` ((γ̄d)²), ``p_core``,
``tau_core`` (ρs(γ̄d)²), ``tau_over_p_core``; for ``-demwalls`` also ``shear_ratio_min``,
``shear_ratio_core``.

The OpenFOAM verification (:func:`verify_foam`) runs the 1-D case
``python/mkt/validation/cases/couette1D`` (:mod:`mkt.validation.foam1d`) on several
meshes against the BVP with identical walls (Θ fixed at the walls) and closures and
commits the convergence table to ``cases/couette1D/convergence.json``.
"""
from __future__ import annotations

import functools
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from ..fileio import save_figure
from . import bvp, flow_data, foam1d
from .records import Record

CASE = "couette"
REPO = bvp.REPO
DATA_DIR = REPO / "dem_calibration" / "data" / "validation" / "couette"
FIGURE_DIR = REPO / "docs" / "figures" / "validation"
CONVERGENCE = Path(__file__).resolve().parent / "cases" / "couette1D" / "convergence.json"
MODELS, SPIN_MODELS, RECORD_MODELS = bvp.MODELS, bvp.SPIN_MODELS, bvp.RECORD_MODELS
"""The variants drawn, those only in the records and checks, and all recorded
(:mod:`mkt.validation.materials`)."""
COLOURS = {"paper": "C0", "refit": "C1", "stock": "C2", "shearRatio": "C5",
           "refit-shearRatio": "C6"}
"""Line colours per model (shearRatio as in the cooling figures)."""
MODEL_CURVES = ((0.9, 0.5, 20.0, 0.3), (0.9, 0.5, 20.0, 0.5))
"""(e, μ, H, φ̄) drawn without DEM data (the DEM campaign's states)."""


# ---------------------------------------------------------------------------- DEM
def load_dem(data_dir: Path = DATA_DIR) -> list[dict[str, Any]]:
    """Finished DEM Couette results (status done) in ``data_dir``, sorted by key."""
    return flow_data.load_dem(data_dir, "couette")


def dem_core(res: dict[str, Any], frac: float = 0.5) -> dict[str, tuple[float, float]]:
    """(mean, standard error) of the DEM quantities over the middle ``frac`` of the gap;
    the core shear rate from a least-squares line through u_x there."""
    prof = res["profiles"]
    z = np.array(prof["z"], dtype=float)
    H = float(res["case"]["H"])
    zmid = 0.5 * (np.nanmin(z) + np.nanmax(z))     # the bins span the gap symmetrically
    sel = np.abs(z - zmid) <= 0.5 * frac * H
    out: dict[str, tuple[float, float]] = {}
    for q, name in (("phi", "phi_core"), ("T", "T_core"), ("p", "p_core"), ("tau", "tau_core"),
                    ("tau_over_p", "tau_over_p_core")):
        if q in prof and (c := flow_data.core_mean(prof, q, sel)) is not None:
            out[name] = c
    if "ux" in prof:
        m, s = flow_data.profile(prof, "ux")
        ok = sel & np.isfinite(m)
        if ok.sum() >= 3:
            A = np.vstack([z[ok] - zmid, np.ones(ok.sum())]).T
            coef, *_ = np.linalg.lstsq(A, m[ok], rcond=None)
            w = np.where(np.isfinite(s[ok]) & (s[ok] > 0), s[ok], np.nanmax(s[ok]) if
                         np.any(np.isfinite(s[ok])) else 0.0)
            se = float(np.sqrt(np.sum(((z[ok] - zmid) * w) ** 2)) / np.sum((z[ok] - zmid) ** 2))
            out["gamma_dot_core"] = (float(coef[0]), se)
    return out


# ---------------------------------------------------------------------------- model
def _state(res_or_tuple) -> dict[str, float]:
    if isinstance(res_or_tuple, dict):
        c = res_or_tuple["case"]
        return {"H": float(c["H"]), "phi": float(c["phi"]), "e": float(c["e"]),
                "mu": float(c["mu"])}
    e, mu, H, phi = res_or_tuple
    return {"H": H, "phi": phi, "e": e, "mu": mu}


def predict(variant: str, state: dict[str, float]) -> bvp.Profile:
    """The gap in DEM units (d = ρs = 1, U = H/2): no slip, zero Θ flux — homogeneous
    simple shear, in closed form (:func:`bvp.couette_homogeneous`; the BVP reproduces
    it to 1e-9, tests/test_validation_bvp.py)."""
    m = bvp.material(variant, state["e"], state["mu"], d=1.0, rho_s=1.0)
    return bvp.couette_homogeneous(m, state["H"], state["H"] / 2.0, state["phi"])


DEMWALL_MODELS = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio",
                  "shearRatioRoughSpheres")
"""Models of the ``-demwalls`` records (the BVP with the DEM's wall slip and wall T)."""


def dem_walls(res: dict[str, Any]) -> dict[str, float] | None:
    """The DEM's conditions at the edges of the flowing gap (module doc): z_a, z_b (d),
    U (half the velocity difference), Θw (mean T of the two edge bins), φ̄ between them;
    None when the profile does not have them."""
    prof = res["profiles"]
    z = np.array(prof["z"], dtype=float)
    H = float(res["case"]["H"])
    zmid = 0.5 * (np.nanmin(z) + np.nanmax(z))
    sel = np.abs(z - zmid) <= 0.5 * H - 1.0 + 1e-9
    if sel.sum() < 5 or not all(q in prof for q in ("phi", "T", "ux")):
        return None
    phi, T, ux = (flow_data.profile(prof, q)[0][sel] for q in ("phi", "T", "ux"))
    zs = z[sel]
    if not (np.all(np.isfinite(phi)) and np.all(np.isfinite(T)) and np.all(np.isfinite(ux))):
        return None
    return {"z_a": float(zs[0]), "z_b": float(zs[-1]), "U": 0.5 * float(ux[-1] - ux[0]),
            "Theta_wall": 0.5 * float(T[0] + T[-1]),
            "phi_mean": float(np.trapezoid(phi, zs) / (zs[-1] - zs[0]))}


def predict_dem_walls(variant: str, state: dict[str, float],
                      walls: dict[str, float]) -> bvp.Profile:
    """The BVP between the DEM's flowing-gap edges with the DEM's slip velocity and wall
    T (DEM units; z measured as in the DEM profile). Cached; read-only."""
    return _predict_dem_walls(variant, tuple(sorted(state.items())),
                              tuple(sorted(walls.items())))


@functools.lru_cache(maxsize=256)
def _predict_dem_walls(variant: str, skey: tuple, wkey: tuple) -> bvp.Profile:
    state, w = dict(skey), dict(wkey)
    m = bvp.material(variant, state["e"], state["mu"], d=1.0, rho_s=1.0)
    ref = None
    if m.sheared:       # continue from the Table I twin's (cached) solution
        ref = _predict_dem_walls(m.table_I.variant, skey, wkey)
        ref = replace(ref, z=ref.z - w["z_a"])
    pr = bvp.couette(m, w["z_b"] - w["z_a"], w["U"], w["phi_mean"],
                     Theta_wall=w["Theta_wall"], balance="p", tol=1e-5, table_I=ref)
    return replace(pr, z=pr.z + w["z_a"])


def predict_local(variant: str, state: dict[str, float], phi: float,
                  gamma_dot: float) -> dict[str, float]:
    """Steady homogeneous shear of the model at (φ, γ̇) (DEM units)."""
    m = bvp.material(variant, state["e"], state["mu"], d=1.0, rho_s=1.0)
    h = bvp.couette_homogeneous(m, 1.0, 0.5 * gamma_dot, phi)
    return {"T_core": float(h.Theta[0]), "p_core": float(h.p[0]), "tau_core": float(h.tau[0]),
            "tau_over_p_core": float(h.tau[0] / h.p[0])}


def records(results: list[dict[str, Any]],
            models: tuple[str, ...] = RECORD_MODELS) -> list[Record]:
    """One record per (DEM state, model, quantity)."""
    recs: list[Record] = []
    for res in results:
        st = _state(res)
        core = dem_core(res)
        for v in models:
            try:
                pr = predict(v, st)
            except ValueError as exc:
                recs.append(Record(CASE, v, "no_solution", {**st, "reason": str(exc)[:80]}))
                continue
            pred = {"phi_core": pr.core(pr.phi), "gamma_dot_core": pr.core(pr.gamma_dot),
                    "T_core": pr.core(pr.Theta), "p_core": pr.core(pr.p),
                    "tau_core": pr.core(pr.tau), "tau_over_p_core": pr.core(pr.tau / pr.p)}
            for q, val in pred.items():
                d, se = core.get(q, (None, None))
                recs.append(Record.compare(CASE, v, q, st, d, se, val))
            if "phi_core" in core and "gamma_dot_core" in core and core["gamma_dot_core"][0] > 0:
                try:
                    loc = predict_local(v, st, core["phi_core"][0], core["gamma_dot_core"][0])
                except ValueError:
                    continue
                for q, val in loc.items():
                    d, se = core.get(q, (None, None))
                    recs.append(Record.compare(CASE, f"{v}-local", q, st, d, se, val))
        walls = dem_walls(res)
        for v in (m for m in models if m in DEMWALL_MODELS) if walls else ():
            try:
                pr = predict_dem_walls(v, st, walls)
            except ValueError as exc:
                recs.append(Record(CASE, f"{v}-demwalls", "no_solution",
                                   {**st, "reason": str(exc)[:80]}))
                continue
            fr = min(1.0, 0.5 * st["H"] / (walls["z_b"] - walls["z_a"]))  # DEM's core band
            pred = {"phi_core": pr.core(pr.phi, fr), "gamma_dot_core": pr.core(pr.gamma_dot, fr),
                    "T_core": pr.core(pr.Theta, fr), "p_core": pr.core(pr.p, fr),
                    "tau_core": pr.core(pr.tau, fr),
                    "tau_over_p_core": pr.core(pr.tau / pr.p, fr)}
            ws = {**st, "Theta_wall": walls["Theta_wall"], "U_wall": walls["U"],
                  "phi_gap": walls["phi_mean"]}
            for q, val in pred.items():
                d, se = core.get(q, (None, None))
                recs.append(Record.compare(CASE, f"{v}-demwalls", q, ws, d, se, val))
            if v != "stock":
                m = bvp.material(v, st["e"], st["mu"], d=1.0, rho_s=1.0)
                r = bvp.shear_ratio(m, pr.phi, pr.Theta, pr.gamma_dot)
                recs.append(Record(CASE, f"{v}-demwalls", "shear_ratio_min", ws, None, None,
                                   float(np.min(r)), None))
                recs.append(Record(CASE, f"{v}-demwalls", "shear_ratio_core", ws, None, None,
                                   pr.core(r, fr), None))
    return recs


# ---------------------------------------------------------------------------- figures
def plot_profiles(res: dict[str, Any] | None, state: dict[str, float], path: Path) -> Path:
    """φ, u, T across the gap: DEM (if any) and the model variants of MODELS."""
    plt = flow_data.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(11, 3.6), sharey=True)
    H = state["H"]
    if res is not None:
        prof = res["profiles"]
        z = np.array(prof["z"], dtype=float)
        z0 = 0.5 * (np.nanmin(z) + np.nanmax(z)) - 0.5 * H
        for a, q in zip(ax, ("phi", "ux", "T")):
            m, s = flow_data.profile(prof, q)
            a.errorbar(m, z - z0, xerr=s, fmt="o", ms=3, color="k", label="DEM")
    for v in MODELS:
        try:
            pr = predict(v, state)
        except ValueError:
            continue
        ls = ":" if v.endswith("shearRatio") else "-"   # drawn over their Table I twins
        for a, y in zip(ax, (pr.phi, pr.u, pr.Theta)):
            a.plot(y, pr.z, ls, color=COLOURS[v], label=f"model {v}")
    walls = dem_walls(res) if res is not None else None
    for v in ("paper", "shearRatio") if walls else ():
        try:
            pr = predict_dem_walls(v, state, walls)
        except ValueError:
            continue
        for a, y in zip(ax, (pr.phi, pr.u, pr.Theta)):
            a.plot(y, pr.z - z0, "--" if v == "paper" else "-.", color=COLOURS[v], lw=1.6,
                   label=f"{v}-demwalls (DEM slip, wall T)")
    ax[0].set_xlabel("φ")
    ax[1].set_xlabel("u_x / (γ̄ d)")
    ax[2].set_xlabel("T / (γ̄ d)²")
    ax[0].set_ylabel("z / d")
    ax[2].set_xscale("log")
    ax[1].legend(fontsize=7, loc="lower right")
    title = (f"Couette H = {H:g} d, φ̄ = {state['phi']:g}, e = {state['e']:g}, "
             f"μ = {state['mu']:g}: model walls no slip, zero Θ flux"
             + ("; dashed: the DEM's slip and wall T" if walls else ""))
    if res is None:
        title += " — no DEM data"
    fig.suptitle(title, fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


def plot_convergence(conv: dict[str, Any], path: Path) -> Path:
    plt = flow_data.pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.8))
    for k, series in enumerate(conv.get("series", [])):
        ns = [r["n"] for r in series["rows"]]
        for q, mk in (("u", "o"), ("Theta", "s"), ("phi", "^")):
            ax.loglog(ns, [r["err"][q] for r in series["rows"]], mk + ("-", "--", "-.", ":")[k % 4],
                      color={"u": "C0", "Theta": "C1", "phi": "C2"}[q],
                      label=f"{series['label']}: {q}")
    if conv.get("series"):
        n0 = np.array([min(r["n"] for s in conv["series"] for r in s["rows"]),
                       max(r["n"] for s in conv["series"] for r in s["rows"])], dtype=float)
        ax.loglog(n0, 1e-2 * (n0 / n0[0]) ** -2, "k:", label="slope −2")
    foam1d.mesh_refinement_axis(ax, sorted({r["n"] for s in conv.get("series", [])
                                            for r in s["rows"]}))
    ax.set_xlabel("cells across the gap N")
    ax.set_ylabel("max |OpenFOAM − BVP| / max |BVP|")
    ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_title("1-D Couette: OpenFOAM vs the mkt.model BVP", fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


# ---------------------------------------------------------------------------- OpenFOAM
FOAM_SET = {"h": 0.01, "U": 0.5, "phi_mean": 0.3, "e": 0.9, "mu": 0.5, "theta_wall_factor": 0.5}
"""The verification state: gap 10 d (d = 1 mm, ρs = 2500 kg/m³), γ̄ = 100 1/s, φ̄ = 0.3,
e = 0.9, μ = 0.5, wall Θ half the homogeneous value (colder walls: Θ boundary layers)."""


def verify_foam(ns=(25, 50, 100, 200, 400), variant: str = "paper",
                theta_pressure_gradient: bool = False, end_time: float = 3.0,
                delta_t: float = 2e-3, workdir: Path | None = None,
                progress: bool = True, acceleration: float = 0.0) -> dict[str, Any]:
    """Run the 1-D OpenFOAM Couette on meshes ``ns``; the errors against the BVP.

    ``acceleration`` (m/s²): a body force along the flow on the particles (the chute's
    along-slope gravity; phaseAcceleration fvOption), τ then falls linearly across the gap.

    twoPhaseEulerFoam has no momentum predictor: each pressure corrector is one Jacobi
    sweep of the viscous term, and a steady state needs ~N² sweeps, so the case uses
    nCorrectors = max(1, N // 12). Each mesh after the first starts from the steady
    state of the previous one (grid sequencing); the steadiness (largest relative change
    over the last 0.5 s) is recorded with the errors.
    """
    s = FOAM_SET
    m = bvp.material(variant, s["e"], s["mu"])
    hom = bvp.couette_homogeneous(m, s["h"], s["U"], s["phi_mean"])
    Tw = s["theta_wall_factor"] * float(hom.Theta[0])
    workdir = Path(workdir or REPO / "runs" / "validation" / "couette1D")
    rows = []
    prof = None
    initial = None
    for n in ns:
        c = foam1d.CouetteCase(n=int(n), h=s["h"], U=s["U"], phi_mean=s["phi_mean"],
                               Theta_wall=Tw, e=s["e"], mu=s["mu"], variant=variant,
                               end_time=end_time, delta_t=delta_t, write_interval=0.5,
                               theta_pressure_gradient=theta_pressure_gradient,
                               n_correctors=max(1, int(n) // 12), acceleration=acceleration)
        if prof is None:
            prof = bvp.couette(m, s["h"], s["U"], s["phi_mean"], Theta_wall=Tw,
                               balance=c.balance, acceleration=acceleration, tol=1e-10)
        acc = f"_a{acceleration:g}" if acceleration else ""
        case = workdir / f"{variant}_{'tpg' if theta_pressure_gradient else 'notpg'}{acc}_n{n}"
        t0 = time.monotonic()
        foam1d.write_case(case, c, initial)
        wall = foam1d.run_case(case)
        st = foam1d.read_state(case)
        zc = (np.arange(int(n)) + 0.5) * s["h"] / int(n)
        initial = {"z": zc, "u": st["u"], "Theta": st["Theta"], "phi": st["phi"]}
        rows.append({"n": int(n), "n_correctors": c.n_correctors,
                     "err": foam1d.compare(st, prof, s["h"]),
                     "steadiness": foam1d.steadiness(case),
                     "steadiness_by": foam1d.steadiness(case, per_quantity=True),
                     "wall_s": round(wall, 1),
                     "cpu_s": foam1d.execution_time(case),
                     "gas": foam1d.gas_terms(st, prof, 1e-3), "time": st["time"]})
        if progress:
            print(f"couette1D {variant} n={n}: {rows[-1]['err']} steadiness "
                  f"{rows[-1]['steadiness']:.1e} ({time.monotonic() - t0:.0f} s)", flush=True)
    for q in ("u", "Theta", "phi"):
        orders = foam1d.convergence([r["err"][q] for r in rows], [r["n"] for r in rows])
        for r, o in zip(rows, orders):
            r.setdefault("order", {})[q] = o
    return {"label": f"{variant}, ThetaPressureGradient {'on' if theta_pressure_gradient else 'off'}"
                     f" (BVP balance '{'p' if theta_pressure_gradient and variant != 'stock' else 'phi'}')"
                     + (f", body force {acceleration:g} m/s2" if acceleration else ""),
            "acceleration": acceleration,
            "variant": variant, "theta_pressure_gradient": theta_pressure_gradient,
            "Theta_wall": Tw, "set": s, "end_time": end_time, "delta_t": delta_t,
            "initial": "homogeneous state on the first mesh, then the previous mesh's steady state",
            "rows": rows}


def load_convergence(path: Path = CONVERGENCE) -> dict[str, Any]:
    """The committed convergence table (:func:`foam1d.read_convergence`)."""
    return foam1d.read_convergence(path)


def save_convergence(series: list[dict[str, Any]], path: Path = CONVERGENCE) -> None:
    """Write the series (:func:`foam1d.write_convergence`)."""
    foam1d.write_convergence(series, path)


def convergence_records(conv: dict[str, Any]) -> list[Record]:
    """The OpenFOAM-vs-BVP errors as records (model 'openfoam-<variant>', dem = BVP)."""
    recs = []
    for s in conv.get("series", []):
        for r in s["rows"]:
            for q in ("u", "Theta", "phi"):
                state = {"N": r["n"], "phi": s["set"]["phi_mean"], "e": s["set"]["e"],
                         "mu": s["set"]["mu"], "H": s["set"]["h"] / 1e-3,
                         "ThetaPressureGradient": "on" if s["theta_pressure_gradient"] else "off",
                         "acceleration": s.get("acceleration", 0.0)}
                recs.append(Record(CASE, f"openfoam-{s['variant']}", f"{q}_vs_bvp", state,
                                   None, None, r["err"][q], r["err"][q]))
    return recs


# ---------------------------------------------------------------------------- entry points
def report(*, figures: Path | None = FIGURE_DIR, data_dir: Path = DATA_DIR) -> list[Record]:
    """Records from the committed DEM data and the committed OpenFOAM convergence table;
    figures (profiles DEM vs models, convergence) into ``figures``."""
    res = load_dem(data_dir)
    recs = records(res)
    conv = load_convergence()
    recs += convergence_records(conv)
    if figures is not None:
        figures = Path(figures)
        if res:
            for r in res:
                st = _state(r)
                plot_profiles(r, st, figures / f"couette_H{st['H']:g}_phi{st['phi']:g}"
                                               f"_e{st['e']:g}_mu{st['mu']:g}.png")
        else:
            for t in MODEL_CURVES:
                st = _state(t)
                plot_profiles(None, st, figures / f"couette_H{st['H']:g}_phi{st['phi']:g}"
                                                  f"_e{st['e']:g}_mu{st['mu']:g}.png")
        if conv.get("series"):
            plot_convergence(conv, figures / "couette_openfoam_convergence.png")
    return recs


def run(*, progress: bool = True, figures: Path | None = FIGURE_DIR,
        foam: bool = True) -> list[Record]:
    """The OpenFOAM verification series (paper and refit N = 25…400, stock N = 25…200,
    paper with a body force 0.6 m/s² N = 25…200: ~50 min on two loaded cores), then
    :func:`report`.

    The DEM Couette campaign is run by ``mkt dem`` (dem_calibration/campaigns); this
    uses whatever results it has committed.
    """
    if foam:
        series = [verify_foam(variant="paper", progress=progress),
                  verify_foam(variant="refit", progress=progress),
                  verify_foam(ns=(25, 50, 100, 200), variant="stock", progress=progress),
                  verify_foam(ns=(25, 50, 100, 200), variant="paper", acceleration=0.6,
                              progress=progress)]
        save_convergence(series)
    return report(figures=figures)


def summary(recs: list[Record]) -> str:
    lines = []
    dem = [r for r in recs if r.dem is not None and r.rel_error is not None]
    if not dem:
        lines.append("couette: no DEM data (dem_calibration/data/validation/couette has no "
                     "finished result): model curves only")
    for m in RECORD_MODELS + tuple(f"{v}-local" for v in RECORD_MODELS) + \
            tuple(f"{v}-demwalls" for v in DEMWALL_MODELS):
        for q in ("T_core", "tau_over_p_core"):
            errs = [r.rel_error for r in dem if r.model == m and r.quantity == q]
            if errs:
                lines.append(f"couette {m:12s} {q:16s}: rel. error {100 * min(errs):+.1f} % ... "
                             f"{100 * max(errs):+.1f} % over {len(errs)} states")
        rr = [r.prediction for r in recs if r.model == m and r.quantity == "shear_ratio_min"]
        if rr:
            lines.append(f"couette {m:12s} shear ratio r   : min {min(rr):.4f} over "
                         f"{len(rr)} states (the option acts where r < 1)")
    fo = [r for r in recs if r.model.startswith("openfoam")]
    if fo:
        nmax = max(r.state["N"] for r in fo)
        worst = max(r.prediction for r in fo if r.state["N"] == nmax)
        lines.append(f"couette OpenFOAM vs BVP on N = {nmax}: max rel. difference {worst:.2e}")
    return "\n".join(lines) + "\n"


CHECK_MODELS = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio",
                "shearRatioRoughSpheres")
CHECK_TOL = 0.15
"""The Couette check: core T and φ within 15 % of DEM (docs/validation.md § 2.3)."""


def checks_markdown(results: list[dict[str, Any]] | None = None,
                    recs: list[Record] | None = None) -> str:
    """The Couette check (core T and φ within 15 % of DEM) as the markdown table of
    docs/validation.md: per DEM state and model, the relative errors of the three
    predictions (walls = no slip, zero flux; local; demwalls) and r of demwalls."""
    results = load_dem() if results is None else results
    recs = records(results, CHECK_MODELS) if recs is None else recs
    models = [m for m in CHECK_MODELS if any(r.model == m for r in recs)]
    by = {(r.model, r.quantity, r.state["H"], r.state["phi"], r.state["e"], r.state["mu"]): r
          for r in recs if "H" in r.state}

    def cell(m, q, key, sign=True):
        r = by.get((m, q) + key)
        if r is None or r.rel_error is None:
            return "—"
        ok = "" if abs(r.rel_error) <= CHECK_TOL else " ✗"
        return f"{100 * r.rel_error:+.1f} %{ok}"

    lines = ["| DEM state: H/d, φ̄, e, μ (DEM run) | DEM core φ, γ̇/γ̄, T | model | T walls | "
             "T local | T demwalls | φ walls | φ demwalls | r demwalls: min, core |",
             "|---|---|---|---|---|---|---|---|---|"]
    for res in results:
        st = _state(res)
        key = (st["H"], st["phi"], st["e"], st["mu"])
        core = dem_core(res)
        first = True
        for m in models:
            rmin = by.get((f"{m}-demwalls", "shear_ratio_min") + key)
            rcore = by.get((f"{m}-demwalls", "shear_ratio_core") + key)
            rr = f"{rmin.prediction:.4f}, {rcore.prediction:.4f}" if rmin and rcore else "—"
            head = (f"{st['H']:g}, {st['phi']:g}, {st['e']:g}, {st['mu']:g} ({res.get('state')})",
                    f"{core['phi_core'][0]:.3f}, {core['gamma_dot_core'][0]:.3f}, "
                    f"{core['T_core'][0]:.4f}") if first else ("", "")
            first = False
            lines.append(f"| {head[0]} | {head[1]} | {m} | {cell(m, 'T_core', key)} | "
                         f"{cell(m + '-local', 'T_core', key)} | "
                         f"{cell(m + '-demwalls', 'T_core', key)} | {cell(m, 'phi_core', key)} | "
                         f"{cell(m + '-demwalls', 'phi_core', key)} | {rr} |")
    return "\n".join(lines) + "\n"
