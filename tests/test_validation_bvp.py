"""The 1-D boundary-value problems of mkt.validation.bvp against independent truths:
closed forms (homogeneous shear from mkt.model.steady_shear, stock kinetic theory's
homogeneous balance written out here, the Bagnold chute), the momentum balance of the
chute (hydrostatic pressure integral, tau/p = tan theta), the energy balance of the
Theta equation (wall fluxes = net dissipation), and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mkt import model, stock
from mkt.validation import bvp

E, MU = 0.9, 0.5
H, U = 0.01, 0.5          # gamma_dot = 100 1/s


@pytest.fixture(scope="module")
def paper():
    return bvp.material("paper", E, MU)


@pytest.fixture(scope="module")
def hot_wall(paper):
    hom = bvp.couette_homogeneous(paper, H, U, 0.3)
    return bvp.couette(paper, H, U, 0.3, Theta_wall=0.5 * float(hom.Theta[0]), tol=1e-7)


@pytest.mark.parametrize("variant", ["paper", "refit"])
def test_couette_zero_flux_is_steady_shear(variant):
    """Zero-flux walls: the BVP reproduces mkt.model.steady_shear (Eqs. 29, 42, 1)."""
    m = bvp.material(variant, E, MU)
    pr = bvp.couette(m, H, U, 0.4, tol=1e-8)
    ss = model.steady_shear(0.4, E, MU, m.params, 2 * U / H, m.d, m.rho_s,
                            shearCorrection="none")
    assert np.allclose(pr.Theta, float(ss.T), rtol=1e-9, atol=0)
    assert np.allclose(pr.phi, 0.4, rtol=1e-9)
    assert np.allclose(pr.p, float(ss.p), rtol=1e-9)
    assert np.allclose(pr.tau, float(ss.tau), rtol=1e-8)
    assert np.allclose(pr.u, -U + 2 * U * pr.z / H, rtol=0, atol=1e-9 * U)


def test_couette_zero_flux_stock_closed_form():
    """Stock kineticTheory: rho_s nu gd^2 = 12(1-e^2) phi^2 rho_s g0 Theta^1.5/(d sqrt(pi)),
    nu = nu1 sqrt(Theta) (Gidaspow), so Theta = nu1 gd^2 d sqrt(pi)/(12(1-e^2)phi^2 g0)."""
    m = bvp.material("stock", E, MU)
    pr = bvp.couette(m, H, U, 0.3, tol=1e-8)
    g0 = stock.g0_CarnahanStarling(0.3)
    nu1 = stock.nu_Gidaspow(0.3, 1.0, g0, m.rho_s, m.d, E)
    gd = 2 * U / H
    T = nu1 * gd ** 2 * m.d * math.sqrt(math.pi) / (12 * (1 - E ** 2) * 0.3 ** 2 * g0)
    assert np.allclose(pr.Theta, T, rtol=1e-9)


def test_couette_fixed_wall_balances(paper, hot_wall):
    """Fixed wall Theta: p and tau uniform, mean phi kept, Theta symmetric, u odd, q = kappa
    dTheta/dz (finite differences), and the energy balance q(h) - q(0) = int (Gamma - Jvis)."""
    pr = hot_wall
    Tw = pr.info["Theta_wall"]
    assert pr.Theta[0] == pytest.approx(Tw, rel=1e-12) and pr.Theta[-1] == pytest.approx(Tw, rel=1e-12)
    assert np.ptp(pr.p) / pr.p.mean() < 1e-10
    assert np.ptp(pr.tau) / pr.tau.mean() < 1e-10
    assert pr.bulk_phi == pytest.approx(0.3, rel=1e-5)
    # colder walls: Theta lowest and phi highest at the walls (p = rho_s H(phi) Theta uniform)
    assert pr.Theta.max() > 1.5 * Tw and pr.phi[0] > pr.phi[len(pr.phi) // 2]
    zr = H - pr.z[::-1]
    assert np.allclose(np.interp(pr.z, zr, pr.Theta[::-1]), pr.Theta, rtol=1e-4)
    assert np.allclose(np.interp(pr.z, zr, -pr.u[::-1]), pr.u, atol=1e-5 * U)
    dT = np.gradient(pr.Theta, pr.z, edge_order=2)
    mid = slice(5, -5)
    assert np.allclose(pr.q[mid], (pr.kappa * dT)[mid], rtol=2e-3, atol=1e-3 * np.abs(pr.q).max())
    net = np.trapezoid(pr.Gamma - pr.Jvis, pr.z)
    assert pr.q[-1] - pr.q[0] == pytest.approx(net, rel=1e-4)
    # negative control: the homogeneous state does not satisfy this wall condition
    assert abs(float(bvp.couette_homogeneous(paper, H, U, 0.3).Theta[0]) - Tw) > 0.4 * Tw


def test_couette_phi_balance(paper):
    """balance='phi' (the solver's pPrime grad(phi) = 0): phi uniform, p not."""
    pr = bvp.couette(paper, H, U, 0.3, Theta_wall=0.0015, balance="phi", tol=1e-7)
    assert np.allclose(pr.phi, 0.3)
    assert np.ptp(pr.p) / pr.p.mean() > 0.1
    assert np.ptp(pr.tau) / pr.tau.mean() < 1e-10


def test_chute_local_is_bagnold(paper):
    """Zero-flux chute: each layer in steady shear at phi_theta, tau/p = tan theta,
    u = (2/3) A (h^1.5 - (h - z)^1.5)."""
    th = 25.0
    pr = bvp.chute_local(paper, 0.02, th, g=9.81)
    ph = bvp.phi_theta(paper, th)
    ss = model.steady_shear(ph, E, MU, paper.params, pr.gamma_dot[:-1], paper.d, paper.rho_s,
                            regularised=True, shearCorrection="none")
    assert float(ss.eta[0]) == pytest.approx(math.tan(math.radians(th)), rel=1e-9)
    assert np.allclose(pr.Theta[:-1], ss.T, rtol=1e-9)
    assert np.allclose(pr.Gamma[:-1], pr.Jvis[:-1], rtol=1e-9)
    p_w = paper.rho_s * 9.81 * math.cos(math.radians(th)) * ph * (0.02 - pr.z)
    assert np.allclose(pr.p, p_w, rtol=1e-9, atol=1e-9)
    # u'' from the closed form against finite differences of u
    assert np.allclose(np.gradient(pr.u, pr.z)[1:-20], pr.gamma_dot[1:-20], rtol=1e-3)


def test_chute_bvp_momentum_balance(paper):
    """The BVP with a hot base: tau/p = tan theta everywhere, and the hydrostatic pressure
    integral p(z) = p_top + rho_s g cos(theta) int_z^h phi (trapezoid, independent)."""
    th, h, ptop = 25.0, 0.02, 50.0
    loc = bvp.chute_local(paper, h, th, p_top=ptop)
    pr = bvp.chute(paper, h, th, p_top=ptop, Theta_base=2 * float(loc.Theta[0]), tol=1e-7)
    assert np.allclose(pr.tau / pr.p, math.tan(math.radians(th)), rtol=1e-10)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (pr.phi[1:] + pr.phi[:-1]) * np.diff(pr.z))])
    above = cum[-1] - cum
    p_w = ptop + paper.rho_s * 9.81 * math.cos(math.radians(th)) * above
    assert np.allclose(pr.p, p_w, rtol=2e-5)
    assert abs(pr.u[0]) < 1e-12 and np.all(np.diff(pr.u) > 0)
    assert pr.Theta[0] == pytest.approx(2 * float(loc.Theta[0]), rel=1e-10)
    assert abs(pr.q[-1]) < 1e-9 * np.abs(pr.q).max() + 1e-30


def test_theta_stop(paper):
    """The local model flows only above atan(eta_s(mu)) (Eq. 42 at phi -> phic)."""
    ts = bvp.theta_stop(paper)
    assert ts == pytest.approx(math.degrees(math.atan(0.382)), abs=0.2)
    assert bvp.phi_theta(paper, ts - 0.5) is None
    assert bvp.phi_theta(paper, ts + 1.0) is not None
    with pytest.raises(bvp.NoSolution, match="no steady uniform flow"):
        bvp.chute_local(paper, 0.02, ts - 1.0)


def test_gamma_dot_inversion(paper):
    """gamma_dot_from_tau inverts source_terms' tau on the increasing branch; below the
    minimum stress ratio it refuses."""
    phi = np.array([0.1, 0.3, 0.55])
    T = np.array([1e-3, 2e-3, 5e-4])
    gd = np.array([50.0, 80.0, 30.0])
    st = model.source_terms(phi, T, gd, E, MU, paper.d, paper.rho_s, shearCorrection="none")
    assert np.allclose(bvp.gamma_dot_from_tau(paper, phi, T, st.tau), gd, rtol=1e-9)
    emin, _ = bvp.eta_min(paper, phi)
    assert np.all(emin < 0.382)
    with pytest.raises(bvp.NoSolution, match="below the model's minimum stress ratio"):
        bvp.gamma_dot_from_tau(paper, phi, T, 0.9 * emin * st.p)
    assert np.allclose(bvp.phi_from_p(paper, st.p, T), phi, rtol=1e-12)


@pytest.mark.parametrize("call, match", [
    (lambda: bvp.material("foo", E, MU), "variant = 'foo'"),
    (lambda: bvp.material("paper", 1.2, MU), r"e = 1.2 is outside the valid range \(0, 1\)"),
    (lambda: bvp.material("paper", E, -0.1), r"mu = -0.1 is outside"),
    (lambda: bvp.couette(bvp.material("paper", E, MU), -1.0, U, 0.3), r"h = -1.0 is outside"),
    (lambda: bvp.couette(bvp.material("paper", E, MU), H, U, 0.7), r"phi_mean = 0.7 is outside"),
    (lambda: bvp.couette(bvp.material("paper", E, MU), H, U, 0.3, balance="x"), "balance = 'x'"),
    (lambda: bvp.couette(bvp.material("paper", E, MU), H, U, 0.3, Theta_wall=-1.0),
     r"Theta_wall = -1.0 is outside"),
    (lambda: bvp.chute(bvp.material("paper", E, MU), 0.02, 95.0, p_top=1.0), r"theta = 95.0"),
    (lambda: bvp.chute(bvp.material("paper", E, MU), 0.02, 25.0, p_top=0.0), r"p_top = 0.0"),
])
def test_bad_input(call, match):
    with pytest.raises(ValueError, match=match):
        call()


def _profile_json(z, **fields):
    return {k: {"mean": [float(x) for x in v], "sem": [0.01 * abs(float(x)) for x in v]}
            for k, v in fields.items()} | {"z": [float(x) for x in z]}


def test_couette_records_read_dem(tmp_path):
    """A synthetic DEM file holding the paper model's own homogeneous state gives zero
    error for 'paper' and the local variant; a perturbed T shows up (negative control)."""
    import json
    from mkt.validation import couette
    st = {"H": 20.0, "phi": 0.4, "e": E, "mu": MU}
    m = bvp.material("paper", E, MU, d=1.0, rho_s=1.0)
    hom = bvp.couette_homogeneous(m, 20.0, 10.0, 0.4)
    z = np.arange(0.5, 20.0, 1.0)
    one = np.ones_like(z)
    T = float(hom.Theta[0])
    prof = _profile_json(z, phi=0.4 * one, ux=-10.0 + z, T=T * one, p=float(hom.p[0]) * one,
                         tau=float(hom.tau[0]) * one, tau_over_p=float(hom.tau[0] / hom.p[0]) * one)
    res = {"kind": "couette", "status": "done", "case": {"kind": "couette", **st},
           "profiles": prof}
    (tmp_path / "a.json").write_text(json.dumps(res))
    (tmp_path / "campaign_x.json").write_text(json.dumps({"name": "x"}))   # not a result
    recs = couette.records(couette.load_dem(tmp_path), models=("paper", "shearRatio"))
    by = {(r.model, r.quantity): r for r in recs}
    for v in ("paper", "shearRatio"):     # shearRatio: the homogeneous state has r = 1
        for q in ("T_core", "p_core", "tau_core", "tau_over_p_core", "phi_core", "gamma_dot_core"):
            assert abs(by[(v, q)].rel_error) < 1e-6, (v, q)
        assert abs(by[(f"{v}-local", "T_core")].rel_error) < 1e-6
        # DEM walls (slip velocity, wall T) of a homogeneous gap: the BVP gives it back
        for q in ("T_core", "phi_core", "gamma_dot_core", "tau_over_p_core"):
            assert abs(by[(f"{v}-demwalls", q)].rel_error) < 1e-5, (v, q)
        assert by[(f"{v}-demwalls", "shear_ratio_min")].prediction == pytest.approx(1.0, abs=1e-5)
    assert {"shearRatio", "refit-shearRatio"} <= set(couette.MODELS)
    w = couette.dem_walls(res)
    assert (w["z_a"], w["z_b"], w["U"]) == (1.5, 18.5, pytest.approx(8.5))
    assert w["Theta_wall"] == pytest.approx(T) and w["phi_mean"] == pytest.approx(0.4)
    prof["T"]["mean"] = [1.1 * T] * len(z)
    (tmp_path / "a.json").write_text(json.dumps(res))
    recs = couette.records(couette.load_dem(tmp_path), models=("paper",))
    r = [r for r in recs if r.model == "paper" and r.quantity == "T_core"][0]
    assert r.rel_error == pytest.approx(1 / 1.1 - 1, rel=1e-6)
    assert "no DEM data" in couette.summary(couette.records([]))


def test_chute_records_read_dem(tmp_path):
    """Chute: a DEM file with the paper model's Bagnold layer (same weight) gives zero error."""
    import json
    from mkt.validation import chute
    th, h = 25.0, 20.0
    m = bvp.material("paper", E, MU, d=1.0, rho_s=1.0)
    loc = bvp.chute_local(m, h, th, g=1.0)
    weight = float(loc.p[0])
    zc = np.arange(0.5, h, 1.0)
    prof = _profile_json(zc + 1.0, phi=np.interp(zc, loc.z, loc.phi), ux=np.interp(zc, loc.z, loc.u),
                         T=np.interp(zc, loc.z, loc.Theta))
    res = {"kind": "chute", "status": "done", "state": "steady",
           "case": {"kind": "chute", "theta": th, "h": h, "e": E, "mu": MU},
           "global": {"u": {"mean": loc.mean_u, "sem": 0.0}},
           "derived": {"weight_pressure": weight, "thickness": h,
                       "froude": loc.mean_u / math.sqrt(math.cos(math.radians(th)) * h)},
           "profiles": prof}
    (tmp_path / "c.json").write_text(json.dumps(res))
    recs = chute.records(chute.load_dem(tmp_path), models=("paper", "stock", "shearRatio"))
    by = {(r.model, r.quantity): r for r in recs}
    for v in ("paper", "shearRatio"):
        for q in ("u_mean", "froude", "phi_core"):
            assert abs(by[(v, q)].rel_error) < 1e-6, (v, q)
    assert by[("shearRatio", "flows")].prediction == 1.0
    assert {"shearRatio", "refit-shearRatio"} <= set(chute.MODELS)
    assert abs(by[("paper", "T_core")].rel_error) < 5e-3     # bin centres vs the core mean
    assert by[("paper", "flows")].prediction == 1.0 and by[("stock", "flows")].prediction == 0.0


def test_couette_body_force(paper):
    """A body force rho_s phi a along the flow (the chute's along-slope gravity):
    the shear stress the closures give falls as d tau/dz = -rho_s phi a, and the wall fluxes
    balance the net dissipation; a = 0 is the plain gap (negative control)."""
    a = 0.6
    pr = bvp.couette(paper, H, U, 0.3, Theta_wall=0.0015, balance="phi", acceleration=a,
                     tol=1e-7)
    dtau = np.gradient(pr.tau, pr.z, edge_order=2)
    assert np.allclose(dtau, -paper.rho_s * pr.phi * a, rtol=1e-6)
    assert pr.tau[0] - pr.tau[-1] == pytest.approx(paper.rho_s * a * 0.3 * H, rel=1e-9)
    net = np.trapezoid(pr.Gamma - pr.Jvis, pr.z)
    assert pr.q[-1] - pr.q[0] == pytest.approx(net, rel=1e-4)
    plain = bvp.couette(paper, H, U, 0.3, Theta_wall=0.0015, balance="phi", tol=1e-7)
    assert np.ptp(plain.tau) / plain.tau.mean() < 1e-10
    with pytest.raises(ValueError, match="acceleration = nan"):
        bvp.couette(paper, H, U, 0.3, acceleration=float("nan"))


# ---------------------------------------------------------------- shearCorrection shearRatio
@pytest.fixture(scope="module")
def shear_ratio():
    return bvp.material("shearRatio", E, MU)


@pytest.fixture(scope="module")
def sr_hot_wall(paper, shear_ratio):
    """Walls hotter than the homogeneous state (Theta_w = 2 Theta_hom): conduction heats
    the gap, T > M (gd d)^2, so r < 1 and the option acts."""
    hom = bvp.couette_homogeneous(paper, H, U, 0.3)
    Tw = 2.0 * float(hom.Theta[0])
    return (bvp.couette(shear_ratio, H, U, 0.3, Theta_wall=Tw, tol=1e-7),
            bvp.couette(paper, H, U, 0.3, Theta_wall=Tw, tol=1e-7))


def test_shear_ratio_homogeneous_is_table_I(paper, shear_ratio):
    """Homogeneous Couette without conduction: r = 1, so the option is Table I to round-off
    (closed form and BVP), and the shearRatio closures balance Jvis = Gamma there."""
    for phi in (0.1, 0.3, 0.5):
        a = bvp.couette_homogeneous(paper, H, U, phi)
        b = bvp.couette_homogeneous(shear_ratio, H, U, phi)
        assert float(bvp.shear_ratio(shear_ratio, phi, b.Theta[0], b.gamma_dot[0])) == \
            pytest.approx(1.0, abs=1e-14)
        for q in ("Theta", "p", "tau", "Jvis", "Gamma", "kappa"):
            assert np.allclose(getattr(b, q), getattr(a, q), rtol=1e-13, atol=0), (phi, q)
        assert abs(b.Gamma[0] - b.Jvis[0]) < 1e-13 * b.Gamma[0]
    a = bvp.couette(paper, H, U, 0.4, tol=1e-8)
    b = bvp.couette(shear_ratio, H, U, 0.4, tol=1e-8)
    for q in ("u", "Theta", "phi", "p", "tau"):
        assert np.allclose(np.interp(a.z, b.z, getattr(b, q)), getattr(a, q), rtol=1e-9,
                           atol=1e-12 * U), q


def test_shear_ratio_chute_local_is_table_I(paper, shear_ratio):
    """The local steady-shear rheology (phi_theta, theta_stop, Bagnold layer) is Table I
    exactly with the option: every layer has r = 1 (computed, not assumed)."""
    assert bvp.theta_stop(shear_ratio) == pytest.approx(bvp.theta_stop(paper), abs=1e-12)
    for th in (22.0, 25.0, 30.0):
        assert bvp.phi_theta(shear_ratio, th) == pytest.approx(bvp.phi_theta(paper, th), abs=1e-13)
        a, b = bvp.chute_local(paper, 0.02, th), bvp.chute_local(shear_ratio, 0.02, th)
        r = bvp.shear_ratio(shear_ratio, b.phi[:-1], b.Theta[:-1], b.gamma_dot[:-1])
        assert np.allclose(r, 1.0, rtol=0, atol=1e-13)
        for q in ("u", "Theta", "p", "tau", "Gamma", "Jvis"):
            assert np.allclose(getattr(b, q), getattr(a, q), rtol=1e-12,
                               atol=1e-14 * np.abs(getattr(a, q)).max()), (th, q)


def test_shear_ratio_inversion(shear_ratio, paper):
    """(phi, gamma_dot) from (p, tau) with the option, at states with r < 1 and r > 1;
    phi_from_p needs gamma_dot there; eta_min (Table I's eta(I')) is refused."""
    phi = np.array([0.15, 0.3, 0.45, 0.55, 0.3])
    T = np.array([4e-3, 8e-3, 8e-3, 2e-3, 1e-3])
    gd = np.array([60.0, 60.0, 30.0, 50.0, 200.0])
    r = bvp.shear_ratio(shear_ratio, phi, T, gd)
    assert np.any(r < 0.7) and np.any(r > 1.0)
    st = model.source_terms(phi, T, gd, E, MU, shear_ratio.d, shear_ratio.rho_s,
                            shearCorrection="shearRatio")
    ph, g = bvp.phi_gamma_dot_from_p_tau(shear_ratio, st.p, T, st.tau)
    assert np.allclose(ph, phi, rtol=1e-11) and np.allclose(g, gd, rtol=1e-10)
    assert np.allclose(bvp.phi_from_p(shear_ratio, st.p, T, gd), phi, rtol=1e-12)
    assert np.allclose(bvp.gamma_dot_from_tau(shear_ratio, phi, T, st.tau), gd, rtol=1e-10)
    # negative control: Table I's inversion of the same (p, tau) misses where r < 1
    ph0 = bvp.phi_from_p(paper, st.p, T)
    assert np.max(np.abs(ph0 - phi)[r < 1]) > 1e-3 and np.allclose(ph0[r > 1], phi[r > 1])
    with pytest.raises(ValueError, match="gamma_dot = None"):
        bvp.phi_from_p(shear_ratio, st.p, T)
    with pytest.raises(ValueError, match="eta_min: variant = 'shearRatio'"):
        bvp.eta_min(shear_ratio, phi)


def test_shear_ratio_cold_walls_are_table_I(paper, shear_ratio):
    """Colder walls: conduction cools the gap below the local steady-shear T, r > 1
    everywhere, so the option is Table I (to the BVP tolerance)."""
    hom = bvp.couette_homogeneous(paper, H, U, 0.3)
    Tw = 0.5 * float(hom.Theta[0])
    a = bvp.couette(paper, H, U, 0.3, Theta_wall=Tw, tol=1e-7)
    b = bvp.couette(shear_ratio, H, U, 0.3, Theta_wall=Tw, tol=1e-7)
    assert np.min(bvp.shear_ratio(shear_ratio, b.phi, b.Theta, b.gamma_dot)) > 1.0
    for q in ("Theta", "phi", "u"):
        assert np.allclose(np.interp(a.z, b.z, getattr(b, q)), getattr(a, q), rtol=1e-6,
                           atol=1e-9 * U), q


def test_shear_ratio_hot_walls_balances(sr_hot_wall, shear_ratio, paper):
    """Hot walls with the option (r < 1 across the gap): p and tau uniform (momentum), the
    inventory kept, the integrated Theta balance (production = dissipation + wall flux) to
    the BVP tolerance, the closures re-evaluated independently; and it differs from Table I
    (negative control: the option acts)."""
    b, a = sr_hot_wall
    r = bvp.shear_ratio(shear_ratio, b.phi, b.Theta, b.gamma_dot)
    assert 0.85 < r.min() and r.max() < 0.99
    assert np.ptp(b.p) / b.p.mean() < 1e-10 and np.ptp(b.tau) / b.tau.mean() < 1e-10
    assert b.bulk_phi == pytest.approx(0.3, rel=1e-5)
    lc = bvp.local(shear_ratio, b.phi, b.Theta, b.gamma_dot)
    assert np.allclose(lc.p, b.p, rtol=1e-12) and np.allclose(lc.tau, b.tau, rtol=1e-12)
    prod, diss = np.trapezoid(b.Jvis, b.z), np.trapezoid(b.Gamma, b.z)
    wall_in = b.q[-1] - b.q[0]          # heat conducted in through both walls (q = κ dΘ/dz)
    assert prod + wall_in == pytest.approx(diss, rel=2e-4)
    assert wall_in > 0.05 * diss         # the walls heat the gap
    # with Table I's closures the same fields are not a solution: p would not be uniform
    lp = bvp.local(paper, b.phi, b.Theta, b.gamma_dot)
    assert np.ptp(lp.p) / lp.p.mean() > 1e-3
    assert abs(b.core(b.Theta) / a.core(a.Theta) - 1) > 3e-3


def test_shear_ratio_chute_hot_base(shear_ratio, paper):
    """The chute BVP with a hot base and the option: tau/p = tan(theta), hydrostatic p, the
    Theta balance -q(0) = int(Gamma - Jvis) with q(h) = 0; r < 1 near the base."""
    th, h, ptop = 25.0, 0.02, 50.0
    loc = bvp.chute_local(paper, h, th, p_top=ptop)
    pr = bvp.chute(shear_ratio, h, th, p_top=ptop, Theta_base=2 * float(loc.Theta[0]), tol=1e-7)
    assert np.allclose(pr.tau / pr.p, math.tan(math.radians(th)), rtol=1e-10)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (pr.phi[1:] + pr.phi[:-1]) * np.diff(pr.z))])
    p_w = ptop + shear_ratio.rho_s * 9.81 * math.cos(math.radians(th)) * (cum[-1] - cum)
    assert np.allclose(pr.p, p_w, rtol=2e-5)
    net = np.trapezoid(pr.Gamma - pr.Jvis, pr.z)
    assert -pr.q[0] == pytest.approx(net, rel=1e-3) and abs(pr.q[-1]) < 1e-9 * abs(pr.q[0])
    r = bvp.shear_ratio(shear_ratio, pr.phi, pr.Theta, pr.gamma_dot)
    assert r[0] < 0.9 and r[0] == r.min()


def test_check_tables(tmp_path):
    """The check tables of docs/validation.md are built from the records: a synthetic
    Couette DEM file at the paper model's homogeneous state passes for paper and
    shearRatio; a chute run below theta_stop of refit is 'no steady flow' for refit."""
    import json
    from mkt.validation import chute, couette
    m = bvp.material("paper", E, MU, d=1.0, rho_s=1.0)
    hom = bvp.couette_homogeneous(m, 20.0, 10.0, 0.4)
    z = np.arange(0.5, 20.0, 1.0)
    one = np.ones_like(z)
    prof = _profile_json(z, phi=0.4 * one, ux=-10.0 + z, T=float(hom.Theta[0]) * one)
    res = {"kind": "couette", "status": "done", "state": "steady",
           "case": {"kind": "couette", "H": 20.0, "phi": 0.4, "e": E, "mu": MU}, "profiles": prof}
    recs = couette.records([res], models=("paper", "shearRatio"))
    tab = couette.checks_markdown([res], recs)
    rows = [ln for ln in tab.splitlines() if "| paper |" in ln or "| shearRatio |" in ln]
    assert len(rows) == 2 and all("✗" not in ln for ln in rows)
    assert "+0.0 %" in rows[0]
    loc = bvp.chute_local(m, 10.0, 22.0, g=1.0)
    zc = np.arange(0.5, 10.0, 1.0)
    cres = {"kind": "chute", "status": "done", "state": "steady",
            "case": {"kind": "chute", "theta": 22.0, "h": 10.0, "e": E, "mu": MU},
            "global": {"u": {"mean": 1.5 * loc.mean_u, "sem": 0.0}},
            "derived": {"weight_pressure": float(loc.p[0]), "thickness": 10.0},
            "profiles": _profile_json(zc + 1.0, phi=np.interp(zc, loc.z, loc.phi),
                                      ux=np.interp(zc, loc.z, loc.u),
                                      T=np.interp(zc, loc.z, loc.Theta))}
    ctab = chute.checks_markdown([cres], chute.records([cres], models=("paper", "refit")))
    assert "-33.3 % ✗" in ctab                    # u 1.5x DEM: the model is 1/1.5 - 1 off
    assert "| refit | no steady flow ✗" in ctab
    assert "0 (steady at every depth)" in ctab and "θ < θ_stop = 22.67°" in ctab


# ------------------------------------------------------ shearCorrection shearRatioRoughSpheres
@pytest.fixture(scope="module")
def spin():
    return bvp.material("shearRatioRoughSpheres", E, MU)


@pytest.mark.parametrize("e, mu", [(0.9, 0.5), (0.8, 0.3), (0.7, 0.1), (0.99, 1.0)])
def test_spin_balance_rho(e, mu):
    """Material.rho_r is the root of a_R of the particles' table (exactly, on its linear
    interpolation) and of the two-temperature theory's own quadrature (to the table's
    node spacing); a_R changes sign there (spin gained below, lost above)."""
    from mkt import rough_spheres
    m = bvp.material("shearRatioRoughSpheres", e, mu)
    rho = m.rho_r
    tab = rough_spheres.rotation_table(e, mu)
    aT, aR = tab.factors([0.5 * rho, rho, 2.0 * rho])
    assert abs(aR[1]) < 1e-12 * abs(aR[2]) and aR[0] < 0.0 < aR[2]
    _, aq = rough_spheres.gas(e, mu).factors([rho, 2.0 * rho])
    assert abs(aq[0]) < 2e-3 * aq[1]
    assert bvp.material("refit-shearRatioRoughSpheres", e, mu).rho_r == rho


def test_spin_balance_without_friction():
    """mu = 0: a_R is 0 at every ratio, so there is no root (None) and rho_r is 1 — any value
    gives the same closures (a_T = 1), which equal shearRatio's."""
    from mkt import rough_spheres
    assert rough_spheres.rotation_table(0.9, 0.0).root_R is None
    m = bvp.material("shearRatioRoughSpheres", 0.9, 0.0)
    assert m.rho_r == 1.0
    phi, T, gd = np.array([0.05, 0.3, 0.5]), np.array([1e-2, 1e-3, 1e-4]), np.array([0.0, 5.0, 50.0])
    a = bvp.local(m, phi, T, gd)
    b = bvp.local(bvp.material("shearRatio", 0.9, 0.0), phi, T, gd)
    assert np.allclose(a.Gamma, b.Gamma, rtol=1e-13) and np.allclose(a.p, b.p, rtol=1e-14)


def test_spin_layers_lose_no_spin(spin):
    """In the 1-D layers Theta_r = rho_r Theta: the closure's spin dissipation Gamma_r is 0
    there (the steady Theta_r equation without gas or convection) while Gamma differs from
    shearRatio's where r < 1; negative control: Theta_r = Theta loses spin (Gamma_r > 0)."""
    from mkt import rough_spheres
    from mkt.validation import materials
    phi = np.array([0.02, 0.1, 0.3, 0.5, 0.55])
    T = np.array([1e-2, 4e-3, 1e-3, 1e-4, 1e-5])
    gd = np.array([0.0, 5.0, 20.0, 30.0, 1.0])
    st = materials._source_terms(spin, phi, T, gd)
    assert np.all(np.abs(st.Gamma_r) < 1e-12 * st.Gamma)
    sr = bvp.local(bvp.material("shearRatio", E, MU), phi, T, gd)
    r = bvp.shear_ratio(spin, phi, T, gd)
    low = r < 1.0
    assert 3 <= low.sum() < low.size
    assert np.all(np.abs(st.Gamma / sr.Gamma - 1)[low] > 1e-3)
    assert np.allclose(st.Gamma[~low], sr.Gamma[~low], rtol=1e-13)   # r >= 1: Table I
    off = model.source_terms(phi, T, gd, E, MU, spin.d, spin.rho_s,
                             shearCorrection="shearRatioRoughSpheres", Theta_r=T,
                             rotation=rough_spheres.rotation_table(E, MU))
    assert np.all(off.Gamma_r > 1e-3 * off.Gamma)


def test_spin_steady_layers_are_table_I(paper, spin):
    """Homogeneous Couette and the chute's local layers have r = 1: the option is Table I
    there to round-off, whatever Theta_r (so the chute and Couette checks of the records
    are the paper model's)."""
    for phi in (0.1, 0.3, 0.5):
        a = bvp.couette_homogeneous(paper, H, U, phi)
        b = bvp.couette_homogeneous(spin, H, U, phi)
        for q in ("Theta", "p", "tau", "Jvis", "Gamma", "kappa"):
            assert np.allclose(getattr(b, q), getattr(a, q), rtol=1e-13, atol=0), (phi, q)
    assert bvp.theta_stop(spin) == pytest.approx(bvp.theta_stop(paper), abs=1e-12)
    for th in (22.0, 25.0, 30.0):
        a, b = bvp.chute_local(paper, 0.02, th), bvp.chute_local(spin, 0.02, th)
        for q in ("u", "Theta", "p", "tau", "Gamma", "Jvis"):
            assert np.allclose(getattr(b, q), getattr(a, q), rtol=1e-12,
                               atol=1e-14 * np.abs(getattr(a, q)).max()), (th, q)


def test_spin_hot_walls_balances(spin, paper):
    """Hot walls (r < 1 across the gap) with the option: momentum (p, tau uniform) and the
    integrated Theta balance hold with the option's own closures; the core differs from
    shearRatio's (negative control: the rough-sphere dissipation acts)."""
    hom = bvp.couette_homogeneous(paper, H, U, 0.3)
    Tw = 2.0 * float(hom.Theta[0])
    ref = bvp.couette(paper, H, U, 0.3, Theta_wall=Tw, tol=1e-7)
    b = bvp.couette(spin, H, U, 0.3, Theta_wall=Tw, tol=1e-7, table_I=ref)
    c = bvp.couette(bvp.material("shearRatio", E, MU), H, U, 0.3, Theta_wall=Tw, tol=1e-7,
                    table_I=ref)
    assert np.ptp(b.p) / b.p.mean() < 1e-10 and np.ptp(b.tau) / b.tau.mean() < 1e-10
    lc = bvp.local(spin, b.phi, b.Theta, b.gamma_dot)
    assert np.allclose(lc.Gamma, b.Gamma, rtol=1e-12)
    prod, diss = np.trapezoid(b.Jvis, b.z), np.trapezoid(b.Gamma, b.z)
    assert prod + (b.q[-1] - b.q[0]) == pytest.approx(diss, rel=2e-4)
    assert abs(b.core(b.Theta) / c.core(c.Theta) - 1) > 1e-5
