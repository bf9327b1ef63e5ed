"""The installed plug-in libraries: names, linkage, and which solver loads them.

Independent truths used here: the dynamic linker (``ldd -r``: every symbol
resolved), the ELF dynamic section (``readelf -d``), and the solvers themselves
(each family's solver loads its own library and runs a stock case with a plug-in
model; loading a library into the other family's solver must stop with the guard's
message and exit status 1, not with the stock "Duplicate entry" crash).
"""
from __future__ import annotations

import re
import subprocess

import numpy as np
import pytest

from cpp_cases.fixtures import *  # noqa: F401,F403  (base_case)
from cpp_cases.foamcase import (FAMILIES, OTHER, PLATFORM_LIB, clone, latest_time, lib_path,
                                read_field, run, set_control, solver_ok, stock_kt_ras,
                                write_turbulence)

# the phaseAcceleration fvOption (src_cpp/fvOptions), one library for both families
FVOPTION_LIB = "libmktPhaseAcceleration.so"
# the turbulence and phase-system libraries of the two solver families
FAMILY_LIBS = {"libphaseCompressibleTurbulenceModels.so", "libcompressibleTwoPhaseSystem.so",
               "libtwoPhaseReactingTurbulenceModels.so", "libreactingTwoPhaseSystem.so"}


def test_two_libraries_with_distinct_names_installed():
    names = {FAMILIES[f]["lib"] for f in FAMILIES}
    assert len(names) == 2
    for f in FAMILIES:
        assert lib_path(f).is_file()
        assert (PLATFORM_LIB / FAMILIES[f]["lib"].replace(".so", "Guard.so")).is_file()


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_every_symbol_resolves(family):
    out = subprocess.run(["ldd", "-r", str(lib_path(family))], capture_output=True,
                         text=True, check=True)
    text = out.stdout + out.stderr
    assert "undefined symbol" not in text, text
    assert "not found" not in text, text


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_links_its_own_family_only(family):
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                        subprocess.run(["readelf", "-d", str(lib_path(family))],
                                       capture_output=True, text=True, check=True).stdout)
    own = {"twoPhaseEulerFoam": "libphaseCompressibleTurbulenceModels.so",
           "reactingTwoPhaseEulerFoam": "libtwoPhaseReactingTurbulenceModels.so"}
    assert own[family] in needed
    assert own[OTHER[family]] not in needed
    # the family guard is the last mkt entry after every OpenFOAM library, so that
    # glibc's depth-first sort runs its initialiser first (see mktFamilyGuard.C)
    guard = FAMILIES[family]["lib"].replace(".so", "Guard.so")
    assert guard in needed
    assert needed.index(guard) > needed.index("libOpenFOAM.so")


def _torquato_case(base_case, tmp_path, family, libs):
    case = clone(base_case(family), tmp_path / family)
    set_control(case, end_time=0.0006, libs=libs)
    write_turbulence(case, stock_kt_ras(radial="Torquato"))
    return case


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_loads_into_its_own_solver_by_absolute_path(base_case, tmp_path, family):
    case = _torquato_case(base_case, tmp_path, family, [str(lib_path(family))])
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver")
    assert solver_ok(proc.stdout)
    assert "Selecting radialModel Torquato" in proc.stdout
    assert f"Torquato radial model ({family})" in proc.stdout


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_loads_into_its_own_solver_through_ld_library_path(base_case, tmp_path, family):
    case = _torquato_case(base_case, tmp_path, family, [FAMILIES[family]["lib"]])
    proc = run(case, [FAMILIES[family]["solver"]], "log.solver",
               env={"LD_LIBRARY_PATH": str(PLATFORM_LIB)})
    assert solver_ok(proc.stdout)
    assert f"Torquato radial model ({family})" in proc.stdout


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_refuses_the_other_familys_solver(base_case, tmp_path, family):
    """The library of `family` loaded into the other family's solver: clean refusal."""
    other = OTHER[family]
    case = _torquato_case(base_case, tmp_path, other, [str(lib_path(family))])
    proc = run(case, [FAMILIES[other]["solver"]], "log.solver", check=False)
    assert proc.returncode == 1, proc.stdout[-3000:]
    assert f"mkt FATAL ERROR: {FAMILIES[family]['lib']} is the plug-in for the {family}" \
        in proc.stdout
    assert f'Use libs ("{FAMILIES[other]["lib"]}") with {other}' in proc.stdout
    # the guard runs before the stock libraries of the wrong family register anything
    assert "Duplicate entry" not in proc.stdout


def test_without_the_guard_the_stock_libraries_fail(base_case, tmp_path):
    """Why the guard exists: the wrong family's stock libraries corrupt the tables."""
    family = "twoPhaseEulerFoam"
    other = OTHER[family]
    case = _torquato_case(base_case, tmp_path, other, [str(lib_path(family))])
    proc = run(case, [FAMILIES[other]["solver"]], "log.solver", check=False,
               env={"MKT_DISABLE_FAMILY_GUARD": "1"})
    assert proc.returncode != 0
    assert "Duplicate entry" in proc.stdout


def _needed(lib) -> list[str]:
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]",
                      subprocess.run(["readelf", "-d", str(lib)], capture_output=True,
                                     text=True, check=True).stdout)


def test_fvoption_library_installed_resolved_and_family_free():
    lib = PLATFORM_LIB / FVOPTION_LIB
    assert lib.is_file(), f"{lib} is not installed"
    out = subprocess.run(["ldd", "-r", str(lib)], capture_output=True, text=True, check=True)
    assert "undefined symbol" not in out.stdout + out.stderr, out.stdout + out.stderr
    assert "not found" not in out.stdout + out.stderr
    needed = _needed(lib)
    assert "libfiniteVolume.so" in needed
    assert not FAMILY_LIBS & set(needed), needed


FVOPTIONS = """FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }
push
{
    type            phaseAcceleration;
    active          yes;
    selectionMode   all;
    phaseAccelerationCoeffs { fields (U.particles); acceleration (%r 0 0); }
}
"""


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_fvoption_accelerates_the_phase_in_either_family(base_case, tmp_path, family):
    """The source acts on the phase it names, in either family's solver.

    Three time steps of the stock bed (at rest in x) with a = 10 m/s^2 along x on
    the particles. Newton's second law bounds the alpha-weighted mean particle
    velocity by the free acceleration a*t: drag, the side walls and the pressure
    the mixture builds against them only take from it (measured 0.79 a*t). It must
    be a sizeable part of a*t (> 0.1 a*t): a source missing the factor alpha rho
    (eqn += a in the compressible form) would give ~1/2500 of it. Control: without
    the fvOption the bed stays at rest in x (below 0.1 % of a*t). Newton's law
    layer by layer, with this source driving a periodic chute, is
    tests/test_chute.py.
    """
    a, end = 10.0, 0.0006
    means = {}
    for with_source in (True, False):
        case = clone(base_case(family), tmp_path / f"{family}-{with_source}")
        set_control(case, end_time=end, libs=[FVOPTION_LIB] if with_source else None)
        if with_source:
            (case / "constant" / "fvOptions").write_text(FVOPTIONS % a)
        proc = run(case, [FAMILIES[family]["solver"]], "log.solver",
                   env={"LD_LIBRARY_PATH": str(PLATFORM_LIB)})
        assert solver_ok(proc.stdout)
        if with_source:
            assert re.search(r"phaseAcceleration push: fields .*U\.particles.*, "
                             r"acceleration \(10 0 0\)", proc.stdout), proc.stdout[-3000:]
        t = latest_time(case)
        assert float(t) == pytest.approx(end)
        alpha = read_field(case, t, "alpha.particles")
        u = read_field(case, t, "U.particles")
        means[with_source] = float(np.sum(alpha * u[:, 0]) / np.sum(alpha))
    assert abs(means[False]) < 1e-3 * a * end, means
    assert 0.1 * a * end < means[True] <= a * end * (1 + 1e-9), means
