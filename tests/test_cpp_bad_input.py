"""Bad input stops the solver with a FatalIOError naming the keyword and the file.

Each case writes one invalid constant/turbulenceProperties.particles into a copy of
the stock fluidisedBed tutorial and runs the solver: it must stop before the first
time step with OpenFOAM's "FOAM FATAL IO ERROR", the message must name the keyword
and the dictionary file. Unknown model names give OpenFOAM's own message, whose
list of valid names must contain the plug-in's models. A positive control
(mu outside the table with muExtrapolation clamp) must run, and its log must show the
time steps that the failing runs must not show.
"""
from __future__ import annotations

import re

import pytest

from cpp_cases.fixtures import *  # noqa: F401,F403  (base_case)
from cpp_cases.foamcase import (FAMILIES, clone, cs_ras, lib_path, run, set_control,
                                solver_ok, stock_kt_ras, write_turbulence)

OK = "        e 0.8;\n        mu 0.3;\n"

#: a time step of the solver's loop: the line "Time = <t>" that starts every step
TIME_STEP = re.compile(r"^Time = \S+\s*$", re.M)


def _time_steps(log: str) -> int:
    """The number of time steps a solver log shows."""
    return len(TIME_STEP.findall(log))


def _ras(coeffs: str) -> str:
    return cs_ras(coeffs)


def _stock(extra: str = "", **models) -> str:
    return stock_kt_ras(extra=extra, **models)


# (id, RAS body, keyword that must be named)
CASES = [
    ("e_missing", _ras("        mu 0.3;\n"), "e"),
    ("e_zero", _ras("        e 0;\n        mu 0.3;\n"), "e"),
    ("e_above_one", _ras("        e 1.2;\n        mu 0.3;\n"), "e"),
    ("e_negative", _ras("        e -0.5;\n        mu 0.3;\n"), "e"),
    ("e_one_with_friction", _ras("        e 1;\n        mu 0.3;\n"), "e"),
    ("mu_missing", _ras("        e 0.8;\n"), "mu"),
    ("mu_negative", _ras("        e 0.8;\n        mu -0.1;\n"), "mu"),
    ("mu_outside_table", _ras("        e 0.8;\n        mu 1.5;\n"), "mu"),
    ("mu_outside_table_explicit_error",
     _ras(OK.replace("0.3", "1.5") + "        muExtrapolation error;\n"), "mu"),
    ("phicTable_short", _ras(OK + "        phicTable (0.636 0.613 0.596 0.587);\n"),
     "phicTable"),
    ("etasTable_long",
     _ras(OK + "        etasTable (0.105 0.268 0.357 0.382 0.405 0.41);\n"), "etasTable"),
    ("muTable_short",
     _ras(OK + "        muTable (0 0.1 0.3 0.5);\n"), "phicTable"),
    ("muTable_not_increasing",
     _ras(OK + "        muTable (0 0.3 0.1 0.5 1);\n"), "muTable"),
    ("muTable_repeated_node",
     _ras(OK + "        muTable (0 0.1 0.1 0.5 1);\n"), "muTable"),
    ("muTable_negative_node",
     _ras(OK + "        muTable (-0.1 0.1 0.3 0.5 1);\n"), "muTable"),
    ("phicTable_one", _ras(OK + "        phicTable (0.636 0.613 1 0.587 0.581);\n"),
     "phicTable"),
    ("phicTable_zero", _ras(OK + "        phicTable (0 0.613 0.596 0.587 0.581);\n"),
     "phicTable"),
    ("phicTable_at_phif_plus_deltaPhiReg",
     _ras(OK + "        phicTable (0.636 0.613 0.491 0.587 0.581);\n"), "phicTable"),
    ("etasTable_negative",
     _ras(OK + "        etasTable (0.105 -0.268 0.357 0.382 0.405);\n"), "etasTable"),
    ("deltaPhiReg_too_large", _ras(OK + "        deltaPhiReg 0.7;\n"), "deltaPhiReg"),
    ("deltaPhiReg_zero", _ras(OK + "        deltaPhiReg 0;\n"), "deltaPhiReg"),
    ("phiMin_too_large", _ras(OK + "        phiMin 0.5;\n"), "phiMin"),
    ("muExtrapolation_unknown", _ras(OK + "        muExtrapolation linear;\n"),
     "muExtrapolation"),
    ("conductivityCorrection_unknown", _ras(OK + "        conductivityCorrection yes;\n"),
     "conductivityCorrection"),
    ("shearCorrection_unknown", _ras(OK + "        shearCorrection tableI;\n"),
     "shearCorrection"),
    ("ThetaPressureCoupling_unknown",
     _ras(OK + "        ThetaPressureGradient on;\n        ThetaPressureCoupling implicitt;\n"),
     "ThetaPressureCoupling"),
    ("ThetaPressureCoupling_implicit_without_the_gradient",
     _ras(OK + "        ThetaPressureCoupling implicit;\n"), "ThetaPressureCoupling"),
    # shearRatioRoughSpheres (beyond the paper): its table of the particle pair
    ("rotationTable_not_a_dictionary",
     _ras(OK + "        shearCorrection shearRatioRoughSpheres;\n"
          "        rotationTable 1;\n"), "rotationTable"),
    ("rotationTable_of_another_mu",
     _ras(OK + "        shearCorrection shearRatioRoughSpheres;\n"
          "        rotationTable { e 0.8; mu 0.5; rho (0.1 1); aT (1 1); aR (0 0); }\n"), "mu"),
    ("rotationTable_unequal_lengths",
     _ras(OK + "        shearCorrection shearRatioRoughSpheres;\n"
          "        rotationTable { e 0.8; mu 0.3; rho (0.1 1); aT (1 1 1); aR (0 0); }\n"),
     "aT"),
    ("rotationTable_not_increasing",
     _ras(OK + "        shearCorrection shearRatioRoughSpheres;\n"
          "        rotationTable { e 0.8; mu 0.3; rho (1 0.1); aT (1 1); aR (0 0); }\n"),
     "rho"),
    ("residualAlpha_negative", _ras(OK + "        residualAlpha -1e-4;\n"), "residualAlpha"),
    ("maxNut_zero", _ras(OK + "        maxNut 0;\n"), "maxNut"),
    ("alphaMinFriction_above_alphaMax",
     _ras(OK + "        frictionalStressModel Schaeffer;\n        alphaMax 0.6;\n"
          "        alphaMinFriction 0.65;\n        SchaefferCoeffs { phi 28.5; }\n"),
     "alphaMinFriction"),
    ("frictional_model_without_alphaMax",
     _ras(OK + "        frictionalStressModel Schaeffer;\n        alphaMinFriction 0.5;\n"
          "        SchaefferCoeffs { phi 28.5; }\n"), "alphaMax"),
    # inside stock kineticTheory
    ("stock_radial_mu_outside_table",
     _stock(radial="ChialvoSundaresan",
            extra="        ChialvoSundaresanCoeffs { mu 2; }\n"), "mu"),
    ("stock_radial_without_coeffs", _stock(radial="ChialvoSundaresan"),
     "ChialvoSundaresanCoeffs"),
    ("stock_radial_e_disagrees",
     _stock(radial="ChialvoSundaresan",
            extra="        ChialvoSundaresanCoeffs { e 0.9; mu 0.3; }\n"), "e"),
    # the stock radialModel interface sees neither Theta nor gammaDot: refused, not ignored
    ("stock_radial_shearRatio",
     _stock(radial="ChialvoSundaresan",
            extra="        ChialvoSundaresanCoeffs { mu 0.3; shearCorrection shearRatio; }\n"),
     "shearCorrection"),
    ("stock_radial_phicTable_unequal",
     _stock(radial="ChialvoSundaresan",
            extra="        ChialvoSundaresanCoeffs { mu 0.3; phicTable (0.6 0.5); }\n"),
     "phicTable"),
    ("stock_viscosity_e_above_one",
     _stock(viscosity="GarzoDufty").replace("e                       0.8;",
                                            "e                       1.5;"), "e"),
    ("stock_torquato_phic_above_one",
     _stock(radial="Torquato", extra="        TorquatoCoeffs { phic 1.2; }\n"), "phic"),
    ("stock_torquato_phif_above_phic",
     _stock(radial="Torquato", extra="        TorquatoCoeffs { phic 0.6; phif 0.65; }\n"),
     "phif"),
    ("stock_gd_phiMin_negative",
     _stock(pressure="GarzoDufty", extra="        ChialvoSundaresanCoeffs { phiMin -1; }\n"),
     "phiMin"),
]

NEGATIVE = ["I0", "alpha", "alpha1", "alpha2", "fA", "fB", "psiA", "psiB", "psiC",
            "chiExponent", "gammaDotMin"]
CASES += [(f"negative_{k}", _ras(OK + f"        {k} -0.5;\n"), k) for k in NEGATIVE]
CASES += [(f"zero_{k}", _ras(OK + f"        {k} 0;\n"), k)
          for k in ("I0", "chiExponent", "gammaDotMin")]

# (id, RAS body, model kind, invalid name, names that must be listed as valid)
UNKNOWN = [
    ("RASModel", cs_ras(OK, model="ChialvoSundaresen"), "RASModel", "ChialvoSundaresen",
     ["ChialvoSundaresan", "kineticTheory"]),
    ("frictionalStressModel", _ras(OK + "        frictionalStressModel Coulomb;\n"),
     "frictionalStressModel", "Coulomb", ["none", "JohnsonJackson", "Schaeffer"]),
    ("radialModel", _stock(radial="Chialvo"), "radialModel", "Chialvo",
     ["ChialvoSundaresan", "Torquato", "SinclairJackson"]),
    ("viscosityModel", _stock(viscosity="GarzoDuffy"), "viscosityModel", "GarzoDuffy",
     ["GarzoDufty", "Gidaspow"]),
    ("conductivityModel", _stock(conductivity="Garzo"), "conductivityModel", "Garzo",
     ["GarzoDufty", "Gidaspow"]),
    ("granularPressureModel", _stock(pressure="GD"), "granularPressureModel", "GD",
     ["GarzoDufty", "Lun"]),
]


def _fail(base_case, tmp_path, body, family="twoPhaseEulerFoam"):
    case = clone(base_case(family), tmp_path / "case")
    set_control(case, end_time=0.0004, libs=[str(lib_path(family))])
    write_turbulence(case, body)
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver", check=False)
    assert proc.returncode != 0, f"the solver accepted:\n{body}"
    assert _time_steps(proc.stdout) == 0, proc.stdout[-3000:]   # stopped before the first step
    assert "FOAM FATAL IO ERROR" in proc.stdout, proc.stdout[-3000:]
    return proc.stdout[proc.stdout.index("FOAM FATAL IO ERROR"):]


def _names_keyword(msg: str, keyword: str) -> bool:
    return bool(re.search(rf"(keyword '{keyword}'|keyword {keyword}\b|'{keyword}'"
                          rf"|\b{keyword}:)", msg))


@pytest.mark.parametrize("name,body,keyword", CASES, ids=[c[0] for c in CASES])
def test_bad_value_names_keyword_and_file(base_case, tmp_path, name, body, keyword):
    msg = _fail(base_case, tmp_path, body)
    assert _names_keyword(msg, keyword), msg
    assert "turbulenceProperties.particles" in msg, msg


@pytest.mark.parametrize("name,body,kind,bad,valid", UNKNOWN, ids=[u[0] for u in UNKNOWN])
def test_unknown_model_name_lists_the_valid_ones(base_case, tmp_path, name, body, kind,
                                                 bad, valid):
    msg = _fail(base_case, tmp_path, body)
    assert f"Unknown {kind} type {bad}" in msg, msg
    listed = msg[msg.index("Valid"):]
    for v in valid:
        assert re.search(rf"(?<![A-Za-z0-9_]){v}(?![A-Za-z0-9_])", listed), (v, listed)
    assert "turbulenceProperties.particles" in msg


def test_reacting_family_bad_input(base_case, tmp_path):
    msg = _fail(base_case, tmp_path, _ras("        e 1.2;\n        mu 0.3;\n"),
                family="reactingTwoPhaseEulerFoam")
    assert _names_keyword(msg, "e") and "turbulenceProperties.particles" in msg


def test_control_mu_outside_table_with_clamp_runs(base_case, tmp_path):
    """Positive control: the same mu = 1.5 is accepted with muExtrapolation clamp."""
    family = "twoPhaseEulerFoam"
    case = clone(base_case(family), tmp_path / "case")
    set_control(case, end_time=0.0004, libs=[str(lib_path(family))])
    write_turbulence(case, _ras(OK.replace("0.3", "1.5") + "        muExtrapolation clamp;\n"))
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver")
    assert solver_ok(proc.stdout)
    # the negative control of _fail's "no time step": this run's log shows its steps
    # (endTime 0.0004 s at the tutorial's fixed deltaT 2e-4 s: exactly two)
    assert _time_steps(proc.stdout) == 2, proc.stdout[-3000:]
    m = re.search(r"phic\(mu\) = ([0-9.eE+-]+), etas\(mu\) = ([0-9.eE+-]+)", proc.stdout)
    assert m and float(m.group(1)) == pytest.approx(0.581, abs=1e-15)
    assert float(m.group(2)) == pytest.approx(0.405, abs=1e-15)
