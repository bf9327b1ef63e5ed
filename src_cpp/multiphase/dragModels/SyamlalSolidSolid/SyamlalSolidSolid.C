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

#include "SyamlalSolidSolid.H"
#include "phasePair.H"
#include "phaseSystem.H"
#include "mktContinuousPhase.H"
#include "mktKeywords.H"
#include "mktFieldMap.H"
#include "mathematicalConstants.H"
#include "surfaceInterpolate.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dragModels
{
    defineTypeNameAndDebug(SyamlalSolidSolid, 0);
    addToRunTimeSelectionTable(dragModel, SyamlalSolidSolid, dictionary);
}
}

const Foam::scalar Foam::dragModels::SyamlalSolidSolid::epsMin = 1e-3;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dragModels::SyamlalSolidSolid::SyamlalSolidSolid
(
    const dictionary& dict,
    const phasePair& pair,
    const bool registerObject
)
:
    // no swarm correction: K and Kf are the model's own (Ki, which would use
    // one, is not defined for two solid phases)
    dragModel(pair, registerObject),
    e_
    (
        mkt::getScalar
        (
            dict,
            "e",
            mkt::range(0, false, 1, true),
            "the restitution coefficient between the phases of " + pair.name()
        )
    ),
    Cf_
    (
        mkt::getScalarOrDefault(dict, "Cf", 0, mkt::range::atLeast(0))
    ),
    granularPhases_()
{
    const fvMesh& mesh = pair.phase1().mesh();

    DynamicList<word> names;
    for (const phaseModel& p : pair.phase1().fluid().phases())
    {
        const word model(mkt::continuousPhase::RASModelName(mesh, p.name()));
        if (mkt::continuousPhase::isGranularModel(model))
        {
            names.append(p.name());
        }
    }
    granularPhases_.transfer(names);

    for (const phaseModel* p : {&pair.phase1(), &pair.phase2()})
    {
        if (!granularPhases_.found(p->name()))
        {
            FatalIOErrorInFunction(dict)
                << typeName << " of " << pair.name() << ": phase "
                << p->name() << " is not granular (turbulenceProperties."
                << p->name() << " selects none of the RAS models "
                << "ChialvoSundaresan, kineticTheory, phasePressure); "
                << typeName << " is the drag between two granular phases"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::dragModels::SyamlalSolidSolid::CdRe() const
{
    FatalErrorInFunction
        << typeName << " of " << pair_.name() << ": a drag coefficient CdRe "
        << "is not defined between two solid phases (a turbulent dispersion "
        << "model of this pair would need one)"
        << exit(FatalError);

    return pair_.phase1();
}


Foam::tmp<Foam::volScalarField>
Foam::dragModels::SyamlalSolidSolid::g0() const
{
    const fvMesh& mesh = pair_.phase1().mesh();
    const phaseSystem::phaseModelList& phases = pair_.phase1().fluid().phases();

    // phi = sum_k alpha_k (mkt::continuousPhase's) and s = sum_k alpha_k/d_k
    // over the granular phases, as unregistered temporaries (a registered
    // "phi" would collide with the solver's flux of that name)
    const tmp<volScalarField> tphi
    (
        mkt::continuousPhase::solidsFraction
        (
            pair_.phase1().fluid(),
            granularPhases_,
            pair_.name()
        )
    );
    tmp<volScalarField> ts
    (
        volScalarField::New
        (
            IOobject::groupName("alphaByd", pair_.name()),
            mesh,
            dimensionedScalar(inv(dimLength), Zero)
        )
    );
    volScalarField& s = ts.ref();
    for (const word& n : granularPhases_)
    {
        s += max(phases[n], scalar(0))/phases[n].d();
    }

    const tmp<volScalarField> td1(pair_.phase1().d());
    const tmp<volScalarField> td2(pair_.phase2().d());

    return mkt::fieldMap
    (
        IOobject::groupName("g0", pair_.name()),
        dimless,
        [](const scalar p, const scalar sk, const scalar d1, const scalar d2)
        {
            const scalar eps = max(1 - p, epsMin);
            return 1/eps + 3*d1*d2/((d1 + d2)*sqr(eps))*sk;
        },
        tphi(),
        s,
        td1(),
        td2()
    );
}


Foam::tmp<Foam::volScalarField>
Foam::dragModels::SyamlalSolidSolid::K() const
{
    using constant::mathematical::pi;

    const phaseModel& phase1 = pair_.phase1();
    const phaseModel& phase2 = pair_.phase2();

    const volScalarField alpha1(max(phase1, scalar(0)));
    const volScalarField alpha2(max(phase2, scalar(0)));
    const tmp<volScalarField> trho1(phase1.rho());
    const tmp<volScalarField> trho2(phase2.rho());
    const tmp<volScalarField> td1(phase1.d());
    const tmp<volScalarField> td2(phase2.d());
    const tmp<volScalarField> tmagUr(pair_.magUr());
    const tmp<volScalarField> tg0(g0());

    const scalar c = 3*(1 + e_)*(pi/2 + Cf_*sqr(pi)/8)/(2*pi);

    return mkt::fieldMap
    (
        IOobject::groupName("K", pair_.name()),
        dimK,
        [c]
        (
            const scalar a1, const scalar a2,
            const scalar rho1, const scalar rho2,
            const scalar d1, const scalar d2,
            const scalar magUr, const scalar g0
        )
        {
            return
                c*a1*rho1*a2*rho2*sqr(d1 + d2)*g0*magUr
               /(rho1*pow3(d1) + rho2*pow3(d2));
        },
        alpha1,
        alpha2,
        trho1(),
        trho2(),
        td1(),
        td2(),
        tmagUr(),
        tg0()
    );
}


Foam::tmp<Foam::surfaceScalarField>
Foam::dragModels::SyamlalSolidSolid::Kf() const
{
    return fvc::interpolate(K());
}


// ************************************************************************* //
