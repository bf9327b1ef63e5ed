"""The drag between two granular phases, SyamlalSolidSolid (N-phase library; beyond the
paper: mkt.solid_drag, docs/cpp.md).

Independent truths: the Percus–Yevick contact value (Lebowitz's g0_12 for equal sizes);
a second implementation (the NumPy transcription in mkt.solid_drag against the K the
solver's momentum equations use, cell by cell); the solver's own error path (bad
keywords stop with a FatalIOError naming them).
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import (PLATFORM_LIB, ROOT, assert_keyword_refused, clone,
                                edit_once, prepare_bed, read_field, run, set_control,
                                solver_ok, time_dirs)
from mkt import foam
from mkt.solid_drag import EPS_MIN, K_12, g0_12

TUTORIAL = ROOT / "tutorials" / "binaryFluidisedBed"
SOLVER = "reactingMultiphaseEulerFoam"
PAIR = "smallAndLarge"
D = {"small": 3e-4, "large": 6e-4}
RHO = 2500.0
LIBS = [str(PLATFORM_LIB / "libmktMultiphaseKineticTheoryModels.so")]
DRAG_E, DRAG_CF = "e               0.8;", "Cf              0.3;"


def test_g0_12_equal_sizes_is_percus_yevick():
    phi = np.linspace(0.0, 0.6, 13)
    d = 4e-4
    # two equal-size phases sharing phi: sum_k alpha_k/d_k = phi/d
    np.testing.assert_allclose(g0_12(phi, phi / d, d, d), (1 + phi / 2) / (1 - phi)**2,
                               rtol=1e-14)
    # negative control: 80 % of phi in the small of two sizes 300/600 µm differs (with
    # equal volume fractions of any two sizes g0_12 is the Percus–Yevick value again)
    p = phi[1:]
    g = g0_12(p, p * (0.8 / 3e-4 + 0.2 / 6e-4), 3e-4, 6e-4)
    np.testing.assert_allclose(g, 1 / (1 - p) + 1.8 * p / (1 - p)**2, rtol=1e-14)
    assert np.all(np.abs(g / ((1 + p / 2) / (1 - p)**2) - 1) > 1e-2)
    assert g0_12(1.0, 0.0, d, d) == pytest.approx(1 / EPS_MIN)


@pytest.mark.parametrize("kw, value", [("e", 0.0), ("e", 1.2), ("Cf", -0.1),
                                       ("e", float("nan"))])
def test_K_12_bad_constants_are_value_errors(kw, value):
    args = {"e": 0.8, "Cf": 0.0, kw: value}
    with pytest.raises(ValueError, match=rf"^{kw} = "):
        K_12(0.3, 0.3, RHO, RHO, 3e-4, 6e-4, 0.1, 2.0, **args)


@pytest.fixture(scope="module")
def bed(tmp_path_factory) -> Path:
    return prepare_bed(TUTORIAL, tmp_path_factory.mktemp("ssdrag") / "base")


def _set_velocity(case: Path, phase: str, uy: float) -> None:
    p = case / "0" / f"U.{phase}"
    s, n = re.subn(r"^internalField\s+uniform\s+\([^)]*\);",
                   f"internalField   uniform (0 {uy!r} 0);", p.read_text(), flags=re.M)
    assert n == 1, p
    p.write_text(s)


@pytest.mark.openfoam
def test_the_solvers_K_equals_the_numpy_reference(bed, tmp_path):
    """One step of the binary bed, one outer corrector, the sizes started at ±0.1 m/s:
    the solver evaluates the pair's K (Kd.smallAndLarge, written by writeObjects) from
    alpha after the step's alpha solve (the written alpha at t1) and U before the
    momentum solve (the initial U), so K_12 of those fields must equal it to round-off.
    Negative control: Carnahan–Starling's g0 of the summed phi instead of g0_12 is off
    by > 1 % in the bed (phi > 0.3)."""
    case = clone(bed, tmp_path / "K")
    edit_once(case / "system" / "fvSolution", "nOuterCorrectors 3;", "nOuterCorrectors 1;")
    _set_velocity(case, "small", 0.1)
    _set_velocity(case, "large", -0.1)
    ctrl = case / "system" / "controlDict"
    edit_once(ctrl, "functions\n{", "functions\n{\n    writeKd\n    {\n        type writeObjects;\n"
          "        libs (utilityFunctionObjects);\n        objects (Kd." + PAIR + ");\n"
          "        writeOption anyWrite;\n        writeControl writeTime;\n    }\n")
    set_control(case, end_time=2e-4, libs=LIBS)
    proc = run(case, [SOLVER], "log.solver")
    assert solver_ok(proc.stdout)
    assert "Selecting dragModel for (small and large): SyamlalSolidSolid" in proc.stdout
    t = time_dirs(case)[-1]
    assert t != "0"
    k_foam = foam.read_field(case / t / f"Kd.{PAIR}")
    a = {ph: read_field(case, t, f"alpha.{ph}") for ph in D}
    phi = np.maximum(a["small"], 0) + np.maximum(a["large"], 0)
    s = np.maximum(a["small"], 0) / D["small"] + np.maximum(a["large"], 0) / D["large"]
    g0 = g0_12(phi, s, D["small"], D["large"])
    k_np = K_12(a["small"], a["large"], RHO, RHO, D["small"], D["large"], 0.2, g0, 0.8, 0.3)
    sel = (a["small"] > 1e-3) & (a["large"] > 1e-3)
    assert sel.sum() > 1000 and np.all(k_np[sel] > 1) and np.max(k_np) > 1e6
    np.testing.assert_allclose(k_foam[sel], k_np[sel], rtol=1e-12)
    np.testing.assert_allclose(k_foam[~sel], k_np[~sel], rtol=1e-12, atol=1e-9)
    cs = (1 - phi / 2) / (1 - phi)**3
    k_cs = K_12(a["small"], a["large"], RHO, RHO, D["small"], D["large"], 0.2, cs, 0.8, 0.3)
    bed = sel & (phi > 0.3)
    assert bed.sum() > 1000
    assert np.min(np.abs(k_cs[bed] / k_foam[bed] - 1)) > 0.01


@pytest.mark.openfoam
@pytest.mark.parametrize("what, old, new, expect", [
    ("e", DRAG_E, "e               1.2;", "e = 1.2 must be in (0, 1]"),
    ("e", DRAG_E, "", "is required"),
    ("Cf", DRAG_CF, "Cf              -1;", "Cf = -1 must be >= 0"),
])
def test_bad_keyword_is_a_fatal_io_error(bed, tmp_path, what, old, new, expect):
    case = clone(bed, tmp_path / f"{what}{len(new)}")
    edit_once(case / "constant" / "phaseProperties", old, new)
    set_control(case, end_time=2e-4, libs=LIBS)
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert_keyword_refused(proc, what, expect)


@pytest.mark.openfoam
def test_a_pair_with_the_gas_is_refused(bed, tmp_path):
    case = clone(bed, tmp_path / "gas")
    model = "\n    {\n        type            SyamlalSolidSolid;"
    edit_once(case / "constant" / "phaseProperties", "    (small and large)" + model,
          "    (small and air)" + model)
    set_control(case, end_time=2e-4, libs=LIBS)
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout, proc.stdout[-3000:]
    assert "phase air is not granular" in proc.stdout, proc.stdout[-3000:]
