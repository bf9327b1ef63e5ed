"""The split bed's Johnson–Jackson settings: one phase's frictional stress on the summed
solids fraction of identical phases (mkt.cases.multiphase.split_johnson_jackson).

The truth is OpenFOAM v1912's JohnsonJackson frictional model, re-implemented here from
its source (JohnsonJacksonFrictionalStress.C of the reacting family): the per-phase
pressure at α_k = φ/n must be the share p_f(φ)/n and the per-phase derivative the
one-phase p_f'(φ), at every φ, on both sides of the denominator's floor."""

from __future__ import annotations

import numpy as np
import pytest

from mkt.cases.multiphase import check_split_friction, split_johnson_jackson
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


def test_the_shipped_split_bed_has_the_reference_friction_on_the_sum(tmp_path):
    want = check_split_friction(TUTORIALS / "reactingFluidisedBed",
                                TUTORIALS / "multiphaseFluidisedBed")
    assert want["alphaMinFriction"] == pytest.approx(0.25) and want["Fr"] == pytest.approx(0.05 / 16)
    # negative control: a bed whose phases carry the one-phase values is refused
    with pytest.raises(ValueError, match="alphaMinFriction"):
        check_split_friction(TUTORIALS / "reactingFluidisedBed", TUTORIALS / "binaryFluidisedBed",
                             phases=("small", "large"))
