"""The RAS model itself on an N-cell mesh: ``mktEvaluateClosures -ras``.

The application constructs the two-phase system of a case whose particle phase
carries the ChialvoSundaresan RAS model, corrects the particle turbulence once and
writes the model's own fields (nut, pPrime, Theta, kappa, lambda, gs0 and the
diagnostics gammaDot, chi, ps, Gamma, Jvis, nuYield). So the model's code — the
field loops, the shear-rate computation from grad(U), the equilibrium temperature,
the viscosity limiter, the Theta equation — is covered, not only the header.

The mesh is a chain of unit cubes along x; the shear rate of cell i is imposed
exactly by its top and bottom face velocities ±γ̇ᵢ/2 (Gauss gradient:
∂u_x/∂y = (γ̇ᵢ/2 − (−γ̇ᵢ/2))/1), all other gradients vanish.

Two modes per (e, μ) group:

* ``equilibrium on``: Θ = min(M(γ̇d)², 100) (Eqs. 29, 30; the model's limiter), the
  fields at that Θ;
* ``equilibrium off``: the model's Θ transport equation solved over one time step of
  1e-30 s, so Θ stays the given value to round-off (the ddt coefficient 1.5φρs/Δt
  dominates every other term by > 10²⁰) and the fields are those of the given state.
  Cells with φ = 0 are left out in this mode: there the ddt coefficient vanishes and
  Θ is set by the other terms of the equation.

Groups with ``shearCorrection shearRatio`` (beyond the paper) add, in the transport
mode, states of prescribed shear ratio r = γ̇d/√(T/M) (r < 1, r = 1, r > 1); with
equilibrium on, Θ = M(γ̇d)² stays Table I's and the fields there (r = 1) are Table I.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .. import model
from ..foam import ras_dictionary
from ..params import Parameters
from . import compare as cmp
from . import points as pts_mod
from . import references as refs
from . import runner

RHO_S = 2500.0   # constant/thermophysicalProperties.particles of the template
D = 1e-3         # constant/phaseProperties of the template
MAX_NUT = 1000.0
THETA_MAX = 100.0


@dataclass(frozen=True)
class Group:
    e: float
    mu: float
    conductivityCorrection: str
    equilibrium: bool
    shearCorrection: str | None = None
    """None: the keyword is not written (the C++ default, SHEAR_CORRECTION_DEFAULT)."""


FULL_GROUPS = (Group(0.9, 0.3, "none", True), Group(0.9, 0.3, "none", False),
               Group(0.99, 0.0, "deltaTau", False), Group(0.7, 0.2, "none", True),
               Group(0.7, 0.2, "deltaTau", False), Group(1.0, 0.0, "none", True),
               Group(0.5, 1.0, "deltaTau", True), Group(0.5, 1.0, "none", False),
               Group(0.9, 0.3, "none", False, "shearRatio"),
               Group(0.7, 0.2, "deltaTau", True, "shearRatio"),
               Group(0.99, 0.0, "deltaTau", False, "shearRatio"),
               Group(1.0, 0.0, "none", False, "shearRatio"),
               Group(0.5, 1.0, "none", False, "shearRatio"))
REDUCED_GROUPS = (Group(0.9, 0.3, "none", True), Group(0.9, 0.3, "none", False),
                  Group(0.99, 0.0, "deltaTau", False))
SHEAR_RATIO_GROUPS = (Group(0.9, 0.3, "none", False, "shearRatio"),
                      Group(0.9, 0.3, "none", True, "shearRatio"))
"""The reduced set's groups with shearCorrection shearRatio (the full set has its own)."""


def _shear_correction(g: Group) -> str:
    from . import SHEAR_CORRECTION_DEFAULT
    return SHEAR_CORRECTION_DEFAULT if g.shearCorrection is None else g.shearCorrection


def _states(params: Parameters, g: Group, reduced: bool) -> tuple[np.ndarray, ...]:
    phic = float(params.phic(g.mu))
    phis = [p for p, _ in pts_mod._phi_values(phic, params.deltaPhiReg, params.phiMin, reduced)]
    tags = [t for _, t in pts_mod._phi_values(phic, params.deltaPhiReg, params.phiMin, reduced)]
    Ts = [0.0, 1e-4, 0.01, 1.0, THETA_MAX] if not reduced else [0.0, 0.01, 1.0]
    gds = [0.0, 1e-7, 1e-3, 1.0, 100.0] if not reduced else [0.0, 1e-3, 10.0]
    rows = [(p, t, T, gd) for (p, t) in zip(phis, tags) for T in Ts for gd in gds]
    if g.shearCorrection == "shearRatio" and not g.equilibrium:
        # states of prescribed shear ratio r = gd d/sqrt(T/M): T = M (gd1 d)^2
        # (Eq. 29, Table I's M) with gd = r gd1, r < 1, = 1 (steady shear), > 1
        gd1 = 10.0
        M = model.source_terms(np.array(phis, dtype=float), 0.0, 0.0, g.e, g.mu, D, RHO_S,
                               params, shearCorrection="shearRatio").M
        for (p, t), m in zip(zip(phis, tags), M):
            if np.isfinite(m) and m * (gd1 * D) ** 2 <= THETA_MAX:   # the model's limiter
                rows += [(p, f"{t}, r={r:g}", float(m) * (gd1 * D) ** 2, r * gd1)
                         for r in (0.0, 0.3, 0.9, 1.0, 1.5)]
    if not g.equilibrium:
        rows = [r for r in rows if r[0] > 0.0]
    phi, tag, T, gd = (np.array(c) for c in zip(*rows))
    return phi.astype(float), T.astype(float), gd.astype(float), tag.astype(str)


def _vec_list(v: np.ndarray) -> str:
    body = "\n".join(f"({float(x)!r} 0 0)" for x in v)
    return f"nonuniform List<vector> {v.size}\n(\n{body}\n)"


def _scalar_field(values) -> str:
    v = np.asarray(values, dtype=np.float64)
    return f"nonuniform List<scalar> {runner.foam_list(v)}"


def _write_case(case: Path, params_body: str, g: Group, phi, T, gd,
                family: str = "twoPhaseEuler") -> None:
    n = phi.size
    runner.make_chain_case(case, n)
    tmpl = runner.repo_root() / "tutorials" / "homogeneousShear" / "constant"
    for name in ("g", "thermophysicalProperties.air",
                 "thermophysicalProperties.particles", "turbulenceProperties.air"):
        (case / "constant" / name).write_text((tmpl / name).read_text())
    (case / "constant" / "phaseProperties").write_text(
        (tmpl / f"phaseProperties.{family}").read_text())
    body = "\n".join("        " + ln for ln in params_body.splitlines())
    runner.write_foam_dict(case / "constant" / "turbulenceProperties.particles",
                           ras_dictionary("ChialvoSundaresan", f"""\
{body}
{"        continuousPhase         air;" if family == "multiphase" else ""}
        e                       {g.e!r};
        mu                      {g.mu!r};
        equilibrium             {'on' if g.equilibrium else 'off'};
        conductivityCorrection  {g.conductivityCorrection};
{"" if g.shearCorrection is None else f"        shearCorrection         {g.shearCorrection};"}
        residualAlpha           1e-4;
        maxNut                  {MAX_NUT!r};
        frictionalStressModel   none;
        writeDiagnostics        on;"""))
    ctrl = case / "system" / "controlDict"
    ctrl.write_text(ctrl.read_text().replace("deltaT          1;", "deltaT          1e-30;")
                    .replace("application     mktEvaluateClosures;",
                             "application     mktEvaluateClosures;\n"
                             f"libs            (\"{runner.FAMILIES[family][1]}\");"))
    runner.write_foam_dict(case / "system" / "fvSolution", """\
solvers
{
    "Theta.*"
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-300;
        relTol          0;
        maxIter         20;
    }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 1; nNonOrthogonalCorrectors 0; }
relaxationFactors { equations { ".*" 1; } }
""")
    zero = case / "0"

    def bc(inner: str, walls: str = "type zeroGradient;") -> str:
        return ("boundaryField\n{\n"
                f"    ends {{ {walls} }}\n    bottom {{ {walls} }}\n    top {{ {walls} }}\n"
                "    frontAndBack { type empty; }\n}\n") if inner == "" else inner

    def scalar(name, dims, internal, walls="type zeroGradient;"):
        runner.write_foam_dict(zero / name, f"dimensions {dims};\ninternalField {internal};\n"
                               + bc("", walls), cls="volScalarField")

    scalar("alpha.particles", "[0 0 0 0 0 0 0]", _scalar_field(phi))
    scalar("alpha.air", "[0 0 0 0 0 0 0]", _scalar_field(1.0 - phi))
    scalar("Theta.particles", "[0 2 -2 0 0 0 0]", _scalar_field(T))
    for ph in ("particles", "air"):
        scalar(f"T.{ph}", "[0 0 0 1 0 0 0]", "uniform 300")
        scalar(f"nut.{ph}", "[0 2 -1 0 0 0 0]", "uniform 0", "type calculated; value uniform 0;")
        scalar(f"alphat.{ph}", "[1 -1 -1 0 0 0 0]", "uniform 0", "type calculated; value uniform 0;")
        runner.write_foam_dict(zero / f"U.{ph}", f"""\
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    ends {{ type fixedValue; value uniform (0 0 0); }}
    bottom {{ type fixedValue; value {_vec_list(-0.5 * gd)}; }}
    top {{ type fixedValue; value {_vec_list(0.5 * gd)}; }}
    frontAndBack {{ type empty; }}
}}
""", cls="volVectorField")
    scalar("p", "[1 -1 -2 0 0 0 0]", "uniform 1e5", "type calculated; value uniform 1e5;")
    scalar("p_rgh", "[1 -1 -2 0 0 0 0]", "uniform 1e5", "type fixedFluxPressure; value uniform 1e5;")


THETA_FLOOR = 1e-9
"""Absolute scale of the Theta check with equilibrium off (m²/s²): the one time step
of 1e-30 s moves a zero Θ by Δt S/(1.5 φ ρs) (≤ 3e-24 m²/s² seen, where a cell's
neighbours in the chain carry Θ = 100); the check allows 1e-12 × max(Θ, 1e-9)."""


def _references(phi, T, gd, g: Group, params: Parameters, T_model: np.ndarray,
                Tr_model: np.ndarray | None = None
                ) -> tuple[dict[str, refs.Reference], np.ndarray]:
    """References; Θ against the expected value, every other field at the model's Θ
    (and, with shearCorrection shearRatioRoughSpheres, at the model's Θ_r)."""
    e = np.full_like(phi, g.e)
    mu = np.full_like(phi, g.mu)
    sc = _shear_correction(g)
    if g.equilibrium:
        st0 = model.source_terms(phi, np.zeros_like(phi), gd, e, mu, D, RHO_S, params,
                                 shearCorrection="shearRatio")   # M only
        gdd = gd * D
        with np.errstate(invalid="ignore", over="ignore"):
            Teq = np.where(gdd == 0.0, 0.0, st0.M * gdd * gdd)
        Tm = np.minimum(np.maximum(Teq, 0.0), THETA_MAX)
    else:
        Tm = T
    T_expected = Tm
    Tm = np.maximum(np.asarray(T_model, dtype=np.float64), 0.0)
    # shearCorrection shearRatioRoughSpheres: the model's Θ_r (started at Θ, the case has
    # no Theta_r file) after its step, read back like Θ
    Tr = None
    if sc == model.SHEAR_CORRECTION_SPIN:
        if Tr_model is None:
            raise RuntimeError("verify_ras: the RAS model wrote no Theta_r with "
                               f"shearCorrection {sc}")
        Tr = np.maximum(np.asarray(Tr_model, dtype=np.float64), 0.0)
    r = refs.ras_references(phi, Tm, gd, e, mu, D, RHO_S, params, g.conductivityCorrection,
                            sc, Theta_r=Tr)
    st = model.source_terms(phi, Tm, gd, e, mu, D, RHO_S, params,
                            conductivityCorrection=g.conductivityCorrection,
                            shearCorrection=sc, Theta_r=Tr)
    a = params.alpha
    with np.errstate(divide="ignore", invalid="ignore"):
        cB = np.where(st.B > 0, (a + st.beta) / st.B, 1.0)
    nut = np.minimum(r["nut"], MAX_NUT)
    nuy_scale = st.etas * st.H * Tm / np.maximum(gd, params.gammaDotMin)
    out = {
        "ras.alpha": refs._ref(phi, tol=refs.TOL_EXACT, reason=refs.REASON_EXACT_INPUT),
        "ras.Theta": (refs._ref(T_expected, source="equilibrium: min(M (gd d)^2, 100)")
                      if g.equilibrium else
                      refs._ref(T_expected, np.maximum(T_expected, THETA_FLOOR),
                                source="the given Theta (transport equation, dt = 1e-30 s)")),
        "ras.nut": refs._ref(nut, np.where(nut >= MAX_NUT, MAX_NUT, cB * st.nuInertial + nuy_scale),
                             source="nuInertial + nuYield, limited by maxNut"),
        "ras.nuYield": refs._ref(r["nuYield"], nuy_scale),
        "ras.pPrime": refs._ref(r["pPrime"]),
        "ras.kappa": refs._ref(r["kappa"]),
        "ras.lambda": refs._ref(r["lambda"]),
        "ras.gs0": refs._ref(r["gs0"]),
        "ras.gammaDot": refs._ref(gd),
        "ras.chi": refs._ref(r["chi"]),
        "ras.ps": refs._ref(r["ps"]),
        "ras.Gamma": refs._ref(r["Gamma"], cB * r["Gamma"]),
        "ras.Jvis": refs._ref(r["Jvis"], cB * r["Jvis"]),
        "ras.nuFric": refs._ref(np.zeros_like(phi), np.ones_like(phi), source="frictionalStressModel none"),
    }
    if Tr is not None:
        out["ras.Gamma_r"] = refs._ref(r["Gamma_r"], cB * np.abs(r["Gamma"]) + np.abs(r["Gamma_r"]),
                                       source="shearRatioRoughSpheres at the model's Theta_r")
    if g.conductivityCorrection == "deltaTau":
        with np.errstate(divide="ignore", invalid="ignore"):
            rr = a / st.beta
            cdt = np.where(st.delta_tau > 0, (rr + np.abs(1 - rr) * st.chi) / st.delta_tau, 1.0)
        out["ras.kappa"] = refs._ref(r["kappa"], cdt * r["kappa"])
    # Θ-dependent quantities at the given Θ with equilibrium off: the model's own Θ
    # (equal to the given one to round-off) is what they are evaluated at
    return out, Tm


def verify_ras(family: str = "twoPhaseEuler", params: Parameters | None = None,
               coeffs_file: Path | None = None, reduced: bool = False,
               out: Path | None = None, workdir: Path | None = None,
               groups: tuple[Group, ...] | None = None):
    """The RAS model on N-cell meshes against mkt.model.source_terms (``groups``:
    the (e, μ, options) groups; default those of the full or the reduced set)."""
    from . import Outcome, _coeffs_body, _finish
    from ..params import DEFAULT

    params = DEFAULT if params is None else params
    t0 = time.perf_counter()
    app = runner.find_app(family)
    runner.plugin_library(family)
    if groups is None:
        groups = (REDUCED_GROUPS + SHEAR_RATIO_GROUPS) if reduced else FULL_GROUPS
    body = _coeffs_body(params, coeffs_file)
    allres: dict[str, list] = {}
    allerr: dict[str, list] = {}
    phis, tags = [], []
    with tempfile.TemporaryDirectory(prefix="mkt-verify-ras-", dir=workdir) as tmp:
        for k, g in enumerate(groups):
            phi, T, gd, tag = _states(params, g, reduced)
            case = Path(tmp) / f"group{k}"
            _write_case(case, body, g, phi, T, gd, family)
            runner.run_tool([app, "-ras"], case, "log.evaluate")
            cpp = runner.read_table(case / "ras.dat")
            ref, _ = _references(phi, T, gd, g, params, cpp["ras.Theta"],
                                 cpp.get("ras.Theta_r"))
            res, err = cmp.compare(cpp, ref)
            label = (f"e={g.e:g} mu={g.mu:g} {'equilibrium' if g.equilibrium else 'transport'}"
                     f" {g.conductivityCorrection}"
                     + ("" if g.shearCorrection is None else f" {g.shearCorrection}"))
            for r in res:
                allres.setdefault(r.name, []).append((r, len(phis) and sum(len(p) for p in phis)))
            for kq, v in err.items():
                allerr.setdefault(kq, []).append((sum(len(p) for p in phis), v))
            phis.append(phi)
            tags.append(np.array([f"{t}, {label}, T={x:g}, gd={y:g}"
                                  for t, x, y in zip(tag, T, gd)]))
    # merge the groups: one line per quantity, worst over all groups
    phi_all = np.concatenate(phis)
    tag_all = np.concatenate(tags)
    merged = []
    errs = {}
    for name, lst in allres.items():
        rs = [r for r, _ in lst]
        offs = [o for _, o in lst]
        worst_k = int(np.argmax([r.max_err for r in rs]))
        w = rs[worst_k]
        merged.append(cmp.QuantityResult(
            name, sum(r.n for r in rs), max(r.max_abs for r in rs), max(r.max_rel for r in rs),
            w.max_err, w.tol, all(r.passed for r in rs),
            (offs[worst_k] + w.worst) if w.worst >= 0 else -1, w.reason, w.source,
            missing=any(r.missing for r in rs)))
        if name in allerr:       # a quantity of some groups only (Gamma_r): 0 elsewhere
            errs[name] = np.zeros(phi_all.size)
            for off, v in allerr[name]:
                errs[name][off:off + v.size] = v
    pts = pts_mod.PointSet(phi_all, *(np.zeros_like(phi_all),) * 8, tag_all)
    title = (f"mkt RAS model ChialvoSundaresan on N-cell meshes, {family} family: "
             f"{len(phi_all)} cells in {len(groups)} groups (e, mu, equilibrium on/off, "
             f"conductivityCorrection, shearCorrection){' (reduced set)' if reduced else ''}")
    return _finish(title, merged, errs, pts, out, f"ras-{family}", t0)
