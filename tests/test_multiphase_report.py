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


def _split_pair(tmp_path, monkeypatch, shift: float, halve: bool = True):
    """A one-phase run and a split run of the same known snapshots: the split run's
    phases each α/2 (or α with halve=False), Θ the same, Δp shifted by ``shift`` Pa."""
    from mkt import foam
    from mkt.cases import bed

    centres = np.array([[x, y, 0.0] for y in (0.5, 1.5, 2.5, 3.5) for x in (0.0, 1.0)])
    monkeypatch.setattr(mp, "_centres", lambda run: centres)
    monkeypatch.setattr(mp, "_solids_density", lambda run, k: 2500.0)
    monkeypatch.setattr(bed, "_geometry", lambda run: (4.0, 0.003))
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, 1.0, 201)
    dp = 7000.0 + 500.0 * rng.standard_normal(t.size)
    one, split = tmp_path / "one", tmp_path / "split"
    monkeypatch.setattr(bed, "pressure_drop",
                        lambda run: (t, dp + (shift if Path(run) == split else 0.0), 1.0))
    vol = {one: np.array([1.2e-3]), split: np.array([[6e-4, 6e-4]])}
    monkeypatch.setattr(foam, "load_series", lambda run, f, all_columns=False:
                        (np.array([0.001]), vol[Path(run)]))
    for i, ts in enumerate(("0.5", "0.6", "0.7", "0.8", "0.9", "1")):
        a = np.clip(0.55 - 0.15 * centres[:, 1] + 0.02 * rng.standard_normal(len(centres)), 0, None)
        th = np.full(len(centres), 1e-3 * (1 + i))
        _write(one, ts, "alpha.particles", a)
        _write(one, ts, "Theta.particles", th)
        for k in mp.SPLIT_PHASES:
            _write(split, ts, f"alpha.{k}", a / 2 if halve else a)
            _write(split, ts, f"Theta.{k}", th)
    return one, split, t, dp


def test_split_statistics_known_answers(tmp_path, monkeypatch):
    from mkt.cases import bed

    one, split, t, dp = _split_pair(tmp_path, monkeypatch, shift=70.0)
    r = mp.split_statistics(one, split, 0.5, 1.0)
    w = bed.bed_weight_per_area(1.2e-3, 2500.0, 1.0, 0.003)
    sel = t >= 0.5
    assert r["dp_over_weight"]["one"]["mean"] == pytest.approx(np.mean(dp[sel]) / w, rel=1e-12)
    assert r["dp_over_weight"]["difference"] == pytest.approx(70.0 / w, rel=1e-9)
    assert r["dp_over_weight"]["one"]["standard_error"] == pytest.approx(
        r["dp_over_weight"]["split"]["standard_error"], rel=1e-9)
    assert r["theta_bed"]["difference"] == 0.0
    assert r["theta_bed"]["one"]["mean"] == pytest.approx(3.5e-3, rel=1e-12)
    assert r["alpha_sum_profile"]["max_abs_difference"] == 0.0
    assert r["alpha_sum_profile"]["snapshots"] == [6, 6]


def test_split_statistics_negative_control_unhalved_phases(tmp_path, monkeypatch):
    one, split, _t, _dp = _split_pair(tmp_path, monkeypatch, shift=0.0, halve=False)
    r = mp.split_statistics(one, split, 0.5, 1.0)
    prof = r["alpha_sum_profile"]
    assert prof["max_abs_difference"] > 0.3            # the sum is twice the one-phase α
    assert prof["rows_beyond_2_standard_errors"] == prof["rows"]
