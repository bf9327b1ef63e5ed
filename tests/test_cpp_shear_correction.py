"""The C++ shearCorrection option (beyond the paper, docs/model.md "Unsheared states")
point by point against the NumPy reference, in the three solver families.

Independent truth: ``mkt.model.source_terms(..., shearCorrection="shearRatio")`` (the
NumPy reference, a second implementation). Negative controls: the same C++ values
against the reference WITHOUT the option fail exactly at the states with shear ratio
r < 1 and agree where r >= 1; a bad keyword value stops the RAS model with the
keyword, the value and the valid words named.
"""
from __future__ import annotations

import numpy as np
import pytest

from mkt import model
from mkt.params import DEFAULT
from mkt import verify
from mkt.verify import _coeffs_body, _evaluate, _mkt_model_sets
from mkt.verify import compare as cmp
from mkt.verify import points, ras, references, runner

pytestmark = [pytest.mark.openfoam]

FAMILIES = ["twoPhaseEuler", "reacting", "multiphase"]
PREFIX = "mktShearRatio"


def _shear_ratio_below_one(pts) -> np.ndarray:
    """r = γ̇d/√(T/M) < 1, M of Eq. (30) with Table I's g0 (written out here)."""
    M = model.source_terms(pts.phi, 0.0, 0.0, pts.e, pts.mu, pts.d, pts.rho_s).M
    with np.errstate(divide="ignore", invalid="ignore"):
        gdd_ss = np.sqrt(pts.T / M)
    return pts.gamma_dot * pts.d < gdd_ss


@pytest.mark.parametrize("family", FAMILIES)
def test_closures_with_shear_ratio_agree_with_numpy(family, tmp_path):
    pts = points.model_point_set(DEFAULT, reduced=True)
    cpp = _evaluate(family, pts, _mkt_model_sets(DEFAULT, None), tmp_path)
    ref = references.mkt_references(pts, DEFAULT, PREFIX, submodels=False,
                                    shearCorrection="shearRatio")
    ref = {k: v for k, v in ref.items() if k.startswith(PREFIX + ".")}
    res, _ = cmp.compare(cpp, ref)
    table = cmp.format_table(family, res, pts.tag, pts.phi)
    assert all(r.passed for r in res), table
    assert len(res) == 34            # every closure, the weight, Gamma_r and Gamma_rCoeff (0)
    assert max(r.max_err for r in res) <= 1e-13, table

    # the states cover r < 1, r = 1 (steady shear), r > 1, gammaDot = 0 and T = 0
    w = cpp[PREFIX + ".closures.shearWeight"]
    below = _shear_ratio_below_one(pts)
    tags = pts.tag
    assert np.sum(below & (w < 1)) > 200 and np.sum(~below) > 500
    assert np.any(np.char.endswith(tags, "r=1") & (w == 1.0))
    assert np.any((pts.gamma_dot == 0) & (pts.T > 0) & (w == 0.0))
    assert np.all(w[pts.T == 0.0] == 1.0)       # a cold packing: Table I

    # negative control: the same C++ values against the reference WITHOUT the option
    # fail, at r < 1 states only; where r >= 1 the option is Table I
    ref0 = references.mkt_references(pts, DEFAULT, PREFIX, submodels=False,
                                     shearCorrection="none")
    ref0 = {k: v for k, v in ref0.items() if k.startswith(PREFIX + ".")}
    res0, err0 = cmp.compare(cpp, ref0)
    by0 = {r.name: r for r in res0}
    for q in ("g0", "H", "p", "pPrime", "chi", "deltaGamma", "Gamma", "tau_s", "shearWeight"):
        assert not by0[f"{PREFIX}.closures.{q}"].passed, q
    for name, e in err0.items():
        tol = ref0[name].tol
        assert np.all(e[~below] <= tol), (name, float(np.max(e[~below])))
    g0_off = err0[PREFIX + ".closures.g0"] > 1e-12
    assert np.all(below[g0_off]) and np.sum(g0_off) > 200


@pytest.mark.parametrize("family", FAMILIES)
def test_ras_model_with_shear_ratio_agrees_with_numpy(family, tmp_path):
    """The RAS model itself (mktEvaluateClosures -ras): Theta transport with states of
    r < 1, = 1, > 1, gammaDot = 0, T = 0; and equilibrium on (T = M (gammaDot d)^2
    of Table I, r = 1)."""
    o = verify.verify_ras(family, DEFAULT, reduced=True, out=tmp_path,
                          groups=ras.SHEAR_RATIO_GROUPS)
    assert o.passed, o.table
    names = {r.name for r in o.results}
    assert {"ras.nut", "ras.pPrime", "ras.gs0", "ras.chi", "ras.Gamma", "ras.ps"} <= names
    assert max(r.max_err for r in o.results) <= 1e-13, o.table


@pytest.mark.parametrize("family", FAMILIES)
def test_bad_shear_correction_is_refused_naming_the_keyword(family, tmp_path):
    g = ras.Group(0.9, 0.3, "none", False, "tableI")
    phi, T, gd, _ = ras._states(DEFAULT, ras.REDUCED_GROUPS[1], True)
    ras._write_case(tmp_path, _coeffs_body(DEFAULT, None), g, phi, T, gd, family)
    proc = runner.run_tool([runner.find_app(family), "-ras"], tmp_path, "log.evaluate",
                           check=False)
    assert proc.returncode != 0, proc.stdout[-2000:]
    msg = proc.stdout[proc.stdout.find("FOAM FATAL IO ERROR"):]
    assert "FOAM FATAL IO ERROR" in msg, proc.stdout[-2000:]
    assert "keyword 'shearCorrection'" in msg and "turbulenceProperties.particles" in msg, msg
    assert ("shearCorrection tableI is not one of (none shearRatio shearRatioRoughSpheres)"
            in msg), msg
    # control: the same case with a valid value runs
    g_ok = ras.Group(0.9, 0.3, "none", False, "shearRatio")
    ok = tmp_path / "ok"
    ras._write_case(ok, _coeffs_body(DEFAULT, None), g_ok, phi, T, gd, family)
    runner.run_tool([runner.find_app(family), "-ras"], ok, "log.evaluate")
    assert "shearCorrection shearRatio" in (ok / "log.evaluate").read_text()


def test_steady_shear_with_shear_ratio_is_table_I(tmp_path):
    """Homogeneous simple shear through the real RAS model with shearCorrection
    shearRatio: the steady state has r = 1, so it is Table I's steady shear
    (mkt.model.steady_shear) within the check's convergence, as with none. Dense
    states approach it from above (r < 1 on the way), so the path is not Table I's."""
    o = verify.verify_steady_shear(DEFAULT, None, True, tmp_path, family="twoPhaseEuler",
                                   shearCorrection="shearRatio")
    assert o.passed, o.table
    assert "shearCorrection shearRatio" in o.title
    byname = {r.name: r for r in o.results}
    # measured (reduced set): T 1.7e-8, p 6.8e-8, tau/p 3.7e-9 (none: 7.2e-9, 2.9e-8, 1.6e-9)
    for q in ("T", "p", "tau/p"):
        assert byname[q].max_rel <= 1e-7, (q, byname[q].max_rel)
