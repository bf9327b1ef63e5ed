"""The Θ-gradient part of the particle-pressure force (ThetaPressureGradient).

The Euler–Euler solvers apply the particle pressure as pPrime ∇α (dp/dα at fixed
Θ). The kinetic pressure p = ρs H(α) Θ, Eq. (1), also varies with Θ; the RAS model
can add ρs H ∇Θ (`ThetaPressureGradient on`; the default is off). Check, by Newton's second
law: in a column at uniform α with no gravity, at rest, and a linear Θ profile, the
only force on the particles is −ρs H dΘ/dy, so after one short step
u = −(H/α)(dΘ/dy) Δt (the gas, 2000× lighter, takes the counter-flow that keeps the
mixture flux zero, which changes u by O(ρgas/ρs); drag at rest is zero). With the
option off the particles stay at rest.

Why the default is off: the term is an explicit cell-centred source in the momentum
equation, while the solvers apply every other pressure force through face fluxes.
In the dense homogeneous shear cell (φ = 0.58) this mismatch feeds a spurious
cell-centred z-velocity with zero face fluxes (α stays uniform to ~1e-7): Θ loses
its homogeneity (relative spread over the 4 cells 0.80, γ̇ 0.027, measured) and the
steady-shear verification fails; with the option off the cell stays homogeneous
(spread ~1e-10, the solver tolerance).
"""
from __future__ import annotations

import numpy as np

from cpp_cases.fixtures import *  # noqa: F401,F403  (base_case)
from cpp_cases.foamcase import clone, cs_ras, lib_path, run, set_control, write_turbulence
from mkt import model

FAMILY = "twoPhaseEulerFoam"
ALPHA, E, MU = 0.3, 0.8, 0.3
DTHETA_DY = -1e-2     # Theta = 1e-2 (1.5 - y), m^2/s^2
DT = 1e-5


def _run(base_case, d, on: bool) -> np.ndarray:
    from foamlib import FoamFieldFile, FoamFile

    case = clone(base_case(FAMILY), d)
    set_control(case, end_time=DT, write_interval=DT, delta_t=DT, libs=[str(lib_path(FAMILY))])
    write_turbulence(case, cs_ras(f"        e {E};\n        mu {MU};\n"
                                  f"        ThetaPressureGradient {'on' if on else 'off'};\n"))
    FoamFile(case / "constant" / "g")["value"] = [0.0, 0.0, 0.0]
    for name, value in (("alpha.particles", ALPHA), ("alpha.air", 1.0 - ALPHA)):
        (case / "0" / name).write_text((case / "0" / f"{name}.orig").read_text())
        FoamFieldFile(case / "0" / name).internal_field = value
    for name in ("U.air", "U.particles"):       # both phases at rest
        FoamFieldFile(case / "0" / name).internal_field = [0.0, 0.0, 0.0]
    FoamFieldFile(case / "0" / "U.air").boundary_field["inlet"]["inletVelocity"] = [0.0, 0.0, 0.0]
    # 30 x 200 cells of 5 mm: cell (i, j) has centre y = (j + 1/2) 5 mm
    y = (np.arange(200) + 0.5) * 0.005
    theta = FoamFieldFile(case / "0" / "Theta.particles")
    theta.internal_field = np.repeat(1e-2 * (1.5 - y), 30)
    for patch in ("inlet", "outlet"):
        theta.boundary_field[patch] = {"type": "zeroGradient"}
    run(case, ["twoPhaseEulerFoam"], "log.solver")
    u = np.asarray(FoamFieldFile(case / f"{DT:g}" / "U.particles").internal_field)
    return u[:, 1].reshape(200, 30)


def test_theta_gradient_force(base_case, tmp_path):
    # H of the library's default closure at rest (γ̇ = 0): with shearCorrection
    # shearRatio the shear weight is 0 there, H is Torquato's-g0 H for any Θ > 0
    H = float(model.source_terms(ALPHA, 1e-2, 0.0, E, MU, 3e-4, 2500.0).H)
    expected = -(H / ALPHA) * DTHETA_DY * DT
    on = _run(base_case, tmp_path / "on", True)
    inner = on[20:180, 2:28]        # away from the boundaries' one-sided gradients
    # measured: u/expected = 0.99971, the O(rho_gas/rho_s) counter-flow correction
    np.testing.assert_allclose(inner, expected, rtol=1e-3)
    off = _run(base_case, tmp_path / "off", False)
    assert np.max(np.abs(off[20:180, 2:28])) < 1e-3 * expected


def test_theta_gradient_force_decouples_dense_homogeneous_shear(tmp_path):
    """The reason for the default `off` (module docstring): measured spread 0.8 vs ~1e-10."""
    from mkt.verify import steady

    spread = {}
    for on in (True, False):
        res = steady.run_case(tmp_path / ("on" if on else "off"), [0.3, 0.58], 0.9, 0.5,
                              f"ThetaPressureGradient {'on' if on else 'off'};")
        spread[on] = res["Theta.particles:spread"]
    assert spread[True][1] > 0.1          # phi = 0.58: Theta is no longer uniform
    assert np.all(spread[False] < 1e-6)   # off: homogeneous at both phi
