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
    Foam::dragModels::GidaspowErgunWenYuSummed

Description
    The gas-solid drag of Gidaspow (1994) -- Ergun's packed-bed correlation
    below a gas fraction of 0.8, Wen and Yu's above -- with the gas fraction
    of both parts taken as the continuous phase's alpha_c, for a granular
    phase of reactingMultiphaseEulerFoam's phase system (one gas, any number
    of solid phases):

        K     = 0.75 CdRe max(alpha_d, residualAlpha_d) rho_c nu_c/d^2
        eps   = max(alpha_c, residualAlpha_c)
        CdRe  = (4/3)(150 max(1 - alpha_c, residualAlpha_c)/eps + 1.75 Re)
                                                       (alpha_c <  0.8, Ergun)
        CdRe  = Cd(eps Re) eps Re eps^-3.65           (alpha_c >= 0.8, Wen-Yu)
        Cd Res = 24 (1 + 0.15 Res^0.687)   (Res < 1000)
               = 0.44 max(Res, residualRe)  (Res >= 1000)

    Beyond v1912: v1912's GidaspowErgunWenYu takes Ergun's gas fraction as
    alpha_c but Wen and Yu's as 1 - alpha_d (its WenYu part), which is the
    gas fraction only with a single solid phase. With n solid phases each
    phase's Wen-Yu drag then sees the voidage 1 - alpha_k instead of
    1 - phi (phi the summed solids fraction): at phi = 0.2 shared by two
    phases, (0.9/0.8)^-3.65 = 0.65 of the drag. And two identical phases
    (multiphaseFluidisedBed) do not reproduce one: their summed alpha
    leaves the one-phase bed's by 3e-6 in 10 steps, from the bed surface
    (docs/cpp.md). With one solid phase, 1 - alpha_d = alpha_c and this is
    v1912's model (tested to round-off against it).

        drag
        (
            (small in air)
            {
                type            GidaspowErgunWenYuSummed;
                residualRe      1e-3;   // > 0
                swarmCorrection { type none; }
            }
        );

    Checked at construction (FatalIOError naming the keyword): residualRe
    missing or not > 0.

    Reference:
    \verbatim
        Gidaspow, D. (1994).
        Multiphase flow and fluidization: continuum and kinetic theory
        descriptions.
        Academic press, New York.

        Enwald, H., Peirano, E., & Almstedt, A. E. (1996).
        Eulerian two-phase flow theory applied to fluidization.
        International Journal of Multiphase Flow, 22, 21-66.
        Eq. 86-87, p. 40.
    \endverbatim

SourceFiles
    GidaspowErgunWenYuSummed.C

\*---------------------------------------------------------------------------*/

#ifndef GidaspowErgunWenYuSummed_H
#define GidaspowErgunWenYuSummed_H

#include "dragModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phasePair;

namespace dragModels
{

/*---------------------------------------------------------------------------*\
                   Class GidaspowErgunWenYuSummed Declaration
\*---------------------------------------------------------------------------*/

class GidaspowErgunWenYuSummed
:
    public dragModel
{
    // Private data

        //- Floor of the particle Reynolds number above Res = 1000
        const scalar residualRe_;


public:

    //- Runtime type information
    TypeName("GidaspowErgunWenYuSummed");


    // Static data

        //- The gas fraction at which Wen-Yu takes over from Ergun
        static const scalar alphaSwitch;


    // Constructors

        //- Construct from a dictionary and a phase pair
        GidaspowErgunWenYuSummed
        (
            const dictionary& dict,
            const phasePair& pair,
            const bool registerObject
        );


    //- Destructor
    virtual ~GidaspowErgunWenYuSummed() = default;


    // Member Functions

        //- The drag coefficient times the Reynolds number
        virtual tmp<volScalarField> CdRe() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
