"""The OpenFOAM 1-D Couette (twoPhaseEulerFoam + the ChialvoSundaresan RAS model) against
the mkt.model BVP with the same walls (no slip, fixed wall Theta) and closures, on two
coarse meshes: the differences shrink at second order, and the homogeneous state (the
wrong wall condition) is far off (negative control). The fine-mesh series is
``mkt validate run couette`` (python/mkt/validation/cases/couette1D/convergence.json)."""

from __future__ import annotations

import math
import shutil

import pytest

from mkt.validation import bvp, foam1d
from mkt.validation.couette import FOAM_SET

pytestmark = pytest.mark.openfoam

NS = (10, 20)


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    if shutil.which("twoPhaseEulerFoam") is None:
        pytest.skip("twoPhaseEulerFoam not installed")
    if not (bvp.REPO / "platform" / "lib" / "libmktKineticTheoryModels.so").is_file():
        pytest.skip("platform/lib/libmktKineticTheoryModels.so not built")
    s = FOAM_SET
    m = bvp.material("paper", s["e"], s["mu"])
    hom = bvp.couette_homogeneous(m, s["h"], s["U"], s["phi_mean"])
    Tw = s["theta_wall_factor"] * float(hom.Theta[0])
    prof = bvp.couette(m, s["h"], s["U"], s["phi_mean"], Theta_wall=Tw, balance="phi",
                       tol=1e-8)
    out = {}
    base = tmp_path_factory.mktemp("couette1D")
    for n in NS:
        c = foam1d.CouetteCase(n=n, h=s["h"], U=s["U"], phi_mean=s["phi_mean"], Theta_wall=Tw,
                               e=s["e"], mu=s["mu"], end_time=3.0, delta_t=2e-3,
                               write_interval=0.5, theta_pressure_gradient=False)
        case = base / f"n{n}"
        foam1d.write_case(case, c)
        foam1d.run_case(case)
        out[n] = (foam1d.read_state(case), foam1d.steadiness(case))
    return prof, hom, out


def test_couette1d_against_bvp(runs):
    prof, hom, out = runs
    errs = {}
    for n, (st, steady) in out.items():
        assert st["time"] == pytest.approx(3.0)
        assert steady < 1e-4, f"n = {n}: not steady ({steady:.2e} over the last 0.5 s)"
        errs[n] = foam1d.compare(st, prof, FOAM_SET["h"])
        # phi stays uniform (pPrime grad(phi) = 0 without the Theta-gradient part)
        assert errs[n]["phi"] < 1e-6
    e1, e2 = errs[NS[0]], errs[NS[1]]
    assert e2["Theta"] < 0.05 and e2["u"] < 6e-3
    for q in ("u", "Theta"):
        order = math.log(e1[q] / e2[q]) / math.log(NS[1] / NS[0])
        assert 1.5 < order < 2.6, f"{q}: observed order {order:.2f}"
    # negative control: the homogeneous (zero-flux) state is far from the run
    st = out[NS[1]][0]
    far = foam1d.compare(st, hom, FOAM_SET["h"])
    assert far["Theta"] > 10 * e2["Theta"]


def test_gas_does_not_matter(runs):
    prof, _, out = runs
    g = foam1d.gas_terms(out[NS[1]][0], prof, 1e-3)
    assert g["drag_force_over_stress_gradient"] < 1e-5
    assert g["drag_damping_over_dissipation"] < 1e-4


def test_bad_case_input(tmp_path):
    with pytest.raises(ValueError, match=r"n = 1 cells is outside the valid range"):
        foam1d.write_case(tmp_path / "x", foam1d.CouetteCase(n=1))
    with pytest.raises(ValueError, match=r"variant = 'foo'"):
        foam1d.write_case(tmp_path / "x", foam1d.CouetteCase(n=10, variant="foo"))
    with pytest.raises(ValueError, match=r"Theta_wall = -1.0 is outside"):
        foam1d.write_case(tmp_path / "x", foam1d.CouetteCase(n=10, Theta_wall=-1.0))


def test_case_names_the_variants_shear_correction():
    """The 1-D case's ChialvoSundaresanCoeffs carry the variant's shearCorrection (the
    BVP's), e.g. shearRatioRoughSpheres for refit-shearRatioRoughSpheres."""
    from mkt import params
    for v, sc in (("paper", "none"), ("refit-shearRatio", "shearRatio"),
                  ("shearRatioRoughSpheres", "shearRatioRoughSpheres"),
                  ("refit-shearRatioRoughSpheres", "shearRatioRoughSpheres")):
        text = foam1d._turbulence(foam1d.CouetteCase(n=10, variant=v), params.DEFAULT)
        assert f"shearCorrection         {sc};" in text, v


def test_convergence_table_keeps_each_profile_once(tmp_path):
    """write_convergence/read_convergence: series that share a reference profile get it
    back equal, stored once; series without one and a missing file read as before."""
    import json
    prof = {"z": [0.0, 0.5, 1.0], "u": [0.0, 0.1, 0.2], "Theta": [1e-3] * 3, "phi": [0.5] * 3}
    other = dict(prof, u=[0.0, 0.2, 0.4])
    series = [{"variant": "paper", "rows": [], "bvp": prof},
              {"variant": "paper", "rows": [], "bvp": dict(prof)},
              {"variant": "refit", "rows": [], "bvp": other},
              {"variant": "none", "rows": []}]
    path = tmp_path / "convergence.json"
    foam1d.write_convergence(series, path)
    stored = json.loads(path.read_text())
    assert len(stored["bvps"]) == 2 and [s.get("bvp") for s in stored["series"]] == [0, 0, 1, None]
    assert foam1d.read_convergence(path)["series"] == series
    assert foam1d.read_convergence(tmp_path / "missing.json") == {"series": []}
