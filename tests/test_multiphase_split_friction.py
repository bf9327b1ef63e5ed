"""The split bed's Johnson–Jackson settings: one phase's frictional stress on the summed
solids fraction of identical phases (mkt.cases.multiphase.split_johnson_jackson), and
its absolute-fraction thresholds (mkt.cases.multiphase.split_thresholds).

The truth is OpenFOAM v1912's JohnsonJackson frictional model, re-implemented here from
its source (JohnsonJacksonFrictionalStress.C of the reacting family): the per-phase
pressure at α_k = φ/n must be the share p_f(φ)/n and the per-phase derivative the
one-phase p_f'(φ), at every φ, on both sides of the denominator's floor."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from mkt.cases.multiphase import (check_split_friction, check_split_thresholds,
                                  split_johnson_jackson, split_thresholds)
from mkt.cases.run import TUTORIALS

# the stock coefficients of tutorials/reactingFluidisedBed
REF = {"alpha_min_friction": 0.5, "alpha_max": 0.62, "Fr": 0.05, "eta": 2.0, "p": 5.0,
       "alpha_delta_min": 0.05}


def pf(a, amin, amax, Fr, eta, p, dmin):
    """JohnsonJackson::frictionalPressure (v1912)."""
    return Fr * np.maximum(a - amin, 0) ** eta / np.maximum(amax - a, dmin) ** p


def pf_prime(a, amin, amax, Fr, eta, p, dmin):
    """JohnsonJackson::frictionalPressurePrime (v1912)."""
    x = np.maximum(a - amin, 0)
    return Fr * (eta * x ** (eta - 1) * (amax - a) + p * x ** eta) / np.maximum(amax - a, dmin) ** (p + 1)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_per_phase_stress_is_the_share_of_the_summed_fraction(n):
    r = REF
    k = split_johnson_jackson(r["alpha_min_friction"], r["alpha_max"], r["Fr"], r["eta"], r["p"],
                              r["alpha_delta_min"], n)
    phi = np.linspace(0.45, 0.619, 400)   # below the onset, above it, and on the floor
    one = (r["alpha_min_friction"], r["alpha_max"], r["Fr"], r["eta"], r["p"], r["alpha_delta_min"])
    each = (k["alphaMinFriction"], k["alphaMax"], k["Fr"], r["eta"], r["p"], k["alphaDeltaMin"])
    np.testing.assert_allclose(pf(phi / n, *each), pf(phi, *one) / n, rtol=1e-12, atol=0)
    np.testing.assert_allclose(pf_prime(phi / n, *each), pf_prime(phi, *one), rtol=1e-12, atol=0)
    assert np.count_nonzero(pf(phi, *one)) > 100          # the check is not of zeros
    assert np.any(r["alpha_max"] - phi < r["alpha_delta_min"])  # the floor is crossed


def test_negative_control_the_phase_own_alpha_is_not_the_sum():
    """The tutorials' earlier setting (the one-phase values on each phase): no friction
    at all at α_k = φ/2 where the one-phase bed has it."""
    r = REF
    phi = np.array([0.55, 0.59])
    one = (r["alpha_min_friction"], r["alpha_max"], r["Fr"], r["eta"], r["p"], r["alpha_delta_min"])
    assert np.all(pf(phi / 2, *one) == 0) and np.all(pf(phi, *one) > 0)


def test_bad_number_of_phases():
    with pytest.raises(ValueError, match="n = 0"):
        split_johnson_jackson(0.5, 0.62, 0.05, 2, 5, 0.05, 0)


def _split_copy(tmp_path: Path, name: str, edits: list[tuple[str, str]]) -> Path:
    """multiphaseFluidisedBed's constant/ with each phase's friction entry edited."""
    dst = tmp_path / name
    shutil.copytree(TUTORIALS / "multiphaseFluidisedBed" / "constant", dst / "constant")
    for ph in ("particles1", "particles2"):
        f = dst / "constant" / f"turbulenceProperties.{ph}"
        text = f.read_text()
        for old, new in edits:
            assert text.count(old) == 1, old
            text = text.replace(old, new)
        f.write_text(text)
    return dst


STOCK_SPLIT = [("JohnsonJacksonSummed;", "JohnsonJackson;"),
               ("JohnsonJacksonSummedCoeffs", "JohnsonJacksonCoeffs"),
               ("alphaMax                0.62;", "alphaMax                0.31;"),
               ("alphaMinFriction        0.5;", "alphaMinFriction        0.25;"),
               ("Fr                      0.05;", "Fr                      0.003125;"),
               ("alphaDeltaMin           0.05;", "alphaDeltaMin           0.025;")]


def test_the_shipped_split_bed_has_the_reference_friction_on_the_sum(tmp_path):
    """The tutorial: JohnsonJacksonSummed with the one-phase bed's own settings (on φ).
    The stock model with the split settings is the same stress and is accepted too.
    Negative controls: the summed model with the halved settings, and the stock model
    with the one-phase settings (on α_k, i.e. no friction), are refused."""
    ref = TUTORIALS / "reactingFluidisedBed"
    want = check_split_friction(ref, TUTORIALS / "multiphaseFluidisedBed")
    assert want["alphaMinFriction"] == 0.5 and want["Fr"] == 0.05
    with pytest.raises(ValueError, match="JohnsonJacksonSummed alphaMinFriction = 0.25, expected 0.5"):
        check_split_friction(ref, _split_copy(tmp_path, "halved", STOCK_SPLIT[2:]))
    stock = check_split_friction(ref, _split_copy(tmp_path, "stock", STOCK_SPLIT))
    assert stock["alphaMinFriction"] == pytest.approx(0.25)
    assert stock["Fr"] == pytest.approx(0.05 / 16)
    with pytest.raises(ValueError, match="alphaMinFriction = 0.5, expected 0.25"):
        check_split_friction(ref, _split_copy(tmp_path, "one", STOCK_SPLIT[:2]))


# The clipped terms of reactingMultiphaseEulerFoam v1912 and the library, written from
# their sources, as functions of (alpha, threshold): each phase's term at alpha_k = phi/n
# must be 1/n of the one-phase term at phi.
CLIPPED = {
    # dragModel::K: max(alpha_d, residualAlpha) K_i (K_i fixed at fixed alpha_c)
    "residualAlpha": lambda a, r: np.maximum(a, r),
    # the momentum equation's residual term max(residualAlpha - alpha, 0) rho/dt
    "residualAlpha (momentum)": lambda a, r: np.maximum(r - a, 0.0),
    # RanzMarshall::K: 6 max(alpha_d, residualAlpha) kappa Nu/d^2
    "heatTransferResidualAlpha": lambda a, r: np.maximum(a, r),
    # ChialvoSundaresanModel J2 = 0.25 K^2 d |dU|^2/(max(alpha, residualAlpha) rho ...),
    # K = max(alpha, 1e-6) K_i of the phase's drag (its own residual, halved too)
    "rasResidualAlpha": lambda a, r: np.maximum(a, r * 1e-2) ** 2 / np.maximum(a, r),
}


@pytest.mark.parametrize("term", sorted(CLIPPED))
@pytest.mark.parametrize("n", [2, 3])
def test_thresholds_over_n_split_every_clipped_term_exactly(term, n):
    f = CLIPPED[term]
    r = 1e-4
    phi = np.concatenate([[0.0], np.geomspace(1e-9, 1e-2, 300)])   # both sides of r
    np.testing.assert_allclose(f(phi / n, r / n), f(phi, r) / n, rtol=1e-12, atol=0)
    # negative control: the one-phase threshold on each phase is not the split
    bad = np.abs(f(phi / n, r) - f(phi, r) / n) > 1e-3 * np.abs(f(phi, r) / n)
    assert np.count_nonzero(bad) > 10


@pytest.mark.parametrize("n", [2, 3])
def test_prt_over_n_gives_each_phase_its_share_of_the_heat_flux(n):
    """EddyDiffusivity alpha_t = rho nu_t/Prt with a kinetic-theory nu_t that carries
    alpha (nu_t,k = nu_t/n), and the energy equation's laplacian(alpha alpha_eff, h):
    alpha_k (a + rho nu_t,k/Prt_k) = (alpha (a + rho nu_t/Prt))/n only with Prt/n."""
    phi, a, rho, nut, prt = 0.5, 2e-5, 2500.0, 0.3, 1.0
    one = phi * (a + rho * nut / prt)
    assert (phi / n) * (a + rho * (nut / n) / (prt / n)) == pytest.approx(one / n, rel=1e-14)
    assert (phi / n) * (a + rho * (nut / n) / prt) != pytest.approx(one / n, rel=1e-3)


def test_the_shipped_split_bed_has_the_reference_thresholds_over_two():
    want = check_split_thresholds(TUTORIALS / "reactingFluidisedBed",
                                  TUTORIALS / "multiphaseFluidisedBed")
    assert want == pytest.approx({"residualAlpha": 5e-7, "alphaMax": 0.31,
                                  "heatTransferResidualAlpha": 5e-5,
                                  "rasResidualAlpha": 5e-5, "Prt": 0.5}, rel=1e-12)
    # negative control: the binary bed keeps the one-phase values on each phase
    with pytest.raises(ValueError, match="phase small residualAlpha = 1e-06, expected 5e-07"):
        check_split_thresholds(TUTORIALS / "reactingFluidisedBed",
                               TUTORIALS / "binaryFluidisedBed", phases=("small", "large"))


def test_split_thresholds_bad_number_of_phases():
    with pytest.raises(ValueError, match="n = 0"):
        split_thresholds({"Prt": 1.0}, 0)


def test_split_check_refuses_tutorials_of_different_time_steps(tmp_path, monkeypatch):
    """The split bed is compared step by step with the one-phase bed: a split tutorial
    with another deltaT is refused before anything runs (the check's default end time
    is 10 of the tutorials' steps)."""
    import mkt.cases.run as case_run
    from mkt.cases.multiphase import run_split_check

    tut = tmp_path / "tutorials"
    for name in ("reactingFluidisedBed", "multiphaseFluidisedBed"):
        shutil.copytree(TUTORIALS / name / "system", tut / name / "system")
    control = tut / "multiphaseFluidisedBed" / "system" / "controlDict"
    text = control.read_text()
    assert text.count("deltaT          0.0002;") == 1
    control.write_text(text.replace("deltaT          0.0002;", "deltaT          0.0001;"))
    monkeypatch.setattr(case_run, "TUTORIALS", tut)
    with pytest.raises(ValueError, match="the tutorials' deltaT differ"):
        run_split_check(tmp_path / "work", progress=False)
    assert not (tmp_path / "work").exists()
