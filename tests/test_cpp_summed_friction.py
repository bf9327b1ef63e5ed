"""The enduring-contact stress on the summed solids fraction, JohnsonJacksonSummed
(N-phase library; beyond the paper: mkt.summed_friction, docs/cpp.md).

Independent truths: a second implementation in the solver itself (for identical
phases, v1912's stock JohnsonJackson with every fraction divided by n and
Fr n^-(1 - eta + p), mkt.cases.multiphase.split_johnson_jackson, checked against the
v1912 formulas in test_multiphase_split_friction.py); the NumPy transcription in
mkt.summed_friction against the solver's written frictional viscosity, cell by cell;
the solver's own error path.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cpp_cases.foamcase import (PLATFORM_LIB, ROOT, assert_keyword_refused, clone,
                                edit_once, max_rel_difference, prepare_bed, read_field,
                                run, run_steps, set_control)
from mkt import summed_friction as sf

SOLVER = "reactingMultiphaseEulerFoam"
LIBS = [str(PLATFORM_LIB / "libmktMultiphaseKineticTheoryModels.so")]
RHO = 2500.0
# reactingFluidisedBed's one-phase settings (onset 0.5, packing limit 0.62)
ONE_PHASE = {"alpha_min_friction": 0.5, "alpha_max": 0.62, "Fr": 0.05, "eta": 2.0, "p": 5.0,
             "alpha_delta_min": 0.05}
PHI_F = 28.5


@pytest.fixture(scope="module")
def split_bed(tmp_path_factory) -> Path:
    return prepare_bed(ROOT / "tutorials" / "multiphaseFluidisedBed",
                       tmp_path_factory.mktemp("jjsum") / "split")


@pytest.fixture(scope="module")
def binary_bed(tmp_path_factory) -> Path:
    return prepare_bed(ROOT / "tutorials" / "binaryFluidisedBed",
                       tmp_path_factory.mktemp("jjsum") / "binary")


FIELDS = ("alpha.particles1", "Theta.particles1", "nut.particles1", "nuFric.particles1",
          "pPrime.particles1", "U.particles1", "p")


# multiphaseFluidisedBed's JohnsonJacksonSummed entry -> the stock model on α_k = φ/2
# (every fraction halved, Fr / 2^(1 - eta + p) = Fr / 16: split_johnson_jackson)
TO_STOCK = [("frictionalStressModel   JohnsonJacksonSummed;",
             "frictionalStressModel   JohnsonJackson;"),
            ("JohnsonJacksonSummedCoeffs", "JohnsonJacksonCoeffs")]
TO_SPLIT = [("alphaMax                0.62;", "alphaMax                0.31;"),
            ("alphaMinFriction        0.5;", "alphaMinFriction        0.25;"),
            ("Fr                      0.05;", "Fr                      0.003125;"),
            ("alphaDeltaMin           0.05;", "alphaDeltaMin           0.025;")]


@pytest.mark.openfoam
def test_identical_phases_equal_the_split_stock_model(split_bed, tmp_path):
    """multiphaseFluidisedBed (two identical phases) for 10 steps: its JohnsonJacksonSummed
    with the one-phase settings on φ gives the same bed as the stock JohnsonJackson with
    the split settings (every fraction / 2, Fr / 16), to 1e-6 of each field's maximum
    (measured 2026-12-21: α 1e-11, Θ 8e-12, p 1e-13, pPrime 6e-10, U 5e-10, nut 9e-8,
    round-off amplified where φ is just above the onset). Negative control: the stock
    model with the one-phase settings, which sees α_k < onset, has no frictional
    viscosity at all."""
    summed = clone(split_bed, tmp_path / "summed")
    stock = clone(split_bed, tmp_path / "stock")
    wrong = clone(split_bed, tmp_path / "wrong")
    for ph in ("particles1", "particles2"):
        for old, new in TO_STOCK + TO_SPLIT:
            edit_once(stock / "constant" / f"turbulenceProperties.{ph}", old, new)
        for old, new in TO_STOCK:
            edit_once(wrong / "constant" / f"turbulenceProperties.{ph}", old, new)
    t = run_steps(stock, SOLVER, 10, LIBS)
    assert run_steps(summed, SOLVER, 10, LIBS) == t
    assert run_steps(wrong, SOLVER, 10, LIBS) == t
    assert np.max(read_field(stock, t, "nuFric.particles1")) > 1e-3   # friction acts
    for f in FIELDS:
        assert max_rel_difference(stock, summed, t, f) < 1e-6, f
    assert np.max(read_field(wrong, t, "nuFric.particles1")) == 0


@pytest.mark.openfoam
def test_two_sizes_carry_their_share_of_the_summed_stress(binary_bed, tmp_path):
    """binaryFluidisedBed (300/600 µm, φ = 0.55 at the start), one step with one outer
    corrector and the onset at φ = 0.5: each phase's written frictional viscosity
    (from the α of the step's end, where the model is corrected) equals
    ½ w_k p_f(φ)/ρ sin φ_f of mkt.summed_friction to 1e-12 relative. Negative controls:
    without the share (w = 1) it is off by > 10 % in the bed; the stock model on the
    phase's own α (< 0.3 < onset) has no friction at all."""
    case = clone(binary_bed, tmp_path / "one")
    edit_once(case / "system" / "fvSolution", "nOuterCorrectors 3;", "nOuterCorrectors 1;")
    o = ONE_PHASE
    for ph in ("small", "large"):
        text = (case / "constant" / f"turbulenceProperties.{ph}").read_text()
        assert "frictionalStressModel   JohnsonJacksonSummed;" in text
        assert "alphaMinFriction        0.5;" in text and "alphaMax                0.62;" in text
    t = run_steps(case, SOLVER, 1, LIBS)
    a = {ph: read_field(case, t, f"alpha.{ph}") for ph in ("small", "large")}
    phi = np.maximum(a["small"], 0) + np.maximum(a["large"], 0)
    bed = phi > o["alpha_min_friction"] + 1e-3
    assert bed.sum() > 1000
    for ph in ("small", "large"):
        want = sf.nu_f(a[ph], phi, RHO, PHI_F, **o)
        got = read_field(case, t, f"nuFric.{ph}")
        assert np.all(want[bed] > 0)
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-300)
        no_share = 0.5 * sf.p_f(phi, **o) / RHO * np.sin(np.radians(PHI_F))
        assert np.min(np.abs(no_share[bed] / got[bed] - 1)) > 0.1
        assert np.all(sf.p_f(np.maximum(a[ph], 0), **o) == 0)


@pytest.mark.openfoam
@pytest.mark.parametrize("kw, value, expect", [
    ("Fr", "0", "Fr = 0 must be > 0"),
    ("eta", "0.5", "eta = 0.5 must be >= 1"),
    ("phi", "90", "phi = 90 must be in (0, 90)"),
    ("alphaDeltaMin", "0", "alphaDeltaMin = 0 must be in (0, 1)"),
    ("Fr", None, "Fr is required"),
])
def test_bad_keyword_is_a_fatal_io_error(binary_bed, tmp_path, kw, value, expect):
    case = clone(binary_bed, tmp_path / f"{kw}{value}")
    p = case / "constant" / "turbulenceProperties.small"
    s = p.read_text()
    coeffs = s[s.index("JohnsonJacksonSummedCoeffs"):]
    line = next(ln for ln in coeffs.splitlines() if ln.strip().startswith(kw + " "))
    assert s.count(line + "\n") == 1
    p.write_text(s.replace(line + "\n", "" if value is None else f"            {kw} {value};\n"))
    set_control(case, end_time=2e-4, libs=LIBS)
    proc = run(case, [SOLVER], "log.solver", check=False)
    assert_keyword_refused(proc, kw, expect)


def test_numpy_reference_limits():
    """mkt.summed_friction: p_f' is the derivative of p_f off the floor (central
    differences), zero below the onset; the shares of the phases sum to 1 where φ > 0;
    bad constants are ValueErrors naming the keyword."""
    o = ONE_PHASE
    phi = np.linspace(0.505, 0.565, 13)       # above the onset, off the floor (φ < 0.57)
    h = 1e-6
    fd = (sf.p_f(phi + h, **o) - sf.p_f(phi - h, **o)) / (2 * h)
    np.testing.assert_allclose(sf.p_f_prime(phi, **o), fd, rtol=1e-6)
    assert np.all(sf.p_f(np.array([0.3, 0.5]), **o) == 0)
    assert np.all(sf.p_f_prime(np.array([0.3, 0.5]), **o) == 0)
    a1, a2 = np.array([0.1, 0.3, 0.0]), np.array([0.4, 0.3, 0.0])
    w = sf.share(a1, a1 + a2) + sf.share(a2, a1 + a2)
    np.testing.assert_allclose(w, [1, 1, 0])
    for kw, bad in (("Fr", 0.0), ("eta", 0.9), ("p", -1.0), ("alpha_delta_min", 1.0)):
        args = dict(o, **{kw: bad})
        with pytest.raises(ValueError, match="must be"):
            sf.p_f(0.55, **args)
    with pytest.raises(ValueError, match=r"^phi = 0"):
        sf.nu_f(0.3, 0.55, RHO, 0.0, **o)
