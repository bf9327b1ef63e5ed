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
    Foam::dragModels::SyamlalSolidSolid

Description
    The momentum exchange between two granular phases of different sizes
    (Syamlal 1987), as a drag model of the pair (phase1 and phase2) of
    reactingMultiphaseEulerFoam's phase system:

        K = 3 (1 + e)(pi/2 + Cf pi^2/8) alpha1 rho1 alpha2 rho2 (d1 + d2)^2
            g0_12 |U1 - U2| / (2 pi (rho1 d1^3 + rho2 d2^3))       [kg/m^3/s]

    with the binary contact value of Lebowitz (1964), as Syamlal uses it,

        g0_12 = 1/eps + 3 d1 d2/((d1 + d2) eps^2) sum_k alpha_k/d_k,
        eps   = 1 - phi,  phi = sum_k alpha_k over the granular phases k.

    Beyond the paper: Chialvo & Sundaresan (2013) is a theory of one
    monodisperse material, with no exchange between solid phases. Without
    one, two sizes pass through each other freely (binaryFluidisedBed;
    docs/cpp.md, "What is and is not coupled between solid phases"). Only
    momentum is exchanged: the power K |U1 - U2|^2 dissipated by this force
    is not returned to any Theta equation (mkt::continuousPhase::thetaExchange
    stays where a collisional energy exchange would go).

    Selected for a pair of granular phases with no continuous phase between
    them (the blending method gives the pair's (phase1 and phase2) model the
    weight 1 when neither phase is the blending's continuousPhase):

        drag
        (
            (small and large)
            {
                type    SyamlalSolidSolid;
                e       0.9;    // restitution between the two, in (0, 1]
                Cf      0;      // friction coefficient, >= 0 (default 0)
            }
        );

    Checked at construction (FatalIOError): e, Cf out of range; a phase of
    the pair that is not granular (its turbulenceProperties.<phase> selects
    none of the RAS models ChialvoSundaresan, kineticTheory, phasePressure).
    The granular phases k of phi and of the sum are the phases of the system
    with such a RAS model. eps is floored at epsMin = 1e-3 (a regularisation:
    the packing limit of the solver keeps phi below 1 - epsMin in practice).

    Reference:
    \verbatim
        Syamlal, M. (1987).
        The particle-particle drag term in a multiparticle model of
        fluidization.
        Topical report DOE/MC/21353-2373, US Department of Energy.

        Lebowitz, J. L. (1964).
        Exact solution of generalized Percus-Yevick equation for a mixture
        of hard spheres.
        Physical Review 133, A895.
    \endverbatim

SourceFiles
    SyamlalSolidSolid.C

\*---------------------------------------------------------------------------*/

#ifndef SyamlalSolidSolid_H
#define SyamlalSolidSolid_H

#include "dragModel.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class phasePair;

namespace dragModels
{

/*---------------------------------------------------------------------------*\
                      Class SyamlalSolidSolid Declaration
\*---------------------------------------------------------------------------*/

class SyamlalSolidSolid
:
    public dragModel
{
    // Private data

        //- Restitution coefficient between the two phases
        const scalar e_;

        //- Friction coefficient between the two phases
        const scalar Cf_;

        //- The granular phases of the system (phi and the Lebowitz sum)
        wordList granularPhases_;


public:

    //- Runtime type information
    TypeName("SyamlalSolidSolid");


    // Static data

        //- Floor of the gas fraction eps = 1 - phi in g0_12
        static const scalar epsMin;


    // Constructors

        //- Construct from a dictionary and a phase pair
        SyamlalSolidSolid
        (
            const dictionary& dict,
            const phasePair& pair,
            const bool registerObject
        );


    //- Destructor
    virtual ~SyamlalSolidSolid() = default;


    // Member Functions

        //- Not defined for a pair of solid phases (FatalError)
        virtual tmp<volScalarField> CdRe() const;

        //- The binary contact value g0_12
        tmp<volScalarField> g0() const;

        //- The momentum exchange coefficient K [kg/m^3/s]
        virtual tmp<volScalarField> K() const;

        //- K interpolated to the faces (face-momentum equations)
        virtual tmp<surfaceScalarField> Kf() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dragModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
