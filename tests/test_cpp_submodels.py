"""The plug-in's sub-models selected inside OpenFOAM's own kineticTheory RAS model.

Each new sub-model (radialModel ChialvoSundaresan and Torquato, viscosityModel,
conductivityModel and granularPressureModel GarzoDufty) runs the stock
RAS/fluidisedBed tutorial. Where the stock model writes a field that depends on a
sub-model (nut = nu + nuFric, nu from the viscosity model with g0 from the radial
model), the written field is compared with the NumPy reference (mkt.model) evaluated
on the written alpha and Theta: an independent implementation of the same equations.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from cpp_cases.fixtures import *  # noqa: F401,F403  (base_case)
from cpp_cases.foamcase import (D_PARTICLE, FAMILIES, clone, fields_with_nan, lib_path,
                                read_field, run, set_control, solver_ok, stock_kt_ras,
                                write_turbulence)
from mkt import model
from mkt.params import DEFAULT

END = 0.01  # 50 time steps
E = 0.8
MAX_NUT = 1000.0


def _run(base_case, tmp_path, family, name, edit=None, **models):
    case = clone(base_case(family), tmp_path / name)
    set_control(case, end_time=END, libs=[str(lib_path(family))])
    body = stock_kt_ras(**models)
    if edit:
        body = edit(body)
    write_turbulence(case, body)
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver")
    assert solver_ok(proc.stdout)
    assert not fields_with_nan(case)
    return case, proc.stdout


def _check_nut(case, g0_of_phi):
    """nut - nuFric = min(d sqrt(Theta) J(phi, e, g0), maxNut), J of Eqs. (5)-(10)."""
    t = f"{END:g}"
    a = read_field(case, t, "alpha.particles")
    T = read_field(case, t, "Theta.particles")
    nut = read_field(case, t, "nut.particles")
    nuf = read_field(case, t, "nuFric.particles")
    pe = np.maximum(np.clip(a, 0.0, 1.0), DEFAULT.phiMin)
    g = g0_of_phi(pe)
    expected = np.minimum(D_PARTICLE * np.sqrt(T) * model.J(pe, E, g), MAX_NUT)
    assert np.all(np.isfinite(expected))
    assert np.ptp(T) > 0 and np.ptp(a) > 0.1  # a non-trivial state
    err = np.abs((nut - nuf) - expected)
    assert np.all(err <= 1e-12 * nut + 1e-300), float(np.max(err / np.maximum(nut, 1e-300)))


def test_chialvo_sundaresan_radial_with_all_garzo_dufty_models(base_case, tmp_path):
    mu = 0.3
    case, log = _run(base_case, tmp_path, "twoPhaseEulerFoam", "cs_gd",
                     viscosity="GarzoDufty", conductivity="GarzoDufty",
                     pressure="GarzoDufty", radial="ChialvoSundaresan",
                     extra=f"        ChialvoSundaresanCoeffs {{ mu {mu}; }}\n")
    for what in ("radialModel ChialvoSundaresan", "viscosityModel GarzoDufty",
                 "conductivityModel GarzoDufty", "granularPressureModel GarzoDufty"):
        assert f"Selecting {what}" in log
    m = re.search(r"phic\(mu\) = ([0-9.eE+-]+)", log)
    assert m and abs(float(m.group(1)) - 0.596) < 1e-12  # Table II at mu = 0.3
    # without the keyword the sub-model reads its coefficients as shearCorrection none
    # (g0 of Eq. 31 whatever the library's default), so it builds no rotation table; the
    # RAS model with the default prints "rotationTable: 240 nodes" (test_cpp_spin_bed.py)
    assert "shearCorrection none" in log and "rotationTable" not in log
    _check_nut(case, lambda p: model.g0(p, mu, regularised=True))


def test_torquato_radial_with_garzo_dufty_viscosity(base_case, tmp_path):
    case, log = _run(base_case, tmp_path, "twoPhaseEulerFoam", "torquato_gd",
                     viscosity="GarzoDufty", radial="Torquato")
    assert "Selecting radialModel Torquato" in log
    _check_nut(case, lambda p: model.g0_Torquato(p, 0.636, 0.49, regularised=True))


def test_the_radial_model_is_in_effect(base_case, tmp_path):
    """Control for the two tests above: with another g0 the same check fails."""
    case, _ = _run(base_case, tmp_path, "twoPhaseEulerFoam", "torquato_gd2",
                   viscosity="GarzoDufty", radial="Torquato")
    with pytest.raises(AssertionError):
        _check_nut(case, lambda p: model.g0(p, 0.3, regularised=True))


@pytest.fixture(scope="module")
def stock_runs(base_case, tmp_path_factory):
    """The stock tutorial, and the same with e one unit in the last place larger.

    The second run measures how far round-off alone moves the fields in 50 steps
    (the bed amplifies it: ~4e-4 in alpha), the scale for the comparisons below.
    """
    d = tmp_path_factory.mktemp("stock")
    stock, _ = _run(base_case, d, "twoPhaseEulerFoam", "stock")
    old, new = "e                       0.8;", "e                       0.80000000000000016;"
    assert old in stock_kt_ras()
    ulp, _ = _run(base_case, d, "twoPhaseEulerFoam", "ulp",
                  edit=lambda body: body.replace(old, new))
    return stock, ulp


def _max_diff(a, b, field):
    t = f"{END:g}"
    return float(np.max(np.abs(read_field(a, t, field) - read_field(b, t, field))))


@pytest.mark.parametrize("which", ["conductivity", "pressure"])
def test_garzo_dufty_sub_model_alone(base_case, tmp_path, stock_runs, which):
    """GD conductivity / pressure with the stock models otherwise: runs, and matters."""
    stock, ulp = stock_runs
    case, log = _run(base_case, tmp_path, "twoPhaseEulerFoam", which,
                     **{which: "GarzoDufty"})
    name = {"conductivity": "conductivityModel", "pressure": "granularPressureModel"}[which]
    assert f"Selecting {name} GarzoDufty" in log
    noise = _max_diff(stock, ulp, "Theta.particles")
    assert noise > 0
    change = _max_diff(stock, case, "Theta.particles")
    if which == "conductivity":
        # GD's conductivity is not Gidaspow's: Theta changes well beyond round-off
        assert change > 20 * noise, (change, noise)
    else:
        # GD's granular pressure is Eq. (4), the same function as Lun's: the run
        # differs from stock only by round-off (and in cells with alpha < phiMin)
        assert change < 10 * noise, (change, noise)
        assert _max_diff(stock, case, "alpha.particles") < \
            10 * _max_diff(stock, ulp, "alpha.particles")


def test_reacting_family_sub_models(base_case, tmp_path):
    mu = 0.1
    case, log = _run(base_case, tmp_path, "reactingTwoPhaseEulerFoam", "r_cs_gd",
                     viscosity="GarzoDufty", conductivity="GarzoDufty",
                     pressure="GarzoDufty", radial="ChialvoSundaresan",
                     extra=f"        ChialvoSundaresanCoeffs {{ mu {mu}; }}\n")
    assert "ChialvoSundaresan radial model (reactingTwoPhaseEulerFoam)" in log
    _check_nut(case, lambda p: model.g0(p, mu, regularised=True))
