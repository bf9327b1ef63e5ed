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
    Foam::kineticTheoryModels::ChialvoSundaresanCoeffs

Description
    The constants of the Chialvo & Sundaresan (2013) modified kinetic theory,
    read and validated from a ChialvoSundaresanCoeffs dictionary.

    Reference:
    \verbatim
        Chialvo, S., Sundaresan, S. (2013).
        A modified kinetic theory for frictional granular flows in dense and
        dilute regimes.
        Physics of Fluids, 25, 070603.
    \endverbatim

    Keywords (defaults = the paper; docs/model.md, docs/cpp.md):
    \table
        Property     | Description                          | Required | Default
        e            | restitution coefficient, (0, 1]      | yes*     |
        mu           | friction coefficient, >= 0           | yes      |
        muTable      | mu nodes of Table II (increasing)    | no | (0 0.1 0.3 0.5 1)
        phicTable    | phic at the nodes, each in (0, 1)    | no | (0.636 0.613 0.596 0.587 0.581)
        etasTable    | etas at the nodes, each >= 0         | no | (0.105 0.268 0.357 0.382 0.405)
        I0           | Eq. (41), > 0                        | no | 0.2
        alpha        | Eqs. (40), (49), >= 0                | no | 0.36
        alpha1       | Eq. (30), >= 0                       | no | 0.06
        alpha2       | Eq. (31), >= 0                       | no | 0.58
        fA, fB       | f(mu) = fA mu exp(-fB mu), Eq. (23)  | no | 1.5, 3
        psiA, psiB, psiC | psi, Eq. (32), >= 0               | no | 0.3, 2/3, 8
        chiExponent  | exponent in chi, Eq. (41), > 0       | no | 1.5
        deltaPhiReg  | dense regularisation, (0, min phic)  | no | 1e-3
        phiMin       | floor of phi, (0, 0.01]              | no | 1e-6
        gammaDotMin  | floor of gammaDot in nuYield [1/s]   | no | 1e-6
        muExtrapolation | error | clamp                     | no | error
        shearCorrection | none, shearRatio, shearRatioRoughSpheres (beyond the paper) | no | shearRatio
        rotationTable | { e; mu; rho (...); aT (...); aR (...); } | with shearRatioRoughSpheres |
    \endtable
    (*) inside stock kineticTheory, e is read from kineticTheoryCoeffs.

    shearCorrection (beyond the paper; docs/model.md, "Unsheared states:
    shearCorrection shearRatio (beyond the paper)"; docs/cpp.md): none is
    Table I as printed; shearRatio weights the shear-induced parts of Table I
    (the alpha2 term of g0, deltaGamma - 1, the quasi-static chi) by the
    shear ratio r = gammaDot d/sqrt(T/M), exactly Table I wherever r >= 1.
    Its default is ChialvoSundaresanClosures::shearCorrectionDefault
    (ChialvoSundaresanClosures.H), the one place where it is defined.
    shearRatioRoughSpheres (docs/model.md, "Unsheared states with spin") is
    shearRatio with the isotropic part of the dissipation from the
    two-temperature theory of rough spheres, a_T(Theta_r/Theta) with the
    real e, and a transported rotational temperature Theta_r; it reads the
    factors a_T, a_R of the particles' e and mu from rotationTable (written
    by `mkt tables --rotation`; its e and mu must equal the model's).

    Between the nodes of Table II, phic(mu) and etas(mu) are interpolated
    linearly in mu (the rule of docs/model.md and of python/mkt/params.py).

    Every invalid value stops the run with a FatalIOError that names the
    keyword, the value, the valid range and the dictionary file (the readers
    of mktKeywords.H).

SourceFiles
    ChialvoSundaresanCoeffs.C

\*---------------------------------------------------------------------------*/

#ifndef ChialvoSundaresanCoeffs_H
#define ChialvoSundaresanCoeffs_H

#include "dictionary.H"
#include "scalarList.H"
#include "dimensionedScalar.H"
#include "Enum.H"
#include "ChialvoSundaresanClosures.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{

/*---------------------------------------------------------------------------*\
                   Class ChialvoSundaresanCoeffs Declaration
\*---------------------------------------------------------------------------*/

class ChialvoSundaresanCoeffs
{
public:

    //- Behaviour for mu outside the table (keyword muExtrapolation)
    enum class muExtrapolationType
    {
        error,          //!< stop with a FatalIOError
        clamp           //!< use the end values of the table
    };

    //- The names of muExtrapolationType
    static const Enum<muExtrapolationType> muExtrapolationNames;

    //- The conductivity correction deltaLambda (keyword
    //  conductivityCorrection of the RAS model)
    enum class conductivityCorrectionType
    {
        none,           //!< deltaLambda = 1
        deltaTau        //!< deltaLambda = deltaTau
    };

    //- The names of conductivityCorrectionType
    static const Enum<conductivityCorrectionType> conductivityCorrectionNames;

    //- The shear correction (keyword shearCorrection; beyond the paper)
    typedef ChialvoSundaresanClosures::ShearCorrection shearCorrectionType;

    //- The names of shearCorrectionType
    static const Enum<shearCorrectionType> shearCorrectionNames;


private:

    // Private data

        //- mu nodes of Table II
        scalarList muTable_;

        //- phic at the nodes
        scalarList phicTable_;

        //- etas at the nodes
        scalarList etasTable_;

        //- Behaviour for mu outside the table
        muExtrapolationType muExtrapolation_;

        //- Floor of the shear rate in the yield viscosity
        dimensionedScalar gammaDotMin_;

        //- The constants with mu resolved
        ChialvoSundaresanClosures::Constants constants_;


    // Private Member Functions

        //- Linear interpolation in the table (the rule of params.py)
        static scalar interpolate
        (
            const scalarList& x,
            const scalarList& y,
            const scalar xi
        );

        //- Read the rotationTable sub-dictionary into the constants
        //  (shearCorrection shearRatioRoughSpheres)
        void readRotationTable(const dictionary& dict);


public:

    //- Runtime type information (for messages)
    ClassName("ChialvoSundaresanCoeffs");


    // Constructors

        //- Construct from the ChialvoSundaresanCoeffs dictionary and the
        //  dictionary that holds e (the same one for the RAS model,
        //  kineticTheoryCoeffs inside stock kineticTheory)
        ChialvoSundaresanCoeffs
        (
            const dictionary& coeffs,
            const dictionary& eDict
        );


    // Member Functions

        //- Re-read and validate
        void read(const dictionary& coeffs, const dictionary& eDict);

        //- The constants (Table II resolved at mu)
        const ChialvoSundaresanClosures::Constants& constants() const
        {
            return constants_;
        }

        //- phic(mu) of the table (the current mu)
        scalar phic() const
        {
            return constants_.phic;
        }

        //- etas(mu) of the table (the current mu)
        scalar etas() const
        {
            return constants_.etas;
        }

        //- phic at mu (mu checked against the table)
        scalar phic(const dictionary& dict, const scalar mu) const;

        //- Read the conductivity correction (keyword conductivityCorrection
        //  of dict, none | deltaTau, default none)
        void readConductivityCorrection(const dictionary& dict);

        //- The conductivity correction
        conductivityCorrectionType conductivityCorrection() const
        {
            return
                constants_.deltaLambdaTau
              ? conductivityCorrectionType::deltaTau
              : conductivityCorrectionType::none;
        }

        //- Whether the model carries the rotational temperature Theta_r
        //  (shearCorrection shearRatioRoughSpheres)
        bool rotation() const
        {
            return
                constants_.shearCorrection
             == shearCorrectionType::shearRatioRoughSpheres;
        }

        //- The shear correction (keyword shearCorrection)
        shearCorrectionType shearCorrection() const
        {
            return constants_.shearCorrection;
        }

        //- Write the constants in dictionary form
        void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace kineticTheoryModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
