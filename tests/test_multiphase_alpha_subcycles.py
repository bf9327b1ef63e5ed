"""reactingMultiphaseEulerFoam v1912 and alpha sub-cycling (nAlphaSubCycles).

v1912's ``multiphaseSystem::solve`` sub-cycles the phase fractions with a bare
``subCycleTime``: after the sub-cycles α.oldTime() is the value at the start of the last
sub-cycle, so every PIMPLE outer corrector after the first integrates the α equations
from the previous corrector's result instead of from the old time
(``mkt.cases.multiphase.check_alpha_subcycles``). The N-phase tutorials therefore use
``nAlphaSubCycles 1``.

Independent truth used: conservation of each solid phase's volume. The solids cannot
leave (U of every solid phase is fixed at 0 on the inlet and the outlet, slip on the
walls) and the initial volume per phase is the closed form of setFieldsDict's box,
α0 × 0.15 m × 0.5 m × 0.02 m. In the first outer corrector of the first step the
dilatation rates are not yet known, so that corrector's α is off by ~1e-5; a solver
that restarts each corrector from the old time discards it, one that re-integrates
keeps it. Negative control: the same bed with one outer corrector (nothing to discard
the first corrector's error) keeps it. ``nAlphaSubCycles 2`` with the tutorials'
``nOuterCorrectors 3``, measured to keep the error as well (+2.73e-5), is refused by the
library (``mkt::continuousPhase::checkAlphaSubCycles``: a FatalIOError naming the keyword).
"""
from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import PLATFORM_LIB, ROOT, read_field, run, set_control, solver_ok

from mkt.cases.multiphase import SPLIT_PHASES, check_alpha_subcycles, one_phase_multiphase_case

TUTORIALS = ROOT / "tutorials"
DELTA_T = 2e-4
ALPHA0 = 0.275                      # each of the two identical phases in the initial box
BOX_VOLUME = 0.15 * 0.5 * 0.02      # setFieldsDict box (0 0 -0.1)-(0.15 0.5 0.1) in the mesh
CELL_VOLUME = 0.005 * 0.005 * 0.02  # blockMesh 30 x 200 x 1 on 0.15 x 1 x 0.02 m


def test_the_multiphase_cases_do_not_sub_cycle_alpha(tmp_path):
    """The two N-phase tutorials and the one-phase reference bed built for them have
    nAlphaSubCycles 1; a case with 2 (reactingFluidisedBed, the two-phase solver's
    tutorial) is refused with a ValueError naming the keyword and the value."""
    assert check_alpha_subcycles(TUTORIALS / "multiphaseFluidisedBed") == 1
    assert check_alpha_subcycles(TUTORIALS / "binaryFluidisedBed") == 1
    one = one_phase_multiphase_case(TUTORIALS / "reactingFluidisedBed", tmp_path / "one")
    assert check_alpha_subcycles(one) == 1
    with pytest.raises(ValueError, match=r"nAlphaSubCycles = 2"):
        check_alpha_subcycles(TUTORIALS / "reactingFluidisedBed")


def _split_bed(dest: Path, n_sub: int, n_outer: int = 3, expect_ok: bool = True):
    shutil.copytree(TUTORIALS / "multiphaseFluidisedBed", dest,
                    ignore=shutil.ignore_patterns("processor*", "log.*", "polyMesh",
                                                  "postProcessing"))
    fv = dest / "system" / "fvSolution"
    text = re.sub(r"^(\s*nAlphaSubCycles\s+)\d+;", rf"\g<1>{n_sub};", fv.read_text(),
                  flags=re.M)
    text, n = re.subn(r"^(\s*nOuterCorrectors\s+)\d+;", rf"\g<1>{n_outer};", text, flags=re.M)
    assert n == 1
    fv.write_text(text)
    run(dest, ["blockMesh"], "log.blockMesh")
    for orig in (dest / "0").glob("alpha.*.orig"):
        shutil.copy(orig, orig.with_suffix(""))
    run(dest, ["setFields"], "log.setFields")
    set_control(dest, end_time=5 * DELTA_T,
                libs=[str(PLATFORM_LIB / "libmktMultiphaseKineticTheoryModels.so")])
    proc = run(dest, ["reactingMultiphaseEulerFoam"], "log.solver", check=False)
    if expect_ok:
        assert solver_ok(proc.stdout)
        return dest
    return proc


def _volume_error(case: Path) -> dict[str, float]:
    """Relative change of each solid phase's volume after the 5 steps against the closed
    form of the initial bed."""
    v0 = ALPHA0 * BOX_VOLUME
    out = {}
    for k in SPLIT_PHASES:
        a0 = read_field(case, "0", f"alpha.{k}")
        # the set-up itself: setFields put exactly the box's volume in
        assert abs(float(np.sum(a0)) * CELL_VOLUME - v0) < 1e-12 * v0
        a = read_field(case, "0.001", f"alpha.{k}")
        out[k] = float(np.sum(a)) * CELL_VOLUME / v0 - 1.0
    return out


@pytest.mark.openfoam
def test_split_bed_conserves_each_phase_without_sub_cycles_and_not_with_one_corrector(tmp_path):
    """multiphaseFluidisedBed, 5 steps from the packed start: with the tutorial's
    nAlphaSubCycles 1 (3 outer correctors) each phase's volume is kept to 1e-6 (measured
    -4.2e-8); with one outer corrector (negative control) the first corrector's error
    stays (> 1e-5). ~5 s."""
    ok = _volume_error(_split_bed(tmp_path / "sub1", 1))
    bad = _volume_error(_split_bed(tmp_path / "outer1", 1, n_outer=1))
    for k in SPLIT_PHASES:
        assert abs(ok[k]) < 1e-6, (k, ok, bad)
        assert bad[k] > 1e-5, (k, ok, bad)


@pytest.mark.openfoam
def test_sub_cycling_with_outer_correctors_is_refused(tmp_path):
    """nAlphaSubCycles 2 with nOuterCorrectors 3: a FatalIOError naming the keyword and
    the valid setting, before the first step; with one outer corrector 2 sub-cycles run."""
    proc = _split_bed(tmp_path / "sub2", 2, expect_ok=False)
    out = (proc.stdout or "") + (proc.stderr or "")
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in out and "nAlphaSubCycles 2 with PIMPLE nOuterCorrectors 3" in out
    assert "Valid: nAlphaSubCycles 1" in out and "fvSolution" in out
    assert "Starting time loop" not in out
    _split_bed(tmp_path / "sub2outer1", 2, n_outer=1)
