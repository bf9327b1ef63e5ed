"""Reference values (NumPy) for every column the C++ application writes, with the
scale each error is measured against and the tolerance, each with its reason.

Error of a point: |C++ − reference| / scale. The scale is |reference| except where a
quantity is computed by a cancelling sum, where it is the size of the terms (a
round-off of one ulp in a term is then not mistaken for a wrong formula):

* B = α + (β − α)χ and everything proportional to it: scale (α + β)/B × |value|;
* δτ = α/β + (1 − α/β)χ: scale (α/β + |1 − α/β| χ)/δτ × |value|;
* τs = ηs(1 − χ)p and νyield: scale ηs p (resp. ηs H T/max(γ̇, γ̇min)), i.e. the
  factor 1/(1 − χ) of the subtraction 1 − χ as χ → 1.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import model, stock
from ..params import Parameters
from .points import PointSet

__all__ = ["Reference", "TOL_CLOSED_FORM", "TOL_EXACT", "mkt_references", "stock_references",
           "ras_references", "shear_weight"]

TOL_EXACT = 0.0
TOL_CLOSED_FORM = 1e-12
"""Closed-form quantities: the same formulas evaluated in C++ and NumPy with
algebraically equal but differently ordered operations (e.g. (1 − e)(1 + e) against
1 − e², √(K/(K′H)) against √(K/K′ · φ/(1 + 2(1+e)φg0))) differ by a few ulp
(~1e-16); cancellation amplifies this by at most 1/(1 − e²) ≈ 50 (e = 0.99) and the
steep g0 near φc by at most φ/deltaPhiReg ≈ 640 in the exact branch — still below
1e-13. 1e-12 leaves a margin of ten and is ~10⁹ times smaller than any modelling
difference the check is meant to find (a wrong constant changes values by ≥ 1e-4)."""

REASON_EXACT_TABLE = ("Table II interpolation: docs/model.md requires the same order of "
                      "operations, so the C++ and NumPy phic/etas agree to the last bit")
REASON_EXACT_INPUT = "echo of the input: the state table must reach the C++ code unchanged"
REASON_CLOSED = "closed form; round-off with cancellation margins (see TOL_CLOSED_FORM)"


@dataclass
class Reference:
    value: np.ndarray
    scale: np.ndarray
    tol: float
    reason: str
    source: str = ""
    alt: "Reference | None" = None
    """An alternative reference (a documented departure of OpenFOAM, mkt.stock._v1912)
    that the C++ value must match when it does not match the published formula."""
    alt_note: str = ""


def _ref(value, scale=None, tol=TOL_CLOSED_FORM, reason=REASON_CLOSED, source="") -> Reference:
    v = np.asarray(value, dtype=np.float64)
    s = np.abs(v) if scale is None else np.abs(np.asarray(scale, dtype=np.float64))
    return Reference(v, np.broadcast_to(s, v.shape).copy(), tol, reason, source)


def _inputs(pts: PointSet) -> dict[str, Reference]:
    return {f"in.{k}": _ref(v, tol=TOL_EXACT, reason=REASON_EXACT_INPUT)
            for k, v in pts.states().items()}


def shear_weight(pts: PointSet, params: Parameters, shearCorrection: str) -> np.ndarray:
    """The weight w(r) that model.source_terms applies (1 for ``none``)."""
    if shearCorrection == "none":
        return np.ones_like(pts.phi)
    pe = np.maximum(pts.phi, params.phiMin)
    phic = params.interpolate(params.phicTable, pts.mu)
    g = model._g0_CS2013(pe, phic, params.alpha2, params.deltaPhiReg, True)[0]
    ef = pts.e - model._f(pts.mu, params)
    return model._shear_ratio_weight(pe, pts.T, pts.gamma_dot * pts.d, pts.e, ef, g, phic,
                                     params)[0]


def _coefficient_condition(pts: PointSet, rotation) -> np.ndarray:
    """How much Gamma_rCoeff amplifies a round-off difference between two tables of the
    same pair (the library's own against NumPy's), per state: its segment slope by
    (|a_R,j| + |a_R,j+1|)/|a_R,j+1 − a_R,j| (adjacent nodes 6e-3 apart in ln ρ), its
    secant to the balance by ρ0/|ρ − ρ0|; at least 1."""
    from ..rough_spheres import rotation_table
    rho = np.asarray(pts.Theta_r, dtype=float) / np.maximum(pts.T, model.VSMALL)
    out = np.ones_like(rho)
    for e, mu in {(float(a), float(b)) for a, b in zip(pts.e, pts.mu)}:
        if mu == 0.0:
            continue
        tab = rotation if rotation is not None else rotation_table(e, mu)
        sel = (pts.e == e) & (pts.mu == mu)
        r = rho[sel]
        j = tab.segment(r)
        a0, a1 = tab.a_R[j], tab.a_R[j + 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            c = np.maximum(1.0, (np.abs(a0) + np.abs(a1)) / np.abs(a1 - a0))
            if tab.root_R is not None:
                c = np.maximum(c, tab.root_R / np.abs(r - tab.root_R))
        out[sel] = np.nan_to_num(c, nan=1e200, posinf=1e200)   # ρ = ρ0 exactly: no bound
    return out


def mkt_references(pts: PointSet, params: Parameters, prefix: str = "mkt",
                   conductivityCorrection: str = "none", submodels: bool = True,
                   torquato=(0.636, 0.49, 1e-3, 1e-6),
                   shearCorrection: str = model.SHEAR_CORRECTION_DEFAULT,
                   rotation=None) -> dict[str, Reference]:
    """References of the plug-in's sub-models and of the RAS model's closures
    (shearCorrection shearRatioRoughSpheres: at the states' Theta_r, with ``rotation``
    or, None, the table of each state's (e, mu))."""
    out = _inputs(pts)
    p0, T, gd, e, mu, d, rho = pts.phi, pts.T, pts.gamma_dot, pts.e, pts.mu, pts.d, pts.rho_s
    spin_on = shearCorrection == model.SHEAR_CORRECTION_SPIN
    spin = {"Theta_r": pts.Theta_r, "rotation": rotation} if spin_on else {}
    st = model.source_terms(p0, T, gd, e, mu, d, rho, params,
                            conductivityCorrection=conductivityCorrection,
                            shearCorrection=shearCorrection, **spin)
    pe = st.phi_e
    a = params.alpha
    with np.errstate(divide="ignore", invalid="ignore"):
        cB = (a + st.beta) / st.B
        r = a / st.beta
        cdt = (r + np.abs(1.0 - r) * st.chi) / st.delta_tau
    cB = np.where(np.isfinite(cB), np.maximum(cB, 1.0), 1.0)
    cdt = np.where(np.isfinite(cdt), np.maximum(cdt, 1.0), 1.0)
    etas_p = st.etas * st.p
    nuy_scale = st.etas * st.H * T / np.maximum(gd, params.gammaDotMin)
    dHdphi = model.H_prime(pe, e, st.g0, st.g0prime)
    c = f"{prefix}.closures."
    q: dict[str, Reference] = {
        "phiE": _ref(pe), "g0": _ref(st.g0), "g0prime": _ref(st.g0prime), "H": _ref(st.H),
        "dHdphi": _ref(dHdphi), "J": _ref(st.J), "Kprime": _ref(st.Kprime),
        "KprimeM": _ref(st.KprimeM), "beta": _ref(st.beta), "M": _ref(st.M),
        "chi": _ref(st.chi), "Iprime": _ref(st.Iprime),
        "B": _ref(st.B, cB * np.abs(st.B)),
        "deltaTau": _ref(st.delta_tau, cdt * np.abs(st.delta_tau)),
        "p": _ref(st.p), "pPrime": _ref(st.pPrime),
        "tau_s": _ref(st.tau_s, etas_p),
        "tau_inertial": _ref(st.tau_inertial, cB * st.tau_inertial),
        "tau": _ref(st.tau, etas_p + cB * st.tau_inertial),
        "nuInertial": _ref(st.nuInertial, cB * st.nuInertial),
        "nuYield": _ref(st.nuYield, nuy_scale),
        "lambda": _ref(st.lambda_),
        "kappa": _ref(st.kappa, st.kappa * (cdt if conductivityCorrection == "deltaTau" else 1.0)),
        "deltaGamma": _ref(st.delta_Gamma, cB * st.delta_Gamma),
        "gammaCoeff": _ref(st.gammaCoeff, cB * st.gammaCoeff),
        "Gamma": _ref(st.Gamma, cB * st.Gamma),
        "Jvis": _ref(st.Jvis, cB * st.Jvis),
        "eeff": _ref(st.eeff), "psi": _ref(st.psi),
        "phic": _ref(st.phic, tol=TOL_EXACT, reason=REASON_EXACT_TABLE),
        "etas": _ref(st.etas, tol=TOL_EXACT, reason=REASON_EXACT_TABLE),
        "shearWeight": (_ref(shear_weight(pts, params, shearCorrection),
                             source="w(r) of shearCorrection shearRatio")
                        if shearCorrection != "none" else
                        _ref(np.ones_like(p0), tol=TOL_EXACT,
                             reason="shearCorrection none: w = 1 exactly (Table I)")),
        # the rotational loss: on the scale of the dissipation (it changes sign)
        "Gamma_r": (_ref(st.Gamma_r, cB * np.abs(st.Gamma) + np.abs(st.Gamma_r),
                         source="shearRatioRoughSpheres, docs/model.md")
                    if spin_on else
                    _ref(np.zeros_like(p0), tol=TOL_EXACT,
                         reason="no rotational temperature: Gamma_r = 0 exactly")),
        # the Theta_r equation's implicit coefficient: on the scale of Gamma/Theta, times
        # the amplification of a table's round-off by its slope or secant
        "Gamma_rCoeff": (_ref(st.Gamma_rCoeff,
                              cB * np.abs(st.gammaCoeff)
                              + np.abs(st.Gamma_rCoeff) * _coefficient_condition(pts, rotation),
                              source="Theta_r equation's coefficient, shearRatioRoughSpheres")
                          if spin_on else
                          _ref(np.zeros_like(p0), tol=TOL_EXACT,
                               reason="no rotational temperature: 0 exactly")),
    }
    out.update({c + k: v for k, v in q.items()})
    if submodels:
        phic = params.interpolate(params.phicTable, mu)
        g, gp = model._g0_CS2013(pe, phic, params.alpha2, params.deltaPhiReg, True)
        tpc, tpf, tdl, tmin = torquato
        pt = np.maximum(p0, tmin)
        gt, gtp = model._g0_torquato(pt, np.full_like(pt, tpc), tpf, tdl, True)
        g0in, g0pin = pts.g0, pts.g0prime
        s = f"{prefix}."
        out.update({
            s + "radial.ChialvoSundaresan.g0": _ref(g, source="Eq. (31), regularised"),
            s + "radial.ChialvoSundaresan.g0prime": _ref(gp, source="Eq. (31), regularised"),
            s + "radial.Torquato.g0": _ref(gt, source="Eq. (12), regularised"),
            s + "radial.Torquato.g0prime": _ref(gtp, source="Eq. (12), regularised"),
            s + "pressure.GarzoDufty.coeff": _ref(rho * model.H(pe, e, g0in), source="Eqs. (1), (4)"),
            s + "pressure.GarzoDufty.coeffPrime": _ref(rho * model.H_prime(pe, e, g0in, g0pin),
                                                      source="d/dphi of Eq. (4)"),
            s + "viscosity.GarzoDufty.nu": _ref(d * np.sqrt(T) * model.J(pe, e, g0in),
                                                source="Eqs. (2), (5)-(10)"),
            s + "conductivity.GarzoDufty.kappa": _ref(model.kappa(pe, e, g0in, T, d, rho),
                                                      source="GD, c* = 0"),
        })
    return out


def stock_references(pts: PointSet, alpha_max: float, L: float, alpha_min_friction: float,
                     prefix: str = "stock") -> dict[str, Reference]:
    """References of OpenFOAM's stock sub-models: the published formulas (mkt.stock),
    with OpenFOAM v1912's documented departures as alternatives."""
    out = _inputs(pts)
    phi, T, e, d, rho, g0, g0p = pts.phi, pts.T, pts.e, pts.d, pts.rho_s, pts.g0, pts.g0prime
    for name, (f, fp, src) in stock.RADIAL.items():
        out[f"{prefix}.radial.{name}.g0"] = _ref(f(phi, alpha_max), source=src)
        out[f"{prefix}.radial.{name}.g0prime"] = _ref(fp(phi, alpha_max), source=src)
    for name, (f, fp, src) in stock.PRESSURE.items():
        out[f"{prefix}.pressure.{name}.coeff"] = _ref(f(phi, g0, rho, e), source=src)
        out[f"{prefix}.pressure.{name}.coeffPrime"] = _ref(fp(phi, g0, g0p, rho, e), source=src)
    for name, (f, src) in stock.VISCOSITY.items():
        extra = (L,) if name == "HrenyaSinclair" else ()
        out[f"{prefix}.viscosity.{name}.nu"] = _ref(f(phi, T, g0, rho, d, e, *extra), source=src)
    for name, (f, src) in stock.CONDUCTIVITY.items():
        extra = (L,) if name == "HrenyaSinclair" else ()
        out[f"{prefix}.conductivity.{name}.kappa"] = _ref(f(phi, T, g0, rho, d, e, *extra),
                                                          source=src)
    for name, (f, note) in stock.DEPARTURES_V1912.items():
        r = out[f"{prefix}.{name}"]
        r.alt = _ref(f(phi, T, g0, g0p, rho, d, e, alpha_max, alpha_min_friction, L),
                     source="OpenFOAM v1912 as implemented")
        r.alt_note = note
    return out


def ras_references(phi, T, gamma_dot, e, mu, d, rho, params: Parameters,
                   conductivityCorrection: str = "none",
                   shearCorrection: str = model.SHEAR_CORRECTION_DEFAULT,
                   Theta_r=None) -> dict[str, np.ndarray]:
    """Per-cell fields of the RAS model at a given state (model.source_terms; ``Theta_r``
    of shearCorrection shearRatioRoughSpheres, None: the spin balance)."""
    st = model.source_terms(phi, T, gamma_dot, e, mu, d, rho, params,
                            conductivityCorrection=conductivityCorrection,
                            shearCorrection=shearCorrection, Theta_r=Theta_r)
    return {"nut": st.nuInertial + st.nuYield, "nuYield": st.nuYield, "kappa": st.kappa,
            "Gamma_r": st.Gamma_r,
            "lambda": st.lambda_, "pPrime": st.pPrime, "ps": st.p, "chi": st.chi,
            "Gamma": st.Gamma, "Jvis": st.Jvis, "gs0": st.g0, "gammaDot": np.asarray(gamma_dot)}
