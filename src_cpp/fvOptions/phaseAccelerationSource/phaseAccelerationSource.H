/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the fvOptions of OpenFOAM v1912 (src/fvOptions,
    buoyancyForce):
    Copyright (C) 2015-2017 OpenFOAM Foundation
    Copyright (C) 2018 OpenCFD Ltd.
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
    Foam::fv::phaseAccelerationSource

Description
    A body force rho*a (alpha*rho*a in a phase momentum equation of the
    Euler-Euler solvers) with a constant acceleration vector a given in the
    dictionary, independent of the gravity field constant/g.

    Why: in twoPhaseEulerFoam the mixture part of gravity, rho_mix*g, is
    carried by p_rgh = p - rho_mix*g.h. On a cyclic pair p_rgh is periodic,
    so a gravity component along the periodic direction only acts as the
    buoyancy alpha_i*(rho_i - rho_mix)*g on each phase: the net force on the
    mixture along the cyclic direction is zero, and a periodic chute with a
    tilted g would not be driven. The chute therefore keeps only the normal
    component of gravity in constant/g and adds the along-slope component
    with this source. The stock buoyancyForce cannot be used: it adds the
    same g that the solver already applies.

Usage (constant/fvOptions)
    \verbatim
    slopeGravity
    {
        type            phaseAcceleration;
        active          yes;
        selectionMode   all;
        phaseAccelerationCoeffs
        {
            fields          (U.particles);
            acceleration    (4.146 0 0);     // m/s^2
        }
    }
    \endverbatim

SourceFiles
    phaseAccelerationSource.C

\*---------------------------------------------------------------------------*/

#ifndef phaseAccelerationSource_H
#define phaseAccelerationSource_H

#include "fvOption.H"
#include "dimensionedVector.H"

namespace Foam
{
namespace fv
{

class phaseAccelerationSource
:
    public option
{
    // Private data

        //- The acceleration
        dimensionedVector a_;


public:

    //- Runtime type information
    TypeName("phaseAcceleration");


    // Constructors

        phaseAccelerationSource
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor
    virtual ~phaseAccelerationSource() = default;


    // Member Functions

        //- Incompressible form: eqn += a
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- Compressible form: eqn += rho*a (alpha*rho*a for a phase: the
        //  base class passes alpha*rho)
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- Re-read the coefficients
        virtual bool read(const dictionary& dict);
};


} // End namespace fv
} // End namespace Foam

#endif

// ************************************************************************* //
