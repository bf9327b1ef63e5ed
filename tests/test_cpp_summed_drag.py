"""The gas-solid drag with the gas fraction as the continuous phase's α_c,
GidaspowErgunWenYuSummed (N-phase library; beyond v1912: docs/cpp.md).

Independent truths: v1912's own GidaspowErgunWenYu, which with one solid phase is the
same correlation (1 − α_d = α_c there), run on the same bed; the split-phase
invariance of multiphaseFluidisedBed (two identical phases reproduce one only if each
phase's drag sees the summed solids fraction: tests/test_cpp_multiphase.py, with the
stock drag as its negative control); the solver's own error path.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from cpp_cases.foamcase import (PLATFORM_LIB, ROOT, assert_keyword_refused, clone,
                                edit_once, max_rel_difference, prepare_bed, run, run_steps,
                                set_control)
from mkt.cases.multiphase import one_phase_multiphase_case

SOLVER = "reactingMultiphaseEulerFoam"
LIBS = [str(PLATFORM_LIB / "libmktMultiphaseKineticTheoryModels.so")]
FIELDS = ("alpha.particles", "Theta.particles", "U.particles", "U.air", "p")
STOCK = "type            GidaspowErgunWenYu;"


@pytest.fixture(scope="module")
def one_phase_bed(tmp_path_factory) -> Path:
    """reactingFluidisedBed as a one-solid-phase case of the N-phase solver (v1912's
    GidaspowErgunWenYu), meshed and filled."""
    base = tmp_path_factory.mktemp("drag")
    one_phase_multiphase_case(ROOT / "tutorials" / "reactingFluidisedBed", base / "src")
    return prepare_bed(base / "src", base / "bed")


def _with_drag(bed: Path, dest: Path, drag: str) -> Path:
    case = clone(bed, dest)
    edit_once(case / "constant" / "phaseProperties", STOCK, f"type            {drag};")
    return case


@pytest.mark.openfoam
def test_one_solid_phase_equals_the_stock_drag(one_phase_bed, tmp_path):
    """One solid phase, 10 steps: GidaspowErgunWenYuSummed gives v1912's
    GidaspowErgunWenYu bed to 1e-7 of each field's maximum (measured 2026-12-23: α 1.8e-9,
    Θ 1.2e-9, p 2e-11 after 10 steps; 6e-14, 3e-12, 6e-15 after one: round-off grown by
    the flow). Negative control: Ergun's correlation everywhere (no Wen–Yu above a gas
    fraction of 0.8) differs from both by more than 1e-4, so the comparison reaches the
    Wen–Yu branch, where the two models are written differently."""
    stock = clone(one_phase_bed, tmp_path / "stock")
    summed = _with_drag(one_phase_bed, tmp_path / "summed", "GidaspowErgunWenYuSummed")
    ergun = _with_drag(one_phase_bed, tmp_path / "ergun", "Ergun")
    t = run_steps(stock, SOLVER, 10, LIBS)
    assert run_steps(summed, SOLVER, 10, LIBS) == t
    assert run_steps(ergun, SOLVER, 10, LIBS) == t
    for f in FIELDS:
        assert max_rel_difference(stock, summed, t, f) < 1e-7, f
    assert max(max_rel_difference(stock, ergun, t, f) for f in FIELDS) > 1e-4


@pytest.mark.openfoam
@pytest.mark.parametrize("value, expect", [
    ("0", "residualRe = 0 must be > 0"),
    ("-1e-3", "residualRe = -0.001 must be > 0"),
    (None, "residualRe is required"),
])
def test_bad_residual_re_is_a_fatal_io_error(one_phase_bed, tmp_path, value, expect):
    case = _with_drag(one_phase_bed, tmp_path / f"re{value}", "GidaspowErgunWenYuSummed")
    p = case / "constant" / "phaseProperties"
    s = p.read_text()
    pattern = r"^( *)residualRe\s+1e-3;\n"
    assert len(re.findall(pattern, s, flags=re.M)) == 1
    s = re.sub(pattern, "" if value is None else rf"\g<1>residualRe      {value};\n", s,
               flags=re.M)
    p.write_text(s)
    set_control(case, end_time=2e-4, libs=LIBS)
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert_keyword_refused(proc, "residualRe", expect)
