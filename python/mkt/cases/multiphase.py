"""The N-phase beds (reactingMultiphaseEulerFoam, libmktMultiphaseKineticTheoryModels):
the split-phase invariance check and the binary bed's segregation measures.

Definitions:

* split-phase invariance: ``multiphaseFluidisedBed`` (the solids as two identical
  granular phases ``particles1``, ``particles2``) against the same bed with one
  granular phase, compared at the same written times over the first steps:
  summed solids fraction α1 + α2 against α (max |difference| over the cells), the
  granular temperature Θ1 (and Θ2) against Θ (max |difference| / max Θ), the pressure
  drop Δp (|difference| / Δp). Two one-phase references: the one-phase bed in the
  N-phase solver (:func:`one_phase_multiphase_case`; the same solver, so the
  difference is the N-phase treatment of the model alone) and ``reactingFluidisedBed``
  (reactingTwoPhaseEulerFoam, whose alpha solver differs: implicit phase pressure
  and a two-phase MULES; so the difference also holds the two solvers' own);
* segregation index of a binary bed S(t) = (ȳ_small − ȳ_large)/ȳ_solids, with
  ȳ_k = Σ α_k y V / Σ α_k V the centre-of-mass height of phase k and ȳ_solids that
  of all solids (uniform cells: V drops out): 0 well mixed, > 0 the small particles
  above the large ones (:func:`segregation_index`); mixing index M = 1 − |S|;
* per-phase time-averaged solids-fraction profile: the ``alpha.<phase>Mean`` of the
  fieldAverage function object at the latest time, averaged over each row of cells
  (:func:`phase_profiles`).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any

import numpy as np

from .. import foam
from . import budget

__all__ = ["SPLIT_PHASES", "BINARY_PHASES", "one_phase_multiphase_case", "split_invariance",
           "segregation_index", "phase_profiles", "split_johnson_jackson", "check_split_friction",
           "split_thresholds", "check_split_thresholds", "split_statistics", "check_alpha_subcycles"]

SPLIT_PHASES = ("particles1", "particles2")
"""The two identical granular phases of tutorials/multiphaseFluidisedBed."""
BINARY_PHASES = ("small", "large")
"""The granular phases of tutorials/binaryFluidisedBed (300 µm, 600 µm)."""


def _replace_once(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    if text.count(old) != 1:
        raise ValueError(f"{path}: expected one {old!r}")
    path.write_text(text.replace(old, new))


def check_alpha_subcycles(case: Path) -> int:
    """``nAlphaSubCycles`` of a reactingMultiphaseEulerFoam case (``system/fvSolution``);
    ValueError unless it is 1.

    Why: v1912's ``multiphaseSystem::solve`` sub-cycles the phase fractions with a bare
    ``subCycleTime`` (no ``subCycleField``), so after the sub-cycles α.oldTime() is the
    value at the start of the last sub-cycle, not at the start of the time step. Every
    PIMPLE outer corrector after the first then integrates the α equations from the
    previous corrector's result instead of from the old time: α advances about
    nOuterCorrectors·Δt per time step while the momentum advances Δt, and the ddt terms
    that use α.oldTime() are wrong. (twoPhaseSystem uses ``subCycle<volScalarField>``,
    which restores the old time: the two-phase beds are not affected.) Measured on the
    one-phase bed (docs/cpp.md, "The N-phase family"): with 2 sub-cycles it plugs
    against the outlet, with 1 it does not."""
    text = (Path(case) / "system" / "fvSolution").read_text()
    found = re.findall(r"^\s*nAlphaSubCycles\s+(\d+)\s*;", text, re.M)
    if len(found) != 1:
        raise ValueError(f"{case}/system/fvSolution: expected one nAlphaSubCycles entry, "
                         f"found {len(found)}")
    n = int(found[0])
    if n != 1:
        raise ValueError(f"{case}/system/fvSolution: nAlphaSubCycles = {n}; reactingMultiphase"
                         "EulerFoam v1912 needs 1 (its alpha sub-cycling leaves alpha.oldTime() "
                         "at the last sub-cycle: mkt.cases.multiphase.check_alpha_subcycles)")
    return n


def one_phase_multiphase_case(reacting_bed: Path, dest: Path) -> Path:
    """``reactingFluidisedBed`` made a case of reactingMultiphaseEulerFoam with its one
    granular phase ``particles``: basicMultiphaseSystem (the same phase-system stack),
    no interface compression, ``continuousPhase air``, the N-phase library, no
    ``implicitPhasePressure`` (not used by the N-phase alpha solver), ``nAlphaSubCycles 1``
    (:func:`check_alpha_subcycles`) — the edits that make multiphaseFluidisedBed, without
    the split."""
    shutil.copytree(reacting_bed, dest, ignore=shutil.ignore_patterns(
        "processor*", "log.*", "polyMesh", "postProcessing", "[1-9]*", "0.[0-9]*"))
    c = dest / "constant"
    _replace_once(c / "phaseProperties", "type    basicTwoPhaseSystem;",
                  "type    basicMultiphaseSystem;\n\ninterfaceCompression\n(\n);")
    _replace_once(c / "turbulenceProperties.particles", "        e                       0.8;",
                  "        continuousPhase         air;\n        e                       0.8;")
    s = dest / "system"
    _replace_once(s / "controlDict", "application     reactingTwoPhaseEulerFoam;",
                  "application     reactingMultiphaseEulerFoam;")
    _replace_once(s / "controlDict", '"libmktReactingKineticTheoryModels.so"',
                  '"libmktMultiphaseKineticTheoryModels.so"')
    _replace_once(s / "fvSolution", "        implicitPhasePressure yes;\n", "")
    _replace_once(s / "fvSolution", "        nAlphaSubCycles 2;\n",
                  "        nAlphaSubCycles 1;\n")
    check_alpha_subcycles(dest)
    return dest


_JJ = ("RAS", "ChialvoSundaresanCoeffs")
"""Where the frictional settings sit in turbulenceProperties.<phase>."""


def split_johnson_jackson(alpha_min_friction: float, alpha_max: float, Fr: float, eta: float,
                          p: float, alpha_delta_min: float, n: int) -> dict[str, float]:
    """Per-phase Johnson–Jackson settings that put one phase's frictional stress on the
    summed solids fraction φ of ``n`` identical granular phases (α_k = φ/n).

    The stock model of v1912 sees the phase's own α:
    p_f(α) = Fr max(α − α_min, 0)^η / max(α_max − α, δ)^p, its derivative
    p_f' = Fr [η max(α − α_min, 0)^(η−1) (α_max − α) + p max(α − α_min, 0)^η]
    / max(α_max − α, δ)^(p+1), ν_f = ½ p_f sin φ_f. Dividing α_min, α_max and δ by n
    and taking Fr_k = Fr n^−(1 − η + p) gives, at α_k = φ/n, exactly
    p_f,k = p_f(φ)/n (the phase's share w_k = 1/n, as for every extensive closure),
    ν_f,k = ν_f(φ)/n and p_f,k' = p_f'(φ) (so Σ_k p_f,k' ∇α_k = p_f'(φ) ∇φ): both
    are homogeneous in (α, α_min, α_max, δ), of degrees η − p and η − p − 1.
    Only for identical phases; Pa, dimensionless fractions."""
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"split_johnson_jackson: n = {n!r}, must be an integer >= 1")
    return {"alphaMinFriction": alpha_min_friction / n, "alphaMax": alpha_max / n,
            "Fr": Fr * float(n) ** -(1.0 - eta + p), "alphaDeltaMin": alpha_delta_min / n}


#: the frictional models whose settings ``check_split_friction`` reads: the stock model
#: on the phase's own α, and the N-phase library's on the summed fraction φ
JJ_MODELS = ("JohnsonJackson", "JohnsonJacksonSummed")


def _jj_settings(turbulence_properties: Path) -> dict[str, Any]:
    from foamlib import FoamFile

    f = FoamFile(turbulence_properties)
    c = f[_JJ]
    model = c.get("frictionalStressModel")
    if model not in JJ_MODELS:
        raise ValueError(f"{turbulence_properties}: frictionalStressModel {model!r}, "
                         f"expected one of {list(JJ_MODELS)}")
    jj = c[f"{model}Coeffs"]
    return {"model": model,
            "alphaMinFriction": float(c["alphaMinFriction"]), "alphaMax": float(c["alphaMax"]),
            "Fr": float(jj["Fr"]), "eta": float(jj["eta"]), "p": float(jj["p"]),
            "phi": float(jj["phi"]), "alphaDeltaMin": float(jj["alphaDeltaMin"])}


def check_split_friction(reference: Path, split: Path, phases: tuple[str, ...] = SPLIT_PHASES,
                         one_phase: str = "particles", rtol: float = 1e-12) -> dict[str, float]:
    """The split bed carries the one-phase ``reference`` bed's Johnson–Jackson stress
    (the stock model) on the summed fraction: each phase either ``JohnsonJacksonSummed``
    with the reference's own settings (thresholds of φ), or the stock ``JohnsonJackson``
    with the settings of :func:`split_johnson_jackson` (thresholds of α_k = φ/n; the same
    stress, tested in tests/test_cpp_summed_friction.py). ValueError naming the phase and
    the keyword otherwise. Returns the expected settings of the split bed's model."""
    ref = _jj_settings(Path(reference) / "constant" / f"turbulenceProperties.{one_phase}")
    if ref["model"] != "JohnsonJackson":
        raise ValueError(f"{reference}: frictionalStressModel {ref['model']!r}, the one-phase "
                         "reference has the stock JohnsonJackson")
    out: dict[str, float] = {}
    for k in phases:
        got = _jj_settings(Path(split) / "constant" / f"turbulenceProperties.{k}")
        if got["model"] == "JohnsonJacksonSummed":
            want = {key: ref[key] for key in ("alphaMinFriction", "alphaMax", "Fr",
                                              "alphaDeltaMin")}
        else:
            want = split_johnson_jackson(ref["alphaMinFriction"], ref["alphaMax"], ref["Fr"],
                                         ref["eta"], ref["p"], ref["alphaDeltaMin"],
                                         len(phases))
        for key in ("eta", "p", "phi"):
            want[key] = ref[key]
        for key, value in want.items():
            if abs(got[key] - value) > rtol * abs(value):
                raise ValueError(f"{split}: turbulenceProperties.{k} {got['model']} {key} = "
                                 f"{got[key]:g}, expected {value:g} (the reference's "
                                 "Johnson-Jackson stress on the summed fraction of "
                                 f"{len(phases)} identical phases)")
        if out and want != out:
            raise ValueError(f"{split}: the phases {list(phases)} carry different frictional "
                             "models")
        out = want
    return out


RAS_RESIDUAL_ALPHA = 1e-4
"""ChialvoSundaresanCoeffs ``residualAlpha`` when absent (the C++ default)."""
EDDY_PRT = 1.0
"""``Prt`` of OpenFOAM's EddyDiffusivity when absent from the RAS coefficients."""


def split_thresholds(reference: dict[str, float], n: int) -> dict[str, float]:
    """Per-phase absolute-fraction settings of ``n`` identical granular phases that
    make each phase exactly 1/n of the one-phase bed with settings ``reference``:
    every value divided by n.

    Why each (reactingMultiphaseEulerFoam v1912 and the library; all are terms
    homogeneous of degree 1 in (α, threshold), so α_k = φ/n with threshold/n gives
    exactly 1/n of the one-phase term, and with the one-phase threshold it does not
    where α is near it):

    * ``residualAlpha`` (phaseProperties): the drag K = max(α_d, residualAlpha) K_i and
      the momentum equation's max(residualAlpha − α, 0) ρ/Δt;
    * ``alphaMax`` (phaseProperties): the per-phase upper bound of MULES;
    * ``heatTransferResidualAlpha``: RanzMarshall's K = 6 max(α_d, residualAlpha) κ Nu/d²;
    * ``rasResidualAlpha``: the drag production J2 ∝ K²/max(α, residualAlpha) of the
      Θ equation (ChialvoSundaresanCoeffs ``residualAlpha``);
    * ``Prt``: EddyDiffusivity's α_t = ρ ν_t/Prt, where ν_t of a kinetic-theory model
      already carries α (its stress is ρ ν_t ∇U), and the phase energy equation
      multiplies by α again (laplacian(α α_eff, h)): with ν_t,k = ν_t/n, Prt/n gives
      α_t,k = α_t, so the phase's heat flux is 1/n of the one-phase one.
    """
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"split_thresholds: n = {n!r}, must be an integer >= 1")
    return {key: value / n for key, value in reference.items()}


def _threshold_settings(case: Path, phase: str, continuous: str = "air") -> dict[str, float]:
    from foamlib import FoamFile

    c = Path(case) / "constant"
    pp = FoamFile(c / "phaseProperties")
    text = (c / "phaseProperties").read_text()
    m = re.search(r"heatTransfer\s*\(.*?\(\s*" + re.escape(phase) + r"\s+in\s+"
                  + re.escape(continuous) + r"\s*\)\s*\{([^}]*)\}", text, re.S)
    if m is None:
        raise ValueError(f"{c / 'phaseProperties'}: no heatTransfer entry "
                         f"({phase} in {continuous})")
    r = re.search(r"residualAlpha\s+([^;\s]+)\s*;", m.group(1))
    if r is None:
        raise ValueError(f"{c / 'phaseProperties'}: heatTransfer ({phase} in {continuous}) "
                         "has no residualAlpha")
    ras = FoamFile(c / f"turbulenceProperties.{phase}")[_JJ]
    return {"residualAlpha": float(pp[phase]["residualAlpha"]),
            "alphaMax": float(pp[phase]["alphaMax"]),
            "heatTransferResidualAlpha": float(r.group(1)),
            "rasResidualAlpha": float(ras.get("residualAlpha", RAS_RESIDUAL_ALPHA)),
            "Prt": float(ras.get("Prt", EDDY_PRT))}


def check_split_thresholds(reference: Path, split: Path, phases: tuple[str, ...] = SPLIT_PHASES,
                           one_phase: str = "particles", rtol: float = 1e-12) -> dict[str, float]:
    """The split bed's absolute-fraction settings are the one-phase ``reference``
    bed's divided by the number of phases (:func:`split_thresholds`); ValueError
    naming the phase, the keyword, its value and the expected one otherwise. Returns
    the expected per-phase settings."""
    want = split_thresholds(_threshold_settings(reference, one_phase), len(phases))
    for k in phases:
        got = _threshold_settings(split, k)
        for key, value in want.items():
            if abs(got[key] - value) > rtol * abs(value):
                raise ValueError(f"{split}: phase {k} {key} = {got[key]:g}, expected "
                                 f"{value:g} (the reference's {one_phase} value / "
                                 f"{len(phases)} for {len(phases)} identical phases: "
                                 "mkt.cases.multiphase.split_thresholds)")
    return want


def _field(run: Path, t: str, name: str) -> np.ndarray:
    return foam.read_field(run / t / name)


def _dp(run: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, p_inlet − p_outlet) of the bed's function objects (the gas head, the same
    in the runs compared, is not removed)."""
    t_in, p_in = foam.load_series(run, "inletPressure")
    t_out, p_out = foam.load_series(run, "outletPressure")
    n = min(len(t_in), len(t_out))
    return t_in[:n], p_in[:n] - p_out[:n]


def split_invariance(one: Path, split: Path, phases: tuple[str, ...] = SPLIT_PHASES,
                     one_phase: str = "particles") -> list[dict[str, Any]]:
    """Per common written time t > 0: max |Σα_k − α|, max |Θ_k − Θ|/max Θ (worst k),
    |Δp_split − Δp_one|/|Δp_one| (Δp from the function objects at the nearest sample)."""
    t_one = {p.name for p in foam.time_dirs(one, f"alpha.{one_phase}")}
    times = sorted((p.name for p in foam.time_dirs(split, f"alpha.{phases[0]}")
                    if p.name in t_one and float(p.name) > 0), key=float)
    if not times:
        raise ValueError(f"{one} and {split} have no common written time after 0")
    td1, dp1 = _dp(one)
    td2, dp2 = _dp(split)
    rows = []
    for t in times:
        a = _field(one, t, f"alpha.{one_phase}")
        a_sum = sum(_field(split, t, f"alpha.{k}") for k in phases)
        th = _field(one, t, f"Theta.{one_phase}")
        th_max = float(np.max(np.abs(th)))
        d_theta = max(float(np.max(np.abs(_field(split, t, f"Theta.{k}") - th))) for k in phases)
        i1 = int(np.argmin(np.abs(td1 - float(t))))
        i2 = int(np.argmin(np.abs(td2 - float(t))))
        rows.append({
            "t": float(t),
            "alpha_sum_max_abs": float(np.max(np.abs(a_sum - a))),
            "theta_max_rel": d_theta / th_max if th_max > 0 else float("nan"),
            "theta_max": th_max,
            "dp_rel": float(abs(dp2[i2] - dp1[i1]) / abs(dp1[i1])),
            "dp_one": float(dp1[i1]),
        })
    return rows


def _centres(run: Path) -> np.ndarray:
    return foam.cell_centres(run)


def segregation_index(run: Path, phases: tuple[str, str] = BINARY_PHASES,
                      axis: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """(t, S) at every written time of the run: S = (ȳ_small − ȳ_large)/ȳ_solids
    (uniform cells), phases = (small, large)."""
    y = _centres(run)[:, axis]
    ts, ss = [], []
    for tdir in foam.time_dirs(run, f"alpha.{phases[0]}"):
        a_s = foam.read_field(tdir / f"alpha.{phases[0]}", y.size)
        a_l = foam.read_field(tdir / f"alpha.{phases[1]}", y.size)
        ys = float(np.sum(a_s * y) / np.sum(a_s))
        yl = float(np.sum(a_l * y) / np.sum(a_l))
        ym = float(np.sum((a_s + a_l) * y) / np.sum(a_s + a_l))
        ts.append(float(tdir.name))
        ss.append((ys - yl) / ym)
    return np.asarray(ts), np.asarray(ss)


def phase_profiles(run: Path, phases: tuple[str, ...] = BINARY_PHASES,
                   axis: int = 1) -> dict[str, np.ndarray]:
    """Row-averaged time-averaged α of each phase at the latest time (``alpha.<k>Mean``):
    {"y": heights, k: profile}; ValueError if the run has no time averages yet."""
    centres = _centres(run)
    latest = foam.time_dirs(run)[-1]
    y = np.round(centres[:, axis], 9)
    rows = np.unique(y)
    out: dict[str, np.ndarray] = {"y": rows}
    for k in phases:
        f = latest / f"alpha.{k}Mean"
        if not f.exists():
            raise ValueError(f"run {str(run)!r} has no alpha.{k}Mean at {latest.name} "
                             "(the averages start at the fieldAverage timeStart)")
        a = foam.read_field(f, y.size)
        out[k] = np.array([a[y == r].mean() for r in rows])
    return out


def _phase_names(run: Path) -> list[str]:
    text = (run / "constant" / "phaseProperties").read_text()
    m = re.search(r"^phases\s*\(([^)]*)\)", text, re.M)
    if not m:
        raise ValueError(f"{run}/constant/phaseProperties has no phases (...)")
    return m.group(1).split()


def granular_phases(run: Path) -> list[str]:
    """The phases of the run whose RAS model is ChialvoSundaresan."""
    out = []
    for k in _phase_names(run):
        f = run / "constant" / f"turbulenceProperties.{k}"
        if f.exists() and re.search(r"^\s*RASModel\s+ChialvoSundaresan\s*;", f.read_text(), re.M):
            out.append(k)
    return out


def _solids_density(run: Path, phase: str) -> float:
    from foamlib import FoamFile

    thermo = FoamFile(run / "constant" / f"thermophysicalProperties.{phase}")
    return float(thermo["mixture"]["equationOfState"]["rho"])


def multiphase_summary(run: Path, t_start: float | None = None) -> dict[str, Any]:
    """Summary of an N-phase bed run: per granular phase the volume drift of the
    solidsVolume function object (mass conservation), Θ range at the written times,
    the time-averaged Δp/W over t ≥ t_start (default the later half; W of all solid
    phases, buoyancy removed), and for a two-phase binary bed the segregation index."""
    from . import bed

    run = Path(run)
    phases = granular_phases(run)
    if not phases:
        raise ValueError(f"run {str(run)!r} has no ChialvoSundaresan phase")
    t_v, vols = foam.load_series(run, "solidsVolume", all_columns=True)
    vols = np.atleast_2d(vols.T).T
    t, dp, rho_g = bed.pressure_drop(run)
    _length, area = bed._geometry(run)
    weight = sum(bed.bed_weight_per_area(float(vols[0, i]), _solids_density(run, k), rho_g, area)
                 for i, k in enumerate(phases))
    t0 = 0.5 * float(t[-1]) if t_start is None else float(t_start)
    sel = t >= t0
    summary: dict[str, Any] = {
        "run": str(run), "phases": phases, "t_end": float(t[-1]), "t_start_average": t0,
        "weight_per_area_Pa": weight,
        "dp_over_weight_mean": float(np.mean(dp[sel] / weight)) if np.any(sel) else None,
        "samples": int(np.count_nonzero(sel)),
        "volume_drift_rel": {k: float(np.max(np.abs(vols[:, i] - vols[0, i])) / vols[0, i])
                             for i, k in enumerate(phases)},
    }
    theta = {}
    for k in phases:
        vals = [foam.read_field(d / f"Theta.{k}") for d in foam.time_dirs(run, f"Theta.{k}")]
        vals = [np.atleast_1d(v) for v in vals]
        theta[k] = {"min": float(min(v.min() for v in vals)),
                    "max": float(max(v.max() for v in vals)),
                    "finite": bool(all(np.all(np.isfinite(v)) for v in vals))}
    summary["theta"] = theta
    if tuple(phases) == BINARY_PHASES:
        ts, s = segregation_index(run)
        summary["segregation_index"] = {"t": ts.tolist(), "S": s.tolist()}
    if (run / "postProcessing" / budget.FORCE_FUNCTION).is_dir():
        summary["momentum_budget"] = budget.momentum_budget(
            run, phases, [_solids_density(run, k) for k in phases], weight, t0,
            drop=(t, dp, rho_g))
    return summary


def multiphase_report(run: Path, out: Path, t_start: float | None = None) -> dict[str, Any]:
    """summary.json and figures of an N-phase bed run in ``out``: Δp/W against time;
    for the binary bed the segregation index S(t) and the per-phase time-averaged α
    profiles (when the run has time averages)."""
    import json

    from ..fileio import atomic_write_text, save_figure
    from ..plots import _plt
    from . import bed

    plt = _plt()

    run, out = Path(run), Path(out)
    out.mkdir(parents=True, exist_ok=True)
    s = multiphase_summary(run, t_start)
    t, dp, _rho = bed.pressure_drop(run)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, dp / s["weight_per_area_Pa"], lw=0.8)
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("Δp / W")
    ax.set_title(f"{run.name}: {', '.join(s['phases'])}")
    save_figure(fig, out / "pressure_drop.png")
    if s.get("momentum_budget", {}).get("windows"):
        rows = s["momentum_budget"]["windows"]
        tm = [0.5 * (r["t_a"] + r["t_b"]) for r in rows]
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
        top.plot(tm, [r["dp"] for r in rows], "o-", ms=3, lw=0.8, label="⟨Δp⟩/W")
        top.axhline(1.0, color="k", lw=0.5)
        top.set_ylabel("share of W")
        top.set_title("W = Δp + F/A − dM/dt/A + R, per window")
        top.legend(fontsize=7)
        for key, label in (("F", "⟨F⟩/(A W)"), ("dMdt", "dM/dt/(A W)"), ("R", "rest R")):
            bottom.plot(tm, [r[key] for r in rows], "o-", ms=3, lw=0.8, label=label)
        bottom.axhline(0.0, color="k", lw=0.5)
        bottom.set_xlabel("t [s] (window midpoints)")
        bottom.set_ylabel("share of W")
        bottom.legend(fontsize=7)
        save_figure(fig, out / "momentum_budget.png")
    if "segregation_index" in s:
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(s["segregation_index"]["t"], s["segregation_index"]["S"], "o-", ms=3)
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlabel("t [s]")
        ax.set_ylabel("S = (ȳ_small − ȳ_large)/ȳ_solids")
        save_figure(fig, out / "segregation_index.png")
        try:
            prof = phase_profiles(run)
        except ValueError as err:
            s["profiles"] = str(err)
        else:
            s["profiles"] = {k: v.tolist() for k, v in prof.items()}
            fig, ax = plt.subplots(figsize=(4, 5))
            for k in BINARY_PHASES:
                ax.plot(prof[k], prof["y"], label=k)
            ax.set_xlabel("time-averaged α")
            ax.set_ylabel("y [m]")
            ax.legend()
            save_figure(fig, out / "alpha_profiles.png")
    atomic_write_text(out / "summary.json", json.dumps(s, indent=2) + "\n")
    return s


def _bed_series(run: Path, t_start: float, t_end: float, phases: list[str], bed_alpha: float
                ) -> dict[str, Any]:
    """Δp/W samples (function objects) and, per written time in [t_start, t_end], the row profile
    of the summed α and the α-weighted mean Θ of the bed cells (summed α > bed_alpha)."""
    from . import bed

    t, dp, rho_g = bed.pressure_drop(run)
    t_v, vols = foam.load_series(run, "solidsVolume", all_columns=True)
    vols = np.atleast_2d(vols.T).T
    _length, area = bed._geometry(run)
    weight = sum(bed.bed_weight_per_area(float(vols[0, i]), _solids_density(run, k), rho_g, area)
                 for i, k in enumerate(phases))
    centres = _centres(run)
    times, rows, theta = [], [], []
    for d in foam.time_dirs(run, f"alpha.{phases[0]}"):
        if not t_start <= float(d.name) <= t_end * (1 + 1e-12):
            continue
        n = len(centres)   # a uniform field reads as one value
        a = [np.broadcast_to(_field(run, d.name, f"alpha.{k}"), (n,)) for k in phases]
        th = [np.broadcast_to(_field(run, d.name, f"Theta.{k}"), (n,)) for k in phases]
        a_sum = sum(a)
        ys, prof = bed._row_profile(centres, a_sum)
        m = a_sum > bed_alpha
        theta.append(float(sum(np.sum(ak[m] * tk[m]) for ak, tk in zip(a, th)) / np.sum(a_sum[m])))
        times.append(float(d.name))
        rows.append(prof)
    sel = (t >= t_start) & (t <= t_end * (1 + 1e-12))
    return {"dp_over_weight": dp[sel] / weight, "times": np.array(times), "y": ys,
            "rows": np.array(rows), "theta_bed": np.array(theta)}


def split_statistics(one: Path, split: Path, t_start: float, t_end: float = np.inf,
                     phases: tuple[str, ...] = SPLIT_PHASES, one_phase: str = "particles",
                     bed_alpha: float = 0.1) -> dict[str, Any]:
    """Time-averaged statistics of the split bed against the one-phase bed over
    t_start ≤ t ≤ t_end [s]: Δp/W (every function-object sample; standard error by block
    averaging, mkt.cases.bed.pooled_time_average, its ``standard_error_max``), the
    α-weighted bed-mean Θ of the written times (same), and the row-averaged summed α
    profile of the written times with the standard error of each row's mean over the
    snapshots (std/√n: the snapshots are treated as independent, which they are not
    for a slugging bed at 0.02 s apart, so this error is a lower bound). The
    difference split − one of each mean with the combined error √(se₁² + se₂²)."""
    from . import bed

    out: dict[str, Any] = {"t_start": float(t_start)}
    series = {"one": _bed_series(Path(one), t_start, t_end, [one_phase], bed_alpha),
              "split": _bed_series(Path(split), t_start, t_end, list(phases), bed_alpha)}
    for q in ("dp_over_weight", "theta_bed"):
        r = {}
        for name, sr in series.items():
            x = sr[q]
            if len(x) >= bed.MIN_SERIES:
                pt = bed.pooled_time_average([x])
                r[name] = {"mean": pt["mean"], "standard_error": pt["standard_error_max"],
                           "samples": int(len(x))}
            else:
                r[name] = {"mean": float(np.mean(x)),
                           "standard_error": float(np.std(x, ddof=1) / np.sqrt(len(x))),
                           "samples": int(len(x))}
        r["difference"] = r["split"]["mean"] - r["one"]["mean"]
        r["difference_standard_error"] = float(np.hypot(r["split"]["standard_error"],
                                                        r["one"]["standard_error"]))
        out[q] = r
    p1, p2 = series["one"]["rows"], series["split"]["rows"]
    m1, m2 = p1.mean(axis=0), p2.mean(axis=0)
    se = np.hypot(p1.std(axis=0, ddof=1) / np.sqrt(len(p1)), p2.std(axis=0, ddof=1) / np.sqrt(len(p2)))
    i = int(np.argmax(np.abs(m2 - m1)))
    out["alpha_sum_profile"] = {
        "y": series["one"]["y"].tolist(), "one": m1.tolist(), "split": m2.tolist(),
        "standard_error": se.tolist(), "snapshots": [int(len(p1)), int(len(p2))],
        "max_abs_difference": float(abs(m2[i] - m1[i])), "at_y": float(series["one"]["y"][i]),
        "its_standard_error": float(se[i]),
        "rows_beyond_2_standard_errors": int(np.count_nonzero(np.abs(m2 - m1) > 2 * se)),
        "rows": int(len(m1))}
    out["t_end"] = [float(series["one"]["times"][-1]), float(series["split"]["times"][-1])]
    return out


SPLIT_TOLERANCE = {"steps": 10, "alpha_sum_max_abs": 1e-7, "dp_rel": 1e-7,
                   "theta_max_rel_in_bed": 1e-6, "bed_alpha": 0.1}
"""The split-phase invariance stated for the first ``steps`` time steps against the
one-phase bed in the same solver: Σα to 1e-7 (absolute, every cell), Δp to 1e-7
(relative), Θ to 1e-6 (relative to the cell's Θ, in the bed: α > 0.1). Why: the N-phase
model is exactly split-invariant (two identical phases carry exactly half of every term
and stay bit-identical to each other) once every absolute fraction is halved
(:func:`split_thresholds`) and the gas-solid drag takes the gas fraction as α_c
(``GidaspowErgunWenYuSummed``; v1912's Wen–Yu part takes 1 − α_d, which gave Σα 3.3e-6
after 10 steps). What is left is round-off grown by the flow: read at 17 digits,
Σα 3.3e-14 after one step and 1.3e-9 after 10 (2026-12-23; the one-phase bed started
one ulp apart: 2.2e-8). The fields are read as written, at 8 significant digits (1e-8
on α ≤ 1): the bounds are ten of those steps for α and Δp, and ten times the largest
in-bed Θ difference measured at 8 digits (1e-7). Negative control: the stock drag
fails them (tests/test_cpp_multiphase.py)."""


def run_split_check(work: Path, end_time: float | None = None,
                    write_interval: float | None = None,
                    progress: bool = True) -> dict[str, Any]:
    """Run ``reactingFluidisedBed`` (reactingTwoPhaseEulerFoam), the one-phase bed in
    reactingMultiphaseEulerFoam and ``multiphaseFluidisedBed`` to ``end_time`` in
    ``work``/{reacting,one,split}; return the invariance rows against both references
    and whether the stated tolerance holds (against the one-phase N-phase bed, at the
    written times up to SPLIT_TOLERANCE["steps"] steps). ``end_time`` defaults to those
    steps of the tutorials' time step, ``write_interval`` to ``end_time``; ValueError if
    the two tutorials' time steps differ."""
    from .run import TUTORIALS, _set_entry, run_case

    from foamlib import FoamFile

    steps = {name: float(FoamFile(TUTORIALS / name / "system" / "controlDict")["deltaT"])
             for name in ("reactingFluidisedBed", "multiphaseFluidisedBed")}
    if len(set(steps.values())) != 1:
        raise ValueError(f"split check: the tutorials' deltaT differ ({steps}); the split "
                         "bed is compared step by step with the one-phase bed")
    if end_time is None:
        end_time = SPLIT_TOLERANCE["steps"] * steps["multiphaseFluidisedBed"]
    if write_interval is None:
        write_interval = end_time
    work = Path(work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    # compare like with like: the split bed's Johnson-Jackson stress is the one-phase
    # bed's on the summed fraction (each phase's stock model sees its own alpha)
    check_split_friction(TUTORIALS / "reactingFluidisedBed", TUTORIALS / "multiphaseFluidisedBed")
    check_split_thresholds(TUTORIALS / "reactingFluidisedBed", TUTORIALS / "multiphaseFluidisedBed")
    check_alpha_subcycles(TUTORIALS / "multiphaseFluidisedBed")
    run_case("reactingFluidisedBed", work / "reacting", end_time=end_time,
             write_interval=write_interval, progress=progress)
    run_case("multiphaseFluidisedBed", work / "split", end_time=end_time,
             write_interval=write_interval, progress=progress)
    one = work / "one"
    if one.exists():
        shutil.rmtree(one)
    one_phase_multiphase_case(TUTORIALS / "reactingFluidisedBed", one)
    control = one / "system" / "controlDict"
    _set_entry(control, "endTime", end_time)
    _set_entry(control, "writeInterval", write_interval)
    foam.run_with_progress(["bash", str(one / "Allrun")], one,
                           one / "log.reactingMultiphaseEulerFoam", end_time,
                           env=foam.openfoam_env(), desc="one-phase N-phase bed",
                           progress=progress)
    vs_one = split_invariance(one, work / "split")
    vs_reacting = split_invariance(work / "reacting", work / "split")

    dt = steps["reactingFluidisedBed"]           # the one-phase case is its copy
    tol = SPLIT_TOLERANCE
    early = [r for r in vs_one if r["t"] <= tol["steps"] * dt * (1 + 1e-9)]
    theta_bed = []
    for r in early:
        t = _time_name(one, r["t"])
        a = _field(one, t, "alpha.particles")
        th = _field(one, t, "Theta.particles")
        m = a > tol["bed_alpha"]
        d = max(float(np.max(np.abs(_field(work / "split", t, f"Theta.{k}")[m] - th[m])
                             / np.maximum(th[m], 1e-300))) for k in SPLIT_PHASES)
        theta_bed.append(d)
        r["theta_max_rel_in_bed"] = d
    passed = bool(early) and all(
        r["alpha_sum_max_abs"] <= tol["alpha_sum_max_abs"] and r["dp_rel"] <= tol["dp_rel"]
        and r["theta_max_rel_in_bed"] <= tol["theta_max_rel_in_bed"] for r in early)
    return {"vs_one_phase_multiphase": vs_one, "vs_reactingTwoPhaseEulerFoam": vs_reacting,
            "tolerance": tol, "passed": passed, "checked_times": [r["t"] for r in early]}


def _time_name(run: Path, t: float) -> str:
    for p in foam.time_dirs(run):
        if abs(float(p.name) - t) <= 1e-12 * max(1.0, t):
            return p.name
    raise ValueError(f"{run} has no time {t}")
