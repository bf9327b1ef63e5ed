"""The ``phasePressureSecant`` interpolation scheme of the plug-in (docs/cpp.md, "The
phase-pressure force"): the face value of pPrime in the solvers' phase-pressure term as
the secant of the particle pressure at fixed Θ between the face's two cells.

Independent truth: the secant recomputed here, face by face, from the fields the solver
wrote at the same instant (α, Θ, γ̇ to 17 digits) with the NumPy reference
(:func:`mkt.model.source_terms`: p = ρs H Θ with the tutorial's shearCorrection, at the
face's mean Θ and γ̇) and v1912's Johnson–Jackson frictional pressure transcribed from
its source (Fr (α − αmin)^η / max(αmax − α, αDeltaMin)^p):

    pPrime_f = [p(α_N) − p(α_P)] / (α_N − α_P),

against the face field pPrimef.particles the model writes with writeDiagnostics (the
fvc::interpolate the solver's phase-pressure term calls), on every interior face of
reactingFluidisedBed after a few steps from its packed start (its own secant entry taken
out and the frictional onset put at 0.5, below the tutorial's φc), where the bed's
surface and the frictional range α > 0.5 make pPrime steep. Tolerance 1e-10 relative to the
face's value (the difference quotient loses about |p|/|Δp| of the 16 digits), on the faces
with |Δα| > 1e-6 (measured 2026-12-23: 1.4e-12 on 4178 of the 11770 interior faces).
The negative control: v1912's own face value, the linear mean of the written cell
pPrime, misses the secant by up to 28 times at the steep faces; and the same case with
the default ``linear`` scheme writes that mean (so the check sees which scheme ran).
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import (D_PARTICLE, RHO_PARTICLE, ROOT, clone, decompose, latest_time,
                                lib_path, prepare_bed, read_field, run, run_steps, set_control,
                                solver_ok, without_secant)
from mkt import model

SOLVER = "reactingTwoPhaseEulerFoam"
FAMILY = "reactingTwoPhaseEulerFoam"
STEPS = 10
SECANT = '    interpolate(pPrime.particles) phasePressureSecant particles;\n'

# The tutorial's particles (constant/turbulenceProperties.particles of reactingFluidisedBed)
E, MU = 0.8, 0.3
JJ = {"Fr": 0.05, "eta": 2.0, "p": 5.0, "alphaDeltaMin": 0.05,
      "alphaMinFriction": 0.5, "alphaMax": 0.62}


def _label_list(path: Path) -> np.ndarray:
    text = path.read_text()
    body = text[text.index("FoamFile"):]
    body = body[body.index("}") + 1:]
    m = re.search(r"(\d+)\s*\(", body)
    n = int(m.group(1))
    vals = np.array(body[m.end():body.index(")", m.end())].split(), dtype=np.int64)
    assert vals.size == n
    return vals


def _with_scheme(case: Path, entry: str) -> None:
    f = case / "system" / "fvSchemes"
    text = f.read_text()
    text, n = re.subn(r"(interpolationSchemes\s*\{\s*default\s+linear;\n)", r"\1" + entry,
                      text)
    assert n == 1
    f.write_text(text)


def _linear_case(case: Path) -> None:
    """The prepared tutorial as this module's base: the tutorial's own phasePressureSecant
    entry (and its comment) taken out, so v1912's linear mean is the face value, and the
    frictional onset at JJ's 0.5 (the tutorials start it at φc(0.3) = 0.596), so that the
    steep frictional range is on the faces the check compares."""
    f = case / "system" / "fvSchemes"
    f.write_text(without_secant(f.read_text()))
    assert "phasePressureSecant" not in f.read_text()
    t = case / "constant" / "turbulenceProperties.particles"
    text, n = re.subn(r"alphaMinFriction\s+[0-9.]+;", f"alphaMinFriction {JJ['alphaMinFriction']};",
                      t.read_text())
    assert n == 1
    t.write_text(text)


def _frictional_pressure(a: np.ndarray) -> np.ndarray:
    """v1912 JohnsonJacksonFrictionalStress::frictionalPressure (Pa)."""
    return (JJ["Fr"] * np.maximum(a - JJ["alphaMinFriction"], 0.0) ** JJ["eta"]
            / np.maximum(JJ["alphaMax"] - a, JJ["alphaDeltaMin"]) ** JJ["p"])


def _secant(aP, aN, T, gd) -> np.ndarray:
    def p(a):
        return model.source_terms(a, T, gd, E, MU, D_PARTICLE, RHO_PARTICLE,
                                  shearCorrection="shearRatio").p + _frictional_pressure(a)
    return (p(aN) - p(aP)) / (aN - aP)


@pytest.fixture(scope="module")
def beds(tmp_path_factory) -> dict[str, Path]:
    """reactingFluidisedBed after STEPS steps from its packed start, with the secant scheme
    and with the default linear interpolation."""
    base = tmp_path_factory.mktemp("secant")
    prepared = prepare_bed(ROOT / "tutorials" / "reactingFluidisedBed", base / "prepared")
    _linear_case(prepared)
    out = {}
    for name in ("secant", "linear"):
        case = clone(prepared, base / name)
        if name == "secant":
            _with_scheme(case, SECANT)
        run_steps(case, SOLVER, STEPS, [str(lib_path(FAMILY))])
        out[name] = case
    return out


def _faces(case: Path):
    t = latest_time(case)
    own = _label_list(case / "constant" / "polyMesh" / "owner")
    nei = _label_list(case / "constant" / "polyMesh" / "neighbour")
    own = own[:nei.size]
    fields = {k: read_field(case, t, f"{k}.particles")
              for k in ("alpha", "Theta", "gammaDot", "pPrime")}
    pf = read_field(case, t, "pPrimef.particles")
    assert pf.size == nei.size
    # the face's Theta and gammaDot: the mean of its two cells, as the scheme takes them
    for k in ("Theta", "gammaDot"):
        fields[k + "_f"] = 0.5 * (fields[k][own] + fields[k][nei])
    return own, nei, fields, pf


def _check_secant(case: Path) -> None:
    own, nei, f, pf = _faces(case)
    aP, aN = f["alpha"][own], f["alpha"][nei]
    T, gd = f["Theta_f"], f["gammaDot_f"]
    big = np.abs(aN - aP) > 1e-6          # well above the round-off of the quotient
    assert big.sum() > 100
    want = np.maximum(_secant(aP[big], aN[big], T[big], gd[big]), 0.0)
    got = pf[big]
    rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-300)
    assert float(rel.max()) < 1e-10, float(rel.max())
    # every face is a finite non-negative diffusivity
    assert np.all(np.isfinite(pf)) and np.all(pf >= 0)

    # negative control: v1912's face value, the linear mean of the cell pPrime, is not it
    linear = 0.5 * (f["pPrime"][own] + f["pPrime"][nei])
    miss = np.abs(linear[big] - want) / np.maximum(np.abs(want), 1e-300)
    assert float(miss.max()) > 0.1, float(miss.max())


@pytest.mark.openfoam
def test_the_face_value_is_the_secant_of_the_pressure(beds):
    _check_secant(beds["secant"])


@pytest.mark.openfoam
def test_the_secant_across_processor_boundaries(beds, tmp_path):
    """mpirun -np 2, the simple decomposition cutting the column at half its height,
    y = 0.5 m, which is the packed bed's surface (setFieldsDict: α = 0.55 below): the 30
    faces on the processor boundary are the steepest of all. They take the cell across the
    coupling, so the reconstructed face field is the secant of the reconstructed cell
    fields on every face, those included."""
    case = clone(beds["linear"], tmp_path / "np2")
    _with_scheme(case, SECANT)
    set_control(case, end_time=2e-4 * STEPS, libs=[str(lib_path(FAMILY))])
    decompose(case, "simple", 2)
    proc = run(case, ["mpirun", "--oversubscribe", "-np", "2", SOLVER, "-parallel"],
               "log.solver")
    assert solver_ok(proc.stdout)
    run(case, ["reconstructPar", "-latestTime"], "log.reconstructPar")
    _check_secant(case)


@pytest.mark.openfoam
def test_the_default_interpolation_writes_the_linear_mean(beds):
    own, nei, f, pf = _faces(beds["linear"])
    linear = 0.5 * (f["pPrime"][own] + f["pPrime"][nei])
    scale = max(float(np.abs(linear).max()), 1e-300)
    assert float(np.abs(pf - linear).max()) / scale < 1e-13
    aP, aN = f["alpha"][own], f["alpha"][nei]
    big = np.abs(aN - aP) > 1e-6
    T, gd = f["Theta_f"], f["gammaDot_f"]
    sec = np.maximum(_secant(aP[big], aN[big], T[big], gd[big]), 0.0)
    assert float(np.max(np.abs(pf[big] - sec) / np.maximum(sec, 1e-300))) > 0.1


@pytest.mark.openfoam
@pytest.mark.parametrize("entry, message", [
    ("    interpolate(pPrime.particles) phasePressureSecant;\n",
     "missing the granular phase's name"),
    ("    interpolate(pPrime.particles) phasePressureSecant grains;\n",
     "phase grains has no ChialvoSundaresan RAS model"),
])
def test_bad_scheme_arguments_are_refused(beds, tmp_path, entry, message):
    case = clone(beds["linear"], tmp_path / "bad")
    _with_scheme(case, entry)
    set_control(case, end_time=2e-4, libs=[str(lib_path(FAMILY))])
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert not solver_ok(proc.stdout)
    assert "phasePressureSecant" in proc.stdout and message in proc.stdout, proc.stdout[-2000:]


@pytest.mark.openfoam
def test_the_cell_momentum_form_is_refused(beds, tmp_path):
    """faceMomentum no: the solver interpolates rAU pPrime, which is not a pressure
    derivative; the scheme refuses it rather than return a wrong face value."""
    case = clone(beds["linear"], tmp_path / "pU")
    _with_scheme(case, SECANT)
    f = case / "system" / "fvSolution"
    text, n = re.subn(r"faceMomentum\s+yes;", "faceMomentum no;", f.read_text())
    assert n == 1
    f.write_text(text)
    set_control(case, end_time=2e-4, libs=[str(lib_path(FAMILY))])
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in proc.stdout
    assert "needs PIMPLE { faceMomentum yes; }" in proc.stdout, proc.stdout[-2000:]


@pytest.mark.openfoam
def test_twoPhaseEulerFoam_needs_the_name_it_interpolates(tmp_path):
    """twoPhaseEulerFoam interpolates D + pPrime under that expression's name: the plain
    key would never be used there, so it is refused with the name to select."""
    case = prepare_bed(ROOT / "tutorials" / "fluidisedBed", tmp_path / "tpef")
    _linear_case(case)
    _with_scheme(case, SECANT)
    set_control(case, end_time=2e-4, libs=[str(lib_path("twoPhaseEulerFoam"))])
    proc = run(case, ["twoPhaseEulerFoam"], "log.solver", check=False)
    assert proc.returncode != 0 and "FOAM FATAL IO ERROR" in proc.stdout
    assert "interpolate((turbulentDispersionModel:D+pPrime.particles))" in proc.stdout, \
        proc.stdout[-2000:]
