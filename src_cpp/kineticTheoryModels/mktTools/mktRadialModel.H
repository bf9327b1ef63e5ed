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

Class
    Foam::mkt::radialModel

Description
    What the plug-in's radial models (radialModels::ChialvoSundaresan,
    radialModels::Torquato) share: g0 and g0prime of the stock radialModel
    interface, evaluated cell by cell and face by face from one scalar
    function radial(alpha) = {g0, g0'} of the derived model (which floors
    and regularises phi itself). The fields are named g0<type> and
    g0prime<type>. The kinetic theory's alphaMinFriction and alphaMax are
    not used: the packing limit is the model's own.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef mktRadialModel_H
#define mktRadialModel_H

#include "radialModel.H"
#include "ChialvoSundaresanClosures.H"
#include "mktFieldMap.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

/*---------------------------------------------------------------------------*\
                         Class radialModel Declaration
\*---------------------------------------------------------------------------*/

class radialModel
:
    public kineticTheoryModels::radialModel
{
    typedef ChialvoSundaresanClosures::Radial Radial;

    //- One part (g0 or g0prime) of radial(alpha) as a field
    tmp<volScalarField> map
    (
        const word& name,
        const volScalarField& alpha,
        double Radial::*part
    ) const
    {
        return
            mkt::fieldMap
            (
                name + type(),
                dimless,
                [this, part](scalar a) { return radial(a).*part; },
                alpha
            );
    }


public:

    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        using kineticTheoryModels::radialModel::radialModel;


    //- Destructor
    virtual ~radialModel() = default;


    // Member Functions

        //- g0 and its derivative at the (unfloored) phase fraction alpha
        virtual Radial radial(const scalar alpha) const = 0;

        tmp<volScalarField> g0
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const
        {
            return map("g0", alpha, &Radial::g0);
        }

        tmp<volScalarField> g0prime
        (
            const volScalarField& alpha,
            const dimensionedScalar& alphaMinFriction,
            const dimensionedScalar& alphaMax
        ) const
        {
            return map("g0prime", alpha, &Radial::g0prime);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mkt
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
