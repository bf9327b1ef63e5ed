/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
-------------------------------------------------------------------------------
License
    This file is part of mkt, derived from OpenFOAM.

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

Description
    The two-temperature factors a_T(rho), a_R(rho), rho = Theta_r/Theta, of
    the calibration's contact law (linear spring-dashpot, tangential spring
    kt/kn = 2/7 without dashpot, Coulomb cap, solid spheres), for
    shearCorrection shearRatioRoughSpheres when no rotationTable is given:
    the same algorithm as python/mkt/rough_spheres.py (beta_contact: the
    binary contact integrated with 4000 steps per contact duration;
    FrictionalGas.factors: the trapezoid rule in ln psi on 4401 nodes from
    1e-5 to 1e6; the 240 geometric nodes rho from 1e-3 to 1e3 of
    rotation_table), so that the table equals `mkt tables --rotation` to
    round-off (docs/model.md, "Unsheared states with spin"). Beyond the
    paper; nothing fitted.

\*---------------------------------------------------------------------------*/

#ifndef RoughSpheresTable_H
#define RoughSpheresTable_H

#include <cmath>
#include <algorithm>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ChialvoSundaresanClosures
{
namespace roughSpheres
{

//- 4I/(m d^2) of a solid sphere
constexpr double q = 0.4;

//- The calibration's tangential/normal stiffness ratio
constexpr double ktOverKn = 2.0/7.0;

//- Time steps per contact duration
constexpr int contactSteps = 4000;

//- Quadrature nodes in ln psi
constexpr int nPsi = 4401;

//- Nodes of the table in rho
constexpr int nRho = 240;


//- numpy.linspace(a, b, n): a + i (b - a)/(n - 1), the last node b exactly
inline std::vector<double> linspace(double a, double b, int n)
{
    std::vector<double> x(n);
    const double step = (b - a)/(n - 1);
    for (int i = 0; i < n; ++i)
    {
        x[i] = i*step + a;
    }
    x[n - 1] = b;
    return x;
}


//- The tangential restitution beta(psi) of one binary contact, g_t' = -beta
//  g_t (python/mkt/rough_spheres.py beta_contact, step for step)
inline std::vector<double> betaContact
(
    const std::vector<double>& psi,
    double e,
    double mu
)
{
    const std::size_t n = psi.size();
    const double oneQ = 1.0 + 1.0/q;
    const double le = std::log(e);
    const double gamman = 2.0*(-le)/std::sqrt(M_PI*M_PI + le*le);
    const double tc = M_PI/std::sqrt(1.0 - 0.25*gamman*gamman);
    const double dt = tc/contactSteps;
    const double kt = ktOverKn;

    std::vector<double> beta(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        // psi = 0 (no tangential motion) takes the value of psi = 1e-9
        const double p = (psi[k] > 0) ? psi[k] : 1e-9;
        double delta = 0, u = 1, gt = p, xi = 0;
        for (int s = 0; s < 2*contactSteps; ++s)
        {
            const double fn = delta + gamman*u;
            xi = xi + gt*dt;
            double ft = -kt*xi;
            const double cap = mu*std::abs(fn);
            if (std::abs(ft) > cap)
            {
                ft = ((ft > 0) - (ft < 0))*cap;
                xi = (kt > 0) ? -ft/kt : 0.0;
            }
            gt = gt + oneQ*ft*dt;
            u = u - fn*dt;
            delta = delta + u*dt;
            if (delta <= 0)
            {
                break;
            }
        }
        beta[k] = -gt/p;
    }
    return beta;
}


//- a_T and a_R on the nodes rho (python/mkt/rough_spheres.py
//  FrictionalGas.factors with T = 1)
inline void table
(
    double e,
    double mu,
    std::vector<double>& rho,
    std::vector<double>& aT,
    std::vector<double>& aR
)
{
    const std::vector<double> lnPsi =
        linspace(std::log(1e-5), std::log(1e6), nPsi);
    std::vector<double> psi(nPsi);
    for (int i = 0; i < nPsi; ++i)
    {
        psi[i] = std::exp(lnPsi[i]);
    }
    const std::vector<double> beta = betaContact(psi, e, mu);
    std::vector<double> eta(nPsi), psi4(nPsi);
    for (int i = 0; i < nPsi; ++i)
    {
        eta[i] = (1.0 + beta[i])*q/(2.0*(1.0 + q));
        psi4[i] = std::pow(psi[i], 4);
    }

    // numpy.geomspace(1e-3, 1e3, 240): 10^linspace(-3, 3), ends exact
    const std::vector<double> ex = linspace(-3.0, 3.0, nRho);
    rho.resize(nRho);
    aT.resize(nRho);
    aR.resize(nRho);
    for (int j = 0; j < nRho; ++j)
    {
        rho[j] = std::pow(10.0, ex[j]);
    }
    rho[0] = 1e-3;
    rho[nRho - 1] = 1e3;

    // Without friction the tangential impulse vanishes: a_T = 1, a_R = 0 at
    // every rho, the values the quadrature gives for e < 1 (its integrands are
    // 0); set directly, so that e = 1 (where the normalisation 1 - e^2 is 0)
    // is no 0/0 (python/mkt/rough_spheres.py does the same)
    if (mu == 0)
    {
        std::fill(aT.begin(), aT.end(), 1.0);
        std::fill(aR.begin(), aR.end(), 0.0);
        return;
    }

    const double T = 1.0;
    for (int j = 0; j < nRho; ++j)
    {
        const double st2 = 2.0*T + 5.0*rho[j]*T;
        const double a = 2.0*T/st2;
        double it = 0, ir = 0;
        double ytPrev = 0, yrPrev = 0;
        for (int i = 0; i < nPsi; ++i)
        {
            const double A = 1.0/(4.0*T) + psi[i]*psi[i]/(2.0*st2);
            const double w = psi4[i]/(A*A*A);
            const double yt = w*(eta[i]*a - eta[i]*eta[i]);
            const double yr = w*(eta[i]*(1.0 - a) - eta[i]*eta[i]/q);
            if (i > 0)
            {
                const double dx = lnPsi[i] - lnPsi[i - 1];
                it += dx*(yt + ytPrev)/2.0;
                ir += dx*(yr + yrPrev)/2.0;
            }
            ytPrev = yt;
            yrPrev = yr;
        }
        const double norm = 2.0*(1.0 - e*e)*T*T*st2;
        aT[j] = 1.0 + it/norm;
        aR[j] = ir/norm;
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace roughSpheres
} // End namespace ChialvoSundaresanClosures
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
