"""The Δp/W arithmetic of the bed report on a synthetic run folder (no OpenFOAM).

A fake run directory with a known column (blockMeshDict: length L, inlet area A =
x extent × z extent), gas (molWeight, T.air, the outlet pressure: ideal-gas ρg), solids
(ρs, the solidsVolume series Vs) and pressure series built so that the pressure drop
that supports the bed is a known multiple of the bed weight:

    p_in(t) − p_out = ρg g L + W r(t),   W = ρs Vs g (1 − ρg/ρs) / A,

so ``dp_over_weight`` must return r(t) to round-off. The closed form is written here
from the inputs, independently of mkt.cases.bed. Each term is made large on purpose
(light solids: buoyancy 3 %; a tall column of hot gas: gas head 7 % of W), and the
negative controls show that a wrong area, a missing buoyancy or a missing gas head
would each fail the check.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from cpp_cases.fakerun import header, write_column
from mkt.cases import bed

G, R = 9.81, 8.314462618
LX, L, LZ = 0.2, 1.0, 0.05          # m: inlet area A = LX * LZ = 0.01 m2, column height L
MOL_WEIGHT, T_GAS, P_OUT = 28.9, 600.0, 1.0e5
RHO_S, V_S = 20.0, 0.004            # kg/m3, m3


def _series(run, function, t, values, file="surfaceFieldValue.dat"):
    d = run / "postProcessing" / function / "0"
    d.mkdir(parents=True)
    rows = "\n".join(f"{float(a)!r}\t{float(b)!r}" for a, b in zip(t, values))
    (d / file).write_text(f"# Time\tvalue\n{rows}\n")


def make_run(run, r, t, *, lz=LZ):
    """A fake bed run whose Δp/W is r(t) when read with the true area LX * LZ."""
    write_column(run, LX, L, lz, MOL_WEIGHT, T_GAS)
    (run / "constant" / "thermophysicalProperties.particles").write_text(
        header("dictionary", "thermophysicalProperties.particles")
        + f"mixture\n{{\n    equationOfState\n    {{\n        rho {RHO_S};\n    }}\n}}\n")
    rho_g = P_OUT * MOL_WEIGHT * 1e-3 / (R * T_GAS)
    weight = RHO_S * V_S * G * (1 - rho_g / RHO_S) / (LX * LZ)
    head = rho_g * G * L
    _series(run, "outletPressure", t, np.full(t.size, P_OUT))
    _series(run, "inletPressure", t, P_OUT + head + weight * r)
    _series(run, "solidsVolume", t, np.full(t.size, V_S), file="volFieldValue.dat")
    return rho_g, weight, head


@pytest.fixture
def synthetic(tmp_path):
    t = np.arange(1, 101) * 0.01
    r = 1.0 + 0.1 * np.sin(7.0 * t)
    rho_g, weight, head = make_run(tmp_path / "run", r, t)
    return tmp_path / "run", t, r, rho_g, weight, head


def test_dp_over_weight_is_the_closed_form(synthetic):
    run, t, r, rho_g, weight, head = synthetic
    # the terms are all large enough to matter
    assert rho_g / RHO_S > 0.02 and head / weight > 0.05
    ts, x = bed.dp_over_weight(run, t_start=0.3)
    np.testing.assert_array_equal(ts, t[t >= 0.3])
    np.testing.assert_allclose(x, r[t >= 0.3], rtol=1e-12)
    tt, dp, rho = bed.pressure_drop(run)
    assert rho == pytest.approx(rho_g, rel=1e-14)
    np.testing.assert_allclose(dp, weight * r, rtol=1e-11)


def test_the_pure_functions():
    rho_g = bed.ideal_gas_density(P_OUT, MOL_WEIGHT, T_GAS)
    assert rho_g == pytest.approx(P_OUT * 0.0289 / (R * T_GAS), rel=1e-15)
    assert bed.gas_head(rho_g, L) == pytest.approx(rho_g * G * L, rel=1e-15)
    w = bed.bed_weight_per_area(V_S, RHO_S, rho_g, LX * LZ)
    assert w == pytest.approx((RHO_S - rho_g) * V_S * G / (LX * LZ), rel=1e-14)
    dp = bed.pressure_drop_series(np.array([P_OUT + 10.0]), np.array([P_OUT]), rho_g, L)
    assert dp[0] == pytest.approx(10.0 - rho_g * G * L, rel=1e-12)
    with pytest.raises(ValueError, match="inlet area = 0"):
        bed.bed_weight_per_area(V_S, RHO_S, rho_g, 0.0)


def test_negative_controls(synthetic, tmp_path):
    """The check is not vacuous: each term, got wrong, moves Δp/W beyond the tolerance."""
    run, t, r, rho_g, weight, head = synthetic
    _ts, x = bed.dp_over_weight(run, t_start=0.0)

    def passes(candidate):
        return np.allclose(x, candidate, rtol=1e-9, atol=0)

    assert passes(r)
    # a wrong area: the same series in a case twice as deep (z) reads as half the weight
    make_run(tmp_path / "deep", r, t, lz=2 * LZ)
    _t2, x2 = bed.dp_over_weight(tmp_path / "deep", t_start=0.0)
    assert not np.allclose(x2, r, rtol=1e-3)
    np.testing.assert_allclose(x2, 2 * r, rtol=1e-12)
    # the numbers a computation without buoyancy, or without the gas head, would give
    w_no_buoyancy = RHO_S * V_S * G / (LX * LZ)
    assert not passes(weight * r / w_no_buoyancy)
    assert not passes((weight * r + head) / weight)
    # too few samples after t_start is an error, not a number
    with pytest.raises(ValueError, match=f"fewer than {bed.MIN_SERIES}"):
        bed.dp_over_weight(run, t_start=0.95)
    assert math.isfinite(float(np.mean(x)))


def test_pooled_dp_over_weight_of_two_synthetic_runs(tmp_path):
    """Two runs of known Δp/W series: the pooled mean is their sample-weighted mean
    (over t ≥ each run's start), and the running-average figure is written."""
    from mkt.cases.bed_report import pooled_figure

    t = np.arange(1, 101) * 0.01
    r1 = 1.0 + 0.05 * np.sin(5.0 * t)
    r2 = 0.98 + 0.05 * np.cos(3.0 * t)
    make_run(tmp_path / "a", r1, t)
    make_run(tmp_path / "b", r2, t)
    chains = [(tmp_path / "a", 0.2), (tmp_path / "b", 0.5)]
    pooled, series = bed.pooled_dp_over_weight(chains)
    expected = np.concatenate([r1[t >= 0.2 - 1e-12], r2[t >= 0.5 - 1e-12]]).mean()
    assert pooled["mean"] == pytest.approx(expected, rel=1e-12)
    assert [c["samples"] for c in pooled["chains"]] == [len(x) for _t, x in series] == [81, 51]
    png = pooled_figure(chains, series, pooled, tmp_path / "fig" / "pooled.png")
    assert png.stat().st_size > 5000
