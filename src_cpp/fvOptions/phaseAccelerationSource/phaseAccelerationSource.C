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

\*---------------------------------------------------------------------------*/

#include "phaseAccelerationSource.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(phaseAccelerationSource, 0);
    addToRunTimeSelectionTable(option, phaseAccelerationSource, dictionary);
}
}


Foam::fv::phaseAccelerationSource::phaseAccelerationSource
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    a_("acceleration", dimAcceleration, Zero)
{
    read(dict);
}


void Foam::fv::phaseAccelerationSource::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += a_;
}


void Foam::fv::phaseAccelerationSource::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho*a_;
}


bool Foam::fv::phaseAccelerationSource::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }

    coeffs_.readEntry("fields", fieldNames_);
    applied_.setSize(fieldNames_.size(), false);

    a_.value() = coeffs_.get<vector>("acceleration");

    Info<< "    phaseAcceleration " << name_ << ": fields " << fieldNames_
        << ", acceleration " << a_.value() << " m/s^2" << endl;

    return true;
}


// ************************************************************************* //
