/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the viscosityModels of OpenFOAM v1912 (kineticTheoryModels/viscosityModel):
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
    Foam::kineticTheoryModels::viscosityModels::GarzoDufty

Description
    Garzo-Dufty shear viscosity in the form of Chialvo & Sundaresan (2013),
    Eqs. (2), (5), (7)-(10) (terms in GD's c*(e) neglected):

        nu = d J sqrt(Theta)            (tau = rho_s d gammaDot J sqrt(T))
        J  = (5 sqrt(pi)/96)(eta*_k + eta*_c + eta*_b)
        eta*_k = [1 - (2/5)(1+e)(1-3e) phi g0]
                /([1 - (1-e)^2/4 - (5/24)(1-e^2)] g0)
        eta*_c = (4/5)(1+e) phi g0 eta*_k
        eta*_b = (384/(25 pi))(1+e) phi^2 g0

    nu is the mixture viscosity divided by rho_s, as for the stock viscosity
    models of kineticTheory (the stress is rho_s nu 2 dev(D)); g0 comes from
    the selected radialModel, e from kineticTheoryCoeffs. phi is floored at
    phiMin (optional, in kineticTheoryCoeffs.ChialvoSundaresanCoeffs or
    kineticTheoryCoeffs; default 1e-6).

    References:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013). Physics of Fluids, 25, 070603.
        Garzo, V., Dufty, J. W. (1999). Physical Review E, 59, 5895.
    \endverbatim

SourceFiles
    GarzoDuftyViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef mktGarzoDuftyViscosity_H
#define mktGarzoDuftyViscosity_H

#include "viscosityModel.H"
#include "GarzoDuftyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                         Class GarzoDufty Declaration
\*---------------------------------------------------------------------------*/

class GarzoDufty
:
    public mkt::GarzoDuftyModel<viscosityModel>
{
public:

    //- Runtime type information
    TypeName("GarzoDufty");


    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        using mkt::GarzoDuftyModel<viscosityModel>::GarzoDuftyModel;


    //- Destructor
    virtual ~GarzoDufty() = default;


    // Member Functions

        tmp<volScalarField> nu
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

} // End namespace viscosityModels
} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
