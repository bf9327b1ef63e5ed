"""`mkt verify`: the C++ library point by point against the NumPy reference.

These tests need the C++ applications and plug-in libraries installed by
scripts/setup.sh (platform/, or MKT_PLATFORM); they FAIL, not skip, when they are
missing — a missing build is a broken set-up, not an optional feature.
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from mkt import model
from mkt.params import DEFAULT
from mkt.tables import coefficient_dictionary
from mkt.verify import compare as cmp
from mkt.verify import points, references, runner
from mkt import verify


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mkt.cli", "verify", *args],
                          capture_output=True, text=True)


# --------------------------------------------------------------- the C++ library
@pytest.mark.parametrize("family", ["twoPhaseEuler", "reacting"])
def test_reduced_closures_agree_with_numpy(family, tmp_path):
    o = verify.verify_closures(family, DEFAULT, reduced=True, out=tmp_path)
    assert o.passed, o.table
    names = {r.name for r in o.results}
    # every sub-model and every per-cell quantity of the RAS model is compared (the
    # closures over many (e, mu) with shearCorrection named; the default per pair below)
    for q in ("g0", "g0prime", "p", "pPrime", "nuInertial", "nuYield", "kappa", "Jvis",
              "Gamma", "deltaTau", "deltaGamma", "chi", "Iprime", "phic", "etas"):
        assert f"mktShearRatio.closures.{q}" in names and f"mktShearNone.closures.{q}" in names
    for q in ("radial.ChialvoSundaresan.g0", "radial.Torquato.g0prime",
              "viscosity.GarzoDufty.nu", "conductivity.GarzoDufty.kappa",
              "pressure.GarzoDufty.coeffPrime"):
        assert f"mkt.{q}" in names
    closed = [r for r in o.results if r.tol > 0]
    assert max(r.max_err for r in closed) <= 1e-12
    assert (tmp_path / f"closures-{family}.png").stat().st_size > 10_000
    # shearCorrection shearRatioRoughSpheres (beyond the paper): every closure of each
    # particle pair, the rotational loss included
    for e, mu in points.SPIN_PAIRS:
        for q in ("Gamma", "gammaCoeff", "Gamma_r", "Gamma_rCoeff", "p", "shearWeight"):
            assert f"mktSpin.closures.{q} (e={e}, mu={mu})" in names
            # and with neither keyword nor table: the library's default and its own
            # table (RoughSpheresTable.H)
            assert f"mktSpinOwn.closures.{q} (e={e}, mu={mu})" in names


def test_spin_closures_against_another_pairs_table_fail(tmp_path):
    """The rotational check can fail: the C++ closures of (e, μ) = (0.7, 0.3) against
    references built with the table of μ = 0.5 (a_T, a_R differ by tens of per cent)."""
    from mkt.rough_spheres import rotation_table
    pts = points.spin_point_set(points.model_point_set(DEFAULT, reduced=True), 0.7, 0.3)
    cpp = verify._evaluate("twoPhaseEuler", pts,
                           verify._spin_model_set(DEFAULT, None, 0.7, 0.3), tmp_path)
    good = references.mkt_references(pts, DEFAULT, "mktSpin", "none", submodels=False,
                                     shearCorrection="shearRatioRoughSpheres",
                                     rotation=rotation_table(0.7, 0.3))
    res = {r.name: r for r in cmp.compare(cpp, good)[0]}
    assert res["mktSpin.closures.Gamma"].passed and res["mktSpin.closures.Gamma_r"].passed
    other = rotation_table(0.7, 0.5)
    wrong = references.mkt_references(pts, DEFAULT, "mktSpin", "none", submodels=False,
                                      shearCorrection="shearRatioRoughSpheres",
                                      rotation=type(other)(0.7, 0.3, other.kt_over_kn,
                                                           other.rho, other.a_T, other.a_R))
    res = {r.name: r for r in cmp.compare(cpp, wrong)[0]}
    assert not res["mktSpin.closures.Gamma"].passed
    assert not res["mktSpin.closures.Gamma_r"].passed
    assert res["mktSpin.closures.p"].passed          # the rest does not see the table


@pytest.mark.parametrize("family", ["twoPhaseEuler", "reacting"])
def test_reduced_ras_model_agrees_with_numpy(family, tmp_path):
    o = verify.verify_ras(family, DEFAULT, reduced=True, out=tmp_path)
    assert o.passed, o.table
    names = {r.name for r in o.results}
    assert {"ras.nut", "ras.kappa", "ras.pPrime", "ras.Theta", "ras.Gamma",
            "ras.Jvis"} <= names


def test_a_wrong_constant_in_the_coefficient_dictionary_fails(tmp_path):
    """The harness can fail: alpha2 off by 1e-7 relative in the C++ dictionary."""
    coeffs = tmp_path / "wrong"
    coeffs.write_text(coefficient_dictionary(DEFAULT).replace(
        "alpha2           0.58;", "alpha2           0.5800001;"))
    assert "0.5800001" in coeffs.read_text()
    r = run_cli("--reduced", "--family", "twoPhaseEuler", "--coeffs", str(coeffs),
                "--out", str(tmp_path / "out"))
    assert r.returncode == 1, r.stdout + r.stderr
    assert "mktShearRatio.closures.g0 " in r.stdout and "FAIL" in r.stdout
    # and the right dictionary passes
    good = tmp_path / "good"
    good.write_text(coefficient_dictionary(DEFAULT))
    r = run_cli("--reduced", "--family", "twoPhaseEuler", "--coeffs", str(good),
                "--out", str(tmp_path / "out2"))
    assert r.returncode == 0, r.stdout + r.stderr


@pytest.mark.parametrize("family", ["twoPhaseEuler", "reacting"])
def test_reduced_steady_shear_through_the_ras_model(family, tmp_path):
    o = verify.verify_steady_shear(DEFAULT, reduced=True, out=tmp_path, family=family)
    assert o.passed, o.table
    byname = {r.name: r for r in o.results}
    # measured on the reduced set (twoPhaseEuler / reacting): max relative error
    # T 7.2e-9 / 3.7e-9, p 2.9e-8 / 1.5e-8, tau/p 1.6e-9 / 8.1e-10
    for q in ("T", "p", "tau/p"):
        assert byname[q].max_rel <= 1e-7, (q, byname[q].max_rel)
    assert o.extra["steadiness"] < 1e-7 and o.extra["homogeneity"] < 1e-8


def test_reduced_steady_shear_detects_a_wrong_constant(tmp_path):
    """Negative control: alpha1 (Eq. 27) 1e-5 relative too large in the C++ dictionary
    raises the dense steady temperature by ~1e-5 (T ∝ alpha1 on the dense branch): the
    check fails, although the error is well below the former tolerance 1e-4."""
    coeffs = tmp_path / "wrong"
    coeffs.write_text(coefficient_dictionary(DEFAULT).replace(
        "alpha1           0.06;", "alpha1           0.0600006;"))
    assert "0.0600006" in coeffs.read_text()
    o = verify.verify_steady_shear(DEFAULT, coeffs, reduced=True, out=tmp_path / "out",
                                   family="twoPhaseEuler")
    byname = {r.name: r for r in o.results}
    assert not o.passed and not byname["T"].passed, o.table
    assert 3e-6 < byname["T"].max_rel < 1e-4, o.table


def test_cli_bad_input_exits_2_naming_the_parameter(tmp_path):
    r = run_cli("--family", "threePhase", "--out", str(tmp_path))
    assert r.returncode == 2 and "--family" in r.stderr
    r = run_cli("--coeffs", str(tmp_path / "nope"), "--out", str(tmp_path))
    assert r.returncode == 2 and "--coeffs" in r.stderr
    assert "Traceback" not in r.stderr


def test_missing_application_is_an_error_not_a_skip(tmp_path, monkeypatch):
    monkeypatch.setenv("MKT_PLATFORM", str(tmp_path / "nowhere"))
    with pytest.raises(runner.SetupError, match="mktEvaluateClosures not found"):
        runner.find_app("twoPhaseEuler")


# ------------------------------------------------------- the harness, no C++ needed
def test_point_set_covers_the_range():
    pts = points.model_point_set(DEFAULT)
    tags = set(pts.tag)
    for t in ("phi=0", "phi=phiMin", "dilute", "moderate", "near phic", "phiR-", "phiR",
              "phiR+", "regularised", "phi=phic", "beyond phic", "phi=1"):
        assert t in tags
    assert 0.0 in pts.T and 0.0 in pts.gamma_dot and np.any(pts.gamma_dot < DEFAULT.gammaDotMin)
    assert set(DEFAULT.muTable) <= set(pts.mu)                   # on the nodes
    assert len(set(pts.mu) - set(DEFAULT.muTable)) >= 4         # between the nodes
    assert np.any((pts.e == 1.0) & (pts.mu == 0.0))
    phic = DEFAULT.phic(pts.mu)
    assert np.any(pts.phi == phic - DEFAULT.deltaPhiReg)        # the tangent point itself
    assert 20_000 < len(pts) < 100_000
    red = points.model_point_set(DEFAULT, reduced=True)
    assert len(red) < len(pts) / 10


def test_compare_finds_a_one_ulp_table_difference_and_tolerates_round_off():
    pts = points.model_point_set(DEFAULT, reduced=True)
    ref = references.mkt_references(pts, DEFAULT, submodels=False)
    cpp = {k: v.value.copy() for k, v in ref.items()}
    cpp["mkt.closures.g0"] = cpp["mkt.closures.g0"] * (1 + 4e-16)     # round-off
    cpp["mkt.closures.phic"] = np.nextafter(cpp["mkt.closures.phic"], 1.0)  # one ulp
    cpp["mkt.closures.J"] = cpp["mkt.closures.J"] * (1 + 1e-9)        # a real difference
    del cpp["mkt.closures.chi"]
    res, _ = cmp.compare(cpp, ref)
    by = {r.name: r for r in res}
    assert by["mkt.closures.g0"].passed
    assert not by["mkt.closures.phic"].passed          # the exact-table rule
    assert not by["mkt.closures.J"].passed
    assert not by["mkt.closures.chi"].passed and by["mkt.closures.chi"].missing
    text = cmp.format_table("t", res, pts.tag, pts.phi)
    assert "FAILED" in text and "not written by the C++ application" in text


def test_compare_treats_both_infinite_as_equal():
    r = references._ref(np.array([np.inf, 1.0, 0.0]))
    res, _ = cmp.compare({"x": np.array([1e299, 1.0, 0.0])}, {"x": r})
    assert res[0].passed
    res, _ = cmp.compare({"x": np.array([1e299, 1.0, 1e-300])}, {"x": r})
    assert not res[0].passed                           # 0 against non-zero


def test_read_table_binary_and_ascii(tmp_path):
    names = ["a", "b"]
    data = np.array([[1.0, np.pi], [1e-300, -2.5]])
    for mode in ("binary", "ascii"):
        p = tmp_path / mode
        head = (f"# mktEvaluateClosures x\n# rows 2 columns 2\n# names {' '.join(names)}\n"
                f"{mode}\n").encode()
        body = data.astype("<f8").tobytes() if mode == "binary" else \
            "\n".join(" ".join(repr(float(v)) for v in row) for row in data).encode() + b"\n"
        p.write_bytes(head + body)
        t = runner.read_table(p)
        np.testing.assert_array_equal(t["a"], data[:, 0])
        np.testing.assert_array_equal(t["b"], data[:, 1])


def test_references_are_model_source_terms():
    pts = points.model_point_set(DEFAULT, reduced=True)
    ref = references.mkt_references(pts, DEFAULT)
    st = model.source_terms(pts.phi, pts.T, pts.gamma_dot, pts.e, pts.mu, pts.d, pts.rho_s)
    np.testing.assert_array_equal(ref["mkt.closures.p"].value, st.p)
    np.testing.assert_array_equal(ref["mkt.closures.Jvis"].value, st.Jvis)
    np.testing.assert_array_equal(ref["mkt.closures.phic"].value, DEFAULT.phic(pts.mu))
