"""dem_calibration/finite_size.py: the size-effect statistics against closed forms."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

_PATH = Path(__file__).resolve().parents[1] / "dem_calibration" / "finite_size.py"
_spec = importlib.util.spec_from_file_location("finite_size", _PATH)
fs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(fs)

N3 = np.array([2048.0, 8192.0, 32768.0])


def test_exact_q_inf_plus_a_over_n_is_recovered():
    q_inf, a = 0.75, 300.0
    s = np.array([0.01, 0.02, 0.04])
    r = fs.size_effect(N3, q_inf + a / N3, s)
    assert r["q_inf"] == pytest.approx(q_inf, rel=1e-12)
    assert r["a"] == pytest.approx(a, rel=1e-10)
    assert r["effect"] == pytest.approx(a / 2048.0, rel=1e-10)
    assert r["chi2"] == pytest.approx(0.0, abs=1e-18)


def test_slope_error_is_the_weighted_regression_closed_form():
    s = np.array([0.01, 0.02, 0.04])
    q = np.array([1.00, 0.97, 0.99])          # no exact line: chi2 > 0
    r = fs.size_effect(N3, q, s)
    w, x = 1.0 / s**2, 1.0 / N3
    var_a = 1.0 / (np.sum(w * x**2) - np.sum(w * x) ** 2 / np.sum(w))
    assert r["effect_se"] == pytest.approx(np.sqrt(var_a) / 2048.0, rel=1e-10)
    xb = np.sum(w * x) / np.sum(w)
    a = np.sum(w * (x - xb) * q) / np.sum(w * (x - xb) ** 2)
    assert r["a"] == pytest.approx(a, rel=1e-10)
    assert r["chi2"] > 0.1


def test_no_size_effect_gives_zero_and_two_sizes_give_z_only():
    r = fs.size_effect(N3, np.full(3, 2.0), np.full(3, 0.05))
    assert abs(r["effect"]) < 1e-12 and abs(r["z"]) < 1e-12
    r2 = fs.size_effect(np.array([2048.0, 8192.0]), np.array([1.1, 1.0]), np.array([0.03, 0.04]))
    assert r2["z"] == pytest.approx(0.1 / 0.05, rel=1e-12)
    assert "effect" not in r2


@pytest.mark.parametrize("N,q,s", [([2048.0], [1.0], [0.1]),
                                   ([8192.0, 2048.0], [1.0, 1.0], [0.1, 0.1]),
                                   ([2048.0, 8192.0], [1.0, 1.0], [0.1, 0.0])])
def test_bad_input_is_refused(N, q, s):
    with pytest.raises(ValueError, match="size_effect"):
        fs.size_effect(np.array(N), np.array(q), np.array(s))


def test_no_results_at_all(tmp_path, capsys):
    assert fs.main([str(tmp_path / "a"), str(tmp_path / "b"), str(tmp_path / "c")]) == 1
    assert "no state point" in capsys.readouterr().out


def test_json_table_from_the_committed_data(tmp_path):
    """--json writes one record per point and quantity measured at >= 2 sizes. With the
    N = 2048 and 8192 data only (the N = 32768 folder left out), every record's effect is
    the closed form (q_2048 - q_8192)/q_8192 of its own values and error
    hypot(s_2048, s_8192)/q_8192; with all three the records carry the a/N fit. The
    table loads as `mkt dem fit --size-systematic` reads it."""
    from mkt import fit
    data = _PATH.parent / "data" / "finite_size"
    two = tmp_path / "two.json"
    assert fs.main(["--json", str(two), str(data / "N2048"), str(data / "N8192"),
                    str(tmp_path / "none")]) == 0
    recs = fit.load_size_systematic(two)
    assert len(recs) == 18 and {r["quantity"] for r in recs} == set(fs.QUANTITIES)
    for r in recs:
        assert r["sizes"] == [2048, 8192]
        (q0, q1), (s0, s1) = r["values"], r["sems"]
        assert r["effect_rel"] == pytest.approx((q0 - q1) / q1, rel=1e-12)
        assert r["effect_se_rel"] == pytest.approx(np.hypot(s0, s1) / q1, rel=1e-12)
    three = tmp_path / "three.json"
    assert fs.main(["--json", str(three)]) == 0
    assert all(r["sizes"] == [2048, 8192, 32768] and "a/N fit" in r["method"]
               for r in fit.load_size_systematic(three))
    assert fs.main(["--json"]) == 2
