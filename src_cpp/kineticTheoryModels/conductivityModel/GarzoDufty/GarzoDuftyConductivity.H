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

Class
    Foam::kineticTheoryModels::conductivityModels::GarzoDufty

Description
    Garzo-Dufty pseudothermal conductivity (c* = 0), in the form used by
    established codes (e.g. MFIX's GD_99 option); mkt model sheet:

        kappa   = kappa0 kappa*
        kappa0  = (25 sqrt(pi)/128) rho_s d sqrt(Theta)
        kappa*_k = 32 [1 + (3/5) phi g0 (1+e)^2 (2e - 1)]/(g0 (1+e)(9 + 7e))
        kappa*  = kappa*_k [1 + (6/5) phi g0 (1+e)] + (256/(25 pi)) phi^2 g0 (1+e)

    For e = 1 and phi -> 0, kappa -> the Chapman-Enskog hard-sphere value
    (25 sqrt(pi)/128) rho_s d sqrt(Theta). kappa is the mixture conductivity
    [kg/m/s], as for the stock conductivity models. g0 comes from the selected
    radialModel, e from kineticTheoryCoeffs; phi is floored at phiMin
    (optional, default 1e-6). Inside stock kineticTheory the conductivity is
    not corrected (deltaLambda = 1); the RAS model ChialvoSundaresan offers
    deltaLambda = deltaTau.

    References:
    \verbatim
        Garzo, V., Dufty, J. W. (1999). Physical Review E, 59, 5895.
        Chialvo, S., Sundaresan, S. (2013). Physics of Fluids, 25, 070603.
    \endverbatim

SourceFiles
    GarzoDuftyConductivity.C

\*---------------------------------------------------------------------------*/

#ifndef mktGarzoDuftyConductivity_H
#define mktGarzoDuftyConductivity_H

#include "conductivityModel.H"
#include "GarzoDuftyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace conductivityModels
{

/*---------------------------------------------------------------------------*\
                         Class GarzoDufty Declaration
\*---------------------------------------------------------------------------*/

class GarzoDufty
:
    public mkt::GarzoDuftyModel<conductivityModel>
{
public:

    //- Runtime type information
    TypeName("GarzoDufty");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        using mkt::GarzoDuftyModel<conductivityModel>::GarzoDuftyModel;


    //- Destructor
    virtual ~GarzoDufty() = default;


    // Member Functions

        tmp<volScalarField> kappa
        (
            const volScalarField& alpha1,
            const volScalarField& Theta,
            const volScalarField& g0,
            const volScalarField& rho1,
            const volScalarField& da,
            const dimensionedScalar& e
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace conductivityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
