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

#include "GidaspowErgunWenYuSummed.H"
#include "phasePair.H"
#include "mktKeywords.H"
#include "mktFieldMap.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(GidaspowErgunWenYuSummed, 0);
    addToRunTimeSelectionTable(dragModel, GidaspowErgunWenYuSummed, dictionary);
}
}

const Foam::scalar Foam::dragModels::GidaspowErgunWenYuSummed::alphaSwitch = 0.8;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::GidaspowErgunWenYuSummed::GidaspowErgunWenYuSummed
(
    const dictionary& dict,
    const phasePair& pair,
    const bool registerObject
)
:
    dragModel(dict, pair, registerObject),
    residualRe_
    (
        mkt::getScalar
        (
            dict,
            "residualRe",
            mkt::range::above(0),
            "the floor of the particle Reynolds number of " + pair.name()
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::dragModels::GidaspowErgunWenYuSummed::CdRe() const
{
    const volScalarField& alphac = pair_.continuous();
    const scalar rc = pair_.continuous().residualAlpha().value();
    const scalar residualRe = residualRe_;
    const tmp<volScalarField> tRe(pair_.Re());

    return mkt::fieldMap
    (
        IOobject::groupName("CdRe", pair_.name()),
        dimless,
        [rc, residualRe](const scalar ac, const scalar Re)
        {
            const scalar eps = max(ac, rc);
            if (ac < alphaSwitch)
            {
                // Ergun, as v1912's (gas fraction alpha_c)
                return (4.0/3.0)*(150*max(1 - ac, rc)/eps + 1.75*Re);
            }
            // Wen-Yu with the gas fraction alpha_c (v1912: 1 - alpha_d)
            const scalar Res = eps*Re;
            const scalar CdsRes =
                Res < 1000
              ? 24*(1 + 0.15*pow(Res, 0.687))
              : 0.44*max(Res, residualRe);
            return CdsRes*pow(eps, -3.65)*eps;
        },
        alphac,
        tRe()
    );
}


// ************************************************************************* //
