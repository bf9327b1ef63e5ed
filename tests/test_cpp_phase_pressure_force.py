"""The diagnostic phasePressureForce.<phase> of the ChialvoSundaresan RAS model
(writeDiagnostics on; docs/cpp.md "The phase-pressure force"), through the
``phasePressureForce`` function object of tutorials/binaryFluidisedBed.

Independent truth: the force recomputed here from the written fields the solver used,
pPrime.<phase> and alpha.<phase> (17 digits), as the solvers' face term
−pPrime_f snGrad(α)|S_f| summed over the horizontal interior faces of the uniform mesh
(pPrime_f the linear average of the two cells, fvSchemes ``default linear``; zero on
the inlet and outlet, where pPrime is zero and α zero-gradient):

    F_k = −A Σ_faces ½(pPrime_below + pPrime_above)(α_above − α_below),

A the face area. The function object's vertical component of the volume integral of
the reconstructed field must equal it to round-off (1e-12), for each of the two phases
(measured 2026-12-23 after 30 steps from the packed start: 2.9e-14 and 1.9e-14 of
0.070 N and 0.111 N). The negative control: the same sum with the cell values of pPrime taken from below only
(an upwind face value) differs by more than the tolerance (0.37 N and 0.39 N), so the
check resolves the face interpolation.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import PLATFORM_LIB, ROOT, prepare_bed, read_field, run_steps
from mkt import foam
from mkt.cases import budget

SOLVER = "reactingMultiphaseEulerFoam"
LIBS = [str(PLATFORM_LIB / "libmktMultiphaseKineticTheoryModels.so")]
PHASES = ("small", "large")
STEPS = 30


def _grid(centres: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Values on the (ny, nx) grid of a uniform 2-D mesh."""
    x = np.round(centres[:, 0], 10)
    y = np.round(centres[:, 1], 10)
    xs, ix = np.unique(x, return_inverse=True)
    ys, iy = np.unique(y, return_inverse=True)
    assert len(xs) * len(ys) == len(centres)
    g = np.empty((len(ys), len(xs)))
    g[iy, ix] = values
    return g


def _column_force(pprime: np.ndarray, alpha: np.ndarray, face_area: float,
                  upwind: bool = False) -> float:
    pf = pprime[:-1] if upwind else 0.5 * (pprime[1:] + pprime[:-1])
    return float(-face_area * np.sum(pf * (alpha[1:] - alpha[:-1])))


@pytest.fixture(scope="module")
def bed(tmp_path_factory) -> Path:
    """binaryFluidisedBed after STEPS steps from the packed start, the function
    objects sampled every step."""
    base = tmp_path_factory.mktemp("ppf")
    case = prepare_bed(ROOT / "tutorials" / "binaryFluidisedBed", base / "bed")
    control = case / "system" / "controlDict"
    text = control.read_text()
    text, n = re.subn(r"(phasePressureForce\s*\{\s*\$solidsVolume;)",
                      r"\1\n        writeInterval   1;", text)
    assert n == 1
    control.write_text(text)
    run_steps(case, SOLVER, STEPS, LIBS)
    return case


@pytest.mark.openfoam
def test_the_function_object_is_the_face_sum_of_the_written_fields(bed):
    t = [p.name for p in foam.time_dirs(bed)][-1]
    centres = foam.cell_centres(bed)
    bm = (bed / "system" / "blockMeshDict").read_text()
    nx = int(re.search(r"hex\s*\([^)]*\)\s*\((\d+)\s+\d+\s+\d+\)", bm).group(1))
    from mkt.cases.bed import _geometry

    _length, area = _geometry(bed)
    face_area = area / nx
    tf, cols = foam.load_series(bed, budget.FORCE_FUNCTION, all_columns=True)
    assert tf[-1] == pytest.approx(float(t), rel=1e-12)
    assert len(tf) == STEPS
    row = np.asarray(cols[-1])
    for i, k in enumerate(PHASES):
        pprime = _grid(centres, read_field(bed, t, f"pPrime.{k}"))
        alpha = _grid(centres, read_field(bed, t, f"alpha.{k}"))
        want = _column_force(pprime, alpha, face_area)
        got = float(row[3 * i + 1])
        assert abs(want) > 1e-6, k                  # a force to compare
        assert got == pytest.approx(want, rel=1e-12), k
        upwind = _column_force(pprime, alpha, face_area, upwind=True)
        assert abs(upwind - want) > 1e-6 * abs(want), k
    # the module sums the phases' vertical components
    _t, total = budget.phase_pressure_force_series(bed)
    assert total[-1] == pytest.approx(float(row[1] + row[4]), rel=1e-14)
