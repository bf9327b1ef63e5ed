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

\*---------------------------------------------------------------------------*/

#include "JohnsonJacksonSummedFrictionalStress.H"
#include "mktContinuousPhase.H"
#include "mktKeywords.H"
#include "phaseSystem.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace frictionalStressModels
{
    defineTypeNameAndDebug(JohnsonJacksonSummed, 0);

    addToRunTimeSelectionTable
    (
        frictionalStressModel,
        JohnsonJacksonSummed,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
readCoeffs()
{
    const std::string what("the Johnson-Jackson frictional stress");
    Fr_.value() = mkt::getScalar
    (
        coeffDict_, "Fr", mkt::range::above(0), what, Fr_.dimensions()
    );
    // eta >= 1: pfPrime has the factor max(phi - alphaMinFriction, 0)^(eta-1)
    eta_.value() = mkt::getScalar
    (
        coeffDict_, "eta", mkt::range::atLeast(1), what
    );
    p_.value() = mkt::getScalar
    (
        coeffDict_, "p", mkt::range::atLeast(0), what
    );
    phi_.value() =
        mkt::getScalar
        (
            coeffDict_, "phi", mkt::range(0, false, 90, false), what
        )*constant::mathematical::pi/180;
    alphaDeltaMin_.value() = mkt::getScalar
    (
        coeffDict_, "alphaDeltaMin", mkt::range(0, false, 1, false), what
    );
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
solidsFraction(const phaseModel& phase) const
{
    if (granularPhases_.empty())
    {
        granularPhases_ = mkt::continuousPhase::granularPhases(phase.fluid());
        if (!granularPhases_.found(phase.name()))
        {
            FatalErrorInFunction
                << typeName << " of phase " << phase.name() << ": the phase "
                << "is not one of the granular phases " << granularPhases_
                << " (RASModel ChialvoSundaresan) whose fractions it sums"
                << exit(FatalError);
        }
    }
    return mkt::continuousPhase::solidsFraction
    (
        phase.fluid(),
        granularPhases_,
        phase.name()
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
JohnsonJacksonSummed
(
    const dictionary& dict
)
:
    frictionalStressModel(dict),
    coeffDict_(dict.optionalSubDict(typeName + "Coeffs")),
    Fr_("Fr", dimPressure, 0),
    eta_("eta", dimless, 0),
    p_("p", dimless, 0),
    phi_("phi", dimless, 0),
    alphaDeltaMin_("alphaDeltaMin", dimless, 0),
    granularPhases_()
{
    readCoeffs();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
~JohnsonJacksonSummed()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
frictionalPressure
(
    const phaseModel& phase,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    const volScalarField phi(solidsFraction(phase));

    // the share w = alpha/phi, in [0, 1] (alpha <= phi; 0 where phi = 0)
    const dimensionedScalar phiSmall("phiSmall", dimless, VSMALL);
    const volScalarField w(max(phase, scalar(0))/max(phi, phiSmall));

    return
        w*Fr_*pow(max(phi - alphaMinFriction, scalar(0)), eta_)
       /pow(max(alphaMax - phi, alphaDeltaMin_), p_);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
frictionalPressurePrime
(
    const phaseModel& phase,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax
) const
{
    const volScalarField phi(solidsFraction(phase));

    // v1912's JohnsonJackson formula at phi
    return Fr_*
    (
        eta_*pow(max(phi - alphaMinFriction, scalar(0)), eta_ - 1)
       *(alphaMax - phi)
      + p_*pow(max(phi - alphaMinFriction, scalar(0)), eta_)
    )/pow(max(alphaMax - phi, alphaDeltaMin_), p_ + 1);
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::nu
(
    const phaseModel& phase,
    const dimensionedScalar& alphaMinFriction,
    const dimensionedScalar& alphaMax,
    const volScalarField& pf,
    const volSymmTensorField& D
) const
{
    // v1912's JohnsonJackson nu, of the phase's share pf_k/rho_k
    return dimensionedScalar("1/2", dimTime, 0.5)*pf*sin(phi_);
}


bool
Foam::kineticTheoryModels::frictionalStressModels::JohnsonJacksonSummed::
read()
{
    coeffDict_ <<= dict_.optionalSubDict(typeName + "Coeffs");
    readCoeffs();
    return true;
}


// ************************************************************************* //
