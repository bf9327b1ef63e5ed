/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the radialModels of OpenFOAM v1912 (kineticTheoryModels/radialModel):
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

#include "TorquatoRadial.H"
#include "mktKeywords.H"
#include "mktFamily.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(Torquato, 0);

    addToRunTimeSelectionTable
    (
        radialModel,
        Torquato,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::kineticTheoryModels::radialModels::Torquato::readCoeffs()
{
    const dictionary& coeffs = dict_.optionalSubDict(typeName + "Coeffs");

    phic_ =
        mkt::getScalarOrDefault
        (
            coeffs, "phic", 0.636, mkt::range(0, false, 1, false)
        );
    deltaPhiReg_ = mkt::readDeltaPhiReg(coeffs, phic_, "phic");
    phif_ =
        mkt::getScalarOrDefault
        (
            coeffs,
            "phif",
            0.49,
            mkt::range
            (
                0, false, phic_ - deltaPhiReg_, false, "phic - deltaPhiReg"
            )
        );
    phiMin_ = mkt::readPhiMin(coeffs);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::Torquato::Torquato
(
    const dictionary& dict
)
:
    mkt::radialModel(dict),
    phic_(0.636),
    phif_(0.49),
    deltaPhiReg_(1e-3),
    phiMin_(1e-6)
{
    readCoeffs();

    Info<< "    Torquato radial model (" MKT_FAMILY_NAME "): phic = " << phic_
        << ", phif = " << phif_ << ", deltaPhiReg = " << deltaPhiReg_
        << ", phiMin = " << phiMin_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::ChialvoSundaresanClosures::Radial
Foam::kineticTheoryModels::radialModels::Torquato::radial
(
    const scalar alpha
) const
{
    using namespace ChialvoSundaresanClosures;

    return g0Torquato(phiEff(alpha, phiMin_), phic_, phif_, deltaPhiReg_);
}


bool Foam::kineticTheoryModels::radialModels::Torquato::read()
{
    readCoeffs();
    return true;
}


// ************************************************************************* //
