"""mkt.rough_spheres: the two-temperature cooling of frictional spheres.

Truths: Huthmann & Zippelius's closed forms for constant tangential restitution (Phys.
Rev. E 56, R6275 (1997)); the closed forms of one linear spring–dashpot contact that
sticks, or slides, throughout; a Monte-Carlo sampling of collisions under molecular chaos
(a second implementation of the collision average, sharing only β(ψ)); the smooth limit.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from mkt import rough_spheres as rs

Q = 0.4


def hz(e: float, beta: float, rho: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Huthmann & Zippelius: a_T = A − Bρ, a_R = Cρ − B over (1 − e²)/4."""
    eta = Q * (1 + beta) / (2 * (1 + Q))
    A = (1 - e * e) / 4 + eta * (1 - eta)
    B = eta * eta / Q
    C = eta / Q * (1 - eta / Q)
    n = (1 - e * e) / 4
    return (A - B * rho) / n, (C * rho - B) / n


@pytest.mark.parametrize("e,beta", [(0.9, -0.5), (0.9, 0.5), (0.7, 1.0), (0.95, 0.0)])
def test_constant_beta_is_huthmann_zippelius(e: float, beta: float) -> None:
    rho = np.array([0.0, 0.3, 1.0, 2.5])
    aT, aR = rs.FrictionalGas.constant_beta(e, beta).factors(rho)
    hT, hR = hz(e, beta, rho)
    assert np.allclose(aT, hT, rtol=1e-6, atol=1e-8)
    assert np.allclose(aR, hR, rtol=1e-6, atol=1e-8)


def test_negative_control_another_beta_is_seen() -> None:
    aT, aR = rs.FrictionalGas.constant_beta(0.9, 0.5).factors([1.0])
    hT, _ = hz(0.9, 0.52, np.array([1.0]))
    assert abs(aT[0] / hT[0] - 1) > 1e-2


def test_constant_beta_hcs_is_the_root_of_the_closed_form() -> None:
    e, beta = 0.9, 0.6
    g = rs.FrictionalGas.constant_beta(e, beta)
    rho = g.hcs_rho()
    eta = Q * (1 + beta) / (2 * (1 + Q))
    A, B, C = (1 - e * e) / 4 + eta * (1 - eta), eta * eta / Q, eta / Q * (1 - eta / Q)
    # A − Bρ = (Cρ − B)/ρ  ⇔  Bρ² + (C − A)ρ − B = 0
    exact = (-(C - A) + math.sqrt((C - A) ** 2 + 4 * B * B)) / (2 * B)
    assert rho == pytest.approx(exact, rel=1e-6)
    # started in the HCS, T_r/T stays and T^(-1/2) grows at a_T(ρ*) exactly
    slope, r0, r1 = g.cooling(exact, (1.2, 3.0))
    aT, _ = g.factors([exact])
    assert slope == pytest.approx(aT[0], rel=1e-6)
    assert r0 == pytest.approx(exact, rel=1e-6) and r1 == pytest.approx(exact, rel=1e-6)


def test_smooth_spheres_cool_as_garzo_dufty() -> None:
    g = rs.FrictionalGas.contact(0.8, 0.0)
    aT, aR = g.factors([0.0, 1.0, 5.0])
    assert np.all(aT == 1.0) and np.all(aR == 0.0)
    slope, r0, r1 = g.cooling(1.0, (1.2, 3.0), s_gd=0.37)
    assert slope == pytest.approx(0.37, rel=1e-9)
    # without friction T_r is conserved: T_r/T = T^(-1) = (growth)²
    assert r0 == pytest.approx(1.2 ** 2, rel=1e-8) and r1 == pytest.approx(9.0, rel=1e-8)


def _gamma_omega(e: float) -> tuple[float, float]:
    le = math.log(e)
    g = 2 * (-le) / math.sqrt(math.pi ** 2 + le ** 2)
    return g, math.sqrt(1 - g * g / 4)


@pytest.mark.parametrize("e", [0.7, 0.9])
def test_contact_that_sticks_is_a_tangential_oscillator(e: float) -> None:
    """No cap (μ huge): g_t oscillates at ω_t² = (1 + 1/q) kt/meff for the contact time."""
    gam, om = _gamma_omega(e)
    t_c = math.pi / om
    kt = 0.3
    beta = rs.beta_contact(np.array([0.2, 1.0, 5.0]), e, 1e9, kt_over_kn=kt, steps=20000)
    exact = -math.cos(math.sqrt(3.5 * kt) * t_c)
    assert np.allclose(beta, exact, atol=2e-4)


@pytest.mark.parametrize("e,mu", [(0.7, 0.1), (0.9, 0.5)])
def test_contact_that_slides_takes_mu_times_the_absolute_normal_impulse(e: float, mu: float
                                                                         ) -> None:
    """Sliding throughout: the tangential impulse is μ∫|Fn|dt; with the dashpot Fn turns
    attractive at t* (tan ωt* = −γω/(1 − γ²/2)), so ∫|Fn| = 1 − e − 2 u(t*) > 1 + e."""
    gam, om = _gamma_omega(e)
    ts = (math.atan2(-gam * om, 1 - gam * gam / 2) % math.pi) / om
    u = math.exp(-gam * ts / 2) * (math.cos(om * ts) - gam / (2 * om) * math.sin(om * ts))
    impulse = 1 - e - 2 * u
    assert impulse > 1 + e
    psi = np.array([200.0, 1000.0])
    beta = rs.beta_contact(psi, e, mu, steps=20000)
    assert np.allclose(beta, -1 + 3.5 * mu * impulse / psi, rtol=0, atol=2e-5)
    # Walton's 1 + e in place of the absolute impulse is measurably different here
    assert not np.allclose(beta, rs.beta_walton(psi, e, mu), rtol=0, atol=2e-5)


def test_monte_carlo_collisions_give_the_quadrature() -> None:
    """Sample collisions (v1, v2, ω1, ω2 Maxwellian, n = z, weight v12·n > 0), apply the
    contact's β(ψ), sum the energy changes: the second implementation of a_T, a_R."""
    e, mu, rho = 0.9, 0.5, 0.9
    g = rs.gas(e, mu)
    rng = np.random.default_rng(3)
    n, inertia = 400_000, 0.1
    v1, v2 = rng.normal(0, 1, (n, 3)), rng.normal(0, 1, (n, 3))
    w1 = rng.normal(0, math.sqrt(rho / inertia), (n, 3))
    w2 = rng.normal(0, math.sqrt(rho / inertia), (n, 3))
    z = np.array([0.0, 0.0, 1.0])
    v12 = v1 - v2
    keep = v12[:, 2] > 0
    v1, v2, w1, w2, v12 = v1[keep], v2[keep], w1[keep], w2[keep], v12[keep]
    gn = v12[:, 2]
    gc = v12 + 0.5 * np.cross(w1 + w2, z)
    gt = gc.copy()
    gt[:, 2] = 0.0
    psi = np.linalg.norm(gt, axis=1) / gn
    beta = np.interp(psi, rs.PSI_GRID, g.beta)
    J = -(1 + beta)[:, None] * gt / 7.0
    J[:, 2] = -(1 + e) * 0.5 * gn
    dw = 0.5 * np.cross(z, J) / inertia
    dtr = 0.5 * (np.sum((v1 + J) ** 2 - v1 ** 2, 1) + np.sum((v2 - J) ** 2 - v2 ** 2, 1))
    drot = 0.5 * inertia * (np.sum((w1 + dw) ** 2 - w1 ** 2, 1)
                            + np.sum((w2 + dw) ** 2 - w2 ** 2, 1))
    smooth = -0.25 * (1 - e * e) * gn ** 2
    wsum = np.sum(gn * smooth)
    aT_mc, aR_mc = np.sum(gn * dtr) / wsum, np.sum(gn * drot) / wsum
    aT, aR = g.factors([rho])
    assert aT_mc == pytest.approx(aT[0], rel=0.015)
    assert aR_mc == pytest.approx(aR[0], rel=0.025)


def test_history_and_cooling_agree() -> None:
    g = rs.gas(0.7, 0.5)
    t = np.linspace(0.0, 3.0, 7)
    T, Tr = g.history(1.0, t, s_gd=1.0)
    assert T[0] == 1.0 and Tr[0] == 1.0 and np.all(np.diff(T) < 0)
    u = T ** -0.5
    slope, r0, r1 = g.cooling(1.0, (u[2], u[5]))
    # the least-squares slope lies between the smallest and largest local rates a_T(ρ)
    aT, _ = g.factors(Tr[2:6] / T[2:6])
    assert aT.min() - 1e-9 <= slope <= aT.max() + 1e-9
    assert r0 == pytest.approx(Tr[2] / T[2], rel=1e-6)


@pytest.mark.parametrize("call,word", [
    (lambda: rs.beta_contact([0.1], 1.2, 0.5), "e = 1.2"),
    (lambda: rs.beta_contact([0.1], 0.9, -0.1), "mu = -0.1"),
    (lambda: rs.beta_contact([-1.0], 0.9, 0.1), "psi"),
    (lambda: rs.FrictionalGas.constant_beta(0.9, 1.5), "beta = 1.5"),
    (lambda: rs.gas(0.9, 0.5).factors([-0.2]), "rho"),
    (lambda: rs.gas(0.9, 0.5).cooling(1.0, (0.5, 2.0)), "growth"),
    (lambda: rs.gas(0.9, 0.5).history(-1.0, [1.0]), "rho0"),
])
def test_bad_input_is_refused_by_name(call, word: str) -> None:
    with pytest.raises(ValueError, match=word.replace("(", r"\(")):
        call()
