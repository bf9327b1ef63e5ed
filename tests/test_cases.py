"""Tutorial cases through `mkt case`: short versions of every tutorial.

The full runs (and the pressure-drop and momentum-balance check on a fluidised bed)
are behind commands: `bash scripts/main.sh`, `mkt case compare` (README, Tutorials).
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest

from mkt import cases
from mkt.cli import main

BEDS = ["fluidisedBedKineticTheory", "fluidisedBed", "reactingFluidisedBed"]


def available(name: str) -> bool:
    return (cases.TUTORIALS / name).is_dir()


@pytest.mark.parametrize("name", BEDS)
def test_short_bed_run_and_report(name, tmp_path):
    assert available(name), f"tutorial {name} missing"
    run = cases.run_case(name, tmp_path / name, end_time=0.01, write_interval=0.005,
                         progress=False)
    s = cases.report({name: run}, tmp_path / "report", t_start=0.0)[name]
    assert s["finite"] and s["t_end"] == pytest.approx(0.01)
    assert s["snapshots"] == 3
    # solids inventory conserved to the alpha solver's tolerance over the short run
    assert s["solids_mass_relative_drift_max"] < 1e-6
    assert 0.0 <= s["min_alpha"] and s["max_alpha"] < 0.65
    assert s["min_Theta"] >= 0.0 and s["max_Theta"] < 100.0
    for png in ("pressure_drop.png", "bed_height.png", "profiles.png", f"snapshots_{name}.png"):
        assert (tmp_path / "report" / png).stat().st_size > 5000
    assert json.loads((tmp_path / "report" / "summary.json").read_text())[name]["time_steps"] == 50
    # the solver log's largest alpha over every corrector bounds the written fields' (8 digits)
    assert s["max_alpha_every_step"]["max_alpha"] >= s["max_alpha"] - 1e-8
    assert 0 < s["max_alpha_every_step"]["t"] <= 0.01
    if name != "fluidisedBedKineticTheory":        # the model's diagnostics (writeDiagnostics)
        f = s["friction_below_onset"]
        # the tutorial's onset: φc(0.3) in fluidisedBed, the stock 0.5 in reactingFluidisedBed
        assert f["alphaMinFriction"] == {"fluidisedBed": 0.596, "reactingFluidisedBed": 0.5}[name]
        assert f["cells_below_onset"] > 0
        assert f["cells_with_friction_below_onset"] == 0
        assert s["theta_peak"]["Theta"] == pytest.approx(s["max_Theta"], rel=1e-12)
    if name == "fluidisedBed":
        _check_written_pPrime(run / "0.01")


def _check_written_pPrime(time_dir):
    """The diagnostic pPrime (force balance of the report) is ρs Θ ∂H/∂φ of mkt.model
    (Eq. 1 with the default shearCorrection's g0, at the written Θ and γ̇) where the
    Johnson–Jackson part is zero (α < 0.49, below the tutorial's alphaMinFriction)."""
    from foamlib import FoamFieldFile

    from mkt import model

    def field(n):
        return np.asarray(FoamFieldFile(time_dir / n).internal_field, dtype=float)

    alpha, theta, pprime = field("alpha.particles"), field("Theta.particles"), field("pPrime.particles")
    gd = field("gammaDot.particles")
    sel = (alpha > 1e-3) & (alpha < 0.49)
    assert np.count_nonzero(sel) >= 30          # the bed surface rows at 0.01 s
    e, mu, rho_s, d = 0.8, 0.3, 2500.0, 3e-4
    expected = model.source_terms(alpha[sel], theta[sel], gd[sel], e, mu, d, rho_s).pPrime
    # the written fields have 8 significant digits (writePrecision 8)
    np.testing.assert_allclose(pprime[sel], expected, rtol=1e-6)


def test_parallel_and_resume(tmp_path):
    name = "fluidisedBedKineticTheory"
    run = cases.run_case(name, tmp_path / "par", np_=2, end_time=0.004, write_interval=0.002,
                         progress=False)
    assert (run / "processor1").is_dir() and (run / "0.004" / "alpha.particles").exists()
    # resume the same run to a later time: continues from 0.004, keeps the history
    cases.run_case(name, run, np_=2, end_time=0.008, resume=True, progress=False)
    t, v = cases.load_series(run, "solidsVolume")
    assert t[0] == pytest.approx(0.001) and t[-1] == pytest.approx(0.008)
    assert np.all(np.diff(t) > 0)
    assert (run / "0.008" / "alpha.particles").exists()


def test_start_from_another_run(tmp_path):
    """`run --start-from RUN:T` (a second realisation for pooled averages): the new run
    has the source's history up to T and continues from its written fields; restarted
    from the 8-digit fields, it tracks the source closely over a few steps."""
    from foamlib import FoamFieldFile

    name = "fluidisedBedKineticTheory"
    src = cases.run_case(name, tmp_path / "a", end_time=0.006, write_interval=0.003, progress=False)
    fork = cases.run_case(name, tmp_path / "b", end_time=0.006, start_from=(src, 0.003),
                          progress=False)
    assert not (fork / "log.twoPhaseEulerFoam").read_text().count("Time = 0.001\n")
    ta, va = cases.load_series(src, "inletPressure")
    tb, vb = cases.load_series(fork, "inletPressure")
    np.testing.assert_array_equal(ta, tb)
    early = ta <= 0.003 + 1e-12
    np.testing.assert_array_equal(va[early], vb[early])      # the copied history
    # seen: inlet p 1.2e-7 of its mean; mean |Δα| 2.7e-6, max 1.3e-4 at the sharp bed surface
    assert np.max(np.abs(va - vb)) / np.mean(np.abs(va)) < 1e-5
    a = np.asarray(FoamFieldFile(src / "0.006" / "alpha.particles").internal_field, dtype=float)
    b = np.asarray(FoamFieldFile(fork / "0.006" / "alpha.particles").internal_field, dtype=float)
    assert np.mean(np.abs(a - b)) < 1e-5 and np.max(np.abs(a - b)) < 1e-3
    with pytest.raises(ValueError, match=r"no written time 0.002 \(written times > 0: 0.003, 0.006\)"):
        cases.run_case(name, tmp_path / "c", start_from=(src, 0.002), progress=False)
    with pytest.raises(ValueError, match="exclude each other"):
        cases.run_case(name, tmp_path / "c", start_from=(src, 0.003), resume=True, progress=False)
    assert main(["case", "run", name, "--run-dir", str(tmp_path / "c"), "--start-from", "x"]) == 2


def test_solids_inventory_error_is_a_time_step_error(tmp_path):
    """The solids inventory error of the bed is set by the time step, not by the linear
    solvers' tolerances: over the first 0.02 s it is the same with the alpha
    tolerance 1e-9 (the tutorial's) and 1e-12, and falls when Δt is halved, as a
    consistent time discretisation must (measured: 1.14e-7 at Δt = 2e-4 s, 2.9e-8 at
    1e-4 s, 7.3e-9 at 5e-5 s, i.e. second order from the packed start; in the
    fluidised bed at 14 s, 1.3e-6 per 0.1 s, first order, also unchanged by alpha or
    p_rgh tolerances 1000 times tighter: tutorials/fluidisedBed/README.md). The
    written inventory has ~7e-9 relative resolution (8 digits)."""
    def drift(label, dt, tol):
        run = cases.run_case("fluidisedBed", tmp_path / label, end_time=0.02, write_interval=0.02,
                             edits={"system/controlDict": {"deltaT": dt},
                                    "system/fvSolution": {("solvers", '"alpha.*"', "tolerance"): tol}},
                             progress=False)
        _, v = cases.load_series(run, "solidsVolume")
        return abs(v[-1] / v[0] - 1.0)

    d_ref = drift("dt2e-4", 2e-4, 1e-9)
    d_tol = drift("tol1e-12", 2e-4, 1e-12)
    d_half = drift("dt1e-4", 1e-4, 1e-9)
    assert d_ref > 2e-8                       # resolved: several written digits
    assert abs(d_tol - d_ref) < 2e-8          # the tolerance does not matter
    assert d_half < d_ref / 1.8               # at least first order in the time step


@pytest.mark.openfoam
def test_homogeneous_shear_runs_as_a_copy(tmp_path):
    """`mkt case run homogeneousShear`: a copy like the others; the tutorial's files are
    not touched, RESUME continues from the latest time, NP > 1 is refused by name."""
    import hashlib

    def digest():
        src = cases.TUTORIALS / "homogeneousShear"
        return {p.relative_to(src).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
                for p in sorted(src.rglob("*")) if p.is_file()}

    before = digest()
    run = cases.run_case("homogeneousShear", tmp_path / "hs", end_time=0.05, write_interval=0.05,
                         progress=False)
    assert (run / "0.05" / "Theta.particles").exists()
    cases.run_case("homogeneousShear", run, end_time=0.1, write_interval=0.05, resume=True,
                   progress=False)
    log = (run / "log.twoPhaseEulerFoam").read_text()
    assert "Time = 0.06\n" in log and "Time = 0.01\n" not in log     # continued, not restarted
    assert (run / "0.1" / "Theta.particles").exists()
    with pytest.raises(RuntimeError, match="NP = 2: homogeneousShear runs serially"):
        cases.run_case("homogeneousShear", tmp_path / "np2", np_=2, end_time=0.05, progress=False)
    assert digest() == before


def test_bed_height_definition():
    """Bed height on a synthetic column: α = 0.55 below 0.3 m, 0 above (half-cell crossing)."""
    y = (np.arange(100) + 0.5) / 100
    x = np.tile([0.25, 0.75], 100)
    centres = np.column_stack([x, np.repeat(y, 2), np.zeros(200)])
    alpha = np.where(centres[:, 1] < 0.3, 0.55, 0.0)
    h = cases.bed_height(centres, alpha, cases.HEIGHT_THRESHOLD)
    assert h == pytest.approx(0.3, abs=1e-12)   # midway between rows 0.295 and 0.305


def _write_scalar_field(path, values):
    body = "\n".join(repr(float(v)) for v in values)
    path.write_text("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                    "    class volScalarField;\n    object " + path.name + ";\n}\n"
                    "dimensions [0 0 0 0 0 0 0];\n"
                    f"internalField nonuniform List<scalar>\n{len(values)}\n(\n{body}\n)\n;\n"
                    "boundaryField\n{\n}\n")


def _write_fv_schemes(run, extra=""):
    (run / "system").mkdir(parents=True, exist_ok=True)
    (run / "system" / "fvSchemes").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
        "    object fvSchemes;\n}\ninterpolationSchemes\n{\n    default linear;\n"
        + extra + "}\n")


def test_phase_pressure_force_on_synthetic_fields(tmp_path):
    """F = Σ pPrime_f (α_below − α_above) per column, averaged over the columns.

    Independent truths: with a uniform pPrime = c the sum telescopes to
    c (α_bottom row − α_top row); and a 2-column, 3-row field summed by hand, with
    the linear and the localMin face value (the scheme read from fvSchemes).
    """
    _write_fv_schemes(tmp_path)
    ny, nx = 50, 3
    y = (np.arange(ny) + 0.5) / ny
    x = (np.arange(nx) + 0.5) / nx
    centres = np.column_stack([np.tile(x, ny), np.repeat(y, nx), np.zeros(nx * ny)])
    rng = np.random.default_rng(1)
    alpha = rng.uniform(0.0, 0.6, nx * ny)
    t = tmp_path / "0.5"
    t.mkdir()
    _write_scalar_field(t / "alpha.particles", alpha)
    _write_scalar_field(t / "pPrime.particles", np.full(nx * ny, 250.0))
    (tmp_path / "0.25").mkdir()          # a time without pPrime: skipped
    _write_scalar_field(tmp_path / "0.25" / "alpha.particles", alpha)
    tf, f = cases.phase_pressure_force(tmp_path, centres)
    grid = alpha.reshape(ny, nx)
    assert list(tf) == [0.5]
    assert f[0] == pytest.approx(250.0 * np.mean(grid[0] - grid[-1]), rel=1e-12)

    # by hand: columns (α; pPrime) bottom to top
    #   column 1: α 0.5, 0.4, 0.1; pPrime 100, 60, 0 -> 80*0.1 + 30*0.3 = 17
    #   column 2: α 0.3, 0.5, 0.0; pPrime 40, 100, 0 -> 70*(-0.2) + 50*0.5 = 11
    centres2 = np.array([[0.25, 0.5, 0], [0.75, 0.5, 0], [0.25, 1.5, 0], [0.75, 1.5, 0],
                         [0.25, 2.5, 0], [0.75, 2.5, 0]])
    d2 = tmp_path / "hand"
    (d2 / "1").mkdir(parents=True)
    _write_fv_schemes(d2)
    _write_scalar_field(d2 / "1" / "alpha.particles", [0.5, 0.3, 0.4, 0.5, 0.1, 0.0])
    _write_scalar_field(d2 / "1" / "pPrime.particles", [100, 40, 60, 100, 0, 0])
    _, f2 = cases.phase_pressure_force(d2, centres2)
    assert f2[0] == pytest.approx((17.0 + 11.0) / 2, rel=1e-12)
    # localMin (a regular-expression key, as a case would write it):
    #   column 1: 60*0.1 + 0*0.3 = 6; column 2: 40*(-0.2) + 0*0.5 = -8
    _write_fv_schemes(d2, '    "interpolate\\(\\(rAU\\.particles\\*\\(turbulentDispersionModel:D\\+.*\\)\\)\\)" localMin;\n')
    assert cases.pprime_interpolation(d2) == "localMin"
    _, f3 = cases.phase_pressure_force(d2, centres2)
    assert f3[0] == pytest.approx((6.0 - 8.0) / 2, rel=1e-12)
    _write_fv_schemes(d2, '    "interpolate\\(pPrime\\.particles\\)" harmonic;\n')
    assert cases.phase_pressure_force(d2, centres2)[0].size == 0   # not reconstructed


def _write_vector_field(path, values):
    body = "\n".join("(" + " ".join(repr(float(c)) for c in v) + ")" for v in values)
    path.write_text("FoamFile\n{\n    version 2.0;\n    format ascii;\n"
                    "    class volVectorField;\n    object " + path.name + ";\n}\n"
                    "dimensions [1 -2 -2 0 0 0 0];\n"
                    f"internalField nonuniform List<vector>\n{len(values)}\n(\n{body}\n)\n;\n"
                    "boundaryField\n{\n}\n")


def _column_centres(nx, ny, dy):
    y = (np.arange(ny) + 0.5) * dy
    x = (np.arange(nx) + 0.5) / nx
    return np.column_stack([np.tile(x, ny), np.repeat(y, nx), np.zeros(nx * ny)])


def test_phase_pressure_force_of_other_schemes_from_the_written_force(tmp_path):
    """For a scheme the report cannot sum itself (the plug-in's phasePressureSecant, an
    entry with an argument), F is the column integral of the written force field:
    with f_y uniform per column, F = f_y L averaged over the columns (by hand). A time
    without the field is skipped; without any, no F (negative control: the linear sum
    of the written pPrime would be 250 (α_bottom − α_top) instead)."""
    _write_fv_schemes(tmp_path, '    "interpolate\\(.*pPrime\\.particles.*\\)" '
                                'phasePressureSecant particles;\n')
    assert cases.pprime_interpolation(tmp_path) == "phasePressureSecant"
    nx, ny, dy = 2, 40, 0.025
    centres = _column_centres(nx, ny, dy)
    t = tmp_path / "1"
    t.mkdir()
    fy = np.tile([30.0, 50.0], ny)                  # column 1: 30 N/m³, column 2: 50 N/m³
    _write_vector_field(t / "phasePressureForce.particles",
                        np.column_stack([np.full(nx * ny, 7.0), fy, np.zeros(nx * ny)]))
    _write_scalar_field(t / "alpha.particles", np.linspace(0.6, 0.0, nx * ny))
    _write_scalar_field(t / "pPrime.particles", np.full(nx * ny, 250.0))
    (tmp_path / "0.5").mkdir()
    _write_scalar_field(tmp_path / "0.5" / "alpha.particles", np.zeros(nx * ny))
    tf, f = cases.phase_pressure_force(tmp_path, centres)
    assert list(tf) == [1.0] and f[0] == pytest.approx(40.0 * ny * dy, rel=1e-12)
    _write_fv_schemes(tmp_path)                     # linear: the report's own face sum
    grid = np.linspace(0.6, 0.0, nx * ny).reshape(ny, nx)
    f_lin = cases.phase_pressure_force(tmp_path, centres)[1][0]
    assert f_lin == pytest.approx(250.0 * np.mean(grid[0] - grid[-1]), rel=1e-12)
    assert abs(f_lin - 40.0 * ny * dy) > 10.0
    _write_fv_schemes(tmp_path, '    "interpolate\\(.*pPrime\\.particles.*\\)" '
                                'phasePressureSecant particles;\n')
    (t / "phasePressureForce.particles").unlink()
    assert cases.phase_pressure_force(tmp_path, centres)[0].size == 0


def test_theta_gradient_force_on_synthetic_fields(tmp_path):
    """F_T = −Σ ρs H ΔΘ per column with zero-gradient end faces. Independent truths:
    Θ linear in height with ρs H = ps/Θ uniform, F_T = −ρsH (Θ_top cell − Θ_bottom cell)
    (the face differences telescope); Θ uniform gives 0 whatever ps; a 3-row column by
    hand. ThetaPressureGradient is read from the coefficients (off when absent)."""
    nx, ny, dy = 3, 50, 0.02
    centres = _column_centres(nx, ny, dy)
    y = centres[:, 1]
    theta = 0.01 + 0.2 * y
    t = tmp_path / "2"
    t.mkdir()
    _write_scalar_field(t / "Theta.particles", theta)
    _write_scalar_field(t / "ps.particles", 900.0 * theta)     # ρs H = 900 kg/m³
    tt, ft = cases.theta_gradient_force(tmp_path, centres)
    assert list(tt) == [2.0]
    assert ft[0] == pytest.approx(-900.0 * 0.2 * (ny - 1) * dy, rel=1e-12)
    _write_scalar_field(t / "Theta.particles", np.full(nx * ny, 0.05))
    _write_scalar_field(t / "ps.particles", np.linspace(1.0, 500.0, nx * ny))
    assert cases.theta_gradient_force(tmp_path, centres)[1][0] == pytest.approx(0.0, abs=1e-12)
    # by hand, one column bottom to top: Θ 0.1, 0.3, 0.0 (ps 50, 30, 0):
    #   faces 0.1 | 0.2 | 0.15 | 0.0 → ΔΘ 0.1, −0.05, −0.15; ρsH 500, 100, 0
    #   F_T = −(500·0.1 + 100·(−0.05) + 0) = −45
    d = tmp_path / "hand"
    (d / "1").mkdir(parents=True)
    _write_scalar_field(d / "1" / "Theta.particles", [0.1, 0.3, 0.0])
    _write_scalar_field(d / "1" / "ps.particles", [50.0, 30.0, 0.0])
    one = np.array([[0.5, 0.5, 0], [0.5, 1.5, 0], [0.5, 2.5, 0]])
    assert cases.theta_gradient_force(d, one)[1][0] == pytest.approx(-45.0, rel=1e-12)
    assert not cases.theta_pressure_gradient_on(d)
    (d / "constant").mkdir()
    (d / "constant" / "turbulenceProperties.particles").write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
        "    object turbulenceProperties.particles;\n}\nsimulationType RAS;\n"
        "RAS\n{\n    RASModel ChialvoSundaresan;\n    ChialvoSundaresanCoeffs\n    {\n"
        "        ThetaPressureGradient on;\n    }\n}\n")
    assert cases.theta_pressure_gradient_on(d)


def test_load_series_prefers_the_resumed_segment(tmp_path):
    """A run interrupted after writing 1.0 s, whose process went on to 1.2 s before it
    died, and resumed from 1.0 s: the joined series follows the resumed run after 1.0 s
    (the interrupted process's 1.05-1.2 s rows belong to a trajectory that was lost)."""
    def write(start, times, value):
        d = tmp_path / "postProcessing" / "inletPressure" / start
        d.mkdir(parents=True)
        rows = "\n".join(f"{t:.2f}\t{value}" for t in times)
        (d / "surfaceFieldValue.dat").write_text("# Time\tareaAverage(p)\n" + rows + "\n")

    write("0", np.arange(1, 25) * 0.05, 1.0)        # 0.05 ... 1.20
    write("1", np.arange(21, 41) * 0.05, 2.0)       # 1.05 ... 2.00
    t, v = cases.load_series(tmp_path, "inletPressure")
    np.testing.assert_allclose(t, np.arange(1, 41) * 0.05)
    assert np.all(v[t <= 1.0 + 1e-9] == 1.0) and np.all(v[t > 1.0 + 1e-9] == 2.0)


def test_pooled_time_average_of_independent_chains():
    """Pooling independent correlated chains (AR(1), known mean 0 and known error).

    Independent truths: the pooled mean is the sample-weighted mean of all values; its
    error, √Σ(nᵢ/N)²sᵢ², agrees with the closed-form error of the pooled mean of
    AR(1) chains and with the scatter over independent realisations, and the
    2-sigma intervals cover the true mean about 95 % of the time."""
    from scipy.signal import lfilter

    rng = np.random.default_rng(6)
    a, lengths, reps = 0.9, (3000, 5000), 200

    def chain(n):
        x = lfilter([1.0], [1.0, -a], rng.normal(size=n))
        return x + rng.normal() / math.sqrt(1 - a * a) * a ** np.arange(1, n + 1)

    def exact_var(n):   # variance of the mean of n stationary AR(1) values
        k = np.arange(1, n)
        return (1 + 2 * np.sum((1 - k / n) * a ** k)) / (1 - a * a) / n

    N = sum(lengths)
    truth = math.sqrt(sum((n / N) ** 2 * exact_var(n) for n in lengths))
    means, ses, batch, cover = [], [], [], 0
    for _ in range(reps):
        xs = [chain(n) for n in lengths]
        r = cases.pooled_time_average(xs)
        assert r["mean"] == pytest.approx(np.mean(np.concatenate(xs)), abs=1e-12)
        assert [c["samples"] for c in r["chains"]] == list(lengths)
        assert r["standard_error_max"] >= max(r["standard_error"], *r["batch_means_standard_errors"].values())
        means.append(r["mean"])
        ses.append(r["standard_error"])
        batch.append(list(r["batch_means_standard_errors"].values()))
        cover += abs(r["mean"]) < 2 * r["standard_error"]
    assert np.mean(ses) == pytest.approx(truth, rel=0.10)
    # plain batch means: the longest batches (twice the blocking level) are within
    # 10 % (seen: 0.94 of the truth); shorter ones are biased low for a positively
    # correlated series (seen: 0.74, 0.86), never above the truth on average
    assert all(len(b) == 3 for b in batch)
    mb = np.mean(batch, axis=0) / truth
    assert mb[2] == pytest.approx(1.0, abs=0.10)
    assert mb[0] < mb[1] < mb[2] < 1.05
    assert np.mean([max(s, *b) for s, b in zip(ses, batch)]) >= truth
    assert np.std(means) == pytest.approx(truth, rel=0.20)
    assert 0.90 <= cover / reps <= 0.99
    with pytest.raises(ValueError, match="chain 1 has 5 values"):
        cases.pooled_time_average([np.zeros(100), np.zeros(5)])
    with pytest.raises(ValueError, match="no chains"):
        cases.pooled_time_average([])


def test_case_cli_errors(capsys):
    assert main(["case", "run", "noSuchCase"]) == 2
    assert "valid names" in capsys.readouterr().err
    assert main(["case", "run", "fluidisedBedKineticTheory", "--np", "0"]) == 2
    assert main(["case", "report", "fluidisedBedKineticTheory", "--run-dir", "/nonexistent"]) == 2
    run = str(cases.TUTORIALS / "fluidisedBed")
    assert main(["case", "report", "fluidisedBed", "--run-dir", run, "--pool", "nocolon"]) == 2
    assert "RUN_DIR:T_START" in capsys.readouterr().err
    assert main(["case", "report", "fluidisedBed", "--run-dir", run, "--pool", f"{run}:x"]) == 2
    assert "'x' is not a number" in capsys.readouterr().err
    assert main(["case", "report", "fluidisedBed", "--run-dir", run, "--pool", "/nonexistent:1"]) == 2
    assert "/nonexistent" in capsys.readouterr().err
    assert main(["case", "split-check", "--end-time", "0"]) == 2
    assert "--end-time = 0.0 must be > 0" in capsys.readouterr().err
    assert main(["case", "split-check", "--write-interval", "-1"]) == 2
    assert "--write-interval = -1.0 must be > 0" in capsys.readouterr().err


@pytest.mark.parametrize("name", ["fluidisedBed", "reactingFluidisedBed"])
def test_serial_and_parallel_agree(name, tmp_path):
    """Serial and `-np 2` runs of the same bed agree over their first 100 steps (0.02 s).

    Measured 2026-12-24 with the default shearCorrection shearRatioRoughSpheres
    (fluidisedBed / reactingFluidisedBed): the solids fraction at 0.02 s, mean |Δα|
    4.1e-5 / 6.0e-4 (bound 1e-3; reacting with shearRatio 4.8e-4) and max |Δα|
    1.5e-3 / 5.3e-3 at the sharp bed surface, where α jumps from 0.55 to 0 within a
    cell (bound 1e-2); the inlet–outlet pressure drop series, max difference relative
    to its mean up to 6.9e-3, growing with time from 0 (bound 1e-2); the solids
    inventory to 1e-8 relative. Decomposition changes the order of sums and the
    partitioned linear solvers, so the runs differ at the level of the solver
    tolerances (U 1e-5, p_rgh 1e-8), amplified by the start-up pressure wave and by
    the bubbling flow, which is chaotic: after 5 and 10 steps the difference is the
    same for shearRatio and the default (max |Δα| 8.8e-6 / 1.0e-5 at 5 steps,
    reacting), it is the growth that differs, so the mean bound is the chaotic
    growth's order (as tests/test_binary_bed_parallel.py), not the solver tolerance.
    Negative control: the serial state 50 steps earlier lies outside both α bounds
    (mean 2.7e-3, max 0.08–0.09).
    """
    from foamlib import FoamFieldFile

    runs = {}
    for np_ in (1, 2):
        runs[np_] = cases.run_case(name, tmp_path / f"np{np_}", np_=np_, end_time=0.02,
                                   write_interval=0.01, progress=False)

    def alpha(run, t):
        return np.asarray(FoamFieldFile(run / t / "alpha.particles").internal_field)

    a1, a2 = alpha(runs[1], "0.02"), alpha(runs[2], "0.02")
    assert np.mean(np.abs(a1 - a2)) < 1e-3
    assert np.max(np.abs(a1 - a2)) < 1e-2
    early = alpha(runs[1], "0.01")
    assert np.mean(np.abs(early - a2)) > 1e-3 and np.max(np.abs(early - a2)) > 1e-2
    t1, dp1, _ = cases.pressure_drop(runs[1])
    t2, dp2, _ = cases.pressure_drop(runs[2])
    np.testing.assert_array_equal(t1, t2)
    assert np.max(np.abs(dp1 - dp2)) / np.mean(np.abs(dp1)) < 1e-2
    _, v1 = cases.load_series(runs[1], "solidsVolume")
    _, v2 = cases.load_series(runs[2], "solidsVolume")
    assert np.max(np.abs(v1 - v2)) / v1[0] < 1e-8


def test_resume_drops_a_partly_written_latest_time(tmp_path):
    """A run stopped while writing leaves a time folder with fewer files than the one
    before; `--resume` removes it (the solver cannot restart from it) and keeps complete
    ones. Negative control: a complete latest time is kept."""
    from mkt.cases.run import drop_incomplete_latest

    def write(t: str, names: list[str], base=tmp_path) -> None:
        (base / t).mkdir(parents=True)
        for n in names:
            (base / t / n).write_text("x")

    fields = ["U.a", "alpha.a", "p"]
    write("0", ["U.a"])
    write("0.1", fields)
    write("0.2", fields)
    assert drop_incomplete_latest(tmp_path) == []
    write("0.3", fields[:1])
    write("processor0/0.2", fields)
    write("processor0/0.3", fields[:2])
    assert drop_incomplete_latest(tmp_path) == [tmp_path / "0.3", tmp_path / "processor0" / "0.3"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["0", "0.1", "0.2", "processor0"]
    assert (tmp_path / "processor0" / "0.2").is_dir()
