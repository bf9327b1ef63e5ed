/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the granularPressureModels of OpenFOAM v1912
    (kineticTheoryModels/granularPressureModel):
    Copyright (C) 2011-2015 OpenFOAM Foundation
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

\*---------------------------------------------------------------------------*/

#include "GarzoDuftyPressure.H"
#include "ChialvoSundaresanClosures.H"
#include "mktFieldMap.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{
    defineTypeNameAndDebug(GarzoDufty, 0);

    addToRunTimeSelectionTable
    (
        granularPressureModel,
        GarzoDufty,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::GarzoDufty::
granularPressureCoeff
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    using namespace ChialvoSundaresanClosures;
    const scalar ev = e.value();
    const scalar phiMin = phiMin_;

    return mkt::fieldMap
    (
        "granularPressureCoeffGarzoDufty",
        rho1.dimensions(),
        [=](scalar a, scalar g, scalar rho)
        {
            return rho*H(phiEff(a, phiMin), ev, g);
        },
        alpha1, g0, rho1
    );
}


Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::granularPressureModels::GarzoDufty::
granularPressureCoeffPrime
(
    const volScalarField& alpha1,
    const volScalarField& g0,
    const volScalarField& g0prime,
    const volScalarField& rho1,
    const dimensionedScalar& e
) const
{
    using namespace ChialvoSundaresanClosures;
    const scalar ev = e.value();
    const scalar phiMin = phiMin_;

    return mkt::fieldMap
    (
        "granularPressureCoeffPrimeGarzoDufty",
        rho1.dimensions(),
        [=](scalar a, scalar g, scalar gp, scalar rho)
        {
            return rho*dHdphi(phiEff(a, phiMin), ev, g, gp);
        },
        alpha1, g0, g0prime, rho1
    );
}


// ************************************************************************* //
