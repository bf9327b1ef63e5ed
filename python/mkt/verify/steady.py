"""The dynamic check: homogeneous simple shear through the real RAS model.

``tutorials/homogeneousShear`` (its own Allrun, run in a temporary copy; solver
twoPhaseEulerFoam or reactingTwoPhaseEulerFoam): one
disconnected Couette cell per volume fraction, periodic in the flow direction x,
moving walls ±1 m/s at z = 0, 0.02 m for both phases (γ̇ = 100 1/s), no gravity,
uniform φ, a gas of negligible viscosity (drag ~1e-8 of the dissipation), Θ solved
to steady state by the model's own transport equation (equilibrium off) over 300
strain units. The linear velocity profile with uniform Θ, φ and viscosity is an
exact solution of the discrete equations (see the tutorial's README), so every cell
of a block holds the homogeneous state.

Compared with :func:`mkt.model.steady_shear` (regularised, as the CFD closures):
T (from Theta.particles), p (the model's ps field) and τ/p with τ = ρs nut γ̇ (nut
and γ̇ the model's fields; in simple shear the stress ρs ν 2 dev(D) has the shear
component ρs ν γ̇).
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from .. import model
from ..params import Parameters
from . import compare as cmp
from . import points as pts_mod
from . import runner

TOL_STEADY = 1e-6
REASON_STEADY = ("steady state of the transport equation (time-converged over 300 strain "
                 "units; drag damping ~1e-8, alpha drift ~1e-9, amplified in p near phic); "
                 "measured max 8.1e-7 (p, mu = 1, phi = 0.58) over the full set")
RHO_S, D, GAMMA_DOT = 2500.0, 1e-3, 100.0
NZ = 4


def _read(case: Path, time_name: str, name: str) -> np.ndarray:
    from foamlib import FoamFieldFile

    f = FoamFieldFile(case / time_name / name)
    v = np.asarray(f.internal_field, dtype=np.float64)
    return v


def _latest_times(case: Path) -> list[str]:
    times = []
    for p in case.iterdir():
        try:
            t = float(p.name)
        except ValueError:
            continue
        if p.is_dir() and t > 0:
            times.append((t, p.name))
    return [n for _, n in sorted(times)]


def run_case(work: Path, phis, e: float, mu: float, coeffs_body: str | None,
             end_time: float = 3.0, family: str = "twoPhaseEuler") -> dict[str, np.ndarray]:
    """Run the tutorial for one (e, μ) with one block per φ; return per-block values."""
    src = runner.repo_root() / "tutorials" / "homogeneousShear"
    case = work / f"{family}_e{e:g}_mu{mu:g}"
    shutil.copytree(src, case, ignore=shutil.ignore_patterns("0", "[1-9]*", "log.*",
                                                             "polyMesh", "postProcessing"))
    if coeffs_body is not None:
        tp = case / "constant" / "turbulenceProperties.particles.ChialvoSundaresan"
        text = tp.read_text()
        body = "\n".join("        " + ln for ln in coeffs_body.splitlines())
        text = text.replace("        // the other constants default to the paper (`mkt tables` writes them)",
                            body)
        tp.write_text(text)
    env = runner.openfoam_env()
    env["MKT_PLATFORM"] = str(runner.platform_dir())
    env["PWD"] = str(case)
    r = subprocess.run(["bash", str(case / "Allrun"), "-family", family,
                        "-model", "ChialvoSundaresan",
                        "-e", repr(e), "-mu", repr(mu), "-phi", " ".join(repr(p) for p in phis),
                        "-endTime", repr(end_time)],
                       cwd=case, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"homogeneousShear Allrun failed for e = {e}, mu = {mu}:\n"
                           f"{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    times = _latest_times(case)
    last, prev = times[-1], times[-2]
    out = {}
    n = len(phis)
    for name in ("Theta.particles", "alpha.particles", "nut.particles", "ps.particles",
                 "gammaDot.particles", "Gamma.particles", "Jvis.particles"):
        v = _read(case, last, name).reshape(n, NZ)
        out[name] = v.mean(axis=1)
        out[name + ":spread"] = (v.max(axis=1) - v.min(axis=1)) / np.maximum(np.abs(v).max(axis=1), 1e-300)
    th_prev = _read(case, prev, "Theta.particles").reshape(n, NZ).mean(axis=1)
    out["Theta:change"] = np.abs(out["Theta.particles"] - th_prev) / out["Theta.particles"]
    out["time"] = np.full(n, float(last))
    return out


def verify_steady_shear(params: Parameters | None = None, coeffs_file: Path | None = None,
                        reduced: bool = False, out: Path | None = None,
                        workdir: Path | None = None, family: str = "twoPhaseEuler",
                        shearCorrection: str | None = None):
    """Steady T, p and τ/p of the real RAS model against mkt.model.steady_shear.

    ``shearCorrection`` (:data:`mkt.model.SHEAR_CORRECTIONS`) is written into the
    model's ChialvoSundaresanCoeffs (None: not written, the C++ default). The reference
    is Table I's steady state for every value: steady simple shear has r = 1, where the
    options are Table I (docs/model.md). Each case holds one (e, μ), so with
    shearRatioRoughSpheres the library computes that pair's rotation table, and Θ_r
    (started at Θ) is transported beside Θ without entering it (w = 1).
    """
    from . import Outcome, _coeffs_body, _finish
    from ..params import DEFAULT
    from ..model import SHEAR_CORRECTIONS
    from .references import Reference

    params = DEFAULT if params is None else params
    if shearCorrection is not None and shearCorrection not in SHEAR_CORRECTIONS:
        raise ValueError(f"shearCorrection = {shearCorrection!r} must be one of "
                         f"{', '.join(SHEAR_CORRECTIONS)} in the steady-shear check")
    t0 = time.perf_counter()
    runner.plugin_library(family)
    phis, es, mus = pts_mod.steady_shear_set(reduced)
    body = _coeffs_body(params, coeffs_file)
    if shearCorrection is not None:
        body = body.rstrip("\n") + f"\nshearCorrection {shearCorrection};\n"
    stem = f"steady-shear-{family}" + ("" if shearCorrection is None else f"-{shearCorrection}")
    cols: dict[str, list] = {}
    rows = []
    with tempfile.TemporaryDirectory(prefix="mkt-verify-shear-", dir=workdir) as tmp:
        for e in es:
            for mu in mus:
                res = run_case(Path(tmp), phis, e, mu, body, family=family)
                s = model.steady_shear(np.asarray(phis), e, mu, params, gamma_dot=GAMMA_DOT,
                                       d=D, rho_s=RHO_S, regularised=True)
                tau = RHO_S * res["nut.particles"] * res["gammaDot.particles"]
                vals = {
                    "T": (res["Theta.particles"], s.T),
                    "p": (res["ps.particles"], s.p),
                    "tau/p": (tau / res["ps.particles"], s.eta),
                    "T*": (res["Theta.particles"] / (GAMMA_DOT * D) ** 2, s.T_star),
                    "gammaDot": (res["gammaDot.particles"], np.full(len(phis), GAMMA_DOT)),
                    "alpha": (res["alpha.particles"], np.asarray(phis)),
                    "Gamma/Jvis": (res["Gamma.particles"] / res["Jvis.particles"],
                                   np.ones(len(phis))),
                }
                for k, (c, r) in vals.items():
                    cols.setdefault(k, []).append((c, r))
                for i, p in enumerate(phis):
                    rows.append((p, e, mu, res["Theta:change"][i],
                                 max(res[k + ":spread"][i] for k in ("Theta.particles", "nut.particles",
                                                                     "ps.particles"))))
    phi_all = np.array([r[0] for r in rows])
    tags = np.array([f"e={r[1]:g}, mu={r[2]:g}" for r in rows])
    cpp = {k: np.concatenate([c for c, _ in v]) for k, v in cols.items()}
    refs_ = {k: Reference(np.concatenate([r for _, r in v]),
                          np.abs(np.concatenate([r for _, r in v])), TOL_STEADY, REASON_STEADY,
                          "mkt.model.steady_shear (regularised)")
             for k, v in cols.items()}
    results, errs = cmp.compare(cpp, refs_)
    change = max(r[3] for r in rows)
    spread = max(r[4] for r in rows)
    seconds = time.perf_counter() - t0
    solver = {"twoPhaseEuler": "twoPhaseEulerFoam", "reacting": "reactingTwoPhaseEulerFoam",
              "multiphase": "reactingMultiphaseEulerFoam"}[family]
    title = (f"homogeneous simple shear through the RAS model ChialvoSundaresan "
             f"({solver}, tutorials/homogeneousShear"
             + ("" if shearCorrection is None else f", shearCorrection {shearCorrection}")
             + f"): {len(rows)} states, "
             f"phi {min(phis):g}-{max(phis):g}, e {es}, mu {mus}; steadiness: max relative "
             f"change of Theta over the last 50 strain units {change:.1e}; homogeneity: max "
             f"relative spread over a block's cells {spread:.1e}")
    pts = pts_mod.PointSet(phi_all, *(np.zeros_like(phi_all),) * 8, tags)
    o = _finish(title, results, errs, pts, out, stem, t0,
                {"steadiness": change, "homogeneity": spread, "seconds": seconds})
    return o
