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

#include "mktContinuousPhase.H"
#include "mktKeywords.H"
#include "multiphaseSystem.H"
#include "phasePairKey.H"
#include "IOdictionary.H"
#include "primitiveEntry.H"
#include "mktFieldMap.H"

// * * * * * * * * * * * * The drag of a phase pair  * * * * * * * * * * * * //

// multiphaseSystem declares the drag coefficient of a pair,
//     virtual tmp<volScalarField> Kd(const phasePairKey&) const,
// private (v1912; twoPhaseSystem makes the same function public through its
// Kd()), and the concrete phase system that implements it
// (MomentumTransferPhaseSystem<...>) is a template stack chosen at run time.
// The pointer to the private member is taken with an explicit template
// instantiation, where access checking does not apply ([temp.explicit]/12 of
// C++11); calling through it dispatches to the solver's own implementation,
// i.e. the blended dragModel K() of the pair that the momentum equations use.
namespace
{

typedef Foam::tmp<Foam::volScalarField>
    (Foam::multiphaseSystem::*mktKdMember)(const Foam::phasePairKey&) const;

struct mktKdTag
{
    friend mktKdMember mktKdOf(mktKdTag);
};

template<class Tag, mktKdMember Member>
struct mktExpose
{
    friend mktKdMember mktKdOf(Tag)
    {
        return Member;
    }
};

template struct mktExpose<mktKdTag, &Foam::multiphaseSystem::Kd>;

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::word Foam::mkt::continuousPhase::RASModelName
(
    const fvMesh& mesh,
    const word& phaseName
)
{
    const word dictName
    (
        IOobject::groupName("turbulenceProperties", phaseName)
    );

    // The phase's turbulence model is the registered dictionary of that name
    // once constructed; before, read the file
    autoPtr<IOdictionary> read;
    const dictionary* dictPtr = mesh.findObject<IOdictionary>(dictName);
    if (!dictPtr)
    {
        IOobject io
        (
            dictName,
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<IOdictionary>(true))
        {
            return word::null;
        }
        read.reset(new IOdictionary(io));
        dictPtr = read.get();
    }

    const dictionary& dict = *dictPtr;
    if (dict.getOrDefault<word>("simulationType", "laminar") != "RAS")
    {
        return word::null;
    }
    const dictionary* ras = dict.findDict("RAS");
    return ras ? ras->getOrDefault<word>("RASModel", word::null) : word::null;
}


void Foam::mkt::continuousPhase::checkAlphaSubCycles(const fvMesh& mesh)
{
    // v1912's multiphaseSystem::solve sub-cycles the phase fractions with a
    // bare subCycleTime (twoPhaseSystem uses subCycle<volScalarField>, which
    // restores the old-time fields): after the sub-cycles alpha.oldTime() is
    // the value at the start of the last sub-cycle, so every further PIMPLE
    // outer corrector integrates alpha from the previous corrector's result
    // and alpha advances about nOuterCorrectors*deltaT per time step. With
    // one outer corrector, or one sub-cycle, nothing is lost (docs/cpp.md,
    // "The N-phase family"; tests/test_multiphase_alpha_subcycles.py).
    // The solver's own lookup (solverDict("alpha"), regular expressions
    // such as "alpha.*" matching); a case without it (the closures'
    // evaluator) has nothing to check
    const dictionary solvers(mesh.solutionDict().subOrEmptyDict("solvers"));
    const entry* ePtr = solvers.findEntry("alpha", keyType::REGEX);
    if (!ePtr || !ePtr->isDict())
    {
        return;
    }
    const dictionary& alphaControls = ePtr->dict();
    const label nSub =
        alphaControls.getOrDefault<label>("nAlphaSubCycles", 1);
    const label nOuter =
        mesh.solutionDict().subOrEmptyDict("PIMPLE")
       .getOrDefault<label>("nOuterCorrectors", 1);
    if (nSub > 1 && nOuter > 1)
    {
        FatalIOErrorInFunction(alphaControls)
            << "nAlphaSubCycles " << nSub << " with PIMPLE nOuterCorrectors "
            << nOuter << ": reactingMultiphaseEulerFoam (v1912) does not "
            << "restore alpha.oldTime() after sub-cycling, so each outer "
            << "corrector after the first advances the phase fractions again "
            << "(about nOuterCorrectors*deltaT per step). Valid: "
            << "nAlphaSubCycles 1 (or nOuterCorrectors 1)"
            << exit(FatalIOError);
    }
}


bool Foam::mkt::continuousPhase::isGranularModel(const word& RASModel)
{
    return
        RASModel == "ChialvoSundaresan"
     || RASModel == "kineticTheory"
     || RASModel == "phasePressure";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::mkt::continuousPhase::continuousPhase
(
    const phaseModel& phase,
    const dictionary& coeffDict
)
:
    phase_(phase),
    name_(),
    granularPhases_()
{
    // The phase names of phaseProperties. The phase system is still reading
    // its phases from the entry's token stream (phaseSystem constructor:
    // PtrList from lookup("phases"), one phase after the other) and every
    // lookup of the entry would rewind that stream: the names are read from
    // a copy of the tokens.
    const primitiveEntry* pe =
        dynamic_cast<const primitiveEntry*>
        (
            phase.fluid().findEntry("phases", keyType::LITERAL)
        );
    if (!pe)
    {
        FatalIOErrorInFunction(phase.fluid())
            << "phases (...) is not in " << phase.fluid().name()
            << exit(FatalIOError);
    }
    ITstream is("phases", static_cast<const UList<token>&>(*pe));
    const wordList phases(is);

    if (!coeffDict.found("continuousPhase"))
    {
        fatalKeyword
        (
            coeffDict,
            "continuousPhase",
            "continuousPhase is required (the phase of the drag pair of "
            "granular phase " + phase.name() + ", one of "
          + toString(phases) + ")"
        );
    }

    name_ = coeffDict.get<word>("continuousPhase");

    if (!phases.found(name_))
    {
        fatalKeyword
        (
            coeffDict,
            "continuousPhase",
            "continuousPhase " + name_ + " is not one of the phases "
          + toString(phases)
        );
    }
    if (name_ == phase.name())
    {
        fatalKeyword
        (
            coeffDict,
            "continuousPhase",
            "continuousPhase " + name_ + " is the granular phase itself"
        );
    }

    const word model(RASModelName(phase.mesh(), name_));
    if (isGranularModel(model))
    {
        fatalKeyword
        (
            coeffDict,
            "continuousPhase",
            "continuousPhase " + name_ + " is itself granular (RASModel "
          + model + " in turbulenceProperties." + name_ + "); name the gas "
            "or liquid the granular phase " + phase.name() + " is in"
        );
    }

    checkAlphaSubCycles(phase.mesh());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::phaseModel& Foam::mkt::continuousPhase::phase() const
{
    return phase_.fluid().phases()[name_];
}


Foam::tmp<Foam::volScalarField> Foam::mkt::continuousPhase::K() const
{
    const multiphaseSystem& fluid =
        refCast<const multiphaseSystem>(phase_.fluid());

    return (fluid.*mktKdOf(mktKdTag()))(phasePairKey(phase_.name(), name_));
}


Foam::tmp<Foam::volVectorField> Foam::mkt::continuousPhase::U() const
{
    return tmp<volVectorField>(phase().U());
}


Foam::wordList Foam::mkt::continuousPhase::granularPhases
(
    const phaseSystem& fluid
)
{
    DynamicList<word> names;
    for (const phaseModel& p : fluid.phases())
    {
        if (RASModelName(p.mesh(), p.name()) == "ChialvoSundaresan")
        {
            names.append(p.name());
        }
    }
    return wordList(std::move(names));
}


Foam::tmp<Foam::volScalarField> Foam::mkt::continuousPhase::solidsFraction
(
    const phaseSystem& fluid,
    const wordList& names,
    const word& group
)
{
    tmp<volScalarField> tphi
    (
        volScalarField::New
        (
            IOobject::groupName("phiSolids", group),
            fluid.mesh(),
            dimensionedScalar(dimless, Zero)
        )
    );
    volScalarField& phi = tphi.ref();

    for (const word& n : names)
    {
        phi += max(fluid.phases()[n], scalar(0));
    }

    return tphi;
}


const Foam::wordList& Foam::mkt::continuousPhase::granularPhases() const
{
    if (granularPhases_.empty())
    {
        granularPhases_ = granularPhases(phase_.fluid());
    }
    return granularPhases_;
}


Foam::tmp<Foam::volScalarField>
Foam::mkt::continuousPhase::solidsFraction() const
{
    return solidsFraction(phase_.fluid(), granularPhases(), phase_.name());
}


Foam::tmp<Foam::volScalarField> Foam::mkt::continuousPhase::mixtureTheta
(
    const volScalarField& phiS,
    const volScalarField& Theta
) const
{
    // Why: the force of the solids pressure reaches phase k as
    // pPrime_k grad(alpha_k). With pPrime_k = rho Theta_k dH/dphi (each
    // phase's own Theta) identical phases sum to the one-phase
    // pPrime grad(phi), but a phase whose Theta differs gets a force on its
    // own mass alpha_k rho_k that grows as Theta_k/alpha_k: a heated trace of
    // one size in a bed of the other is accelerated without bound
    // (binaryFluidisedBed stopped at 0.878 s so, docs/cpp.md). The kinetic
    // pressure of the mixture is sum_k (alpha_k/phi) rho H Theta_k =
    // rho H Theta_mix, so with Theta_mix in every pPrime_k the phases together
    // feel d(p_mixture)/d(phi) grad(phi), identical phases are unchanged
    // (Theta_mix = Theta), and a trace's own Theta enters with its small share.
    const wordList& names = granularPhases();
    if (names.size() < 2)
    {
        return tmp<volScalarField>(Theta);
    }

    const fvMesh& mesh = phase_.mesh();
    const phaseSystem::phaseModelList& phases = phase_.fluid().phases();

    tmp<volScalarField> tsum
    (
        volScalarField::New
        (
            IOobject::groupName("alphaTheta", phase_.name()),
            mesh,
            dimensionedScalar(Theta.dimensions(), Zero)
        )
    );
    volScalarField& sum = tsum.ref();
    for (const word& n : names)
    {
        sum +=
            max(phases[n], scalar(0))
           *mesh.lookupObject<volScalarField>(IOobject::groupName("Theta", n));
    }

    tmp<volScalarField> tmix
    (
        volScalarField::New
        (
            IOobject::groupName("ThetaMixture", phase_.name()),
            Theta
        )
    );
    mkt::forEach
    (
        mkt::cellsAndFaces,
        [](scalar& m, const scalar s, const scalar p)
        {
            if (p > 0)
            {
                m = s/p;
            }
        },
        tmix.ref(),
        sum,
        phiS
    );
    return tmix;
}


Foam::tmp<Foam::fvScalarMatrix> Foam::mkt::continuousPhase::thetaExchange
(
    volScalarField& Theta
) const
{
    // No collisional exchange between granular phases (not in the paper)
    return tmp<fvScalarMatrix>
    (
        new fvScalarMatrix(Theta, Theta.dimensions()*dimDensity*dimVol/dimTime)
    );
}


// ************************************************************************* //
