/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the conductivityModels of OpenFOAM v1912
    (kineticTheoryModels/conductivityModel):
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

#include "GarzoDuftyConductivity.H"
#include "ChialvoSundaresanClosures.H"
#include "mktFieldMap.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{
    defineTypeNameAndDebug(GarzoDufty, 0);
    addToRunTimeSelectionTable
    (
        conductivityModel,
        GarzoDufty,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::kineticTheoryModels::conductivityModels::GarzoDufty::kappa
(
    const volScalarField& alpha1,
    const volScalarField& Theta,
    const volScalarField& g0,
    const volScalarField& rho1,
    const volScalarField& da,
    const dimensionedScalar& e
) const
{
    using namespace ChialvoSundaresanClosures;
    const scalar ev = e.value();
    const scalar phiMin = phiMin_;

    return mkt::fieldMap
    (
        "kappaGarzoDufty",
        rho1.dimensions()*da.dimensions()*sqrt(Theta.dimensions()),
        [=](scalar a, scalar T, scalar g, scalar rho, scalar d)
        {
            return
                rho
               *kappaByRho
                (
                    phiEff(a, phiMin), ev, g, d, std::sqrt(max(T, 0.0))
                );
        },
        alpha1, Theta, g0, rho1, da
    );
}


// ************************************************************************* //
