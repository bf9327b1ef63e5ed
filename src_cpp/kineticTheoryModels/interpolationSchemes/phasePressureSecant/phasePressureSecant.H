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
    Foam::phasePressureSecant

Description
    The face value of the particle-pressure derivative pPrime as the secant
    of the particle pressure between the face's two cells, for the
    Euler-Euler solvers' phase-pressure term (beyond the paper).

    The solvers apply the particle pressure p of the ChialvoSundaresan model
    (Chialvo & Sundaresan 2013, Eqs. 1, 4, plus the enduring-contact part) as
    the face force -pPrime_f snGrad(alpha) |Sf| with pPrime_f =
    interpolate(pPrime): where pPrime is steep (near phi_c, at a frictional
    front) that is not the face difference of p, and summed over a column it
    does not telescope. Selected for the interpolation of pPrime in
    fvSchemes, this scheme returns instead the secant
        (p(phi_N) - p(phi_P))/(phi_N - phi_P)
    at the face's Theta and gammaDot (ChialvoSundaresanModel::pPrimeSecant),
    so that pPrime_f snGrad(alpha) = snGrad(p) at those on every face.
    Measured effect (docs/cpp.md): none that matters in the 1-D chute; in
    binaryFluidisedBed unstable at the tutorial's time step from some states
    and no closer to Delta p = W; no tutorial selects it.

    Usage (fvSchemes), with the phase's name as the argument:
    \verbatim
    interpolationSchemes
    {
        default                         linear;
        // reactingTwoPhaseEulerFoam, reactingMultiphaseEulerFoam
        // (faceMomentum yes): interpolate(pPrime.<phase>)
        interpolate(pPrime.particles)   phasePressureSecant particles;
        // twoPhaseEulerFoam (faceMomentum yes) interpolates D + pPrime:
        "interpolate\(.*pPrime\.particles.*\)" phasePressureSecant particles;
    }
    \endverbatim

    A field that is pPrime plus another field of the same dimensions (the
    turbulent-dispersion D of twoPhaseEulerFoam) gets linear(field) plus
    the secant minus linear(pPrime); fields of other dimensions (the
    rAU pPrime of the cell-momentum solvers, faceMomentum no) are refused.

SourceFiles
    phasePressureSecant.C

\*---------------------------------------------------------------------------*/

#ifndef phasePressureSecant_H
#define phasePressureSecant_H

#include "surfaceInterpolationScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class phasePressureSecant Declaration
\*---------------------------------------------------------------------------*/

class phasePressureSecant
:
    public surfaceInterpolationScheme<scalar>
{
    // Private data

        //- The granular phase whose pPrime is interpolated
        const word phaseName_;


    // Private Member Functions

        //- Read the phase's name from the scheme's arguments
        static word readPhaseName(const fvMesh& mesh, Istream& is);

        //- No copy construct
        phasePressureSecant(const phasePressureSecant&) = delete;

        //- No copy assignment
        void operator=(const phasePressureSecant&) = delete;


public:

    //- Runtime type information
    TypeName("phasePressureSecant");


    // Constructors

        //- Construct from mesh and Istream (the phase's name)
        phasePressureSecant(const fvMesh& mesh, Istream& is);

        //- Construct from mesh, faceFlux and Istream
        phasePressureSecant
        (
            const fvMesh& mesh,
            const surfaceScalarField& faceFlux,
            Istream& is
        );


    // Member Functions

        //- The linear weights (for the parts that are not pPrime)
        virtual tmp<surfaceScalarField> weights
        (
            const volScalarField& vf
        ) const;

        using surfaceInterpolationScheme<scalar>::interpolate;

        //- The face values: the secant of p for pPrime
        virtual tmp<surfaceScalarField> interpolate
        (
            const volScalarField& vf
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
