"""mkt.cases.multiphase: the segregation index and the per-phase profiles on synthetic
fields with known answers (no OpenFOAM run: the cell centres are given)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mkt.cases import multiphase as mp

HEADER = """FoamFile {{ version 2.0; format ascii; class volScalarField; object {name}; }}
dimensions [0 0 0 0 0 0 0];
internalField nonuniform List<scalar> {n} ( {values} );
boundaryField {{ }}
"""


def _write(case: Path, t: str, name: str, values) -> None:
    d = case / t
    d.mkdir(parents=True, exist_ok=True)
    v = " ".join(repr(float(x)) for x in values)
    (d / name).write_text(HEADER.format(name=name, n=len(values), values=v))


@pytest.fixture
def column(tmp_path, monkeypatch):
    """Four cells stacked in y at 0.5, 1.5, 2.5, 3.5 (two columns of x)."""
    centres = np.array([[x, y, 0.0] for y in (0.5, 1.5, 2.5, 3.5) for x in (0.0, 1.0)])
    monkeypatch.setattr(mp, "_centres", lambda run: centres)
    return tmp_path, centres


def test_segregation_index_of_known_states(column):
    case, c = column
    n = len(c)
    y = c[:, 1]
    # t = 0: well mixed (equal fractions everywhere) -> S = 0
    _write(case, "0", "alpha.small", np.full(n, 0.2))
    _write(case, "0", "alpha.large", np.full(n, 0.2))
    # t = 1: small only in the top row, large only in the bottom row
    _write(case, "1", "alpha.small", np.where(y == 3.5, 0.4, 0.0))
    _write(case, "1", "alpha.large", np.where(y == 0.5, 0.4, 0.0))
    # t = 2: the reverse
    _write(case, "2", "alpha.small", np.where(y == 0.5, 0.4, 0.0))
    _write(case, "2", "alpha.large", np.where(y == 3.5, 0.4, 0.0))
    t, s = mp.segregation_index(case)
    np.testing.assert_array_equal(t, [0.0, 1.0, 2.0])
    # centre-of-mass heights 3.5 and 0.5, all solids 2.0: S = (3.5 - 0.5)/2
    np.testing.assert_allclose(s, [0.0, 1.5, -1.5], rtol=0, atol=1e-15)


def test_phase_profiles_row_averages(column):
    case, c = column
    y = c[:, 1]
    x = c[:, 0]
    _write(case, "0", "alpha.small", np.zeros(len(c)))
    _write(case, "0.5", "alpha.smallMean", 0.1 * y + 0.01 * x)     # row mean 0.1 y + 0.005
    _write(case, "0.5", "alpha.largeMean", 0.5 - 0.1 * y)
    prof = mp.phase_profiles(case)
    np.testing.assert_allclose(prof["y"], [0.5, 1.5, 2.5, 3.5])
    np.testing.assert_allclose(prof["small"], 0.1 * prof["y"] + 0.005, rtol=1e-14)
    np.testing.assert_allclose(prof["large"], 0.5 - 0.1 * prof["y"], rtol=1e-14)


def test_phase_profiles_without_averages_name_the_field(column):
    case, c = column
    _write(case, "0", "alpha.small", np.zeros(len(c)))
    with pytest.raises(ValueError, match="alpha.smallMean"):
        mp.phase_profiles(case)
