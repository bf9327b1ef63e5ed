"""The N-phase library libmktMultiphaseKineticTheoryModels.so (reactingMultiphaseEulerFoam).

Independent truths used here: the dynamic linker (``ldd -r``) and the ELF dynamic
section (``readelf -d``); the solvers themselves (the library runs in
reactingMultiphaseEulerFoam, is refused by the two two-phase solvers, and the other
two libraries are refused by reactingMultiphaseEulerFoam, each with the guard's
message and exit status 1); symmetry (two identical granular phases started from the
same state stay equal); the closures evaluated by the reacting two-phase library on the
same states (one granular phase and one gas: the N-phase library must give the same
per-cell values).
"""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import (FAMILIES, PLATFORM_LIB, ROOT, fields_with_nan, prepare_bed,
                                read_field, run, set_control, solver_ok, time_dirs)

pytestmark = [pytest.mark.openfoam]

LIB = "libmktMultiphaseKineticTheoryModels.so"
SOLVER = "reactingMultiphaseEulerFoam"
TUTORIAL = ROOT / "tutorials" / "multiphaseFluidisedBed"
# the marker libraries of the two two-phase families
TWO_PHASE_LIBS = {"libphaseCompressibleTurbulenceModels.so", "libcompressibleTwoPhaseSystem.so",
                  "libtwoPhaseReactingTurbulenceModels.so", "libreactingTwoPhaseSystem.so"}
DELTA_T = 2e-4


def _lib() -> Path:
    p = PLATFORM_LIB / LIB
    assert p.is_file(), f"{p} is not installed: build and install src_cpp (scripts/setup.sh)"
    return p


def _needed(lib: Path) -> list[str]:
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                      subprocess.run(["readelf", "-d", str(lib)], capture_output=True,
                                     text=True, check=True).stdout)


@pytest.fixture(scope="module")
def bed(tmp_path_factory) -> Path:
    """The two-identical-phase bed, meshed and initialised once for the module."""
    return prepare_bed(TUTORIAL, tmp_path_factory.mktemp("mp") / "base")


def _clone(base: Path, dest: Path) -> Path:
    shutil.copytree(base, dest, ignore=shutil.ignore_patterns("log.*"))
    return dest


def _coeffs_edit(case: Path, phase: str, old: str, new: str) -> None:
    p = case / "constant" / f"turbulenceProperties.{phase}"
    s = p.read_text()
    assert s.count(old) == 1, (p, old)
    p.write_text(s.replace(old, new))


CONTINUOUS = "        continuousPhase         air;    // the drag pair (required, N phases)\n"


def test_installed_resolved_and_links_the_multiphase_family_only():
    lib = _lib()
    out = subprocess.run(["ldd", "-r", str(lib)], capture_output=True, text=True, check=True)
    assert "undefined symbol" not in out.stdout + out.stderr, out.stdout + out.stderr
    needed = _needed(lib)
    assert "libmultiphaseReactingTurbulenceModels.so" in needed
    assert "libreactingMultiphaseSystem.so" in needed
    assert not TWO_PHASE_LIBS & set(needed), needed
    # the guard is the last mkt entry, after every OpenFOAM library
    assert needed.index(LIB.replace(".so", "Guard.so")) > needed.index(
        "libmultiphaseReactingTurbulenceModels.so")


def test_two_identical_granular_phases_run_and_stay_equal(bed, tmp_path):
    """Two steps of the split bed: both phases get the model, each its own Theta;
    started equal they stay equal (symmetry; a negative control: the fields are not
    trivially zero)."""
    case = _clone(bed, tmp_path / "run")
    set_control(case, end_time=2 * DELTA_T, libs=[str(_lib())])
    proc = run(case, [SOLVER], "log.solver")
    assert solver_ok(proc.stdout)
    assert proc.stdout.count("ChialvoSundaresan (reactingMultiphaseEulerFoam) constants") == 2
    assert "continuousPhase air (drag pair particles1-air)" in proc.stdout
    assert not fields_with_nan(case)
    t = time_dirs(case)[-1]
    th1 = read_field(case, t, "Theta.particles1")
    th2 = read_field(case, t, "Theta.particles2")
    a1 = read_field(case, t, "alpha.particles1")
    assert np.max(th1) > 0 and np.all(th1 >= 0)
    np.testing.assert_allclose(th2, th1, rtol=1e-9, atol=1e-14)
    np.testing.assert_allclose(read_field(case, t, "alpha.particles2"), a1, rtol=1e-9,
                               atol=1e-14)


def _set_internal(path: Path, value: str) -> None:
    s = path.read_text()
    zero = "internalField       uniform 0;"
    assert s.count(zero) == 1, path
    path.write_text(s.replace(zero, f"internalField       uniform {value};"))


def test_phase_pressure_derivative_uses_the_share_weighted_theta(bed, tmp_path):
    """With N granular phases pPrime_k = rho_s Theta_mix dH/dphi(phi), Theta_mix =
    sum_j alpha_j Theta_j/phi (docs/cpp.md; beyond the paper): the two identical phases of
    the split bed started with Theta 1e-3 and 3e-3 m2/s2 (no friction, Table I so that
    dH/dphi is the NumPy one of Eq. 4 with the g0 of Eq. 31). After one step the
    written pPrime of the phase corrected last (particles2: its correct() sees both
    phases' new Theta) equals rho_s Theta_mix dH/dphi from the written fields; negative
    control: the phase's own Theta (the previous formula) is off by > 10 %."""
    from mkt import model
    from mkt.params import DEFAULT

    case = _clone(bed, tmp_path / "mix")
    for ph, th in (("particles1", "1e-3"), ("particles2", "3e-3")):
        _set_internal(case / "0" / f"Theta.{ph}", th)
        _coeffs_edit(case, ph, "shearCorrection         shearRatioRoughSpheres;",
                     "shearCorrection         none;")
        _coeffs_edit(case, ph, "frictionalStressModel   JohnsonJacksonSummed;",
                     "frictionalStressModel   none;")
    set_control(case, end_time=DELTA_T, libs=[str(_lib())])
    proc = run(case, [SOLVER], "log.solver")
    assert solver_ok(proc.stdout)
    t = time_dirs(case)[-1]
    a1, a2 = (np.maximum(read_field(case, t, f"alpha.particles{k}"), 0.0) for k in (1, 2))
    th1, th2 = (read_field(case, t, f"Theta.particles{k}") for k in (1, 2))
    pp2 = read_field(case, t, "pPrime.particles2")
    phi = a1 + a2
    sel = (phi > 0.05) & (phi < 0.55)
    assert sel.sum() > 100
    phi, a1, a2, th1, th2, pp2 = (x[sel] for x in (phi, a1, a2, th1, th2, pp2))
    mix = (a1 * th1 + a2 * th2) / phi
    dH = model.H_prime(phi, 0.8, model.g0(phi, 0.3, DEFAULT, regularised=True),
                       model.g0_prime(phi, 0.3, DEFAULT, regularised=True))
    expect = 2500.0 * mix * dH
    np.testing.assert_allclose(pp2, expect, rtol=1e-6)
    own = 2500.0 * th2 * dH
    assert np.min(np.abs(own / expect - 1.0)) > 0.1


@pytest.mark.parametrize("what, old, new, expect", [
    ("missing", CONTINUOUS, "", "continuousPhase is required"),
    ("unknown", CONTINUOUS, CONTINUOUS.replace(" air;", " gas;"),
     "continuousPhase gas is not one of the phases (particles1 particles2 air)"),
    ("granular", CONTINUOUS, CONTINUOUS.replace(" air;", " particles2;"),
     "continuousPhase particles2 is itself granular"),
    ("itself", CONTINUOUS, CONTINUOUS.replace(" air;", " particles1;"),
     "continuousPhase particles1 is the granular phase itself"),
])
def test_bad_continuous_phase_is_a_fatal_io_error(bed, tmp_path, what, old, new, expect):
    case = _clone(bed, tmp_path / what)
    set_control(case, end_time=DELTA_T, libs=[str(_lib())])
    _coeffs_edit(case, "particles1", old, new)
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout, proc.stdout[-3000:]
    assert "Invalid keyword 'continuousPhase'" in proc.stdout, proc.stdout[-3000:]
    assert expect in proc.stdout, proc.stdout[-3000:]
    assert "turbulenceProperties.particles1" in proc.stdout


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_refused_by_the_two_phase_solvers(tmp_path, family):
    """The N-phase library in a two-phase solver: the guard's message, exit status 1."""
    tut = {"twoPhaseEulerFoam": "fluidisedBed",
           "reactingTwoPhaseEulerFoam": "reactingFluidisedBed"}[family]
    case = tmp_path / tut
    shutil.copytree(ROOT / "tutorials" / tut, case,
                    ignore=shutil.ignore_patterns("processor*", "log.*", "polyMesh"))
    run(case, ["blockMesh"], "log.blockMesh")
    for orig in (case / "0").glob("alpha.*.orig"):
        shutil.copy(orig, orig.with_suffix(""))
    set_control(case, end_time=DELTA_T, libs=[str(_lib())])
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver", check=False)
    assert proc.returncode == 1, proc.stdout[-3000:]
    assert (f"mkt FATAL ERROR: {LIB} is the plug-in for the reactingMultiphaseEulerFoam"
            in proc.stdout)
    assert f'Use libs ("{FAMILIES[family]["lib"]}") with {family}' in proc.stdout
    assert "Duplicate entry" not in proc.stdout


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_the_two_phase_libraries_are_refused_here(bed, tmp_path, family):
    case = _clone(bed, tmp_path / family)
    set_control(case, end_time=DELTA_T, libs=[str(PLATFORM_LIB / FAMILIES[family]["lib"])])
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert proc.returncode == 1, proc.stdout[-3000:]
    assert (f"mkt FATAL ERROR: {FAMILIES[family]['lib']} is the plug-in for the {family}"
            in proc.stdout)
    assert f'Use libs ("{LIB}") with reactingMultiphaseEulerFoam' in proc.stdout
    assert "Duplicate entry" not in proc.stdout


def test_one_granular_phase_same_closures_as_the_reacting_library(tmp_path):
    """One granular phase and one gas: the RAS model's per-cell fields after one correct()
    (mktMultiphaseEvaluateClosures -ras, reactingMultiphaseEulerFoam's multiphaseSystem)
    equal those of the reacting two-phase library (mktReactingEvaluateClosures -ras,
    twoPhaseSystem) on the same states, to 1e-12 relative (the reduced point set of
    `mkt verify`; each family is also checked against mkt.model by `mkt verify`).
    Twice: as `mkt verify` sets it (Δt = 1e-30 s freezes Θ, negligible gas viscosity),
    and with a step of 1e-4 s and air's viscosity, where the drag damping 3 K Θ of the
    pair (the N-phase library reaches K through the phase system's private Kd) changes
    Θ by ~4 % (the control: the same reacting case without drag)."""
    from mkt.params import DEFAULT
    from mkt.verify import _coeffs_body, ras, runner

    body = _coeffs_body(DEFAULT, None)
    checked = 0
    drag_effect = 0.0
    variants = {"verify": ("1e-12", None), "drag": ("1.8e-5", "1e-4"), "nodrag": ("1e-12", "1e-4")}
    for k, g in enumerate(ras.REDUCED_GROUPS):
        phi, T, gd, _tag = ras._states(DEFAULT, g, True)
        tables = {}
        for family, variant in (("reacting", "verify"), ("multiphase", "verify"),
                                ("reacting", "drag"), ("multiphase", "drag"),
                                ("reacting", "nodrag")):
            mu_gas, dt = variants[variant]
            case = tmp_path / f"{family}{k}{variant}"
            ras._write_case(case, body, g, phi, T, gd, family)
            thermo = case / "constant" / "thermophysicalProperties.air"
            text = thermo.read_text()
            assert text.count("mu          1e-12;") == 1
            thermo.write_text(text.replace("mu          1e-12;", f"mu          {mu_gas};"))
            if dt:
                ctrl = case / "system" / "controlDict"
                text = ctrl.read_text()
                assert text.count("deltaT          1e-30;") == 1
                ctrl.write_text(text.replace("deltaT          1e-30;", f"deltaT          {dt};"))
            runner.run_tool([runner.find_app(family), "-ras"], case, "log.evaluate")
            tables[(family, variant)] = runner.read_table(case / "ras.dat")
        th0 = tables[("reacting", "nodrag")]["ras.Theta"]
        th1 = tables[("reacting", "drag")]["ras.Theta"]
        drag_effect = max(drag_effect,
                          float(np.max(np.abs(th1 - th0) / np.maximum(np.abs(th0), 1e-300))))
        for variant in ("verify", "drag"):
            _compare_tables(tables[("reacting", variant)], tables[("multiphase", variant)], g)
            checked += len(phi) * len(tables[("reacting", variant)])
    assert drag_effect > 1e-3
    assert checked > 1000


def _compare_tables(a, b, g) -> None:
    """Every column of two ras.dat tables equal to 1e-12 relative, all finite."""
    assert set(a) == set(b)
    for name in a:
        x, y = np.asarray(a[name]), np.asarray(b[name])
        assert np.all(np.isfinite(x)) and np.all(np.isfinite(y)), name
        scale = np.maximum(np.abs(x), 1e-300)
        bad = np.abs(y - x) > 1e-12 * scale + 1e-300
        assert not np.any(bad), (name, g, x[bad][:3], y[bad][:3])
    # a negative control: the fields are not trivially zero
    assert np.max(np.abs(a["ras.ps"])) > 0 and np.max(np.abs(a["ras.nut"])) > 0


def test_steady_homogeneous_shear_through_the_multiphase_ras_model(tmp_path):
    """`mkt verify --steady-shear` in this family (tutorials/homogeneousShear with
    reactingMultiphaseEulerFoam): the steady state of the transport equations equals the
    model's closed-form steady simple shear (mkt.model), reduced point set."""
    from mkt.params import DEFAULT
    from mkt.verify import verify_steady_shear

    o = verify_steady_shear(DEFAULT, None, True, tmp_path / "out", family="multiphase")
    assert o.passed, o.table


@pytest.mark.slow
def test_split_phase_invariance_first_steps(tmp_path):
    """`mkt case split-check`: multiphaseFluidisedBed against the one-phase bed in the same
    solver over the first 10 steps, within mkt.cases.multiphase.SPLIT_TOLERANCE; the two
    identical phases stay bit-identical to each other. ~25 s."""
    from mkt.cases.multiphase import SPLIT_PHASES, run_split_check

    from foamlib import FoamFile

    res = run_split_check(tmp_path, progress=False)      # 10 steps of the tutorials' Δt
    dt = float(FoamFile(TUTORIAL / "system" / "controlDict")["deltaT"])
    assert res["checked_times"] == [pytest.approx(10 * dt)]
    t = time_dirs(tmp_path / "split")[-1]
    split = tmp_path / "split" / t
    for f in ("alpha", "Theta"):
        a = read_field(tmp_path / "split", t, f"{f}.{SPLIT_PHASES[0]}")
        b = read_field(tmp_path / "split", t, f"{f}.{SPLIT_PHASES[1]}")
        assert np.array_equal(a, b), f
    assert split.is_dir()
    # the two-phase solver's alpha algorithm differs (implicit phase pressure): a larger
    # difference there is expected (and shows the comparison is not vacuous)
    assert res["vs_reactingTwoPhaseEulerFoam"][0]["dp_rel"] > 1e-4
    # where there are no solids (phi = 0, the freeboard) each of the n phases takes the
    # share 1/n of the closures at phiMin, so Theta there is the one-phase Theta too
    # (max |dTheta|/max Theta over every cell 1.4e-8 after 10 steps, 2026-12-23)
    assert res["vs_one_phase_multiphase"][0]["theta_max_rel"] < 1e-6
    # measured 2026-12-23 (8 written digits): sum alpha 1.0e-8, dp 0, Theta in the bed 5.6e-8
    assert res["passed"], res["vs_one_phase_multiphase"][0]


@pytest.mark.slow
def test_split_check_fails_with_the_stock_drag(tmp_path, monkeypatch):
    """Negative control of the check above: multiphaseFluidisedBed with v1912's
    GidaspowErgunWenYu, whose Wen-Yu part takes the gas fraction as 1 - alpha_k, is not
    split-invariant (measured 2026-12-23: sum alpha 3.3e-6 after 10 steps, from the
    bed surface) and the check says so. ~25 s."""
    import mkt.cases.run as case_run
    from mkt.cases.multiphase import SPLIT_TOLERANCE, run_split_check

    tut = tmp_path / "tutorials"
    for name in ("reactingFluidisedBed", "multiphaseFluidisedBed"):
        shutil.copytree(case_run.TUTORIALS / name, tut / name)
    pp = tut / "multiphaseFluidisedBed" / "constant" / "phaseProperties"
    s = pp.read_text()
    assert s.count("type            GidaspowErgunWenYuSummed;") == 2
    pp.write_text(s.replace("GidaspowErgunWenYuSummed;", "GidaspowErgunWenYu;"))
    monkeypatch.setattr(case_run, "TUTORIALS", tut)
    res = run_split_check(tmp_path / "work", progress=False)
    assert not res["passed"]
    assert res["vs_one_phase_multiphase"][0]["alpha_sum_max_abs"] > 10 * SPLIT_TOLERANCE[
        "alpha_sum_max_abs"]


@pytest.mark.slow
def test_binary_bed_short_run_and_report(tmp_path):
    """binaryFluidisedBed for 0.02 s through `mkt case run`, then the N-phase report:
    each solid phase's volume kept to a gross-error bound of 1e-4 (set after measuring:
    reactingMultiphaseEulerFoam itself loses 7.6e-6 of the one-phase bed's solids
    volume over these 100 steps, reactingTwoPhaseEulerFoam 1.5e-7; the binary bed 1.2e-5;
    all measured with 2 alpha sub-cycles, the tutorials now have 1),
    Θ finite and >= 0, the segregation index finite and small (the bed starts well
    mixed: S(0) = 0 exactly, both phases filling the same cells). ~1 min.

    The column's momentum budget (mkt.cases.budget, Newton: A Δp + F − A W = dM/dt +
    the rest) over the report's windows (0.002 s, from 0.01 s): the packed bed settles
    and is stopped, dM/dt/(A W) up to +0.35, and the rest R stays within 0.05 W
    (measured 2026-12-23: −0.022 … −0.038, growing with the deceleration: the inlet
    face, where the solids' flux is fixed at zero, is not in the budget). The negative
    control: with the acceleration's sign reversed the budget misses by more than
    0.3 W."""
    from mkt.cases.multiphase import multiphase_report
    from mkt.cases.run import run_case

    run = run_case("binaryFluidisedBed", tmp_path / "run", end_time=0.02, write_interval=0.002,
                   progress=False)
    s = multiphase_report(run, tmp_path / "report")
    assert s["phases"] == ["small", "large"]
    for k in s["phases"]:
        assert s["volume_drift_rel"][k] < 1e-4
        assert s["theta"][k]["finite"] and s["theta"][k]["min"] >= 0
    seg = s["segregation_index"]
    assert seg["t"][0] == 0 and seg["S"][0] == 0
    assert all(np.isfinite(seg["S"])) and max(abs(x) for x in seg["S"]) < 0.05
    assert (tmp_path / "report" / "segregation_index.png").is_file()
    rows = s["momentum_budget"]["windows"]
    assert len(rows) == 5 and all(r["samples"] == 2 for r in rows)
    assert max(r["dMdt"] for r in rows) > 0.2
    assert max(abs(r["R"]) for r in rows) < 0.05
    assert max(abs(1 - r["dp"] - r["F"] - r["dMdt"]) for r in rows) > 0.3
    assert (tmp_path / "report" / "momentum_budget.png").is_file()
