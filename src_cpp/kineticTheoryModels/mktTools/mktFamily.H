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

Description
    The solver-family specific bits of the plug-in, selected by the build:

      MKT_FAMILY_TWOPHASEEULERFOAM          -> libmktKineticTheoryModels.so
          (twoPhaseEulerFoam; phase system compressibleTwoPhaseSystem, stock
          turbulence library libphaseCompressibleTurbulenceModels.so)
      MKT_FAMILY_REACTINGTWOPHASEEULERFOAM  -> libmktReactingKineticTheoryModels.so
          (reactingTwoPhaseEulerFoam; phase system reactingTwoPhaseSystem,
          stock turbulence library libtwoPhaseReactingTurbulenceModels.so)
      MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM
                                -> libmktMultiphaseKineticTheoryModels.so
          (reactingMultiphaseEulerFoam, N phases; phase system
          reactingMultiphaseSystem, stock turbulence library
          libmultiphaseReactingTurbulenceModels.so, which has no kinetic
          theory: the library carries the stock sub-models itself; the
          drag partner is the named continuousPhase, mktContinuousPhase.H)

    Both families use the same class names (phaseModel, twoPhaseSystem,
    kineticTheoryModels::radialModel, ...) with different layouts, so one
    library serves only its own family.

    Provides
      - mkt::dragCoeff(phase): the drag coefficient K [kg/m^3/s] between the
        phase and the other phase (twoPhaseEulerFoam: looked up through the
        phase system; reacting: the blended coefficient Kd());
      - mkt::otherPhaseU(phase): the other phase's velocity;
      - MKT_FAMILY_NAME: a string for messages.

\*---------------------------------------------------------------------------*/

#ifndef mktFamily_H
#define mktFamily_H

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM) \
  + defined(MKT_FAMILY_REACTINGTWOPHASEEULERFOAM) \
  + defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM) > 1
    #error "mkt: define only one of the solver family macros"
#endif

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    #define MKT_FAMILY_NAME "twoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGTWOPHASEEULERFOAM)
    #define MKT_FAMILY_NAME "reactingTwoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    #define MKT_FAMILY_NAME "reactingMultiphaseEulerFoam"
#else
    #error "mkt: define MKT_FAMILY_TWOPHASEEULERFOAM or MKT_FAMILY_REACTINGTWOPHASEEULERFOAM"
#endif

#if defined(mktFamily_WithPhaseSystem) \
 && defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)

// N phases: the drag partner is named by the granular phase
#include "mktContinuousPhase.H"

#elif defined(mktFamily_WithPhaseSystem)

#include "twoPhaseSystem.H"
#include "phaseModel.H"

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    #include "dragModel.H"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

//- The two-phase system of the phase
inline const twoPhaseSystem& fluid(const phaseModel& phase)
{
    return refCast<const twoPhaseSystem>(phase.fluid());
}

//- Drag coefficient K between the phase and the other phase [kg/m^3/s]
inline tmp<volScalarField> dragCoeff(const phaseModel& phase)
{
#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    const twoPhaseSystem& f = fluid(phase);
    return f.lookupSubModel<dragModel>(phase, f.otherPhase(phase)).K();
#else
    return fluid(phase).Kd();
#endif
}

//- Velocity of the other phase
inline tmp<volVectorField> otherPhaseU(const phaseModel& phase)
{
    return tmp<volVectorField>(fluid(phase).otherPhase(phase).U());
}

} // End namespace mkt
} // End namespace Foam

#endif // mktFamily_WithPhaseSystem

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
