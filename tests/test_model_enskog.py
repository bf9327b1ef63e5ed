"""The reference at finite density: at e = 1 Garzó–Dufty is Enskog's dense hard-sphere gas.

For elastic spheres the Garzó–Dufty transport coefficients (mkt.model: J (η), kappa,
lambda_bulk, Eqs. 5, 7–10 and the conductivity/bulk viscosity of docs/model.md)
must be the Enskog values at every volume fraction, for any contact value χ = g0.
The Enskog values are written here independently, in the variables of the
literature (number density n, particle mass m, hard-sphere diameter σ), not the
model's:

- shear viscosity and thermal conductivity, Chapman & Cowling, *The Mathematical
  Theory of Non-uniform Gases*, 3rd ed. (1970), §16.41–16.42, in the first Sonine
  approximation:

      η = η0 bρ [1/(bρχ) + 4/5 + (4/25)(1 + 12/π) bρχ],
      λ = λ0 bρ [1/(bρχ) + 6/5 + (9/25 + 32/(25π)) bρχ],

  bρ = (2π/3) n σ³, η0 = (5/(16σ²)) √(m k T/π), λ0 = (15/4)(k/m) η0 (Eucken). Chapman
  & Cowling print 0.7614 and 0.7574 for the last constants because they factor out
  their higher-approximation corrections 1.016 (η) and 1.025 (λ) from the whole
  bracket although those correct only the kinetic parts: 4/25 + (48/(25π))/1.016 =
  0.7616 and 9/25 + (32/(25π))/1.025 = 0.7575 (checked below);
- bulk viscosity, Lun, Savage, Jeffrey & Chepurniy, J. Fluid Mech. 140, 223 (1984):
  ξ = (8/3) η_L ρs φ² σ g0 √(T/π) with η_L = (1 + e)/2, here at e = 1.

Temperatures: kT/m = T (the model's T per unit mass, m²/s²); the conductivity for the
heat flux q = −κ∇T (T per unit mass) is κ = λ m/k.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from mkt import model

RHO_S, D, T = 2500.0, 1.3e-3, 0.37           # kg/m³, m, m²/s²
PHI = np.concatenate([[1e-6, 1e-3], np.linspace(0.01, 0.6, 60)])


def _chi_carnahan_starling(phi):
    """Contact value of the Carnahan–Starling equation of state (independent of mkt)."""
    return (1.0 - phi / 2.0) / (1.0 - phi) ** 3


def enskog(phi, chi, rho_s=RHO_S, sigma=D, T=T):
    """Enskog shear viscosity (Pa s), conductivity for ∇T (kg/(m s)) and bulk
    viscosity (Pa s) from the literature forms of the module docstring."""
    m = rho_s * math.pi * sigma ** 3 / 6.0
    n = phi / (math.pi * sigma ** 3 / 6.0)
    b_rho = 2.0 * math.pi / 3.0 * n * sigma ** 3
    eta0 = 5.0 / (16.0 * sigma ** 2) * math.sqrt(m * m * T / math.pi)   # √(m kT/π), kT = mT
    lam0_over_k_per_m = 15.0 / 4.0 * eta0                               # λ0 m/k
    y = b_rho * chi
    eta = eta0 * b_rho * (1.0 / y + 4.0 / 5.0 + 4.0 / 25.0 * (1.0 + 12.0 / math.pi) * y)
    kappa = lam0_over_k_per_m * b_rho * (1.0 / y + 6.0 / 5.0
                                         + (9.0 / 25.0 + 32.0 / (25.0 * math.pi)) * y)
    eta_L = 1.0  # (1 + e)/2 at e = 1
    xi = 8.0 / 3.0 * eta_L * rho_s * phi ** 2 * sigma * chi * math.sqrt(T / math.pi)
    return eta, kappa, xi


def gd(phi, e, chi):
    """The model's GD shear viscosity, conductivity and bulk viscosity (same units)."""
    eta = RHO_S * D * math.sqrt(T) * model.J(phi, e, chi)       # τ = ρs d γ̇ J √T, Eq. (2)
    kappa = model.kappa(phi, e, chi, T, D, RHO_S)
    xi = RHO_S * model.lambda_bulk(phi, e, chi, T, D)          # lambda_bulk is per ρs
    return eta, kappa, xi


def test_printed_chapman_cowling_constants():
    """The first-approximation constants used above give Chapman & Cowling's printed
    0.7614 and 0.7574 once their 1.016/1.025 factors are taken out of the collisional
    transfer parts (the tie of the formulas above to the book)."""
    assert 4 / 25 + 48 / (25 * math.pi) / 1.016 == pytest.approx(0.7614, abs=3e-4)
    assert 9 / 25 + 32 / (25 * math.pi) / 1.025 == pytest.approx(0.7574, abs=3e-4)


@pytest.mark.parametrize("radial", ["CarnahanStarling", "ChialvoSundaresan", "constant"])
def test_garzo_dufty_at_e_1_is_enskog_at_every_phi(radial):
    """η, κ and λ of the model at e = 1 equal Enskog's to round-off over φ ∈ (0, 0.6],
    with the Carnahan–Starling χ, the paper's g0 of Eq. (31) (μ = 0) and an arbitrary
    χ = 2.5 (the identity holds for any contact value)."""
    if radial == "CarnahanStarling":
        chi = _chi_carnahan_starling(PHI)
    elif radial == "ChialvoSundaresan":
        chi = model.g0(np.minimum(PHI, 0.6), 0.0)
    else:
        chi = np.full_like(PHI, 2.5)
    for name, a, b in zip(("eta", "kappa", "lambda"), gd(PHI, 1.0, chi), enskog(PHI, chi)):
        np.testing.assert_allclose(a, b, rtol=1e-13, atol=0, err_msg=name)
    # the dense values are far from the dilute ones: this is a finite-density check
    eta, kappa, _ = enskog(PHI, chi)
    eta0 = 5.0 / 96.0 * RHO_S * D * math.sqrt(math.pi * T)
    assert eta[-1] / eta0 > 10.0 and kappa[-1] / (15 / 4 * eta0) > 10.0


def test_negative_controls_inelastic_and_a_wrong_constant():
    """The comparison can fail: at e = 0.9 GD is not Enskog (its kinetic parts depend
    on e through the cooling rate), and an Enskog viscosity with the printed 0.7614
    instead of the first-approximation constant differs by far more than round-off."""
    chi = _chi_carnahan_starling(PHI)
    eta_gd, kappa_gd, xi_gd = gd(PHI, 0.9, chi)
    eta_e, kappa_e, xi_e = enskog(PHI, chi)
    for a, b in ((eta_gd, eta_e), (kappa_gd, kappa_e), (xi_gd, xi_e)):
        assert np.max(np.abs(a / b - 1.0)) > 1e-2
    # wrong constant: 0.7614 (Chapman & Cowling's, with the 1.016 factored out)
    m = RHO_S * math.pi * D ** 3 / 6.0
    b_rho = 4.0 * PHI
    eta0 = 5.0 / (16.0 * D ** 2) * math.sqrt(m * m * T / math.pi)
    wrong = eta0 * b_rho * (1.0 / (b_rho * chi) + 0.8 + 0.7614 * b_rho * chi)
    eta_gd1 = gd(PHI, 1.0, chi)[0]
    assert np.max(np.abs(wrong / eta_gd1 - 1.0)) > 1e-3
    with pytest.raises(AssertionError):
        np.testing.assert_allclose(eta_gd1, wrong, rtol=1e-13)
