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
    Foam::kineticTheoryModels::radialModels::Torquato

Description
    Torquato's radial distribution function, Eq. (12) of Chialvo & Sundaresan
    (2013): Carnahan-Starling below the freezing point phif, and a pole at the
    random close packing phic above it,

        g0 = gCS(phi)                                phi <= phif
        g0 = gCS(phif)(phic - phif)/(phic - phi)     phi >  phif

    with the exact derivative. Regularised as in docs/model.md: above
    phiR = phic - deltaPhiReg, g0 is replaced by its tangent at phiR (finite,
    increasing, C1 up to phi = 1); phi is floored at phiMin.

    The kinetic theory's alphaMax and alphaMinFriction are not used: phic is
    this model's own coefficient.

    References:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013). Physics of Fluids, 25, 070603,
        Eq. (12).
        Torquato, S. (1995). Physical Review E, 51, 3170.
    \endverbatim

    Usage (in kineticTheoryCoeffs; TorquatoCoeffs is optional):
    \verbatim
        radialModel     Torquato;
        TorquatoCoeffs
        {
            phic        0.636;  // (0, 1), default 0.636 (paper, Figs. 1, 2)
            phif        0.49;   // (0, phic - deltaPhiReg), default 0.49
            deltaPhiReg 1e-3;   // (0, phic), default 1e-3
            phiMin      1e-6;   // (0, 0.01], default 1e-6
        }
    \endverbatim

SourceFiles
    TorquatoRadial.C

\*---------------------------------------------------------------------------*/

#ifndef mktTorquatoRadial_H
#define mktTorquatoRadial_H

#include "mktRadialModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace radialModels
{

/*---------------------------------------------------------------------------*\
                          Class Torquato Declaration
\*---------------------------------------------------------------------------*/

class Torquato
:
    public mkt::radialModel
{
    // Private data

        //- Random close packing
        scalar phic_;

        //- Freezing point
        scalar phif_;

        //- Start of the dense regularisation below phic
        scalar deltaPhiReg_;

        //- Floor of phi
        scalar phiMin_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();


public:

    //- Runtime type information
    TypeName("Torquato");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        Torquato(const dictionary& dict);


    //- Destructor
    virtual ~Torquato() = default;


    // Member Functions

        //- g0 and g0', Eq. (12), at phi = max(min(alpha, 1), phiMin)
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
