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

Class
    Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed

Description
    The Johnson & Jackson (1987) enduring-contact stress of the solids as a
    whole, on the summed solids fraction phi = sum_j max(alpha_j, 0) over the
    granular phases j (those whose RAS model is ChialvoSundaresan) of
    reactingMultiphaseEulerFoam (N phases). For phase k, with its share
    w_k = alpha_k/phi (0 where phi = 0):

        pf_k      = w_k Fr max(phi - alphaMinFriction, 0)^eta
                   /max(alphaMax - phi, alphaDeltaMin)^p            [Pa]
        pfPrime_k = d pf(phi)/d phi  (the stock formula at phi, no share)
        nu_k      = 1/2 [s] (pf_k/rho_k) sin(phi_f)                 [m^2/s]

    alphaMinFriction and alphaMax are those of the phase's RAS coefficients,
    here thresholds of phi. The formulas are v1912's JohnsonJackson
    frictional stress model (including its nu) with the phase's alpha
    replaced by phi and its pressure by the phase's share. Then
    sum_k pfPrime_k grad(alpha_k) = grad(pf(phi)) and sum_k rho_k nu_k =
    the one-phase frictional viscosity at phi: n identical phases together
    carry the stress of the one-phase bed, as the kinetic closures do
    (docs/cpp.md). For identical phases this equals the stock JohnsonJackson
    with every fraction divided by n and Fr n^-(1 - eta + p)
    (mkt.cases.multiphase.split_johnson_jackson); for phases of different
    sizes it is the packing limit of their sum, which the stock model,
    seeing one phase's alpha, cannot give.

    Beyond the paper and beyond v1912: Chialvo & Sundaresan (2013) is for one
    material (its yield stress is the model's own; this model adds the
    enduring-contact stress of the solver's stock practice to the mixture).
    In the N-phase library only.

    Keywords (JohnsonJacksonSummedCoeffs, each checked, a FatalIOError naming
    the keyword): Fr > 0 [Pa]; eta >= 1 (pfPrime finite at the onset); p >= 0;
    phi in (0, 90) [degrees]; alphaDeltaMin in (0, 1).

        frictionalStressModel   JohnsonJacksonSummed;
        alphaMinFriction        0.5;    // onset on phi
        alphaMax                0.62;   // packing limit of phi
        JohnsonJacksonSummedCoeffs
        {
            Fr              0.05;
            eta             2;
            p               5;
            phi             28.5;
            alphaDeltaMin   0.05;
        }

    Reference:
    \verbatim
        Johnson, P. C., & Jackson, R. (1987).
        Frictional-collisional constitutive relations for granular materials,
        with application to plane shearing.
        Journal of Fluid Mechanics, 176, 67-93.
    \endverbatim

SourceFiles
    JohnsonJacksonSummedFrictionalStress.C

\*---------------------------------------------------------------------------*/

#ifndef mktJohnsonJacksonSummedFrictionalStress_H
#define mktJohnsonJacksonSummedFrictionalStress_H

#include "frictionalStressModel.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace frictionalStressModels
{

/*---------------------------------------------------------------------------*\
                    Class JohnsonJacksonSummed Declaration
\*---------------------------------------------------------------------------*/

class JohnsonJacksonSummed
:
    public frictionalStressModel
{
    // Private data

        //- The coefficients
        dictionary coeffDict_;

        //- Material constant for frictional normal stress [Pa]
        dimensionedScalar Fr_;

        //- Material constant for frictional normal stress
        dimensionedScalar eta_;

        //- Material constant for frictional normal stress
        dimensionedScalar p_;

        //- Angle of internal friction [rad]
        dimensionedScalar phi_;

        //- Lower limit of (alphaMax - phi)
        dimensionedScalar alphaDeltaMin_;

        //- The granular phases of the sum (found at the first evaluation)
        mutable wordList granularPhases_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();

        //- The summed solids fraction seen from phase
        tmp<volScalarField> solidsFraction(const phaseModel& phase) const;


public:

    //- Runtime type information
    TypeName("JohnsonJacksonSummed");


    // Constructors

        //- Construct from the RAS coefficients dictionary
        JohnsonJacksonSummed(const dictionary& dict);


    //- Destructor
    virtual ~JohnsonJacksonSummed();


    // Member Functions

        //- The phase's share of the frictional pressure of the solids
        virtual tmp<volScalarField> frictionalPressure
        (
            const phaseModel& phase,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;

        //- d pf(phi)/d phi (no share)
        virtual tmp<volScalarField> frictionalPressurePrime
        (
            const phaseModel& phase,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const;

        //- The frictional viscosity of the phase from its pf (pf/rho)
        virtual tmp<volScalarField> nu
        (
            const phaseModel& phase,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax,
            const volScalarField& pf,
            const volSymmTensorField& D
        ) const;

        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace frictionalStressModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
