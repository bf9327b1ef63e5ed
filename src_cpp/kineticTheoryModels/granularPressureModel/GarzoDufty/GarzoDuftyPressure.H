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

Class
    Foam::kineticTheoryModels::granularPressureModels::GarzoDufty

Description
    Garzo-Dufty granular pressure, Chialvo & Sundaresan (2013), Eqs. (1), (4):

        p      = rho_s H Theta,     H = phi [1 + 2(1 + e) phi g0]
        coeff  = rho_s H
        coeff' = rho_s dH/dphi = rho_s [1 + 4(1+e) phi g0 + 2(1+e) phi^2 g0']

    with the exact derivative (g0' from the selected radialModel). e comes
    from kineticTheoryCoeffs; phi is floored at phiMin (optional, default
    1e-6).

    Reference:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013). Physics of Fluids, 25, 070603.
    \endverbatim

SourceFiles
    GarzoDuftyPressure.C

\*---------------------------------------------------------------------------*/

#ifndef mktGarzoDuftyPressure_H
#define mktGarzoDuftyPressure_H

#include "granularPressureModel.H"
#include "GarzoDuftyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace granularPressureModels
{

/*---------------------------------------------------------------------------*\
                         Class GarzoDufty Declaration
\*---------------------------------------------------------------------------*/

class GarzoDufty
:
    public mkt::GarzoDuftyModel<granularPressureModel>
{
public:

    //- Runtime type information
    TypeName("GarzoDufty");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        using mkt::GarzoDuftyModel<granularPressureModel>::GarzoDuftyModel;


    //- Destructor
    virtual ~GarzoDufty() = default;


    // Member Functions

        tmp<volScalarField> granularPressureCoeff
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;

        tmp<volScalarField> granularPressureCoeffPrime
        (
            const volScalarField& alpha1,
            const volScalarField& g0,
            const volScalarField& g0prime,
            const volScalarField& rho1,
            const dimensionedScalar& e
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularPressureModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
