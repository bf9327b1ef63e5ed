"""mkt.cases.budget on a synthetic run folder with a known budget (no OpenFOAM).

A column of 1 × 4 × 1 uniform cells (blockMeshDict: x 0.2 m, y 1 m, z 0.05 m, so
V = 0.0025 m³ and A = 0.01 m²), two solid phases of densities 2500 and 1500 kg/m³ with
α and U_y written at t = 0, 0.5, …, 2 s, and every-0.01-s series of the inlet and
outlet pressure and of the phase-pressure force built so that over window j

    ⟨Δp⟩ = W d_j,   ⟨F⟩/A = W f_j,   R_j = 1 − d_j − f_j + (M_{j+1} − M_j)/(A Δt W),

with M_j = Σₖ ρₖ V Σ αₖ Uₖ,y written here from the inputs. The closed form is computed
in the test independently of the module (Newton for the column: A Δp + F − A W =
dM/dt, so an upward acceleration needs more than the weight); negative controls show
that a missing or wrongly signed acceleration term, or a force read from the wrong
column, would fail it.
"""
from __future__ import annotations

import numpy as np
import pytest

from cpp_cases.fakerun import header, write_column
from mkt import foam
from mkt.cases import bed, budget

G, R_GAS = 9.81, 8.314462618
LX, L, LZ, NY = 0.2, 1.0, 0.05, 4
AREA, V_CELL = LX * LZ, LX * L * LZ / NY
MOL_WEIGHT, T_GAS, P_OUT = 28.9, 600.0, 1.0e5
PHASES, RHO = ["small", "large"], [2500.0, 1500.0]
TIMES = ["0", "0.5", "1", "1.5", "2"]
W = 5000.0                                         # Pa, given to the budget
D = [1.02, 0.97, 0.95, 1.01]                       # ⟨Δp⟩/W per window
F = [0.01, 0.03, 0.04, 0.02]                       # ⟨F⟩/(A W) per window


def _field(path, cls, values):
    if cls == "volScalarField":
        body = " ".join(repr(float(v)) for v in values)
        dims = "[0 0 0 0 0 0 0]"
    else:
        body = " ".join(f"({float(u)!r} {float(v)!r} {float(w)!r})" for u, v, w in values)
        dims = "[0 1 -1 0 0 0 0]"
    path.write_text(header(cls, path.name) + f"dimensions {dims};\n"
                    f"internalField nonuniform List<{'scalar' if cls == 'volScalarField' else 'vector'}> "
                    f"{len(values)} ( {body} );\nboundaryField\n{{\n}}\n")


def _series(run, function, t, columns, file):
    d = run / "postProcessing" / function / "0"
    d.mkdir(parents=True)
    lines = []
    for i, ti in enumerate(t):
        cells = []
        for c in columns:
            v = c[i]
            cells.append(" ".join(["("] + [repr(float(x)) for x in v] + [")"]) if np.ndim(v)
                         else repr(float(v)))
        lines.append(f"{float(ti)!r}\t" + "\t".join(cells))
    (d / file).write_text("# Time\tvalue\n" + "\n".join(lines) + "\n")


def make_run(run, grading="(1 1 1)"):
    """The synthetic run; returns the per-window closed form (dp, F, dMdt, R) / W."""
    rng = np.random.default_rng(7)
    write_column(run, LX, L, LZ, MOL_WEIGHT, T_GAS,
                 blocks=f"hex (0 1 2 3 4 5 6 7) (1 {NY} 1) simpleGrading {grading}")
    momentum = []
    for t in TIMES:
        (run / t).mkdir(exist_ok=True)
        m = 0.0
        for k, rho in zip(PHASES, RHO):
            a = rng.uniform(0.05, 0.3, NY)
            u = np.zeros((NY, 3))
            u[:, 1] = rng.uniform(-0.4, 0.4, NY)
            u[:, 0] = rng.uniform(-1, 1, NY)         # horizontal: not in the budget
            _field(run / t / f"alpha.{k}", "volScalarField", a)
            _field(run / t / f"U.{k}", "volVectorField", u)
            m += rho * V_CELL * float(np.sum(a * u[:, 1]))
        momentum.append(m)
    # series every 0.01 s: a sine of zero mean over each window on top of the window mean
    rho_g = P_OUT * MOL_WEIGHT * 1e-3 / (R_GAS * T_GAS)
    head = rho_g * G * L
    ts = np.round(np.arange(1, 201) * 0.01, 10)
    window = np.minimum((ts - 1e-9) // 0.5, 3).astype(int)
    wiggle = np.sin(2 * np.pi * (ts % 0.5) / 0.5 - 2 * np.pi * 0.01 / 0.5)
    dp = W * (np.array(D)[window] + 0.2 * wiggle)
    force = W * AREA * (np.array(F)[window] + 0.05 * wiggle)
    share = 0.3                                     # of F on the first phase
    _series(run, "outletPressure", ts, [np.full(ts.size, P_OUT)], "surfaceFieldValue.dat")
    _series(run, "inletPressure", ts, [P_OUT + head + dp], "surfaceFieldValue.dat")
    _series(run, budget.FORCE_FUNCTION, ts,
            [[(1.0, share * f, 2.0) for f in force], [(-3.0, (1 - share) * f, 0.5) for f in force]],
            "volFieldValue.dat")
    dmdt = [(momentum[j + 1] - momentum[j]) / (AREA * 0.5 * W) for j in range(4)]
    res = [1 - D[j] - F[j] + dmdt[j] for j in range(4)]
    return np.array(D), np.array(F), np.array(dmdt), np.array(res)


def test_budget_is_the_closed_form(tmp_path):
    d, f, dmdt, res = make_run(tmp_path / "run")
    # the acceleration term is not negligible in this run (else the test could not tell)
    assert np.max(np.abs(dmdt)) > 0.01
    b = budget.momentum_budget(tmp_path / "run", PHASES, RHO, W)
    rows = b["windows"]
    assert [(r["t_a"], r["t_b"]) for r in rows] == [(0.0, 0.5), (0.5, 1.0), (1.0, 1.5), (1.5, 2.0)]
    assert all(r["samples"] == 50 for r in rows)
    for key, want in (("dp", d), ("F", f), ("dMdt", dmdt), ("R", res)):
        np.testing.assert_allclose([r[key] for r in rows], want, rtol=0, atol=1e-11, err_msg=key)
    assert b["R"]["mean"] == pytest.approx(float(np.mean(res)), abs=1e-12)
    # the gas head is removed: Δp is the closed form only because pressure_drop subtracts it
    _t, dp_series, _rho = bed.pressure_drop(tmp_path / "run")
    assert float(np.mean(dp_series)) / W == pytest.approx(float(np.mean(d)), abs=1e-11)


def test_negative_controls(tmp_path):
    """Without the acceleration term, with its sign reversed, or with F taken from
    the x components, the residuals differ from the closed form by more than the
    tolerance."""
    d, f, dmdt, res = make_run(tmp_path / "run")
    rows = budget.momentum_budget(tmp_path / "run", PHASES, RHO, W)["windows"]
    got = np.array([r["R"] for r in rows])
    assert not np.allclose(got, 1 - d - f, atol=1e-3)
    assert not np.allclose(got, 1 - d - f - dmdt, atol=1e-3)
    t, cols = foam.load_series(tmp_path / "run", budget.FORCE_FUNCTION, all_columns=True)
    wrong = cols[:, 0::3].sum(axis=1)             # x components
    _tf, right = budget.phase_pressure_force_series(tmp_path / "run")
    assert not np.allclose(wrong, right, rtol=1e-3)


def test_bad_input_is_refused(tmp_path):
    make_run(tmp_path / "run")
    with pytest.raises(ValueError, match="weight = 0"):
        budget.momentum_budget(tmp_path / "run", PHASES, RHO, 0.0)
    with pytest.raises(ValueError, match="fewer than two written times"):
        budget.momentum_budget(tmp_path / "run", PHASES, RHO, W, t_start=1.9)
    make_run(tmp_path / "graded", grading="(1 4 1)")
    with pytest.raises(ValueError, match="uniform block mesh"):
        budget.momentum_budget(tmp_path / "graded", PHASES, RHO, W)
