"""0-D homogeneous cooling through the real RAS models in OpenFOAM, against the ODE.

The case is ``tutorials/homogeneousShear`` (twoPhaseEulerFoam; one disconnected
1 × 1 × 4-cell block per φ, periodic in x, zero-gradient Θ at the walls), run in a
temporary copy with the walls and both phases at rest (U = 0, so γ̇ = 0, no
production, no slip), a uniform initial Θ0 and no gravity: every cell holds the same
homogeneous state and only Θ(t) evolves, by the model's own Θ equation

    1.5 φ ρs (Θ^{n+1} − Θ^n)/Δt = −(max(gammaCoeff, 0) + 3 K) Θ^{n+1} − min(gammaCoeff, 0) Θ^n

(Euler implicit where Γ dissipates, explicit where it is a gain — gammaCoeff < 0 only
with ``shearRatioRoughSpheres`` and spin much hotter than translation, the RAS model's
``fvm::SuSp``; gammaCoeff = Γ/Θ evaluated with the old Θ, 3K the drag damping J1,
K the drag coefficient; the drag production J2 ∝ |U − Uc|² is zero).  The same
discrete map with Γ from :mod:`mkt.model` (``paper``, ``refit``) or from the Lun
dissipation with the stock model's g0 (``stock``: SinclairJackson, alphaMax 0.62, as
the stock bed) is the ODE "with the same time discretisation"; the closed form
(Haff's law, :mod:`mkt.validation.cooling`) is approached at first order in Δt
(refinement study).

The gas does not matter: its viscosity is the tutorial's 1e-12 Pa s, so K = 18 μg φ/d²
(SchillerNaumann at Re → 0) ≈ 2e-5 φ kg/(m³ s) and 3K/gammaCoeff ≤ 2e-9 (stored as
``drag_over_dissipation``); the ODE carries the term anyway.

``shearRatioRoughSpheres`` (beyond the paper; docs/model.md "Unsheared states with
spin") carries the rotational temperature Θ_r, started at Θ_r0 = RHO0_SPIN Θ0 (or the
``rho0`` of a run); its
step in the RAS model (ChialvoSundaresanModel::solveThetaR) is, with Gamma_r of the
closures at (Θ^n, Θ_r^n),

    1.5 φ ρs (Θ_r^{n+1} − Θ_r^n)/Δt = −(k + 10 K) Θ_r^{n+1} + k Θ_r^n − Gamma_r,
    k = max(Gamma_rCoeff, max(Gamma_r, 0)/(Θ_r^n + 1e-6))

(Gamma_r linearised about Θ_r^n with the larger of the table's slope, the secant to
the spin balance ρ0 and the Picard loss coefficient: k ≥ 0, and a step moves Θ_r
towards ρ0 Θ without crossing it at any Δt; until
2026-12-24 the gain was explicit, ``explicit_spin_gain``; 10 K the gas damping of spin,
docs/model.md), and Θ's gammaCoeff takes Θ_r^n; the discrete map :func:`discrete_ode`
replicates both.

Drag-only relaxation: e = 1, μ = 0 (no dissipation in either model) and μg = 1e-3 Pa s:
Θ = Θ0 exp(−2 K t/(φ ρs)) = Θ0 exp(−36 μg t/(ρs d²)), the same for every φ.
"""
from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from .. import model, stock
from ..dem.inputs import REPO_ROOT
from ..fileio import atomic_write_text
from .records import Record

RHO_S, D = 2500.0, 1e-3          # the tutorial's particles [kg/m³], [m]
MU_GAS = 1e-12                   # the tutorial's gas viscosity [Pa s]
MU_GAS_DRAG = 1e-3               # for the drag-only relaxation
THETA0 = 0.01                    # initial Θ [m²/s²]
PHIS = (0.05, 0.1, 0.2, 0.3, 0.4, 0.5)
NZ = 4
STEPS = 200                      # time steps of the standard runs
WRITES = 10
RESULT_FILE = REPO_ROOT / "dem_calibration" / "data" / "validation" / "cooling_openfoam.json"
TOL = 1e-6
RUNS = ([("paper", e, mu) for e in (0.7, 0.9) for mu in (0.0, 0.5)]
        + [("refit", e, mu) for e in (0.7, 0.9) for mu in (0.0, 0.5)]
        + [("shearRatio", e, mu) for e in (0.7, 0.9) for mu in (0.0, 0.5)]
        + [("shearRatioRoughSpheres", e, mu) for e in (0.7, 0.9) for mu in (0.1, 0.5)]
        + [("stock", e, 0.0) for e in (0.7, 0.9)])

SHEAR_CORRECTION = {"paper": "none", "refit": "none", "shearRatio": "shearRatio",
                    "shearRatioRoughSpheres": "shearRatioRoughSpheres"}
"""The ``shearCorrection`` each ChialvoSundaresan model runs with (written explicitly
into the case, so the results do not depend on the default)."""


def drag_K(phi: np.ndarray | float, mu_gas: float) -> np.ndarray:
    """SchillerNaumann drag coefficient at zero slip, K = 0.75·24·μg φ/d² [kg/(m³ s)]."""
    return 18.0 * mu_gas * np.asarray(phi, dtype=float) / D ** 2


SPIN = model.SHEAR_CORRECTION_SPIN
RHO0_SPIN = 1.0                  # Θ_r0/Θ0 of the spin runs (equipartition, as the DEM)
THETA_SMALL = 1e-6               # the RAS model's ThetaSmall [m²/s²]


def gamma_coeff(name: str, phi: np.ndarray, theta: np.ndarray, e: float, mu: float,
                theta_r: np.ndarray | None = None) -> np.ndarray:
    """Γ/Θ [kg/(m³ s)] of model ``name`` at γ̇ = 0 (what the RAS model's gammaCoeff is;
    ``theta_r`` for shearRatioRoughSpheres)."""
    return _closures(name, phi, theta, e, mu, theta_r)[0]


def _closures(name: str, phi: np.ndarray, theta: np.ndarray, e: float, mu: float,
              theta_r: np.ndarray | None = None
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(gammaCoeff, Gamma_r, Gamma_rCoeff) of model ``name`` at γ̇ = 0."""
    from .cooling import STOCK_ALPHA_MAX, params_for
    phi = np.asarray(phi, dtype=float)
    theta = np.asarray(theta, dtype=float)
    if name in SHEAR_CORRECTION:
        spin = {}
        if name == SPIN:
            from ..rough_spheres import rotation_table
            spin = {"Theta_r": theta_r, "rotation": rotation_table(e, mu)}
        st = model.source_terms(phi, theta, 0.0, e, mu, D, RHO_S,
                                params_for("refit" if name == "refit" else "paper"),
                                shearCorrection=SHEAR_CORRECTION[name], **spin)
        return np.asarray(st.gammaCoeff), np.asarray(st.Gamma_r), np.asarray(st.Gamma_rCoeff)
    if name == "stock":
        g = stock.g0_SinclairJackson(phi, STOCK_ALPHA_MAX)
        return (RHO_S / D * model.K(phi, e, g) * np.sqrt(theta), np.zeros_like(phi),
                np.zeros_like(phi))
    raise ValueError(f"model = {name!r} is unknown: valid are paper, refit, shearRatio, "
                     f"{SPIN}, stock")


def discrete_ode(name: str, phi: np.ndarray, e: float, mu: float, dt: float, n: int,
                 mu_gas: float = MU_GAS, theta0: float = THETA0, *,
                 rotational: bool = False, rho0: float = RHO0_SPIN,
                 implicit_gain: bool = False, explicit_spin_gain: bool = False
                 ) -> np.ndarray:
    """Θ after each of n Euler-implicit steps (lagged gammaCoeff), shape (n + 1, len(phi));
    with ``rotational`` (shearRatioRoughSpheres only) Θ_r instead, stepped as the module
    doc says, from Θ_r0 = rho0 Θ0. ``implicit_gain``: a negative gammaCoeff implicit too
    (the Sp(−gammaCoeff) the RAS model had before 2026-12-24; a negative control).
    ``explicit_spin_gain``: Θ_r's loss implicit (Picard) and its gain explicit, the step
    the RAS model had until 2026-12-24 (a negative control: it overshoots the spin
    balance where Δt ∂Γ_r/∂Θ_r / (1.5 φ ρs) > 2)."""
    phi = np.asarray(phi, dtype=float)
    out = np.empty((n + 1, len(phi)))
    th = np.full(len(phi), theta0)
    tr = np.full(len(phi), rho0 * theta0)
    out[0] = tr if rotational else th
    K = drag_K(phi, mu_gas)
    c = 1.5 * phi * RHO_S
    for k in range(n):
        gc, gr, grp = _closures(name, phi, th, e, mu, tr if name == SPIN else None)
        if implicit_gain:
            th = th / (1.0 + dt * (gc + 3.0 * K) / c)
        else:
            th = (th - dt * np.minimum(gc, 0.0) * th / c) \
                / (1.0 + dt * (np.maximum(gc, 0.0) + 3.0 * K) / c)
        if name == SPIN and explicit_spin_gain:
            loss = np.maximum(gr, 0.0) / (tr + THETA_SMALL)
            tr = np.maximum((tr - dt * np.minimum(gr, 0.0) / c)
                            / (1.0 + dt * (loss + 10.0 * K) / c), 0.0)
        elif name == SPIN:
            # Γ_r linearised about Θ_r^n with k = max(∂Γ_r/∂Θ_r, Picard loss) implicit
            # (ChialvoSundaresanModel::solveThetaR)
            kr = np.maximum(grp, np.maximum(gr, 0.0) / (tr + THETA_SMALL))
            tr = np.maximum((tr + dt * (kr * tr - gr) / c)
                            / (1.0 + dt * (kr + 10.0 * K) / c), 0.0)
        out[k + 1] = tr if rotational else th
    return out


# --------------------------------------------------------------------------- OpenFOAM
def _prepare(case: Path, name: str, e: float, mu: float, mu_gas: float, dt: float, n: int,
             writes: int, rho0: float = RHO0_SPIN) -> list[str]:
    """Copy the tutorial into ``case`` at rest with Θ0; returns the Allrun arguments."""
    from ..params import load as _load  # noqa: F401  (params_for reads the refit)
    from ..verify import _coeffs_body
    from .cooling import params_for

    src = REPO_ROOT / "tutorials" / "homogeneousShear"
    shutil.copytree(src, case, ignore=shutil.ignore_patterns("0", "[1-9]*", "log.*",
                                                             "polyMesh", "postProcessing"))
    allrun = case / "Allrun"
    allrun.write_text(allrun.read_text().replace("\nUw=1 ", "\nUw=0 "))
    for ph in ("particles", "air"):
        f = case / "0.orig" / f"U.{ph}"
        f.write_text(re.sub(r"uniform \(-?1 0 0\)", "uniform (0 0 0)", f.read_text()))
    f = case / "0.orig" / "Theta.particles"
    # OpenFOAM adds a field file's referenceLevel (the tutorial's 1e-4) to the internal
    # field it reads: drop it, so that the solver starts from Θ0 exactly
    t = re.sub(r"internalField\s+uniform [^;]+;", f"internalField   uniform {THETA0!r};",
               f.read_text())
    f.write_text(re.sub(r"\n\s*referenceLevel[^;]*;", "", t))
    f = case / "constant" / "thermophysicalProperties.air"
    f.write_text(re.sub(r"mu\s+1e-12;", f"mu          {mu_gas!r};", f.read_text()))
    cd = case / "system" / "controlDict"
    text = cd.read_text()
    text = re.sub(r"writeControl\s+[^;]+;", "writeControl    timeStep;", text)
    text = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval   {n // writes};", text)
    text = re.sub(r"purgeWrite\s+[^;]+;", "purgeWrite      0;", text)
    text = re.sub(r"timePrecision\s+[^;]+;", "timePrecision   12;", text)
    text = re.sub(r"\ndeltaT\s+[^;]+;", f"\ndeltaT          {dt!r};", text)
    cd.write_text(text)
    if name == "stock":
        tp = case / "constant" / "turbulenceProperties.particles.kineticTheory"
        t = tp.read_text()
        t = re.sub(r"radialModel\s+\w+;", "radialModel             SinclairJackson;", t)
        t = re.sub(r"alphaMax\s+[0-9.]+;", "alphaMax                0.62;", t)
        t = re.sub(r"alphaMinFriction\s+[0-9.]+;", "alphaMinFriction        0.61;", t)
        tp.write_text(t)
        model_name = "kineticTheory"
    else:
        model_name = "ChialvoSundaresan"
        tp = case / "constant" / "turbulenceProperties.particles.ChialvoSundaresan"
        t = tp.read_text()
        t = re.sub(r"(\n(\s*)conductivityCorrection\s+\w+;)",
                   rf"\1\n\2shearCorrection         {SHEAR_CORRECTION[name]};", t, count=1)
        if name == "refit":
            body = "\n".join("        " + ln for ln in
                             _coeffs_body(params_for("refit"), None).splitlines())
            t = t.replace(
                "        // the other constants default to the paper (`mkt tables` writes them)",
                body)
        if f"shearCorrection         {SHEAR_CORRECTION[name]};" not in t:
            raise RuntimeError(f"{tp}: no conductivityCorrection entry to put shearCorrection after")
        if name == SPIN:
            from ..tables import rotation_table_entry
            table = "\n".join("        " + ln for ln in rotation_table_entry(e, mu).splitlines())
            t = t.replace(f"shearCorrection         {SPIN};",
                          f"shearCorrection         {SPIN};\n{table}", 1)
            f = case / "0.orig" / "Theta_r.particles"
            th = (case / "0.orig" / "Theta.particles").read_text()
            f.write_text(re.sub(r"internalField\s+uniform [^;]+;",
                                f"internalField   uniform {rho0 * THETA0!r};",
                                th.replace("Theta.particles", "Theta_r.particles")))
        tp.write_text(t)
    return ["-family", "twoPhaseEuler", "-model", model_name, "-e", repr(e), "-mu", repr(mu),
            "-phi", " ".join(repr(p) for p in PHIS), "-endTime", repr(n * dt),
            "-deltaT", repr(dt)]


def run_openfoam(name: str, e: float, mu: float, dt: float, n: int, *,
                 mu_gas: float = MU_GAS, writes: int = WRITES,
                 workdir: Path | None = None, rho0: float = RHO0_SPIN) -> dict[str, Any]:
    """Run one 0-D case; returns times [s] and Θ per block (mean of its cells) and the
    relative spread of Θ over a block's cells."""
    from foamlib import FoamFieldFile

    from ..verify import runner

    runner.plugin_library("twoPhaseEuler")
    with tempfile.TemporaryDirectory(prefix="mkt-cooling-0d-", dir=workdir) as tmp:
        case = Path(tmp) / "case"
        args = _prepare(case, name, e, mu, mu_gas, dt, n, writes, rho0)
        env = runner.openfoam_env()
        env["MKT_PLATFORM"] = str(runner.platform_dir())
        env["PWD"] = str(case)
        t0 = time.perf_counter()
        r = subprocess.run(["bash", str(case / "Allrun"), *args], cwd=case, env=env,
                           capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if r.returncode != 0:
            raise RuntimeError(f"0-D cooling run ({name}, e = {e}, mu = {mu}) failed:\n"
                               f"{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
        times = sorted((float(p.name), p.name) for p in case.iterdir()
                       if p.is_dir() and re.fullmatch(r"[0-9.eE+-]+", p.name))
        t_list, th_list, tr_list, spread = [], [], [], 0.0

        def block_means(path: Path) -> tuple[np.ndarray, float]:
            v = np.asarray(FoamFieldFile(path).internal_field, dtype=float)
            if v.ndim == 0:
                v = np.full(len(PHIS) * NZ, float(v))
            v = v.reshape(len(PHIS), NZ)
            m, span = v.mean(axis=1), v.max(1) - v.min(1)
            # relative spread of each block; a block that is 0 throughout (Θ_r from
            # rest) has none
            rel = np.divide(span, m, out=np.where(span > 0, np.inf, 0.0), where=m != 0)
            return m, float(np.max(rel))

        for t, tn in times:
            m, sp = block_means(case / tn / "Theta.particles")
            t_list.append(t)
            th_list.append(m)
            spread = max(spread, sp)
            if (case / tn / "Theta_r.particles").exists():
                m, sp = block_means(case / tn / "Theta_r.particles")
                tr_list.append(m)
                spread = max(spread, sp)
    out = {"t": np.array(t_list), "Theta": np.array(th_list), "spread": spread,
           "wall_time_s": wall}
    if tr_list:
        out["Theta_r"] = np.array(tr_list)
    return out


def check_run(name: str, e: float, mu: float, dt: float, n: int, *,
              mu_gas: float = MU_GAS, writes: int = WRITES,
              rho0: float = RHO0_SPIN) -> dict[str, Any]:
    """OpenFOAM against the discrete ODE (same Δt) and against the closed form; ``rho0``
    = Θ_r0/Θ0 of a shearRatioRoughSpheres run."""
    if not (rho0 >= 0.0 and math.isfinite(rho0)):
        raise ValueError(f"rho0 = {rho0!r} is outside the valid range [0, inf)")
    of = run_openfoam(name, e, mu, dt, n, mu_gas=mu_gas, writes=writes, rho0=rho0)
    phi = np.array(PHIS)
    ode = discrete_ode(name, phi, e, mu, dt, n, mu_gas, rho0=rho0)
    idx = np.rint(of["t"] / dt).astype(int)
    ref = ode[idx]
    dev = np.abs(of["Theta"] - ref) / ref
    gc = gamma_coeff(name, phi, np.full(len(phi), THETA0), e, mu,
                     np.full(len(phi), rho0 * THETA0) if name == SPIN else None)
    out = {"model": name, "e": e, "mu": mu, "dt": dt, "steps": n, "mu_gas": mu_gas,
           "rho0": rho0 if name == SPIN else None,
           "phi": list(PHIS), "t": of["t"].tolist(), "Theta_openfoam": of["Theta"].tolist(),
           "Theta_ode": ref.tolist(), "max_rel_dev": dev.max(axis=0).tolist(),
           "cell_spread": of["spread"], "wall_time_s": of["wall_time_s"],
           "drag_over_dissipation": (3 * drag_K(phi, mu_gas) / np.maximum(gc, 1e-300)).tolist()}
    if name == SPIN:
        if "Theta_r" not in of:
            raise RuntimeError(f"0-D cooling run ({name}): no Theta_r.particles written")
        ref_r = discrete_ode(name, phi, e, mu, dt, n, mu_gas, rotational=True,
                             rho0=rho0)[idx]
        out["Theta_r_openfoam"] = of["Theta_r"].tolist()
        out["Theta_r_ode"] = ref_r.tolist()
        dr = np.abs(of["Theta_r"] - ref_r)        # relative where Θ_r > 0 (rho0 = 0 starts at 0)
        rel_r = np.divide(dr, ref_r, out=np.where(dr == 0, 0.0, np.inf), where=ref_r > 0)
        out["max_rel_dev_Theta_r"] = rel_r.max(0).tolist()
    if gc.max() > 0:
        t_end = float(of["t"][-1])
        s = (of["Theta"][-1] ** -0.5 - THETA0 ** -0.5) / t_end       # 1/m
        out["s_star_openfoam"] = (s * D).tolist()
        if name != SPIN:           # the two-temperature closure has no closed form
            from .cooling import s_star
            exact = np.array([s_star(name, p, e, mu) for p in PHIS])
            out["s_star_closed_form"] = exact.tolist()
    else:  # drag only: closed form exp(-2 K t/(phi rho_s))
        K = drag_K(phi, mu_gas)
        closed = THETA0 * np.exp(-2.0 * K[None, :] * of["t"][:, None] / (phi * RHO_S))
        out["Theta_closed_form"] = closed.tolist()
        out["max_rel_dev_closed_form"] = (np.abs(of["Theta"] - closed) / closed).max(0).tolist()
    return out


def run_all(progress: bool = True, out: Path = RESULT_FILE) -> dict[str, Any]:
    """Every 0-D case (RUNS, the drag-only relaxations, a Δt refinement); results written
    atomically to ``out`` (committed)."""
    from .cooling import s_star
    res: dict[str, Any] = {"schema": "mkt.validation.cooling.openfoam/1",
                           "theta0": THETA0, "rho_s": RHO_S, "d": D, "tolerance": TOL,
                           "cooling": [], "drag_only": [], "refinement": []}
    t0 = time.perf_counter()
    for name, e, mu in RUNS:
        # the time scale (for the spin closure that of GD, the same order)
        smax = max(s_star(name if name != SPIN else "GD", p, e, mu) for p in PHIS) / D
        t_end = 2.0 * THETA0 ** -0.5 / smax            # fastest block: T^-1/2 tripled
        r = check_run(name, e, mu, t_end / STEPS, STEPS)
        res["cooling"].append(r)
        if progress:
            print(f"0-D cooling {name} e={e} mu={mu}: max rel dev vs ODE "
                  f"{max(r['max_rel_dev']):.2e} ({r['wall_time_s']:.1f} s)", flush=True)
    for name in ("paper", "stock"):
        r = check_run(name, 1.0, 0.0, 1e-3, STEPS, mu_gas=MU_GAS_DRAG)
        res["drag_only"].append(r)
        if progress:
            print(f"0-D drag-only {name}: vs discrete {max(r['max_rel_dev']):.2e}, vs closed "
                  f"form {max(r['max_rel_dev_closed_form']):.2e}", flush=True)
    # Δt refinement against the closed form: paper, e = 0.9, mu = 0
    smax = max(s_star("paper", p, 0.9, 0.0) for p in PHIS) / D
    t_end = 2.0 * THETA0 ** -0.5 / smax
    for n in (50, 100, 200, 400):
        r = check_run("paper", 0.9, 0.0, t_end / n, n, writes=1)
        exact = np.array([THETA0 * (1 + THETA0 ** 0.5 * s_star("paper", p, 0.9, 0.0) / D
                                    * t_end) ** -2 for p in PHIS])
        err = np.abs(np.array(r["Theta_openfoam"][-1]) - exact) / exact
        res["refinement"].append({"steps": n, "dt": t_end / n, "max_rel_err_closed_form":
                                  float(err.max()), "max_rel_dev_ode": max(r["max_rel_dev"])})
    ref = res["refinement"]
    res["observed_order"] = [math.log2(a["max_rel_err_closed_form"] / b["max_rel_err_closed_form"])
                             for a, b in zip(ref, ref[1:])]
    # drag-only relaxation: Δt refinement against exp(-2 K t/(phi rho_s)) over 0.2 s, and
    # the Richardson extrapolation of the two finest runs (first order)
    finals = []
    for n in (50, 100, 200, 400):
        r = check_run("paper", 1.0, 0.0, 0.2 / n, n, mu_gas=MU_GAS_DRAG, writes=1)
        finals.append(np.array(r["Theta_openfoam"][-1]))
        res["drag_refinement"] = res.get("drag_refinement", []) + [
            {"steps": n, "dt": 0.2 / n,
             "max_rel_err_closed_form": max(r["max_rel_dev_closed_form"]),
             "max_rel_dev_ode": max(r["max_rel_dev"])}]
    exact = THETA0 * np.exp(-2.0 * drag_K(np.array(PHIS), MU_GAS_DRAG) * 0.2
                            / (np.array(PHIS) * RHO_S))
    rich = 2.0 * finals[-1] - finals[-2]
    res["drag_richardson_max_rel_err"] = float(np.max(np.abs(rich - exact) / exact))
    dr = res["drag_refinement"]
    res["drag_observed_order"] = [math.log2(a["max_rel_err_closed_form"]
                                            / b["max_rel_err_closed_form"])
                                  for a, b in zip(dr, dr[1:])]
    res["wall_time_s"] = time.perf_counter() - t0
    atomic_write_text(out, json.dumps(res, indent=1) + "\n")
    return res


def load_records(path: Path = RESULT_FILE) -> list[Record]:
    """Records of the committed 0-D results: OpenFOAM against the discrete ODE (quantity
    ``Theta_0D_max_rel_dev``; prediction = the deviation, no DEM), OpenFOAM's cooling rate
    against DEM where a DEM point exists, and the drag-only relaxation against its closed
    form."""
    if not Path(path).exists():
        return []
    from .cooling import load_dem
    res = json.loads(Path(path).read_text())
    dem = {(p["state"]["phi"], p["state"]["e"], p["state"]["mu"]): p for p in load_dem()}
    out = []
    for r in res["cooling"]:
        for i, phi in enumerate(r["phi"]):
            state = {"phi": phi, "e": r["e"], "mu": r["mu"], "dt": r["dt"]}
            out.append(Record("cooling", r["model"], "Theta_0D_max_rel_dev_vs_ODE", state,
                              None, None, r["max_rel_dev"][i], None))
            p = dem.get((phi, r["e"], r["mu"]))
            out.append(Record.compare("cooling", r["model"], "s_star_openfoam", state,
                                      p["s_star"] if p else None,
                                      p["s_star_se"] if p else None, r["s_star_openfoam"][i]))
    for r in res["drag_only"]:
        for i, phi in enumerate(r["phi"]):
            state = {"phi": phi, "e": 1.0, "mu": 0.0, "mu_gas": r["mu_gas"], "dt": r["dt"]}
            out.append(Record("cooling", r["model"], "Theta_drag_only_max_rel_dev_vs_closed_form",
                              state, None, None, r["max_rel_dev_closed_form"][i], None))
            out.append(Record("cooling", r["model"], "Theta_drag_only_max_rel_dev_vs_ODE",
                              state, None, None, r["max_rel_dev"][i], None))
    return out
