/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the kineticTheoryModel of OpenFOAM v1912
    (twoPhaseEulerFoam/phaseCompressibleTurbulenceModels/kineticTheoryModels/
    kineticTheoryModel):
    Copyright (C) 2011-2016 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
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

Class
    Foam::RASModels::ChialvoSundaresanModel

Description
    The modified kinetic theory of Chialvo & Sundaresan (2013) for frictional
    granular flows in dense and dilute regimes, as a particle-phase RAS model
    of the Euler-Euler solvers (twoPhaseEulerFoam: libmktKineticTheoryModels;
    reactingTwoPhaseEulerFoam: libmktReactingKineticTheoryModels).

    The complete dynamic model of Table I of the paper, per cell from the local
    state (phi = alpha, Theta, gammaDot = sqrt(2 dev(D):dev(D)), e, mu, d,
    rho_s); all closures are those of ChialvoSundaresanClosures.H, regularised
    as in docs/model.md:

        p          = rho_s H Theta                  Eqs. (1), (4), g0 of (31)
        tau        = tau_s + tau_inertial           Eq. (44)
        tau_s      = etas(mu) chi_s p               Eqs. (43), (45) (yield)
        tau_inert. = beta I' p deltaTau = B I' p    Eqs. (46), (48)
        Jvis       = tau_inertial gammaDot          Eq. (47)
        Gamma      = (rho_s/d) K' Theta^(3/2) deltaGamma          Eq. (50)
        deltaGamma = B sqrt(H)/(phi K' M)           Eq. (51), corrected by
                                                    the factor 1/phi
        I'         = gammaDot d/(phi sqrt(H Theta)) Eq. (35)

    The stress is rho_s nu 2 dev(D) + rho_s lambda tr(D) I (the kineticTheory
    convention), with nu = nuInertial + nuYield (+ the frictional viscosity),

        nuInertial = tau_inertial/(rho_s gammaDot) = d B sqrt(H Theta)/phi
        nuYield    = tau_s/(rho_s max(gammaDot, gammaDotMin))
        lambda     = (4/(3 sqrt(pi))) phi^2 g0 (1 + e) d sqrt(Theta)  (GD bulk)

    The granular temperature obeys the transport equation of OpenFOAM's
    kineticTheory model (convection, conduction, pressure work, drag damping
    3 K Theta and the drag production term J2), with production by the
    inertial stress only (Eq. 47) and the dissipation of Eq. (50):

        3/2 [ddt(alpha rho Theta) + div(alphaRhoPhi Theta) - ...]
          - laplacian(kappa, Theta)
        ==  - p div(U) + tau_inertial && grad(U) - Gamma - 3 K Theta + J2

    With "equilibrium on" the algebraic steady-shear temperature
    Theta = M (gammaDot d)^2, Eqs. (29), (30), is used instead. The
    conductivity is the Garzo-Dufty one times deltaLambda = 1 or deltaTau
    (conductivityCorrection none | deltaTau). As in kineticTheory, Theta is
    limited to [0, 100] m^2/s^2 after each update.

    An OpenFOAM frictionalStressModel (JohnsonJackson, Schaeffer,
    JohnsonJacksonSchaeffer, or none) can be added for enduring contacts above
    alphaMinFriction, as in the stock model: its pressure derivative is added
    to pPrime and its viscosity to nut (limited by maxNut).

    Reference:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013).
        A modified kinetic theory for frictional granular flows in dense and
        dilute regimes.
        Physics of Fluids, 25, 070603, Table I, Eqs. (1)-(51).
    \endverbatim

    Usage (constant/turbulenceProperties.<phase>):
    \verbatim
        simulationType  RAS;
        RAS
        {
            RASModel        ChialvoSundaresan;
            turbulence      on;
            printCoeffs     on;

            ChialvoSundaresanCoeffs
            {
                e               0.8;        // required, (0, 1]
                mu              0.3;        // required, >= 0
                // #include "mktCoefficients"  // the file of `mkt tables`

                equilibrium             off;        // default off
                conductivityCorrection  none;       // none | deltaTau
                residualAlpha           1e-4;       // default 1e-4
                maxNut                  1000;       // default 1000 m^2/s
                frictionalStressModel   none;       // default none
                // alphaMax, alphaMinFriction: required with a frictional
                // stress model (as for kineticTheory)
                writeDiagnostics        off;        // write gammaDot, chi,
                                                    // ps, Gamma, Jvis, ...
            }
        }
    \endverbatim
    The other constants (Table II, I0, alpha, alpha1, alpha2, fA, fB, psiA,
    psiB, psiC, chiExponent, deltaPhiReg, phiMin, gammaDotMin,
    muExtrapolation) default to the paper: see ChialvoSundaresanCoeffs.H and
    docs/cpp.md.

    The JohnsonJacksonParticleSlip/Theta boundary conditions of the stock
    library read kineticTheoryCoeffs and do not work with this model.

SourceFiles
    ChialvoSundaresanModel.C

\*---------------------------------------------------------------------------*/

#ifndef mktChialvoSundaresanModel_H
#define mktChialvoSundaresanModel_H

#include "RASModel.H"
#include "eddyViscosity.H"
#include "phaseCompressibleTurbulenceModel.H"
#include "EddyDiffusivity.H"
#include "phaseModel.H"
#include "frictionalStressModel.H"
#include "ChialvoSundaresanCoeffs.H"
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    #include "mktContinuousPhase.H"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace RASModels
{

/*---------------------------------------------------------------------------*\
                   Class ChialvoSundaresanModel Declaration
\*---------------------------------------------------------------------------*/

class ChialvoSundaresanModel
:
    public eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
{
    // Private data

        // Input Fields

            const phaseModel& phase_;

#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
            //- N phases: the continuous phase (the drag pair, checked) and
            //  the granular phases whose summed fraction the closures see
            mkt::continuousPhase continuous_;
#endif


        // Sub-models

            //- The model constants (validated)
            kineticTheoryModels::ChialvoSundaresanCoeffs coeffs_;

            //- Run-time selected frictional stress model
            autoPtr<kineticTheoryModels::frictionalStressModel>
                frictionalStressModel_;


        // Coefficients

            //- Use the algebraic equilibrium temperature M (gammaDot d)^2
            Switch equilibrium_;

            //- Add the part rho_s H grad(Theta) of grad(p) that the solver's
            //  phase-pressure term pPrime grad(alpha) leaves out
            Switch ThetaPressureGradient_;

            //- ThetaPressureCoupling implicit: the response of the Theta
            //  part of the pressure to the step's compression, a bulk
            //  viscosity zetaTheta_, taken implicitly on the velocity's
            //  change over the step (beyond the paper; needs
            //  ThetaPressureGradient on; docs/cpp.md "The implicit Theta
            //  coupling")
            bool ThetaPressureImplicit_;

            //- Maximum packing phase-fraction (frictional stress model)
            dimensionedScalar alphaMax_;

            //- Min value for which the frictional stresses are zero
            dimensionedScalar alphaMinFriction_;

            //- Residual phase fraction (drag production term)
            dimensionedScalar residualAlpha_;

            //- Maximum turbulent viscosity
            dimensionedScalar maxNut_;

            //- Write the diagnostic fields
            Switch writeDiagnostics_;


        // Fields

            //- The granular temperature
            volScalarField Theta_;

            //- The granular bulk viscosity (divided by rho_s)
            volScalarField lambda_;

            //- The radial distribution function
            volScalarField gs0_;

            //- The granular "thermal" conductivity
            volScalarField kappa_;

            //- The frictional viscosity
            volScalarField nuFric_;

            //- The shear rate sqrt(2 dev(D):dev(D))
            volScalarField gammaDot_;

            //- chi, Eq. (41)
            volScalarField chi_;

            //- The granular pressure (kinetic-theory part) p = rho_s H Theta
            volScalarField ps_;

            //- The dissipation rate Gamma, Eq. (50)
            volScalarField Gamma_;

            //- The production by the inertial stress, Jvis = tau_i gammaDot
            volScalarField Jvis_;

            //- The yield viscosity (divided by rho_s)
            volScalarField nuYield_;

            //- The solvers' phase-pressure force on the phase,
            //  -reconstruct(interpolate(pPrime) snGrad(alpha) |Sf|) [N/m^3]
            //  (with writeDiagnostics, every correct(), for momentum budgets)
            volVectorField phasePressureForce_;

            //- With ThetaPressureCoupling implicit, the bulk viscosity of the
            //  Theta pressure's response over one step, (rho_s H)^2 Theta
            //  deltaT/(1.5 alpha rho_s + max(gammaCoeff, 0) deltaT)
            //  [kg/m/s], of the last correct(); 0 otherwise (written as
            //  zetaTheta.<phase> with writeDiagnostics on and this option)
            volScalarField zetaTheta_;

            //- The rotational temperature Theta_r [m^2/s^2], transported
            //  with shearCorrection shearRatioRoughSpheres only (field
            //  Theta_r.<phase>, read and written; docs/model.md "Unsheared
            //  states with spin")
            autoPtr<volScalarField> Theta_r_;

            //- Theta_r's loss rate Gamma_r [W/m^3] (negative: gain from
            //  Theta), 0 without the option (diagnostic Gamma_r.<phase>)
            volScalarField GammaR_;

            //- The coefficient of Theta_r with which solveThetaR takes
            //  Gamma_r implicitly [kg/m^3/s] (not written; Local::
            //  GammaRCoeffByRho: the table's slope or the secant to the spin
            //  balance, the larger)
            volScalarField GammaRCoeff_;


    // Private Member Functions

        //- rho_s H(alpha) = p/Theta, the kinetic pressure per unit Theta,
        //  Eqs. (1), (4) (cells and patch faces)
        tmp<volScalarField> rhoH() const;

        //- Read and check the RAS-specific coefficients
        void readCoeffs();

        //- Check that a phasePressureSecant selected in fvSchemes for this
        //  phase's pPrime is what the solver uses (faceMomentum yes, the
        //  name the family's solver interpolates); returns whether it is
        bool checkPhasePressureScheme() const;

        //- The solids fraction the closures see: alpha (two phases), the
        //  sum of alpha over the granular phases (N phases)
        tmp<volScalarField> solidsFraction(const volScalarField& alpha) const;

        //- The phase's share alpha/phi of the solids' stresses, pressure,
        //  dissipation and conductivity: 1 (two phases)
        tmp<volScalarField> share
        (
            const volScalarField& alpha,
            const volScalarField& phiS
        ) const;

        //- The shear rate field from D = symm(grad(U))
        void calcGammaDot(const volSymmTensorField& D);

        //- Evaluate the closures at the current Theta (and Theta_r): sets
        //  lambda_, kappa_, gs0_, chi_, ps_, Gamma_, Jvis_, nuYield_, GammaR_,
        //  GammaRCoeff_,
        //  psCoeff = rho_s H and gammaCoeff = Gamma/Theta (cells and patch
        //  faces), and returns nuInertial
        tmp<volScalarField> evaluateClosures
        (
            const volScalarField& alpha,
            const volScalarField& w,
            const volScalarField& da,
            volScalarField& psCoeff,
            volScalarField& gammaCoeff
        );

        //- Solve the Theta_r equation (shearCorrection
        //  shearRatioRoughSpheres) with the Gamma_r of the closures and the
        //  drag coefficient beta (gas damping of spin); continuity is
        //  ddt(alpha, rho) + div(alphaRhoPhi), computed once for Theta's
        //  equation and this one
        void solveThetaR
        (
            const volScalarField& alpha,
            const dimensionedScalar& ThetaSmall,
            const volScalarField& beta,
            const volScalarField& continuity
        );

        void correctNut()
        {}

        //- No copy construct
        ChialvoSundaresanModel(const ChialvoSundaresanModel&) = delete;

        //- No copy assignment
        void operator=(const ChialvoSundaresanModel&) = delete;


public:

    //- ThetaPressureCoupling: the Theta part of the pressure force taken
    //  explicitly (Theta of the last step), or with its response to the
    //  step's compression implicit in the velocity
    enum class ThetaPressureCouplingType
    {
        explicitCoupling,
        implicitCoupling
    };

    //- The names of ThetaPressureCoupling: explicit, implicit
    static const Enum<ThetaPressureCouplingType> ThetaPressureCouplingNames;

    //- Runtime type information
    TypeName("ChialvoSundaresan");


    // Constructors

        //- Construct from components
        ChialvoSundaresanModel
        (
            const volScalarField& alpha,
            const volScalarField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const phaseModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~ChialvoSundaresanModel();


    // Member Functions

        //- Re-read model coefficients if they have changed
        virtual bool read();

        //- Return the effective viscosity
        virtual tmp<volScalarField> nuEff() const
        {
            return this->nut();
        }

        //- Return the effective viscosity on patch
        virtual tmp<scalarField> nuEff(const label patchi) const
        {
            return this->nut(patchi);
        }

        //- Return the turbulence kinetic energy
        virtual tmp<volScalarField> k() const;

        //- Return the turbulence kinetic energy dissipation rate
        virtual tmp<volScalarField> epsilon() const;

        //- Return the Reynolds stress tensor
        virtual tmp<volSymmTensorField> R() const;

        //- Return the phase-pressure'
        // (derivative of phase-pressure w.r.t. phase-fraction)
        virtual tmp<volScalarField> pPrime() const;

        //- Return the face-phase-pressure'
        // (derivative of phase-pressure w.r.t. phase-fraction)
        virtual tmp<surfaceScalarField> pPrimef() const;

        //- pPrime on the faces as the secant of the particle pressure at
        //  the face's Theta and gammaDot between the face's two cells, so that
        //  pPrime_f snGrad(alpha) is the face difference of p (the
        //  phasePressureSecant interpolation scheme; beyond the paper)
        tmp<surfaceScalarField> pPrimeSecant() const;

        //- Return the effective stress tensor
        virtual tmp<volSymmTensorField> devRhoReff() const;

        //- Return the source term for the momentum equation
        virtual tmp<fvVectorMatrix> divDevRhoReff(volVectorField& U) const;

        //- Solve the granular temperature equation and correct the viscosity
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace RASModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
