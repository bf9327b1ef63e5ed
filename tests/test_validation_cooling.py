"""Homogeneous cooling: the ODE against Haff's closed form, the records and `mkt validate`,
a tiny DEM box against Garzó–Dufty, and the 0-D OpenFOAM run against the ODE."""
from __future__ import annotations

import json
import math
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

from mkt import model
from mkt.validation import CASES, KEYS, Record, case_module, to_json
from mkt.validation import cooling

ROOT = Path(__file__).resolve().parents[1]
MKT = [str(ROOT / ".venv" / "bin" / "mkt")]


# ------------------------------------------------------------------ the ODE
@pytest.mark.parametrize("name", cooling.MODELS)
@pytest.mark.parametrize("phi,e,mu", [(0.05, 0.7, 0.0), (0.3, 0.9, 0.5), (0.5, 0.7, 0.1)])
def test_ode_follows_haffs_law(name: str, phi: float, e: float, mu: float) -> None:
    """solve_ivp with Γ from the model at every step = the closed form T^(-1/2) = T0^(-1/2) + s t."""
    s = cooling.s_star(name, phi, e, mu) / 1e-3          # d = 1 mm: s in 1/m
    T0 = 0.04
    t_end = 3.0 * T0 ** -0.5 / s                          # T^(-1/2) grows by a factor 4
    t = np.linspace(0.0, t_end, 21)
    _, T = cooling.solve_ode(name, phi, e, mu, T0, t_end, d=1e-3, rho_s=2500.0, t_eval=t)
    exact = cooling.haff_T(t, T0, s)
    assert np.max(np.abs(T / exact - 1.0)) < 1e-8
    # negative control: a rate 1 % off is seen
    wrong = cooling.haff_T(t, T0, 1.01 * s)
    assert np.max(np.abs(T / wrong - 1.0)) > 1e-2


def test_rates_from_the_published_formulas() -> None:
    """GD: s* = (12/√π) φ g0 (1 − e²)/3 (Eqs. 3, 6, CS g0); paper: K′δΓ/(3φ) with χ = 0."""
    phi, e = 0.2, 0.9
    g = (1 - phi / 2) / (1 - phi) ** 3
    assert cooling.s_star("GD", phi, e, 0.0) == pytest.approx(
        12 / math.sqrt(math.pi) * phi * g * (1 - e * e) / 3, rel=1e-13)
    st = model.source_terms(phi, 1.0, 0.0, e, 0.5, 1.0, 1.0, shearCorrection="none")
    assert float(st.chi) == 0.0                           # γ̇ = 0: the dense-regime blend
    assert cooling.s_star("paper", phi, e, 0.5) == pytest.approx(
        float(st.Kprime * st.delta_Gamma) / (3 * phi), rel=1e-13)
    with pytest.raises(ValueError, match="model = .nope..*paper, refit, stock, GD, GD_eeff"):
        cooling.s_star("nope", phi, e, 0.0)


# ------------------------------------------------------------------ records and CLI
def test_record_keys_and_relative_error() -> None:
    r = Record.compare("cooling", "paper", "s_star", {"phi": 0.1}, 2.0, 0.1, 3.0)
    assert r.rel_error == pytest.approx(0.5)
    assert Record.compare("cooling", "GD", "s_star", {}, None, None, 1.0).rel_error is None
    d = json.loads(to_json([r]))
    assert list(d[0]) == list(KEYS)


def test_unknown_and_missing_case_names(monkeypatch) -> None:
    with pytest.raises(ValueError, match="'nope'.*chute, cooling, couette"):
        case_module("nope")
    monkeypatch.setitem(CASES, "fake", "mkt.validation._no_such_module")
    with pytest.raises(RuntimeError, match="not implemented yet"):
        case_module("fake")


def test_cli_json_and_exit_codes(tmp_path: Path) -> None:
    r = subprocess.run([*MKT, "validate", "report", "cooling", "--json", "--no-figures"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    recs = json.loads(r.stdout)
    assert recs and all(list(x) == list(KEYS) for x in recs)
    models = {x["model"] for x in recs if x["quantity"] == "s_star"}
    assert models == set(cooling.ALL_MODELS)
    rot = [x for x in recs if x["quantity"] == "Tr_over_T_end"]
    assert {x["model"] for x in rot} == {cooling.ROUGH, cooling.SPIN}
    for m in (cooling.ROUGH, cooling.SPIN):
        assert sum(x["model"] == m for x in rot) == sum(
            x["model"] == m and x["quantity"] == "s_star" for x in recs)
    r = subprocess.run([*MKT, "validate", "report", "cooling", "--no-figures"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and "roughSpheres: T_r/T at the window's end" in r.stdout, r.stdout
    r = subprocess.run([*MKT, "validate", "report", "nope"], capture_output=True, text=True,
                       cwd=ROOT)
    assert r.returncode == 2 and "nope" in r.stderr and "cooling" in r.stderr
    r = subprocess.run([*MKT, "validate", "report"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 2 and "NAME" in r.stderr


def test_rough_spheres_without_friction_is_garzo_dufty_over_any_window() -> None:
    """The two-temperature model of a committed frictionless run: a_T = 1, so its s* is
    GD's (Haff's straight line) whatever the window; T_r is conserved, so T_r/T at the
    window's end is the growth squared times T_r0/T0."""
    pts = [p for p in cooling.load_dem() if p["state"]["mu"] == 0.0]
    assert pts
    for p in pts[:3]:
        st = p["state"]
        r = cooling.rough_prediction(p)
        assert r["s_star"] == pytest.approx(cooling.s_star("GD", st["phi"], st["e"], 0.0),
                                            rel=1e-9)
        ends = [x["fit"]["growth_end"] for x in p["replicas"]]
        rho0 = p["metadata"]["settings"]["rot_ratio"]
        assert r["Tr_over_T_end"] == pytest.approx(rho0 * np.mean(np.square(ends)), rel=1e-8)


# ------------------------------------------------------------------ DEM
@pytest.fixture(scope="module")
def engine(tmp_path_factory) -> Path:
    from mkt.dem import engine as eng
    return eng.ensure_engine(tmp_path_factory.mktemp("engine-build"))


def test_tiny_dem_box_follows_haff_with_the_gd_rate(engine: Path, tmp_path: Path,
                                                    monkeypatch) -> None:
    """N = 500, φ = 0.2, e = 0.8, frictionless, to T^(-1/2) x 2: s* within 10 % of GD (CS g0)
    (one small box: noise ~3 %, pre-collisional velocity correlations a few % low), an
    interrupted run resumes to the same trajectory, and e = 0.9's GD rate is refused."""
    from mkt.dem.params import StatePoint
    from mkt.validation import dem_cooling as dc

    monkeypatch.setenv("MKT_LIGGGHTS", str(engine))
    cs = dc.CoolingSettings(n_particles=500, growth_target=2.0, replicas=1,
                            equilibration_collisions=5.0, samples_per_chunk=50,
                            dumps_per_chunk=4)
    cp = dc.CoolingPoint(StatePoint(0.2, 0.8, 0.0), 500)
    stop = threading.Event()
    with pytest.raises(dc.PointInterrupted):  # stopped after its first chunk
        dc.run_point(cp, cs, 10007, tmp_path, stop=stop, log=lambda msg: stop.set())
    assert json.loads((tmp_path / "rep0" / "progress.json").read_text())["chunks_done"] == 1
    r = dc.run_point(cp, cs, 10007, tmp_path)
    assert r["status"] == "done", r.get("error")
    rep = r["replicas"][0]
    assert rep["fit"]["max_rel_residual"] < 0.03 and rep["fit"]["growth_end"] > 1.6
    gd = cooling.s_star("GD", 0.2, 0.8, 0.0)
    assert abs(r["s_star"] / gd - 1.0) < 0.10
    assert abs(r["s_star"] / cooling.s_star("GD", 0.2, 0.9, 0.0) - 1.0) > 0.3
    # T_r stays at T0: no tangential force without friction
    tr = np.array(rep["series"]["Tr_star"])
    assert np.allclose(tr, 1.0, rtol=1e-9)


def test_campaign_file_is_valid() -> None:
    from mkt.validation import dem_cooling as dc
    c = dc.load_campaign()
    assert len(c.points) == 36 and len({p.state.key for p in c.points}) == 36
    assert c.settings.kn_star == 1e6 and c.settings.dt_fraction == 0.05


# ------------------------------------------------------------------ OpenFOAM 0-D
@pytest.mark.openfoam
def test_openfoam_0d_cooling_matches_the_ode() -> None:
    """The RAS model's Θ equation in a 0-D cell = the Euler-implicit ODE with Γ from
    mkt.model, to 1e-6 (measured ~1e-13), and the drag-only relaxation = its discrete map."""
    from mkt.validation import foam_cooling as fc
    r = fc.check_run("paper", 0.7, 0.5, 2e-5, 20, writes=2)
    assert max(r["max_rel_dev"]) < 1e-6 and r["cell_spread"] < 1e-10
    assert max(r["drag_over_dissipation"]) < 1e-8
    assert r["Theta_openfoam"][-1][0] < 0.99 * fc.THETA0     # it did cool
    # shearCorrection shearRatio (beyond the paper) in the same transient: C++ = ODE with
    # mkt.model's option; negative control: it is not the paper's cooling
    s = fc.check_run("shearRatio", 0.7, 0.5, 2e-5, 20, writes=2)
    assert max(s["max_rel_dev"]) < 1e-6
    paper_ode = fc.discrete_ode("paper", np.array(fc.PHIS), 0.7, 0.5, 2e-5, 20)[-1]
    assert np.min(np.abs(np.array(s["Theta_openfoam"][-1]) / paper_ode - 1)) > 1e-3
    # shearCorrection shearRatioRoughSpheres (beyond the paper): Θ and the transported Θ_r
    # of the RAS model = the discrete map with mkt.model's closure; negative control: Θ is
    # not shearRatio's (eeff) cooling
    r = fc.check_run(fc.SPIN, 0.7, 0.1, 2e-5, 20, writes=2)
    assert max(r["max_rel_dev"]) < 1e-6 and max(r["max_rel_dev_Theta_r"]) < 1e-6
    assert np.min(np.abs(np.array(r["Theta_openfoam"][-1]) / np.array(
        fc.discrete_ode("shearRatio", np.array(fc.PHIS), 0.7, 0.1, 2e-5, 20)[-1]) - 1)) > 1e-4
    assert r["Theta_r_openfoam"][-1][-1] < 0.999 * fc.RHO0_SPIN * fc.THETA0   # spin decays
    d = fc.check_run("paper", 1.0, 0.0, 1e-3, 10, mu_gas=fc.MU_GAS_DRAG, writes=1)
    assert max(d["max_rel_dev"]) < 1e-6
    assert max(d["max_rel_dev_closed_form"]) < 0.01          # first order in dt, 1e-3 s


@pytest.mark.openfoam
def test_openfoam_0d_spin_feeding_translation_stays_positive() -> None:
    """shearRatioRoughSpheres with spin ten times hotter than translation (e 0.9, μ 0.5):
    Γ < 0 (spin feeds Θ), so the RAS model treats it explicitly (fvm::SuSp). At a step
    where the implicit treatment's denominator 1 + Δt gammaCoeff/(1.5 φ ρs) is negative:
    OpenFOAM = the discrete map with the split to 1e-9, Θ stays positive and rises while
    the total (3/2)(Θ + Θ_r) falls every step (collisions only dissipate); negative
    control: the implicit map gives Θ < 0 at φ = 0.5 and creates energy at φ = 0.4."""
    from mkt.validation import foam_cooling as fc
    phi, dt, n = np.array(fc.PHIS), 4e-3, 5
    gc = fc.gamma_coeff(fc.SPIN, phi, np.full(phi.size, fc.THETA0), 0.9, 0.5,
                        np.full(phi.size, 10.0 * fc.THETA0))
    assert np.all(gc < 0) and np.min(1 + dt * gc / (1.5 * phi * fc.RHO_S)) < 0
    r = fc.check_run(fc.SPIN, 0.9, 0.5, dt, n, writes=n, rho0=10.0)
    assert max(r["max_rel_dev"]) < 1e-9 and max(r["max_rel_dev_Theta_r"]) < 1e-9
    th, tr = np.array(r["Theta_openfoam"]), np.array(r["Theta_r_openfoam"])
    assert th.shape == (n + 1, phi.size) and np.all(th > 0) and np.all(tr >= 0)
    assert np.all(th[1] > th[0])                              # spin feeds translation
    energy = th + tr
    assert np.all(np.diff(energy, axis=0) < 0)
    old = fc.discrete_ode(fc.SPIN, phi, 0.9, 0.5, dt, 1, rho0=10.0, implicit_gain=True)
    old_r = fc.discrete_ode(fc.SPIN, phi, 0.9, 0.5, dt, 1, rho0=10.0, rotational=True)
    assert old[1, -1] < 0 and old[1, -2] + old_r[1, -2] > energy[0, -2]


def _spin_from_rest(dt: float, n: int, explicit: bool = False):
    from mkt.validation import foam_cooling as fc
    phi = np.array(fc.PHIS)
    th = fc.discrete_ode(fc.SPIN, phi, 0.9, 0.5, dt, n, rho0=0.0, explicit_spin_gain=explicit)
    tr = fc.discrete_ode(fc.SPIN, phi, 0.9, 0.5, dt, n, rho0=0.0, rotational=True,
                         explicit_spin_gain=explicit)
    return th, tr


def test_spin_step_never_crosses_the_spin_balance() -> None:
    """The Θ_r step (k = max(table slope, secant to ρ0, Picard loss), docs/model.md):
    from Θ_r = 0 (spin gained from translation, e 0.9, μ 0.5) at Δt = 10 ms, where
    Δt k/(1.5 φ ρs) ≫ 2, every step lands between Θ_r^n and ρ0 Θ^n; it and the
    explicit-gain map differ at first order in Δt; negative control: the explicit
    gain of before 2026-12-24 lands at 16 ρ0 Θ^n (φ = 0.5)."""
    from mkt.rough_spheres import rotation_table
    rho0 = rotation_table(0.9, 0.5).root_R
    th, tr = _spin_from_rest(1e-2, 20)
    target = rho0 * th[:-1]
    lo, hi = np.minimum(tr[:-1], target), np.maximum(tr[:-1], target)
    assert np.all(tr[1:] >= lo * (1 - 1e-12)) and np.all(tr[1:] <= hi * (1 + 1e-12))
    assert np.all(tr[1] > 0.1 * rho0 * th[0])                    # it does gain spin
    _, tr_old = _spin_from_rest(1e-2, 1, explicit=True)
    assert np.max(tr_old[1] / (rho0 * th[0])) > 10.0
    # both steps are first order in Δt for the same ODE: at t = 0.8 ms their difference
    # (1.6 % in Θ_r, 0.24 % in Θ at Δt = 20 µs) falls tenfold with Δt
    diffs = []
    for dt, n in ((2e-5, 40), (2e-6, 400)):
        new, old = _spin_from_rest(dt, n), _spin_from_rest(dt, n, explicit=True)
        diffs.append([np.max(np.abs(new[i][-1] / old[i][-1] - 1)) for i in (0, 1)])
    ratio = np.array(diffs[0]) / np.array(diffs[1])
    assert np.all((ratio > 8) & (ratio < 12)), ratio


@pytest.mark.openfoam
def test_openfoam_0d_spin_from_rest_at_a_large_step() -> None:
    """The RAS model's Θ_r step at Δt = 10 ms from Θ_r = 0 (e 0.9, μ 0.5): OpenFOAM = the
    discrete map to 1e-9, and every step lands between Θ_r^n and ρ0 Θ^n."""
    from mkt.rough_spheres import rotation_table
    from mkt.validation import foam_cooling as fc
    r = fc.check_run(fc.SPIN, 0.9, 0.5, 1e-2, 6, writes=6, rho0=0.0)
    assert max(r["max_rel_dev"]) < 1e-9
    tr, th = np.array(r["Theta_r_openfoam"]), np.array(r["Theta_openfoam"])
    ref = np.array(r["Theta_r_ode"])
    assert np.max(np.abs(tr[1:] - ref[1:]) / ref[1:]) < 1e-9
    target = rotation_table(0.9, 0.5).root_R * th[:-1]
    lo, hi = np.minimum(tr[:-1], target), np.maximum(tr[:-1], target)
    assert np.all(tr[1:] >= lo * (1 - 1e-9)) and np.all(tr[1:] <= hi * (1 + 1e-9))
    assert np.all(tr[1:] > 0)


def test_0d_cooling_refuses_a_bad_spin_ratio() -> None:
    """check_run names rho0 and its valid range before it runs anything."""
    from mkt.validation import foam_cooling as fc
    for bad in (-1.0, float("nan")):
        with pytest.raises(ValueError, match=r"rho0 = .* is outside the valid range \[0, inf\)"):
            fc.check_run(fc.SPIN, 0.9, 0.5, 1e-3, 2, rho0=bad)
