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

\*---------------------------------------------------------------------------*/

#include "phasePressureSecant.H"
#include "ChialvoSundaresanModel.H"
#include "linear.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(phasePressureSecant, 0);

    surfaceInterpolationScheme<scalar>::
        addMeshConstructorToTable<phasePressureSecant>
        addphasePressureSecantscalarMeshConstructorToTable_;

    surfaceInterpolationScheme<scalar>::
        addMeshFluxConstructorToTable<phasePressureSecant>
        addphasePressureSecantscalarMeshFluxConstructorToTable_;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::word Foam::phasePressureSecant::readPhaseName
(
    const fvMesh& mesh,
    Istream& is
)
{
    if (is.eof())
    {
        FatalIOErrorInFunction(is)
            << "interpolation scheme phasePressureSecant: missing the "
            << "granular phase's name (e.g. phasePressureSecant particles) "
            << "in " << mesh.time().system()/"fvSchemes" << nl
            << exit(FatalIOError);
    }
    return word(is);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::phasePressureSecant::phasePressureSecant
(
    const fvMesh& mesh,
    Istream& is
)
:
    surfaceInterpolationScheme<scalar>(mesh),
    phaseName_(readPhaseName(mesh, is))
{}


Foam::phasePressureSecant::phasePressureSecant
(
    const fvMesh& mesh,
    const surfaceScalarField&,
    Istream& is
)
:
    surfaceInterpolationScheme<scalar>(mesh),
    phaseName_(readPhaseName(mesh, is))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::phasePressureSecant::weights
(
    const volScalarField&
) const
{
    return this->mesh().surfaceInterpolation::weights();
}


Foam::tmp<Foam::surfaceScalarField> Foam::phasePressureSecant::interpolate
(
    const volScalarField& vf
) const
{
    const fvMesh& mesh = this->mesh();
    const word modelName
    (
        IOobject::groupName(turbulenceModel::propertiesName, phaseName_)
    );
    const RASModels::ChialvoSundaresanModel* modelPtr =
        mesh.findObject<RASModels::ChialvoSundaresanModel>(modelName);

    if (!modelPtr)
    {
        FatalErrorInFunction
            << "interpolation scheme phasePressureSecant " << phaseName_
            << " (for " << vf.name() << "): phase " << phaseName_
            << " has no ChialvoSundaresan RAS model (" << modelName
            << " not found); the scheme interpolates that model's pPrime"
            << nl << exit(FatalError);
    }
    const word pPrimeName(IOobject::groupName("pPrime", phaseName_));
    if
    (
        vf.dimensions() != dimPressure
     || vf.name().find(pPrimeName) == std::string::npos
    )
    {
        FatalErrorInFunction
            << "interpolation scheme phasePressureSecant " << phaseName_
            << ": " << vf.name() << " (dimensions " << vf.dimensions()
            << ") is not " << pPrimeName << " " << dimPressure
            << " or a sum with it; select the scheme for "
            << "interpolate(pPrime." << phaseName_ << ") (faceMomentum yes) "
            << "only" << nl << exit(FatalError);
    }

    if (vf.name() == pPrimeName)
    {
        return modelPtr->pPrimeSecant();
    }

    // pPrime plus another field (D + pPrime of twoPhaseEulerFoam): that
    // field linear, pPrime as the secant
    return
        linearInterpolate(vf)
      + modelPtr->pPrimeSecant()
      - linearInterpolate(modelPtr->pPrime());
}


// ************************************************************************* //
