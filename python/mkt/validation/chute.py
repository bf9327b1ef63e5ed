"""Inclined chute: DEM against the 1-D model (flow state, φ, ū, Froude number, T, h_stop).

DEM (``dem_calibration/data/validation/chute/*.json``, written by ``mkt.dem.flows``,
schema mkt.dem.flow/1): a rough base of fixed particles, periodic along and across the
slope, layer of h_count d at angle θ; units d = ρs = g = 1. A file is used when it has
``"kind": "chute"`` and ``"status": "done"``: its ``state`` (steady, stopped,
accelerating, decelerating), ``global.u`` (mean velocity), ``derived`` (froude =
u_mean/√(g cosθ h_count), thickness) and ``profiles`` (phi, ux, T).

Model (:mod:`mkt.validation.bvp`, variants paper, refit, stock, shearRatio,
refit-shearRatio, shearRatioRoughSpheres, refit-shearRatioRoughSpheres — the last four
with ``shearCorrection shearRatio`` or ``shearRatioRoughSpheres``, which every layer of
this closed form leaves at Table I, r = 1, checked in the tests): the steady, fully
developed layer with zero Θ flux at the base and at the free surface, which the BVP
solves in closed form (:func:`bvp.chute_local`): every layer is in steady homogeneous
shear at the one φθ with η_ss(φθ) = tanθ and the Bagnold profile
u(z) = (2/3)A(h^{3/2} − (h − z)^{3/2}). So the model's flow rule is Fr ∝ h (no
h_stop(θ) curve): it flows at every depth for θ_stop < θ < θ_max and nowhere else,
θ_stop = atan(min η_ss) (= atan ηs(μ) for the modified model, φ → φc) and θ_max =
atan(max η_ss) (faster: no steady state, it accelerates).  A hot or cold base
(:func:`bvp.chute` with ``Theta_base``) is the BVP's non-local version; it needs a
normal load at the surface (p_top > 0) because Θ → 0 at a free surface.

The model layer carries the DEM layer's weight (``derived.weight_pressure``): its depth
is weight/(φθ cosθ); the Froude number uses h_count as the DEM's definition does.

Quantities: ``flows`` (1 steady flow, 0 no steady flow: DEM 1 for state steady, 0 for
stopped or accelerating, no DEM value for runs not settled),
``phi_core`` (middle half of the layer), ``u_mean`` (√(gd)), ``froude``, ``T_core``
(g d), ``theta_stop`` (degrees, against the DEM bracket of the stopping angle at each
depth where one exists).
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..fileio import save_figure
from . import bvp, flow_data
from .records import Record

CASE = "chute"
REPO = bvp.REPO
DATA_DIR = REPO / "dem_calibration" / "data" / "validation" / "chute"
FIGURE_DIR = REPO / "docs" / "figures" / "validation"
MODELS, SPIN_MODELS, RECORD_MODELS = bvp.MODELS, bvp.SPIN_MODELS, bvp.RECORD_MODELS
"""The variants drawn, those only in the records and checks, and all recorded
(:mod:`mkt.validation.materials`)."""
COLOURS = {"paper": "C0", "refit": "C1", "stock": "C2", "shearRatio": "C5",
           "refit-shearRatio": "C6"}
"""Line colours per model (shearRatio as in the cooling figures)."""
MODEL_PAIRS = ((0.9, 0.5),)
"""(e, μ) drawn without DEM data (the inclinedChute tutorial's particles)."""


def load_dem(data_dir: Path = DATA_DIR) -> list[dict[str, Any]]:
    """Finished DEM chute results (status done) in ``data_dir``."""
    return flow_data.load_dem(data_dir, "chute")


def _state(res: dict[str, Any]) -> dict[str, float]:
    c = res["case"]
    return {"theta": float(c["theta"]), "h": float(c["h"]), "e": float(c["e"]),
            "mu": float(c["mu"])}


def dem_values(res: dict[str, Any]) -> dict[str, tuple[float, float | None]]:
    """DEM quantities: flows, u_mean, froude, and core φ, T (middle half of the layer
    above the base plane z = 1 d, layer depth = the file's thickness or h_count)."""
    out: dict[str, tuple[float, float | None]] = {}
    st = res.get("state")
    if st in ("steady", "stopped", "accelerating"):   # no verdict for others (not settled)
        out["flows"] = (1.0 if st == "steady" else 0.0, None)
    u = (res.get("global") or {}).get("u")
    if u:
        out["u_mean"] = (float(u["mean"]), float(u.get("sem") or 0.0))
    der = res.get("derived") or {}
    if der.get("froude") is not None:
        out["froude"] = (float(der["froude"]), float(der.get("froude_sem") or 0.0))
    prof = res.get("profiles")
    if prof:
        h = float(der.get("thickness") or res["case"]["h"])
        z = np.array(prof["z"], dtype=float) - 1.0
        sel = (z >= 0.25 * h) & (z <= 0.75 * h)
        for q, name in (("phi", "phi_core"), ("T", "T_core")):
            if q in prof and (c := flow_data.core_mean(prof, q, sel)) is not None:
                out[name] = c
    return out


def theta_range(variant: str, e: float, mu: float) -> tuple[float, float]:
    """(θ_stop, θ_max) in degrees: the model's steady uniform flows lie in between."""
    m = bvp.material(variant, e, mu, d=1.0, rho_s=1.0)
    top = m.phic - 0.5 * m.params.deltaPhiReg if variant != "stock" else 0.6399
    grid = np.linspace(0.02, top, 4000)
    et = bvp._eta_ss(m, grid)
    return bvp.theta_stop(m), math.degrees(math.atan(float(np.max(et))))


def predict(variant: str, state: dict[str, float],
            weight: float | None = None) -> bvp.Profile | None:
    """The closed-form steady layer (DEM units), or None where the model has none.

    ``weight``: the DEM layer's normal weight per area ρs g cosθ ∫φ dz (ρs g d units);
    the model layer then carries the same solids (depth weight/(φθ cosθ)), otherwise
    its depth is h.
    """
    m = bvp.material(variant, state["e"], state["mu"], d=1.0, rho_s=1.0)
    h = state["h"]
    if weight is not None:
        ph = bvp.phi_theta(m, state["theta"])
        if ph is None:
            return None
        h = weight / (ph * math.cos(math.radians(state["theta"])))
    try:
        return bvp.chute_local(m, h, state["theta"], g=1.0)
    except bvp.NoSolution:
        return None


def records(results: list[dict[str, Any]],
            models: tuple[str, ...] = RECORD_MODELS) -> list[Record]:
    recs: list[Record] = []
    for res in results:
        st = _state(res)
        dem = dem_values(res)
        for v in models:
            pr = predict(v, st, (res.get("derived") or {}).get("weight_pressure"))
            pred: dict[str, float | None] = {"flows": 0.0 if pr is None else 1.0}
            if pr is not None:
                th = math.radians(st["theta"])
                pred.update({"phi_core": pr.core(pr.phi), "u_mean": pr.mean_u,
                             "froude": pr.mean_u / math.sqrt(math.cos(th) * st["h"]),
                             "T_core": pr.core(pr.Theta)})
            for q, val in pred.items():
                d, se = dem.get(q, (None, None))
                recs.append(Record.compare(CASE, v, q, st, d, se, val))
    # the stopping angle: DEM brackets (largest stopped theta < smallest flowing theta at one h)
    for (e, mu, h), br in _theta_brackets(results).items():
        lo, hi = br
        if lo is None or hi is None:
            continue
        for v in models:
            ts, _ = theta_range(v, e, mu)
            recs.append(Record.compare(CASE, v, "theta_stop", {"h": h, "e": e, "mu": mu},
                                       0.5 * (lo + hi), 0.5 * (hi - lo), ts))
    return recs


def _theta_brackets(results) -> dict[tuple, list]:
    out: dict[tuple, list] = {}
    for r in results:
        st = _state(r)
        key = (st["e"], st["mu"], st["h"])
        b = out.setdefault(key, [None, None])
        if r.get("state") == "stopped":
            b[0] = st["theta"] if b[0] is None else max(b[0], st["theta"])
        elif r.get("state") in ("steady", "accelerating"):
            b[1] = st["theta"] if b[1] is None else min(b[1], st["theta"])
    return out


# ---------------------------------------------------------------------------- figures
def plot_profiles(res: dict[str, Any] | None, state: dict[str, float], path: Path) -> Path:
    plt = flow_data.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(11, 3.6), sharey=True)
    if res is not None and res.get("profiles"):
        prof = res["profiles"]
        z = np.array(prof["z"], dtype=float) - 1.0
        for a, q in zip(ax, ("phi", "ux", "T")):
            m, s = flow_data.profile(prof, q)
            a.errorbar(m, z, xerr=s, fmt="o", ms=3, color="k", label=f"DEM ({res.get('state')})")
    weight = ((res or {}).get("derived") or {}).get("weight_pressure")
    for v in MODELS:
        c = COLOURS[v]
        pr = predict(v, state, weight)
        if pr is None:
            ax[0].plot([], [], color=c, label=f"model {v}: no steady flow")
            continue
        ls = ":" if v.endswith("shearRatio") else "-"   # drawn over their Table I twins
        for a, y in zip(ax, (pr.phi, pr.u, pr.Theta)):
            a.plot(y, pr.z, ls, color=c, label=f"model {v}")
    ax[0].set_xlabel("φ")
    ax[1].set_xlabel("u_x / √(g d)")
    ax[2].set_xlabel("T / (g d)")
    ax[0].set_ylabel("z / d above the base")
    ax[0].legend(fontsize=7)
    t = (f"chute θ = {state['theta']:g}°, h = {state['h']:g} d, e = {state['e']:g}, "
         f"μ = {state['mu']:g}: model zero Θ flux at base and surface")
    fig.suptitle(t + ("" if res is not None else " — no DEM data"), fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


FLOW_RULE_STYLES = (("paper", "-"), ("refit", "--"), ("stock", ":"), ("shearRatio", "-."))
"""Models drawn in the flow-rule figure and their line styles (refit-shearRatio is
refit's line: the closed form is Table I at r = 1)."""


def plot_flow_rule(results, e: float, mu: float, path: Path) -> Path:
    """Fr = ū/√(g cosθ h) against h: DEM points per θ and the model's (Fr ∝ h) lines."""
    plt = flow_data.pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4))
    sel = [r for r in results if _state(r)["e"] == e and _state(r)["mu"] == mu]
    thetas = sorted({_state(r)["theta"] for r in sel}) or [22.0, 24.0, 26.0]
    hs = np.linspace(5, 45, 30)
    for k, th in enumerate(thetas):
        col = f"C{k % 10}"
        pts = [(_state(r)["h"], dem_values(r).get("froude")) for r in sel
               if _state(r)["theta"] == th and r.get("state") == "steady"]
        pts = [(h, f) for h, f in pts if f is not None]
        if pts:
            ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts],
                        yerr=[p[1][1] or 0 for p in pts], fmt="o", color=col, label=f"DEM {th:g}°")
        for v, ls in FLOW_RULE_STYLES:
            fr = []
            for h in hs:
                pr = predict(v, {"theta": th, "h": h, "e": e, "mu": mu})
                fr.append(np.nan if pr is None else
                          pr.mean_u / math.sqrt(math.cos(math.radians(th)) * h))
            if np.any(np.isfinite(fr)):
                ax.plot(hs, fr, ls, color=col, lw=1, label=f"{th:g}°" if ls == "-" else None)
    for v, ls in FLOW_RULE_STYLES:
        ax.plot([], [], ls, color="grey", label=f"model {v}")
    ax.set_xlabel("h / d")
    ax.set_ylabel("Fr = ū / √(g h cos θ)")
    ax.set_yscale("log")
    ax.legend(fontsize=6, ncol=2)
    ax.set_title(f"flow rule, e = {e:g}, μ = {mu:g}" + ("" if sel else " — no DEM data"),
                 fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


def plot_h_stop(results, e: float, mu: float, path: Path) -> Path:
    """h_stop(θ): DEM brackets (stopped / flowing runs) and the models' θ_stop (vertical:
    the local model flows at every depth above θ_stop)."""
    plt = flow_data.pyplot()
    fig, ax = plt.subplots(figsize=(5, 4))
    sel = [r for r in results if _state(r)["e"] == e and _state(r)["mu"] == mu]
    for r in sel:
        s = _state(r)
        st = r.get("state")
        mk, col = (("x", "k") if st == "stopped" else ("o", "C3") if st == "steady" else ("^", "C4"))
        ax.plot(s["theta"], s["h"], mk, color=col)
    ax.plot([], [], "x", color="k", label="DEM stopped")
    ax.plot([], [], "o", color="C3", label="DEM steady")
    ax.plot([], [], "^", color="C4", label="DEM accelerating / other")
    for v in MODELS:
        c = COLOURS[v]
        ts, tm = theta_range(v, e, mu)
        lw = 3.0 if v.endswith("shearRatio") else 1.0       # under their Table I twins
        ax.axvline(ts, color=c, ls="-", lw=lw, alpha=0.6 if lw > 1 else 1.0, zorder=1 if lw > 1 else 2,
                   label=f"{v}: θ_stop = {ts:.1f}°")
        ax.axvline(tm, color=c, ls=":", lw=lw, alpha=0.6 if lw > 1 else 1.0, zorder=1 if lw > 1 else 2,
                   label=f"{v}: θ_max = {tm:.1f}°")
    ax.set_xlabel("θ (degrees)")
    ax.set_ylabel("h / d")
    ax.set_xlim(10, 35)
    ax.set_ylim(0, 1.1 * max([_state(r)["h"] for r in sel] + [40.0]))
    ax.legend(fontsize=6)
    ax.set_title(f"h_stop(θ), e = {e:g}, μ = {mu:g}" + ("" if sel else " — no DEM data"),
                 fontsize=9)
    out = save_figure(fig, path)
    plt.close(fig)
    return out


# ---------------------------------------------------------------------------- entry points
def report(*, figures: Path | None = FIGURE_DIR, data_dir: Path = DATA_DIR) -> list[Record]:
    from . import chute_foam
    res = load_dem(data_dir)
    recs = records(res)
    conv = chute_foam.load_convergence()
    recs += chute_foam.convergence_records(conv)
    if figures is not None:
        figures = Path(figures)
        if conv.get("series"):
            chute_foam.plot_convergence(conv, figures / "chute_openfoam_convergence.png")
        pairs = sorted({(_state(r)["e"], _state(r)["mu"]) for r in res}) or list(MODEL_PAIRS)
        for e, mu in pairs:
            plot_flow_rule(res, e, mu, figures / f"chute_flow_rule_e{e:g}_mu{mu:g}.png")
            plot_h_stop(res, e, mu, figures / f"chute_h_stop_e{e:g}_mu{mu:g}.png")
        steady = [r for r in res if r.get("profiles")]
        if steady:
            for r in steady:
                s = _state(r)
                plot_profiles(r, s, figures / f"chute_theta{s['theta']:g}_h{s['h']:g}"
                                              f"_e{s['e']:g}_mu{s['mu']:g}.png")
        else:
            s = {"theta": 25.0, "h": 20.0, "e": 0.9, "mu": 0.5}
            plot_profiles(None, s, figures / "chute_theta25_h20_e0.9_mu0.5.png")
    return recs


def run(*, progress: bool = True, figures: Path | None = FIGURE_DIR,
        foam: bool = True) -> list[Record]:
    """The OpenFOAM 1-D chute verification series (:func:`chute_foam.run_series`: paper,
    refit and stock, ~50 min on two loaded cores), then :func:`report`. The model side
    needs no runs (closed form); the DEM chute campaign is run by ``mkt dem`` and
    committed."""
    if foam:
        from . import chute_foam
        chute_foam.run_series(progress=progress)
    return report(figures=figures)


def summary(recs: list[Record]) -> str:
    lines = []
    if not any(r.dem is not None for r in recs):
        lines.append("chute: no DEM data (dem_calibration/data/validation/chute has no "
                     "finished result): model curves only")
    pairs = sorted({(r.state["e"], r.state["mu"]) for r in recs}) or list(MODEL_PAIRS)
    for e, mu in pairs:
        for v in RECORD_MODELS:
            ts, tm = theta_range(v, e, mu)
            lines.append(f"chute {v:6s} e={e:g} mu={mu:g}: steady uniform flow for "
                         f"{ts:.2f} deg < theta < {tm:.2f} deg at every depth (no h_stop(theta))")
    for v in RECORD_MODELS:
        fl = [r for r in recs if r.model == v and r.quantity == "flows" and r.dem is not None]
        if fl:
            agree = sum(1 for r in fl if r.prediction == r.dem)
            lines.append(f"chute {v:6s}: flow state agrees with DEM in {agree}/{len(fl)} runs")
    return "\n".join(lines) + "\n"


CHECK_MODELS = ("paper", "refit", "stock", "shearRatio", "refit-shearRatio",
                "shearRatioRoughSpheres")
CHECK_PHI, CHECK_U, CHECK_HSTOP = 0.015, 0.15, 0.10
"""The chute checks where DEM flows steadily (docs/validation.md § 3.2): core φ within
0.015, ū within 15 %, h_stop(θ) within 10 %."""


def h_stop_brackets(results) -> dict[tuple, tuple[float | None, float | None]]:
    """DEM h_stop per (e, μ, θ): (largest stopped h, smallest flowing h — steady or
    accelerating), None where the runs do not bracket it."""
    out: dict[tuple, list] = {}
    for r in results:
        s = _state(r)
        b = out.setdefault((s["e"], s["mu"], s["theta"]), [None, None])
        if r.get("state") == "stopped":
            b[0] = s["h"] if b[0] is None else max(b[0], s["h"])
        elif r.get("state") in ("steady", "accelerating"):
            b[1] = s["h"] if b[1] is None else min(b[1], s["h"])
    return {k: (v[0], v[1]) for k, v in out.items()}


def model_h_stop(variant: str, e: float, mu: float, theta: float) -> str:
    """The model's h_stop(θ) in words: the local model has none (module doc)."""
    ts, tm = theta_range(variant, e, mu)
    if theta <= ts:
        return f"∞ (θ < θ_stop = {ts:.2f}°: no steady flow at any depth)"
    if theta >= tm:
        return f"none (θ > θ_max = {tm:.2f}°: no steady flow at any depth)"
    return "0 (steady at every depth)"


def checks_markdown(results: list[dict[str, Any]] | None = None,
                    recs: list[Record] | None = None) -> str:
    """The chute checks as the markdown tables of docs/validation.md: per DEM run that
    flows steadily, core φ (difference), ū and T_core (relative) per model; then
    h_stop(θ) of DEM and of the models at the angles where DEM flows steadily."""
    results = load_dem() if results is None else results
    recs = records(results, CHECK_MODELS) if recs is None else recs
    models = [m for m in CHECK_MODELS if any(r.model == m for r in recs)]
    by = {(r.model, r.quantity, r.state.get("theta"), r.state["h"], r.state["e"],
           r.state["mu"]): r for r in recs}
    lines = ["| DEM run: θ, h/d, e, μ | DEM core φ, ū, T | model | φ − φ_DEM | ū | T_core |",
             "|---|---|---|---|---|---|"]
    steady = [r for r in results if r.get("state") == "steady"]
    for res in steady:
        s = _state(res)
        key = (s["theta"], s["h"], s["e"], s["mu"])
        dv = dem_values(res)
        first = True
        for m in models:
            fl = by.get((m, "flows") + key)
            head = (f"{s['theta']:g}°, {s['h']:g}, {s['e']:g}, {s['mu']:g}",
                    f"{dv['phi_core'][0]:.4f}, {dv['u_mean'][0]:.3f} ± {dv['u_mean'][1]:.3f}, "
                    f"{dv['T_core'][0]:.4f}") if first else ("", "")
            first = False
            if fl is None or fl.prediction == 0.0:
                lines.append(f"| {head[0]} | {head[1]} | {m} | no steady flow ✗ | ✗ | — |")
                continue
            ph, u, T = (by[(m, q) + key] for q in ("phi_core", "u_mean", "T_core"))
            dphi = ph.prediction - ph.dem
            lines.append(
                f"| {head[0]} | {head[1]} | {m} | {dphi:+.4f}{'' if abs(dphi) <= CHECK_PHI else ' ✗'} | "
                f"{100 * u.rel_error:+.1f} %{'' if abs(u.rel_error) <= CHECK_U else ' ✗'} | "
                f"{100 * T.rel_error:+.0f} % |")
    lines += ["", "| θ, e, μ | DEM h_stop/d (stopped < h_stop < flowing) | " +
              " | ".join(models) + " |", "|---|---|" + "---|" * len(models)]
    br = h_stop_brackets(results)
    for (e, mu, th) in sorted({(_state(r)["e"], _state(r)["mu"], _state(r)["theta"])
                               for r in steady}):
        lo, hi = br.get((e, mu, th), (None, None))
        dem = (f"{lo:g} < h_stop < {hi:g}" if lo is not None and hi is not None else
               f"< {hi:g} (no stopped run)" if hi is not None else "—")
        lines.append(f"| {th:g}°, {e:g}, {mu:g} | {dem} | " +
                     " | ".join(model_h_stop(m, e, mu, th) for m in models) + " |")
    return "\n".join(lines) + "\n"


def shear_ratio_survey(results: list[dict[str, Any]] | None = None,
                       lid: float = 1.0) -> list[dict[str, Any]]:
    """Where the shearRatio option acts in a chute: the BVP (:func:`bvp.chute`) of each
    flowing DEM run (steady, accelerating or not settled, with profiles) for ``paper``
    and ``shearRatio``, with Θ at the base fixed to the DEM's T in the first bin above
    the base plane with φ ≥ 0.9 of the core's (not mixed with the base layer) and a lid of ``lid`` d of the layer's weight (the free surface is
    singular, module doc), carrying the DEM layer's weight. Not part of the report
    (~2 s per run). Returns per run: r's minimum and where (z/h), the fraction of the
    depth with r < 1, and the option's effect on core φ, ū and core T
    (shearRatio − paper)."""
    results = load_dem() if results is None else results
    out = []
    for res in results:
        if res.get("state") not in ("steady", "accelerating", "not settled") or \
                not res.get("profiles"):
            continue
        s = _state(res)
        prof = res["profiles"]
        z = np.array(prof["z"], dtype=float) - 1.0
        T, _ = flow_data.profile(prof, "T")
        phi, _ = flow_data.profile(prof, "phi")
        core = dem_values(res).get("phi_core")
        weight = (res.get("derived") or {}).get("weight_pressure")
        if core is None or weight is None:
            continue
        # the first bin above the base plane that is not part of the base layer
        ok = np.nonzero((z >= 0.0) & np.isfinite(T) & (phi >= 0.9 * core[0]))[0]
        if not ok.size:
            continue
        Tb = float(T[ok[0]])
        row: dict[str, Any] = {"state": s, "dem_state": res.get("state"), "Theta_base": Tb}
        prs = {}
        for v in ("paper", "shearRatio"):
            m = bvp.material(v, s["e"], s["mu"], d=1.0, rho_s=1.0)
            ph = bvp.phi_theta(m, s["theta"])
            if ph is None:
                break
            c = math.cos(math.radians(s["theta"]))
            h = weight / (ph * c)
            try:
                prs[v] = bvp.chute(m, h - lid, s["theta"], g=1.0, p_top=ph * c * lid,
                                   Theta_base=Tb, tol=1e-5)
            except ValueError as exc:
                row[f"{v}_error"] = str(exc)[:80]
        if len(prs) == 2:
            a, b = prs["paper"], prs["shearRatio"]
            m = bvp.material("shearRatio", s["e"], s["mu"], d=1.0, rho_s=1.0)
            r = bvp.shear_ratio(m, b.phi, b.Theta, b.gamma_dot)
            k = int(np.argmin(r))
            row.update({"r_min": float(r[k]), "z_over_h_at_r_min": float(b.z[k] / b.z[-1]),
                        "depth_fraction_r_below_1": float(np.trapezoid(
                            (r < 1.0).astype(float), b.z) / (b.z[-1] - b.z[0])),
                        "d_phi_core": b.core(b.phi) - a.core(a.phi),
                        "rel_d_u_mean": b.mean_u / a.mean_u - 1.0,
                        "rel_d_T_core": b.core(b.Theta) / a.core(a.Theta) - 1.0,
                        "paper_u_mean": a.mean_u, "paper_T_core": a.core(a.Theta)})
        out.append(row)
    return out
