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

Class
    Foam::kineticTheoryModels::radialModels::ChialvoSundaresan

Description
    The radial distribution function of Chialvo & Sundaresan (2013), Eq. (31):

        g0 = gCS(phi) + alpha2 phi^2/(phic(mu) - phi)^(3/2)

    with gCS the Carnahan-Starling function, Eq. (11), and phic(mu) from
    Table II (linear in mu between the nodes). g0prime is the exact analytic
    derivative (it enters pPrime, and so the alpha equation):

        g0' = dgCS/dphi + alpha2 [2 phi s^(-3/2) + (3/2) phi^2 s^(-5/2)],
        s = phic - phi.

    Regularised as in docs/model.md: above phiR = phic - deltaPhiReg, g0 is
    replaced by its tangent at phiR (finite, increasing, C1 up to phi = 1);
    phi is floored at phiMin. The kinetic theory's alphaMax and
    alphaMinFriction are not used.

    shearCorrection (beyond the paper, docs/model.md): the stock radialModel
    interface sees neither Theta nor gammaDot, so the shear ratio cannot be
    formed: this sub-model is g0 of Eq. (31) whatever the default of the
    option (without the keyword its coefficients are read as
    shearCorrection none), and an explicit "shearCorrection shearRatio" or
    "shearRatioRoughSpheres" in its ChialvoSundaresanCoeffs is refused (FatalIOError naming the keyword);
    the option acts in the RAS model ChialvoSundaresan (docs/cpp.md).

    Reference:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013).
        A modified kinetic theory for frictional granular flows in dense and
        dilute regimes.
        Physics of Fluids, 25, 070603, Eqs. (11), (31), Table II.
    \endverbatim

    Usage (in kineticTheoryCoeffs; e is read from kineticTheoryCoeffs):
    \verbatim
        radialModel     ChialvoSundaresan;
        ChialvoSundaresanCoeffs
        {
            mu          0.3;    // required
            // optional: muTable, phicTable, etasTable, alpha2, deltaPhiReg,
            // phiMin, muExtrapolation, ... (see ChialvoSundaresanCoeffs.H)
        }
    \endverbatim

SourceFiles
    ChialvoSundaresanRadial.C

\*---------------------------------------------------------------------------*/

#ifndef mktChialvoSundaresanRadial_H
#define mktChialvoSundaresanRadial_H

#include "mktRadialModel.H"
#include "ChialvoSundaresanCoeffs.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

/*---------------------------------------------------------------------------*\
                      Class ChialvoSundaresan Declaration
\*---------------------------------------------------------------------------*/

class ChialvoSundaresan
:
    public mkt::radialModel
{
    // Private data

        //- The model constants (mu, Table II, regularisation)
        ChialvoSundaresanCoeffs coeffs_;


    // Private Member Functions

        //- The coefficients dictionary read as shearCorrection none when
        //  the keyword is absent (g0 of Eq. 31 needs no rotation table)
        static dictionary tableICoeffs(const dictionary& coeffsDict);

        //- Refuse an explicit shearCorrection other than none
        void checkShearCorrection() const;


public:

    //- Runtime type information
    TypeName("ChialvoSundaresan");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        ChialvoSundaresan(const dictionary& dict);


    //- Destructor
    virtual ~ChialvoSundaresan() = default;


    // Member Functions

        //- g0 and g0', Eq. (31), at phi = max(min(alpha, 1), phiMin)
        ChialvoSundaresanClosures::Radial radial(const scalar alpha) const;

        virtual bool read();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace radialModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
