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

#include "ChialvoSundaresanRadial.H"
#include "mktFamily.H"
#include "mktKeywords.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{
    defineTypeNameAndDebug(ChialvoSundaresan, 0);

    addToRunTimeSelectionTable
    (
        radialModel,
        ChialvoSundaresan,
        dictionary
    );
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::radialModels::ChialvoSundaresan::ChialvoSundaresan
(
    const dictionary& dict
)
:
    mkt::radialModel(dict),
    coeffs_(tableICoeffs(dict.subDict(typeName + "Coeffs")), dict)
{
    checkShearCorrection();
    Info<< "    ChialvoSundaresan radial model (" MKT_FAMILY_NAME "):" << nl;
    coeffs_.write(Info);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::dictionary
Foam::kineticTheoryModels::radialModels::ChialvoSundaresan::tableICoeffs
(
    const dictionary& coeffsDict
)
{
    // This sub-model is g0 of Eq. (31) whatever the library's default
    // shearCorrection: without the keyword it reads the coefficients as
    // shearCorrection none (so no rotation table is built for it); an explicit
    // value other than none is refused by checkShearCorrection
    dictionary d(coeffsDict);
    if (!d.found("shearCorrection", keyType::LITERAL))
    {
        d.add("shearCorrection", word("none"));
    }
    return d;
}


void Foam::kineticTheoryModels::radialModels::ChialvoSundaresan::
checkShearCorrection() const
{
    // The stock radialModel interface (g0(alpha, alphaMinFriction, alphaMax))
    // sees neither Theta nor gammaDot, so the shear ratio of shearCorrection
    // shearRatio cannot be formed here: this sub-model is g0 of Eq. (31)
    // always, and an explicit shearRatio is refused rather than ignored
    const dictionary& coeffsDict = dict_.subDict(typeName + "Coeffs");
    if
    (
        coeffsDict.found("shearCorrection", keyType::LITERAL)
     && coeffs_.shearCorrection()
     != ChialvoSundaresanCoeffs::shearCorrectionType::none
    )
    {
        mkt::fatalKeyword
        (
            coeffsDict,
            "shearCorrection",
            "shearCorrection "
          + ChialvoSundaresanCoeffs::shearCorrectionNames
            [
                coeffs_.shearCorrection()
            ]
          + " needs Theta and gammaDot of the cell, which the radial model"
            " interface of stock kineticTheory does not see; valid here:"
            " (none) (g0 of Eq. (31)); use the RAS model ChialvoSundaresan"
            " for (none shearRatio shearRatioRoughSpheres)"
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::ChialvoSundaresanClosures::Radial
Foam::kineticTheoryModels::radialModels::ChialvoSundaresan::radial
(
    const scalar alpha
) const
{
    using namespace ChialvoSundaresanClosures;
    const Constants& c = coeffs_.constants();

    return
        g0ChialvoSundaresan
        (
            phiEff(alpha, c.phiMin), c.phic, c.alpha2, c.deltaPhiReg
        );
}


bool Foam::kineticTheoryModels::radialModels::ChialvoSundaresan::read()
{
    coeffs_.read(dict_.subDict(typeName + "Coeffs"), dict_);
    checkShearCorrection();
    return true;
}


// ************************************************************************* //
