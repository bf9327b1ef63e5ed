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
    Foam::mkt::continuousPhase

Description
    The continuous phase of a granular phase in reactingMultiphaseEulerFoam
    (N phases, one multiphaseSystem), named in the RAS coefficients of the
    granular phase:

        ChialvoSundaresanCoeffs
        {
            continuousPhase air;    // required
            ...
        }

    Checked at construction (each a FatalIOError naming the keyword
    continuousPhase): missing; not one of the phases of phaseProperties; the
    granular phase itself; a phase that is itself granular (its
    turbulenceProperties.<phase> selects the RAS model ChialvoSundaresan,
    kineticTheory or phasePressure). Also refused (a FatalIOError naming
    nAlphaSubCycles in system/fvSolution): nAlphaSubCycles > 1 together with
    PIMPLE nOuterCorrectors > 1, which v1912's multiphaseSystem integrates
    wrongly (it does not restore alpha.oldTime() after sub-cycling).

    Provides what the granular-temperature equation takes from the gas:
      - K(): the drag coefficient of the pair (granular phase, continuous
        phase) [kg/m^3/s], exactly the one the solver's momentum equations
        use (the phase system's blended Kd of the pair; see the .C file for
        how it is reached);
      - U(): the continuous phase's velocity;
    and the solids fraction the closures see:
      - solidsFraction(): phi = the sum of alpha over the granular phases of
        the system (those whose RAS model is ChialvoSundaresan), >= alpha;
      - mixtureTheta(): the share-weighted granular temperature of those
        phases, Theta_mix = sum_j alpha_j Theta_j/phi, the Theta of the
        phase-pressure derivative pPrime_k (beyond the paper: its theory is for
        one material at one Theta; see the .C file and docs/cpp.md).

    Nothing else couples the granular phases: there is no collisional
    exchange of momentum or fluctuation energy between two granular phases
    (the paper's theory is for one monodisperse material); thetaExchange()
    is where such a model would add its source to the Theta equation of a
    phase, and returns no source.

SourceFiles
    mktContinuousPhase.C

\*---------------------------------------------------------------------------*/

#ifndef mktContinuousPhase_H
#define mktContinuousPhase_H

#include "phaseModel.H"
#include "volFields.H"
#include "fvMatrices.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

/*---------------------------------------------------------------------------*\
                       Class continuousPhase Declaration
\*---------------------------------------------------------------------------*/

class continuousPhase
{
    // Private data

        //- The granular phase
        const phaseModel& phase_;

        //- The name of its continuous phase
        word name_;

        //- The names of the granular phases of the system (found at the
        //  first call of solidsFraction, when every phase exists)
        mutable wordList granularPhases_;


public:

    // Static Member Functions

        //- The RAS model selected in turbulenceProperties.<phaseName>
        //  ("" for a laminar phase or without the file)
        static word RASModelName(const fvMesh& mesh, const word& phaseName);

        //- Is the RAS model one of a granular phase
        static bool isGranularModel(const word& RASModel);

        //- FatalIOError for nAlphaSubCycles > 1 with nOuterCorrectors > 1
        //  (v1912's multiphaseSystem does not restore alpha.oldTime())
        static void checkAlphaSubCycles(const fvMesh& mesh);


    // Constructors

        //- Construct from the granular phase and its RAS coefficients
        //  (reads and checks continuousPhase)
        continuousPhase(const phaseModel& phase, const dictionary& coeffDict);


    // Member Functions

        //- The continuous phase's name
        const word& name() const
        {
            return name_;
        }

        //- The continuous phase
        const phaseModel& phase() const;

        //- The drag coefficient of the pair [kg/m^3/s]
        tmp<volScalarField> K() const;

        //- The continuous phase's velocity
        tmp<volVectorField> U() const;

        //- The summed fraction of the granular phases
        tmp<volScalarField> solidsFraction() const;

        //- The names of the phases of fluid whose RAS model is
        //  ChialvoSundaresan (the granular phases the closures sum over)
        static wordList granularPhases(const phaseSystem& fluid);

        //- phi = sum of max(alpha, 0) over the named phases of fluid (an
        //  unregistered temporary named phiSolids.<group>)
        static tmp<volScalarField> solidsFraction
        (
            const phaseSystem& fluid,
            const wordList& names,
            const word& group
        );

        //- The names of the granular phases
        const wordList& granularPhases() const;

        //- The share-weighted Theta of the granular phases,
        //  sum_j max(alpha_j, 0) Theta_j/phi (phiS: the summed fraction;
        //  Theta: the calling phase's, returned itself with one granular
        //  phase and used where phi = 0)
        tmp<volScalarField> mixtureTheta
        (
            const volScalarField& phiS,
            const volScalarField& Theta
        ) const;

        //- The source of Theta of this phase from collisions with the other
        //  granular phases: none (not in the paper); the place for such a
        //  model
        tmp<fvScalarMatrix> thetaExchange(volScalarField& Theta) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mkt
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
