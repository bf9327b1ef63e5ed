"""ThetaPressureCoupling: the Θ part of the particle-pressure force, explicit or implicit.

With `ThetaPressureGradient on` the model adds ρs H ∇Θ to the particles' momentum
(tests/test_cpp_pressure_gradient.py), with Θ of the last step. Above φc − deltaPhiReg
ρs H = ps/Θ is 10⁷–10⁸ kg/m³ and the dissipation slaves Θ to the compression work of
Eq. (47), so that force holds the last step's −ρs H Θ ∇·u: a bulk viscosity
zetaTheta = (ρs H)² Θ Δt/(1.5 α ρs + max(gammaCoeff, 0) Δt), applied explicitly, and
unstable where zetaTheta Δt/(α ρs Δx²) exceeds about 1/2 (docs/cpp.md "The implicit
Theta coupling"). `ThetaPressureCoupling implicit` adds the same viscosity implicitly on
the velocity's change over the step.

Checks:
- a box (the bed's patches, no gas inflow) of the reacting bed's particles at rest at
  α = 0.6 > φc(0.3) = 0.596, no gravity, the gas at rest, Θ = 1e-5 m²/s² with a hotter
  inlet face (the bed's inlet condition Θ = 1e-4): with the explicit coupling it runs away within twenty
  steps (negative control: the solver stops, or α leaves [0, 1]); with the implicit
  coupling it stays bounded (α of every corrector below the solver's alphaMax);
- in steady homogeneous shear the velocity does not change from step to step, so the
  option changes nothing there: the steady state with implicit equals the one with
  explicit to the solver's tolerance.
"""
from __future__ import annotations

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import ROOT, clone, lib_path, read_field, run, set_control
from mkt.validation.chute_foam import SECANT_SCHEME

pytestmark = pytest.mark.openfoam

TUTORIAL = ROOT / "tutorials" / "reactingFluidisedBed"
SOLVER = "reactingTwoPhaseEulerFoam"
PHI0 = 0.6          # above phic(0.3) = 0.596
DT = 1e-4           # the reacting bed's step with the onset at phic
END = 0.03          # 300 steps; the explicit coupling stops at 0.0019 s (measured, docs/cpp.md)
ALPHA_MAX = 0.62    # the solver's bound on alpha (phaseProperties)

BLOCKMESH = """FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
scale 1;
vertices ((0 0 -0.01) (0.1 0 -0.01) (0.1 0.1 -0.01) (0 0.1 -0.01)
          (0 0 0.01) (0.1 0 0.01) (0.1 0.1 0.01) (0 0.1 0.01));
blocks (hex (0 1 2 3 4 5 6 7) (20 20 1) simpleGrading (1 1 1));
edges ();
patches
(
    patch inlet ((1 5 4 0))
    patch outlet ((3 7 6 2))
    wall walls ((0 4 7 3) (2 6 5 1))
    empty frontAndBackPlanes ((0 3 2 1) (4 5 6 7))
);
mergePatchPairs ();
"""

_ALPHA = re.compile(r"^alpha\.particles volume fraction = \S+\s+Min\([^)]*\) = (\S+)"
                    r"\s+Max\([^)]*\) = (\S+)", re.M)


def _prepare(dest: Path) -> Path:
    """The box without its coupling: meshed, at rest, the reacting bed's settings with
    the onset at phic, the secant and ThetaPressureGradient on."""
    from foamlib import FoamFieldFile, FoamFile

    case = dest / "base"
    shutil.copytree(TUTORIAL, case, ignore=shutil.ignore_patterns(
        "processor*", "log.*", "polyMesh", "postProcessing", "[1-9]*", "*.orig"))
    (case / "system" / "blockMeshDict").write_text(BLOCKMESH)
    run(case, ["blockMesh"], "log.blockMesh")
    set_control(case, end_time=END, write_interval=END, delta_t=DT, write_precision=10,
                libs=[str(lib_path(SOLVER))])
    FoamFile(case / "constant" / "g")["value"] = [0.0, 0.0, 0.0]
    for name, value in (("alpha.particles", PHI0), ("alpha.air", 1.0 - PHI0)):
        shutil.copy(TUTORIAL / "0" / f"{name}.orig", case / "0" / name)
        FoamFieldFile(case / "0" / name).internal_field = value
    for name in ("U.air", "U.particles"):
        FoamFieldFile(case / "0" / name).internal_field = [0.0, 0.0, 0.0]
    FoamFieldFile(case / "0" / "U.air").boundary_field["inlet"]["inletVelocity"] = [0.0, 0.0, 0.0]
    FoamFieldFile(case / "0" / "Theta.particles").internal_field = 1e-5
    tp = case / "constant" / "turbulenceProperties.particles"
    s = tp.read_text()
    s, n = re.subn(r"alphaMinFriction\s+[^;]*;", "alphaMinFriction 0.596;", s)
    assert n == 1
    tp.write_text(s.replace("equilibrium             off;",
                            "equilibrium             off;\n        ThetaPressureGradient on;"))
    sch = case / "system" / "fvSchemes"
    sch.write_text(sch.read_text().replace("default     linear;\n",
                                           "default     linear;\n" + SECANT_SCHEME))
    return case


def _box(base: Path, coupling: str) -> tuple[int, float, float, str]:
    """Run a copy of the prepared box with the coupling; (exit code, min and max alpha
    of every corrector, log)."""
    case = clone(base, base.parent / coupling)
    tp = case / "constant" / "turbulenceProperties.particles"
    tp.write_text(tp.read_text().replace(
        "ThetaPressureGradient on;",
        f"ThetaPressureGradient on;\n        ThetaPressureCoupling {coupling};"))
    proc = run(case, [SOLVER], "log.solver", check=False, timeout=900)
    log = (case / "log.solver").read_text(errors="replace")
    found = [(float(a), float(b)) for a, b in _ALPHA.findall(log)]
    lo = min((a for a, _ in found), default=math.nan)
    hi = max((b for _, b in found), default=math.nan)
    return proc.returncode, lo, hi, log


def test_explicit_coupling_runs_away_implicit_stays_bounded(tmp_path):
    base = _prepare(tmp_path)
    rc, lo, hi, log = _box(base, "explicit")
    assert "ThetaPressureCoupling explicit" in log
    # negative control: the explicit coupling's runaway (measured: a floating-point
    # exception at t = 0.0019 s, alpha 1.09 in a corrector before it)
    assert rc != 0 or hi > 1 or lo < 0, (rc, lo, hi)

    rc, lo, hi, log = _box(base, "implicit")
    assert "ThetaPressureCoupling implicit" in log
    assert rc == 0, log[-3000:]
    assert 0 < lo and hi < ALPHA_MAX, (lo, hi)
    theta = read_field(tmp_path / "implicit", f"{END:g}", "Theta.particles")
    assert np.all(np.isfinite(theta)) and np.all(theta >= 0)


def test_implicit_coupling_leaves_steady_shear_unchanged(tmp_path):
    from mkt.verify import steady

    res = {c: steady.run_case(tmp_path / c, [0.3], 0.8, 0.3,
                              f"ThetaPressureGradient on;\nThetaPressureCoupling {c};")
           for c in ("explicit", "implicit")}
    for name in ("Theta.particles", "gammaDot.particles", "ps.particles"):
        np.testing.assert_allclose(res["implicit"][name], res["explicit"][name], rtol=1e-6,
                                   err_msg=name)
