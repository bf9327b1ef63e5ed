/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
-------------------------------------------------------------------------------
License
    This file is part of mkt.

    mkt is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    mkt is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with mkt.  If not, see <http://www.gnu.org/licenses/>.

Namespace
    Foam::ChialvoSundaresanClosures

Description
    Every per-cell formula of the modified kinetic theory, as pure scalar inline
    functions of double (no OpenFOAM type is used, so the header also serves
    stand-alone verification programs). The sub-models (radial, viscosity,
    conductivity, granular pressure) and the RAS model ChialvoSundaresan all
    evaluate their closures here, so that one implementation exists and its
    numbers are those of the NumPy reference python/mkt/model.py. The
    specification is docs/model.md (same names, same regularisation).

    Reference:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013).
        A modified kinetic theory for frictional granular flows in dense and
        dilute regimes.
        Physics of Fluids, 25, 070603.
    \endverbatim

    The arithmetic (operation order, -expm1 in psi, the table interpolation)
    follows python/mkt/model.py, so both give the same doubles up to a few
    units in the last place; integer and half-integer powers are products and
    square roots (not pow, which costs ~10 times more) - the only difference
    from NumPy's x**a, one or two units in the last place.

    Equation numbers below are the paper's:
      - Garzo-Dufty base functions H, eta*_k, eta*_c, eta*_b, J, K:
        Eqs. (4)-(10); Carnahan-Starling g0: Eq. (11); Torquato g0: Eq. (12);
      - f(mu), e_eff, K': Eqs. (22)-(26); M: Eq. (30); g0: Eq. (31);
        psi: Eq. (32); I': Eq. (35); beta: Eq. (38); B: Eq. (40);
        chi: Eq. (41); eta_s chi_s: Eq. (43);
      - dynamic model (Table I): Eqs. (44)-(51), with Eq. (51) corrected by the
        factor 1/phi (docs/model.md explains and tests/test_model_dynamic.py
        checks why): deltaGamma = B sqrt(H)/(phi K' M).

    Regularisation (docs/model.md, "Behaviour outside the model's range"):
      - every closure is evaluated at phiE = max(min(phi, 1), phiMin);
      - above phiR = phic - deltaPhiReg the singular functions of (phic - phi)
        (g0 of Eq. 31 and of Eq. 12, and the dense branch of M) are replaced by
        their tangents at phiR;
      - chi = (gd)^n/max((I0 phi sqrt(H T))^n + (gd)^n, VSMALL), gd = gammaDot d;
      - I' = gd/max(phi sqrt(H T), VSMALL);
      - nuYield divides by max(gammaDot, gammaDotMin);
      - K'M is evaluated as max(J, K' Mdense), so that e = 1, mu = 0 gives
        K' = 0, Gamma = 0 and finite deltaGamma;
      - psi(mu = 0) = 1 and K/K'(f = 0) = 1 exactly.

    Beyond the paper: shearCorrection shearRatio (docs/model.md, "Unsheared
    states: shearCorrection shearRatio (beyond the paper)"). Table I was
    calibrated in steady simple shear only; with this option the
    shear-induced parts of Table I are weighted by the shear ratio
    r = gammaDot d/sqrt(T/M) (M of Eq. 30 with the g0 of Eq. 31), with
    w = 1 - (1 - min(r, 1)^2)^2:
      - g0 = gT + w (g0_Eq31 - gT), g0' likewise (w held fixed), gT Torquato's
        g0 of Eq. (12) with phif = 0.49 and phic(mu); H, dH/dphi, J, K', K'M,
        beta, M recomputed with this g0;
      - chi of Eq. (41) with gammaDot d -> max(gammaDot d, sqrt(T/M));
      - deltaGamma = 1 + w (deltaGamma_Eq51 - 1).
    Exactly Table I wherever r >= 1 (w = 1; steady simple shear has r = 1).
    Every caller evaluates a cell state through evaluateCell (or its static
    half evaluateCellStatic), which applies the option of the Constants.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef ChialvoSundaresanClosures_H
#define ChialvoSundaresanClosures_H

#include <cmath>
#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ChialvoSundaresanClosures
{

//- OpenFOAM's VSMALL for double precision
static const double vSmall = 1.0e-300;

static const double pi = 3.14159265358979323846;
static const double sqrtPi = std::sqrt(pi);


// * * * * * * * * * * * * * * Shear correction  * * * * * * * * * * * * * //

//- The values of the keyword shearCorrection (beyond the paper,
//  docs/model.md "Unsheared states: shearCorrection shearRatio (beyond the
//  paper)"): Table I as printed, or its shear-induced parts weighted by the
//  shear ratio
enum class ShearCorrection
{
    none,           //!< Table I as printed
    shearRatio,     //!< weighted by w(r), r = gammaDot d/sqrt(T/M)

    //- shearRatio whose unsheared part of the dissipation is the
    //  two-temperature theory of rough spheres, with the rotational
    //  temperature Theta_r transported (docs/model.md, "Unsheared states with
    //  spin"; python/mkt/model.py source_terms)
    shearRatioRoughSpheres
};

//- The default of shearCorrection: the ONE place where it is defined (the
//  Constants below and the keyword reader of ChialvoSundaresanCoeffs use it).
//  shearRatioRoughSpheres: identical to Table I in steady simple shear (the
//  calibration), within 1e-4 of shearRatio in the measured wall-bounded
//  flows, and the one the homogeneous-cooling validation supports (within
//  15 % of DEM at all 36 points; docs/validation.md; README).
//  SHEAR_CORRECTION_DEFAULT of python/mkt/model.py is the same word.
constexpr ShearCorrection shearCorrectionDefault =
    ShearCorrection::shearRatioRoughSpheres;

//- phif of Torquato's g0, Eq. (12): the unsheared limit of g0 under
//  shearCorrection shearRatio (PHIF_TORQUATO of python/mkt/model.py)
constexpr double phifTorquato = 0.49;


// * * * * * * * * * * * * * * * Constants  * * * * * * * * * * * * * * * * //

//- The model constants with mu resolved (Table II interpolated at mu)
struct Constants
{
    //- Normal restitution coefficient
    double e = 0.9;

    //- Interparticle friction coefficient
    double mu = 0;

    //- Critical volume fraction phic(mu) (Table II, linear in mu)
    double phic = 0.636;

    //- Yield stress ratio etas(mu) (Table II, linear in mu)
    double etas = 0.105;

    double I0 = 0.2;
    double alpha = 0.36;
    double alpha1 = 0.06;
    double alpha2 = 0.58;
    double fA = 1.5;
    double fB = 3;
    double psiA = 0.3;
    double psiB = 2.0/3.0;
    double psiC = 8;
    double chiExponent = 1.5;
    double deltaPhiReg = 1e-3;
    double phiMin = 1e-6;

    //- Floor of the shear rate in the yield viscosity [1/s]
    double gammaDotMin = 1e-6;

    //- Conductivity correction deltaLambda = deltaTau (else 1)
    bool deltaLambdaTau = false;

    //- The shear correction (beyond the paper; docs/model.md)
    ShearCorrection shearCorrection = shearCorrectionDefault;

    //- shearRatioRoughSpheres: a_T and a_R of the two-temperature theory on
    //  the nodes rho = Theta_r/Theta (strictly increasing; keyword
    //  rotationTable, from `mkt tables --rotation`); empty otherwise
    std::vector<double> rotationRho;
    std::vector<double> rotationAT;
    std::vector<double> rotationAR;

    //- The spin balance rho0 of the table, a_R(rho0) = 0 (balanceRho); -1
    //  where it has none (no friction, or a_R of one sign)
    double rotationRho0 = -1;

    // Derived by derive()

        //- f(mu), Eq. (23)
        double f = 0;

        //- e_eff = e - f(mu), Eq. (22)
        double eeff = 0.9;

        //- K/K' = (1 - e^2)/(1 - eeff^2), exactly 1 for f = 0
        double KoverKp = 1;

        //- psi(e, mu), Eq. (32), exactly 1 for mu = 0
        double psi = 1;
};


// * * * * * * * * * * * * * * Rotation table * * * * * * * * * * * * * * * //

//- a_T and a_R of the two-temperature theory at one rho = Theta_r/Theta,
//  and the slope d a_R/d rho of the segment rho[j] <= rho < rho[j + 1]
//  (the end segment's outside the table, where a_R itself is the end
//  value): a part of the coefficient the Theta_r equation is linearised
//  with (Local::GammaRCoeffByRho)
struct RotationFactors
{
    double aT;
    double aR;
    double dAR;
};

//- The slope of a table's segment j (python/mkt/rough_spheres.py
//  RotationTable.slope_R, same operation order)
inline double segmentSlope
(
    const std::vector<double>& x,
    const std::vector<double>& y,
    std::size_t j
)
{
    return (y[j + 1] - y[j])/(x[j + 1] - x[j]);
}

//- Linear interpolation of a table in rho, the end node's value outside it:
//  numpy.interp, in its operation order (python/mkt/rough_spheres.py
//  RotationTable.factors)
inline double interpTable
(
    const std::vector<double>& x,
    const std::vector<double>& y,
    double v,
    std::size_t j
)
{
    const double slope = (y[j + 1] - y[j])/(x[j + 1] - x[j]);
    return slope*(v - x[j]) + y[j];
}

//- rho0 with a_R(rho0) = 0 on the table's interpolation: the first segment
//  with a_R[j] <= 0 < a_R[j + 1], its linear root; -1 where there is none
//  (python/mkt/rough_spheres.py RotationTable.root_R, same operation
//  order)
inline double balanceRho
(
    const std::vector<double>& rho,
    const std::vector<double>& aR
)
{
    for (std::size_t j = 0; j + 1 < rho.size(); ++j)
    {
        if (aR[j] <= 0 && aR[j + 1] > 0)
        {
            return rho[j] - aR[j]*(rho[j + 1] - rho[j])/(aR[j + 1] - aR[j]);
        }
    }
    return -1;
}

inline RotationFactors rotationFactors
(
    const std::vector<double>& rho,
    const std::vector<double>& aT,
    const std::vector<double>& aR,
    double v
)
{
    const std::size_t n = rho.size();
    if (!(v > rho[0]))
    {
        return {aT[0], aR[0], segmentSlope(rho, aR, 0)};
    }
    if (!(v < rho[n - 1]))
    {
        return {aT[n - 1], aR[n - 1], segmentSlope(rho, aR, n - 2)};
    }
    // the node j with rho[j] <= v < rho[j + 1]
    const std::size_t j =
        std::size_t(std::upper_bound(rho.begin(), rho.end(), v) - rho.begin())
      - 1;
    const double dAR = segmentSlope(rho, aR, j);
    if (v == rho[j])
    {
        return {aT[j], aR[j], dAR};
    }
    return {interpTable(rho, aT, v, j), interpTable(rho, aR, v, j), dAR};
}


// * * * * * * * * * * * * * * Modifications  * * * * * * * * * * * * * * * //

//- f(mu) = fA mu exp(-fB mu), Eq. (23)
inline double f(double mu, double fA, double fB)
{
    return fA*mu*std::exp(-fB*mu);
}

//- psi = 1 + psiA (1 - e^2)^(-psiB) [1 - exp(-psiC mu)], Eq. (32);
//  exactly 1 at mu = 0 (no 0*inf at e = 1). Infinite for e = 1, mu > 0
//  (refused when the coefficients are read).
inline double psi
(
    double e,
    double mu,
    double psiA,
    double psiB,
    double psiC
)
{
    if (mu == 0)
    {
        return 1.0;
    }
    const double sat = -std::expm1(-psiC*mu);
    return 1.0 + psiA*sat/std::pow((1.0 - e)*(1.0 + e), psiB);
}

//- Fill the derived members of c
inline void derive(Constants& c)
{
    c.f = f(c.mu, c.fA, c.fB);
    c.eeff = c.e - c.f;
    // K'/K = (1 - eeff^2)/(1 - e^2), Eq. (26); exactly 1 where f = 0
    c.KoverKp =
        (c.f == 0)
      ? 1.0
      : 1.0
       /(
            (1.0 - c.eeff)*(1.0 + c.eeff)
           /((1.0 - c.e)*(1.0 + c.e))
        );
    c.psi = psi(c.e, c.mu, c.psiA, c.psiB, c.psiC);
}


// * * * * * * * * * * * * Radial distribution functions  * * * * * * * * * //

//- A radial distribution function and its derivative
struct Radial
{
    double g0;
    double g0prime;
};

//- The volume fraction used inside the closures: clamp to [0, 1], floor phiMin
inline double phiEff(double phi, double phiMin)
{
    return std::max(std::min(phi, 1.0), phiMin);
}

//- The regularisation of docs/model.md: above phiR (= phic - deltaPhiReg)
//  the radial function is replaced by its tangent at phiR (finite,
//  increasing, C1); exact(phi) is the unregularised function
template<class Exact>
inline Radial tangentAbove(double phi, double phiR, const Exact& exact)
{
    if (phi > phiR)
    {
        Radial r = exact(phiR);
        r.g0 += r.g0prime*(phi - phiR);
        return r;
    }
    return exact(phi);
}

//- Carnahan-Starling, Eq. (11): (1 - phi/2)/(1 - phi)^3
inline double gCS(double phi)
{
    const double s = 1.0 - phi;
    return (1.0 - 0.5*phi)/(s*s*s);
}

//- d gCS/d phi = (5/2 - phi)/(1 - phi)^4
inline double gCSprime(double phi)
{
    const double s = 1.0 - phi;
    const double s2 = s*s;
    return (2.5 - phi)/(s2*s2);
}

//- Eq. (31) without regularisation: gCS + alpha2 phi^2/(phic - phi)^(3/2)
inline Radial g0ChialvoSundaresanExact(double phi, double phic, double alpha2)
{
    const double s = phic - phi;
    const double s15 = s*std::sqrt(s);
    return
    {
        gCS(phi) + alpha2*phi*phi/s15,
        gCSprime(phi) + alpha2*(2.0*phi/s15 + 1.5*phi*phi/(s15*s))
    };
}

//- Eq. (31), regularised: tangent at phiR = phic - deltaPhiReg above phiR
inline Radial g0ChialvoSundaresan
(
    double phi,
    double phic,
    double alpha2,
    double deltaPhiReg
)
{
    return tangentAbove
    (
        phi,
        phic - deltaPhiReg,
        [=](double p) { return g0ChialvoSundaresanExact(p, phic, alpha2); }
    );
}

//- Eq. (12) without regularisation (Torquato 1995): gCS below phif,
//  gCS(phif)(phic - phif)/(phic - phi) above
inline Radial g0TorquatoExact(double phi, double phic, double phif)
{
    if (phi <= phif)
    {
        return {gCS(phi), gCSprime(phi)};
    }
    const double gf = gCS(phif)*(phic - phif);
    const double s = phic - phi;
    return {gf/s, gf/(s*s)};
}

//- Eq. (12), regularised: tangent at phiR = phic - deltaPhiReg above phiR
inline Radial g0Torquato
(
    double phi,
    double phic,
    double phif,
    double deltaPhiReg
)
{
    return tangentAbove
    (
        phi,
        phic - deltaPhiReg,
        [=](double p) { return g0TorquatoExact(p, phic, phif); }
    );
}


// * * * * * * * * * * * * * * Garzo-Dufty functions * * * * * * * * * * * * //

//- H = phi [1 + 2(1 + e) phi g0], Eq. (4); p = rho_s H T, Eq. (1)
inline double H(double phi, double e, double g0)
{
    return phi*(1.0 + 2.0*(1.0 + e)*phi*g0);
}

//- dH/dphi = 1 + 4(1 + e) phi g0 + 2(1 + e) phi^2 g0'
inline double dHdphi(double phi, double e, double g0, double g0prime)
{
    return 1.0 + (1.0 + e)*phi*(4.0*g0 + 2.0*phi*g0prime);
}

//- eta*_k, Eq. (8)
inline double etaStarK(double phi, double e, double g0)
{
    return
        (1.0 - 0.4*(1.0 + e)*(1.0 - 3.0*e)*phi*g0)
       /((1.0 - 0.25*(1.0 - e)*(1.0 - e) - (5.0/24.0)*(1.0 - e*e))*g0);
}

//- J = (5 sqrt(pi)/96)(eta*_k + eta*_c + eta*_b), Eqs. (5), (7)-(10)
inline double J(double phi, double e, double g0)
{
    // eta* = eta*_k (1 + (4/5)(1+e) phi g0) + eta*_b = eta*_k + eta*_c + eta*_b
    const double etaK = etaStarK(phi, e, g0);
    const double etaB = (384.0/(25.0*pi))*(1.0 + e)*phi*phi*g0;
    return (5.0*sqrtPi/96.0)*(etaK*(1.0 + 0.8*(1.0 + e)*phi*g0) + etaB);
}

//- K = (12/sqrt(pi)) phi^2 g0 (1 - e^2), Eq. (6)
inline double K(double phi, double e, double g0)
{
    return (12.0/sqrtPi)*phi*phi*g0*(1.0 - e)*(1.0 + e);
}

//- GD conductivity kappa* (c* = 0) such that
//  kappa = (25 sqrt(pi)/128) rho_s d sqrt(T) kappa* (model sheet)
inline double kappaStar(double phi, double e, double g0)
{
    const double sqr1pe = (1.0 + e)*(1.0 + e);
    const double kK =
        32.0*(1.0 + 0.6*phi*g0*sqr1pe*(2.0*e - 1.0))
       /(g0*(1.0 + e)*(9.0 + 7.0*e));
    return
        kK*(1.0 + 1.2*phi*g0*(1.0 + e))
      + (256.0/(25.0*pi))*phi*phi*g0*(1.0 + e);
}

//- kappa/rho_s = (25 sqrt(pi)/128) d sqrt(T) kappa*   [m^2/s]
inline double kappaByRho
(
    double phi,
    double e,
    double g0,
    double d,
    double sqrtT
)
{
    return (25.0*sqrtPi/128.0)*d*sqrtT*kappaStar(phi, e, g0);
}

//- GD shear viscosity / rho_s = d J sqrt(T): tau = rho_s d gammaDot J sqrt(T),
//  Eq. (2)   [m^2/s]
inline double nuGD(double phi, double e, double g0, double d, double sqrtT)
{
    return d*sqrtT*J(phi, e, g0);
}

//- Bulk viscosity / rho_s = (4/(3 sqrt(pi))) phi^2 g0 (1 + e) d sqrt(T)
//  (GD with c* = 0, identical to Lun et al.)   [m^2/s]
inline double lambdaByRho
(
    double phi,
    double e,
    double g0,
    double d,
    double sqrtT
)
{
    return (4.0/(3.0*sqrtPi))*phi*phi*g0*(1.0 + e)*d*sqrtT;
}


// * * * * * * * * * * * * * * * Dense branch of M * * * * * * * * * * * * * //

//- Dense branch of M, alpha1 (phic - phi)^(-1/2), Eqs. (27), (30), replaced
//  by its tangent at phiR = phic - deltaPhiReg above phiR
inline double Mdense
(
    double phi,
    double phic,
    double alpha1,
    double deltaPhiReg
)
{
    const double phiR = phic - deltaPhiReg;
    if (phi > phiR)
    {
        const double s = phic - phiR;
        return
            alpha1/std::sqrt(s)
          + 0.5*alpha1/(s*std::sqrt(s))*(phi - phiR);
    }
    return alpha1/std::sqrt(phic - phi);
}


//- x^n for x >= 0, with the common exponent 1.5 as x sqrt(x)
inline double powN(double x, double n)
{
    return (n == 1.5) ? x*std::sqrt(x) : std::pow(x, n);
}


// * * * * * * * * * * * * * * Per-cell evaluation * * * * * * * * * * * * * //

//- The state-independent part of the closures at one volume fraction
struct Static
{
    //- Effective volume fraction (clamped, floored)
    double phi;
    double g0;
    double g0prime;
    double H;
    double dHdphi;
    double J;

    //- K' = (12/sqrt(pi)) phi^2 g0 (1 - eeff^2), Eqs. (25), (26)
    double Kp;

    //- Dense branch of M, alpha1 (phic - phi)^(-1/2), Eq. (30)
    double Mdense;

    //- K' M = max(J, K' Mdense), Eq. (30)
    double KpM;

    //- beta = phi psi J sqrt(K/(K' H)), Eq. (38)
    double beta;
};

//- The closures built on g0 at the effective volume fraction phi for a given
//  g0, g0' (those of Eq. 31, or the blend of shearCorrection shearRatio)
inline Static staticFromRadial(const Constants& c, double phi, const Radial& r)
{
    Static s;
    s.phi = phi;
    s.g0 = r.g0;
    s.g0prime = r.g0prime;
    s.H = H(s.phi, c.e, s.g0);
    s.dHdphi = dHdphi(s.phi, c.e, s.g0, s.g0prime);
    s.J = J(s.phi, c.e, s.g0);
    s.Kp =
        (12.0/sqrtPi)*s.phi*s.phi*s.g0*(1.0 - c.eeff)*(1.0 + c.eeff);
    s.Mdense = Mdense(s.phi, c.phic, c.alpha1, c.deltaPhiReg);
    s.KpM = std::max(s.J, s.Kp*s.Mdense);
    // beta = phi psi J sqrt(K/(K'H)) evaluated as
    // psi J sqrt((K/K') phi/(1 + 2(1+e) phi g0)), Eq. (38)
    const double h = 1.0 + 2.0*(1.0 + c.e)*s.phi*s.g0;
    s.beta = c.psi*s.J*std::sqrt(c.KoverKp*s.phi/h);
    return s;
}

//- Evaluate the state-independent closures of Table I (g0 of Eq. 31) at phi
//  (raw cell value). For a cell state use evaluateCell/evaluateCellStatic,
//  which apply the shear correction; this is Table I whatever the option
//  (e.g. for the steady-shear temperature T = M (gammaDot d)^2)
inline Static evaluateStatic(const Constants& c, double phiRaw)
{
    const double phi = phiEff(phiRaw, c.phiMin);
    return
        staticFromRadial
        (
            c,
            phi,
            g0ChialvoSundaresan(phi, c.phic, c.alpha2, c.deltaPhiReg)
        );
}

//- M = max(J/K', Mdense), Eq. (30); the steady shear temperature is
//  T = M (gammaDot d)^2. Returns a huge finite number for K' = 0 (e = 1,
//  mu = 0: no dissipation).
inline double M(const Static& s)
{
    return std::max(s.J/std::max(s.Kp, vSmall), s.Mdense);
}

//- The state-dependent closures
struct Local
{
    //- chi = 1/((I0/I')^n + 1), Eq. (41)
    double chi;

    //- I' = gammaDot d/(phi sqrt(H T)), Eq. (35)
    double Iprime;

    //- B = alpha + (beta - alpha) chi, Eq. (40)
    double B;

    //- deltaTau = alpha/beta + (1 - alpha/beta) chi, Eq. (49)
    double deltaTau;

    //- p/rho_s = H T, Eq. (1)   [m^2/s^2]
    double pByRho;

    //- tau_s/rho_s = etas chi_s p/rho_s, Eq. (45)   [m^2/s^2]
    double tauYieldByRho;

    //- tau_inertial/rho_s = beta I' p deltaTau = d gammaDot B sqrt(H T)/phi,
    //  Eqs. (46), (48)   [m^2/s^2]
    double tauInertialByRho;

    //- nuInertial = tau_inertial/(rho_s gammaDot) = d B sqrt(H T)/phi [m^2/s]
    double nuInertial;

    //- nuYield = tau_s/(rho_s max(gammaDot, gammaDotMin))   [m^2/s]
    double nuYield;

    //- Bulk viscosity / rho_s (GD, c* = 0)   [m^2/s]
    double lambda;

    //- Conductivity / rho_s, kappa0 kappa* deltaLambda   [m^2/s]
    double kappa;

    //- deltaGamma = B sqrt(H)/(phi K' M), Eq. (51) corrected
    double deltaGamma;

    //- Gamma/(rho_s T) = K' sqrt(T) deltaGamma/d, Eq. (50)   [1/s]
    double GammaCoeff;

    //- Jvis/rho_s = tau_inertial gammaDot/rho_s, Eq. (47)   [m^2/s^3]
    double JvisByRho;

    //- Gamma_r/rho_s = K(e) a_R T^(3/2)/d, the rotational temperature's
    //  loss (negative: gain) with shearCorrection shearRatioRoughSpheres;
    //  0 otherwise   [m^2/s^3]
    double GammaRByRho;

    //- The coefficient of Theta_r with which the Theta_r equation takes
    //  Gamma_r implicitly, / rho_s: K(e) a' sqrt(T)/d, a' the larger of the
    //  table's segment slope d a_R/d rho (RotationFactors) and the secant
    //  a_R/(rho - rho0) to the spin balance (so that a step never crosses
    //  it); 0 without the option   [1/s]
    double GammaRCoeffByRho;
};

//- Evaluate the closures in the state (T, gammaDot) with diameter d, with
//  gdChi the gammaDot d entering chi of Eq. (41), w the weight of
//  deltaGamma - 1 (gdChi = gammaDot d, w = 1: Table I) and Tr the rotational
//  temperature (read with shearCorrection shearRatioRoughSpheres only)
inline Local evaluateLocal
(
    const Constants& c,
    const Static& s,
    double T,
    double gammaDot,
    double d,
    double gdChi,
    double w,
    double Tr = 0
)
{
    Local l;
    T = std::max(T, 0.0);
    gammaDot = std::max(gammaDot, 0.0);

    const double sqrtT = std::sqrt(T);
    const double sqrtHT = std::sqrt(s.H*T);
    const double phiSqrtHT = s.phi*sqrtHT;
    const double gd = gammaDot*d;
    const double n = c.chiExponent;

    const double y = powN(c.I0*s.phi*sqrtHT, n);
    const double x = powN(gdChi, n);
    l.chi = x/std::max(y + x, vSmall);
    l.Iprime = gd/std::max(phiSqrtHT, vSmall);
    l.B = c.alpha + (s.beta - c.alpha)*l.chi;
    // alpha/beta + (1 - alpha/beta) chi = B/beta, Eq. (49)
    l.deltaTau = l.B/s.beta;

    l.pByRho = s.H*T;
    l.tauYieldByRho = c.etas*(1.0 - l.chi)*l.pByRho;
    l.nuInertial = d*l.B*sqrtHT/s.phi;
    l.tauInertialByRho = gammaDot*l.nuInertial;
    l.nuYield =
        c.etas*(1.0 - l.chi)*s.H*T/std::max(gammaDot, c.gammaDotMin);
    l.lambda = lambdaByRho(s.phi, c.e, s.g0, d, sqrtT);
    l.kappa =
        kappaByRho(s.phi, c.e, s.g0, d, sqrtT)
       *(c.deltaLambdaTau ? l.deltaTau : 1.0);
    l.deltaGamma = l.B*std::sqrt(s.H)/(s.phi*s.KpM);
    if (w < 1)
    {
        // shearCorrection shearRatio: 1 + w (deltaGamma - 1), in the
        // operation order of python/mkt/model.py
        l.deltaGamma = l.deltaGamma - (1.0 - w)*(l.deltaGamma - 1.0);
    }
    l.GammaCoeff = (1.0/d)*s.Kp*l.deltaGamma*sqrtT;
    l.JvisByRho = l.tauInertialByRho*gammaDot;
    l.GammaRByRho = 0;
    l.GammaRCoeffByRho = 0;
    if (c.shearCorrection == ShearCorrection::shearRatioRoughSpheres)
    {
        // Gamma = (rho_s/d) T^(3/2) [w K' deltaGamma_Eq51 + (1 - w) K(e) a_T]
        // (the isotropic part's friction from Theta_r instead of eeff),
        // exactly Table I where w = 1; in the operation order of
        // python/mkt/model.py source_terms
        const double ratio = std::max(Tr, 0.0)/std::max(T, vSmall);
        const RotationFactors rf =
            rotationFactors(c.rotationRho, c.rotationAT, c.rotationAR, ratio);
        const double Ks =
            (12.0/sqrtPi)*s.phi*s.phi*s.g0*(1.0 - c.e)*(1.0 + c.e);
        if (w < 1)
        {
            const double Km =
                s.Kp*l.deltaGamma - (1.0 - w)*(s.Kp - Ks*rf.aT);
            l.GammaCoeff = (1.0/d)*Km*sqrtT;
        }
        l.GammaRByRho = (1.0/d)*Ks*rf.aR*T*sqrtT;
        double slope = rf.dAR;
        if (c.rotationRho0 > 0 && ratio != c.rotationRho0)
        {
            slope = std::max(slope, rf.aR/(ratio - c.rotationRho0));
        }
        l.GammaRCoeffByRho = (1.0/d)*Ks*slope*sqrtT;
    }

    return l;
}

//- Evaluate the closures of Table I in the state (T, gammaDot) with
//  diameter d for the static state s (no shear correction)
inline Local evaluate
(
    const Constants& c,
    const Static& s,
    double T,
    double gammaDot,
    double d
)
{
    return
        evaluateLocal
        (
            c, s, T, gammaDot, d, std::max(gammaDot, 0.0)*d, 1.0
        );
}


// * * * * * * * * * * * * * The state of one cell  * * * * * * * * * * * * //

//- The (possibly blended) static state of a cell and the shear weight
struct CellStatic
{
    //- The static closures (Table I, or with the blended g0)
    Static s;

    //- The shear weight w(r) (1 for shearCorrection none)
    double w;

    //- The gammaDot d entering chi, Eq. (41): gammaDot d, or
    //  max(gammaDot d, sqrt(T/M)) with shearCorrection shearRatio
    double gdChi;
};

//- The static closures of a cell state (phi raw, T, gammaDot, d) with the
//  shear correction of c; the order of operations is that of
//  python/mkt/model.py (source_terms, _shear_ratio_weight), so that C++ and
//  NumPy agree to round-off. shearRatio is beyond the paper (docs/model.md,
//  "Unsheared states: shearCorrection shearRatio (beyond the paper)").
inline CellStatic evaluateCellStatic
(
    const Constants& c,
    double phiRaw,
    double T,
    double gammaDot,
    double d
)
{
    T = std::max(T, 0.0);
    gammaDot = std::max(gammaDot, 0.0);

    CellStatic cs;
    cs.s = evaluateStatic(c, phiRaw);
    const double gdd = gammaDot*d;
    cs.w = 1.0;
    cs.gdChi = gdd;

    if (c.shearCorrection != ShearCorrection::none)
    {
        // The steady-shear gammaDot d of the local (phi, T): sqrt(T/M), M of
        // Eq. (30) with the g0 of Eq. (31) (Table I's steady state); 0 where
        // M is infinite (K' = 0: e = 1, mu = 0) or T = 0, so that r = inf
        // (w = 1) there, also at gammaDot = 0 (a cold static packing)
        const double gddSS =
            (cs.s.Kp > 0)
          ? std::sqrt(T/std::max(cs.s.J/cs.s.Kp, cs.s.Mdense))
          : 0.0;

        // w = 1 - (1 - min(r, 1)^2)^2, r = gdd/gddSS
        double q = 1.0;
        if (!(gdd >= gddSS))
        {
            const double r = gdd/gddSS;
            q = r*r;
        }
        cs.w = 1.0 - (1.0 - q)*(1.0 - q);
        cs.gdChi = std::max(gdd, gddSS);

        if (cs.w < 1)
        {
            // g0 = gT + w (g0 - gT) as g0 - (1 - w)(g0 - gT): exactly Eq. (31)
            // where w = 1
            const Radial t =
                g0Torquato(cs.s.phi, c.phic, phifTorquato, c.deltaPhiReg);
            const double v = 1.0 - cs.w;
            Radial b;
            b.g0 = cs.s.g0 - v*(cs.s.g0 - t.g0);
            b.g0prime = cs.s.g0prime - v*(cs.s.g0prime - t.g0prime);
            cs.s = staticFromRadial(c, cs.s.phi, b);
        }
    }

    return cs;
}

//- The closures of a cell state: the static state and the local closures
struct Cell
{
    //- The static closures (Table I, or with the blended g0)
    Static s;

    //- The state-dependent closures
    Local l;

    //- The shear weight w(r) (1 for shearCorrection none)
    double w;
};

//- THE entry point for a cell state (phi raw, T, gammaDot, d and, with
//  shearCorrection shearRatioRoughSpheres, the rotational temperature Tr):
//  the (possibly blended) static state and the local closures, with the
//  shear correction of c (Table I for shearCorrection none)
inline Cell evaluateCell
(
    const Constants& c,
    double phiRaw,
    double T,
    double gammaDot,
    double d,
    double Tr = 0
)
{
    const CellStatic cs = evaluateCellStatic(c, phiRaw, T, gammaDot, d);
    Cell cell;
    cell.s = cs.s;
    cell.l = evaluateLocal(c, cs.s, T, gammaDot, d, cs.gdChi, cs.w, Tr);
    cell.w = cs.w;
    return cell;
}


// * * * * * * * * * * * * * * * Steady simple shear * * * * * * * * * * * * //

//- Steady homogeneous simple shear, Eqs. (29), (42): T = M (gammaDot d)^2
//  and the stress ratio tau/p = etas chi_s + B I'
struct SteadyShear
{
    double T;
    double pByRho;
    double tauByRho;
    double eta;
};

inline SteadyShear steadyShear
(
    const Constants& c,
    double phi,
    double gammaDot,
    double d
)
{
    const Static s = evaluateStatic(c, phi);
    SteadyShear ss;
    const double gd = gammaDot*d;
    ss.T = M(s)*gd*gd;
    const Local l = evaluate(c, s, ss.T, gammaDot, d);
    ss.pByRho = l.pByRho;
    ss.tauByRho = l.tauYieldByRho + l.tauInertialByRho;
    ss.eta = ss.tauByRho/std::max(ss.pByRho, vSmall);
    return ss;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ChialvoSundaresanClosures
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
