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
    The one loop idiom of the plug-in: a closure evaluated element by element
    on volFields, on the cells and on the faces of every patch.

      mkt::forEach(where, op, f0, f1, ...)
          op(f0[i], f1[i], ...) for every cell i and, with where =
          mkt::cellsAndFaces, for every face i of every patch (the arguments'
          patch values, as field algebra would give them). Fields passed
          non-const are passed to op by reference and may be written (the
          outputs); const fields are read. Fields of any type (scalar,
          symmTensor, ...) may be mixed.

      mkt::fieldMap(name, dims, op, f0, f1, ...)
          a new volScalarField (calculated patches) res with
          res[i] = op(f0[i], f1[i], ...) on the cells and on every patch face.

    The same on surfaceFields (all arguments surfaceFields): forEach runs
    over the internal faces and, with cellsAndFaces, the faces of every
    patch; mkt::sideValues(vf) gives the owner and the neighbour cell's
    values of vf on every face (across couplings on coupled patches), and
    mkt::faceMean(vf) their mean, so that a closure of the two cells of a
    face is a forEach on faces.

    Writing a patch value by reference bypasses the patch type: write only
    into calculated fields on cellsAndFaces (results and diagnostics), and
    use mkt::cells plus correctBoundaryConditions() for a field with
    boundary conditions.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef mktFieldMap_H
#define mktFieldMap_H

#include "volFields.H"
#include "surfaceFields.H"
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

//- Where an evaluation runs
enum where
{
    cells,              //!< the cells only
    cellsAndFaces       //!< the cells and the faces of every patch
};


namespace detail
{

//- The cells' values (patchi < 0) or the faces' values of patch patchi
template<class Type>
inline const Field<Type>& part
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const label patchi
)
{
    return patchi < 0 ? f.primitiveField() : f.boundaryField()[patchi];
}

//- The same, writable
template<class Type>
inline Field<Type>& part
(
    GeometricField<Type, fvPatchField, volMesh>& f,
    const label patchi
)
{
    if (patchi < 0)
    {
        return f.primitiveFieldRef();
    }
    return f.boundaryFieldRef()[patchi];
}

//- The internal faces' values (patchi < 0) or those of patch patchi
template<class Type>
inline const Field<Type>& part
(
    const GeometricField<Type, fvsPatchField, surfaceMesh>& f,
    const label patchi
)
{
    return patchi < 0 ? f.primitiveField() : f.boundaryField()[patchi];
}

//- The same, writable
template<class Type>
inline Field<Type>& part
(
    GeometricField<Type, fvsPatchField, surfaceMesh>& f,
    const label patchi
)
{
    if (patchi < 0)
    {
        return f.primitiveFieldRef();
    }
    return f.boundaryFieldRef()[patchi];
}

//- op(parts[i]...) for i < n
template<class Op, class... Parts>
inline void apply(const label n, const Op& op, Parts&... parts)
{
    for (label i = 0; i < n; ++i)
    {
        op(parts[i]...);
    }
}

//- res = op(args...)
template<class Op>
struct assign
{
    const Op& op;

    template<class... Args>
    void operator()(scalar& res, const Args&... args) const
    {
        res = op(args...);
    }
};

} // End namespace detail


//- op(f0[i], fs[i]...) on the cells (surfaceFields: the internal faces)
//  and, with cellsAndFaces, on the faces of every patch
template<class Op, class Field0, class... Fields>
void forEach(const where w, const Op& op, Field0& f0, Fields&... fs)
{
    detail::apply
    (
        detail::part(f0, -1).size(),
        op,
        detail::part(f0, -1),
        detail::part(fs, -1)...
    );

    if (w == cellsAndFaces)
    {
        forAll(f0.boundaryField(), patchi)
        {
            detail::apply
            (
                f0.boundaryField()[patchi].size(),
                op,
                detail::part(f0, patchi),
                detail::part(fs, patchi)...
            );
        }
    }
}


//- A new volScalarField res = op(f0, fs...), element by element on the cells
//  and on every patch face
template<class Op, class... Fields>
tmp<volScalarField> fieldMap
(
    const word& name,
    const dimensionSet& dims,
    const Op& op,
    const volScalarField& f0,
    const Fields&... fs
)
{
    tmp<volScalarField> tres(volScalarField::New(name, f0.mesh(), dims));

    forEach(cellsAndFaces, detail::assign<Op>{op}, tres.ref(), f0, fs...);

    return tres;
}


//- The values of vf on the two sides of every face, as surfaceFields
//  (first: the owner cell's; second: the neighbour cell's; on a coupled
//  patch the cell inside and the cell across the coupling; on the other
//  patches both are the patch value), from one evaluated copy of vf
inline std::pair<tmp<surfaceScalarField>, tmp<surfaceScalarField>>
sideValues(const volScalarField& vf)
{
    const fvMesh& mesh = vf.mesh();

    // A copy with constraint patches only, evaluated, so that its coupled
    // patches hold the cells across the coupling
    volScalarField cf
    (
        volScalarField::New
        (
            vf.name() + "Coupled",
            mesh,
            dimensioned<scalar>("zero", vf.dimensions(), 0)
        )
    );
    cf.primitiveFieldRef() = vf.primitiveField();
    cf.correctBoundaryConditions();

    std::pair<tmp<surfaceScalarField>, tmp<surfaceScalarField>> res;
    for (const label side : {0, 1})
    {
        tmp<surfaceScalarField> tside
        (
            surfaceScalarField::New
            (
                vf.name() + (side == 0 ? "Owner" : "Neighbour"),
                mesh,
                dimensioned<scalar>("zero", vf.dimensions(), 0)
            )
        );
        surfaceScalarField& sf = tside.ref();

        const labelUList& cellOf = side == 0 ? mesh.owner() : mesh.neighbour();
        scalarField& si = sf.primitiveFieldRef();
        forAll(si, facei)
        {
            si[facei] = vf[cellOf[facei]];
        }

        forAll(sf.boundaryField(), patchi)
        {
            const fvPatchScalarField& pc = cf.boundaryField()[patchi];
            scalarField& sp = sf.boundaryFieldRef()[patchi];
            if (pc.coupled())
            {
                sp = side == 0
                   ? pc.patchInternalField()
                   : pc.patchNeighbourField();
            }
            else
            {
                sp = vf.boundaryField()[patchi];
            }
        }

        (side == 0 ? res.first : res.second) = tside;
    }

    return res;
}


//- The mean of the two sides' values of vf on every face (sideValues)
inline tmp<surfaceScalarField> faceMean(const volScalarField& vf)
{
    const auto s = sideValues(vf);
    return 0.5*(s.first() + s.second());
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mkt
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
