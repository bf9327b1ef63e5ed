/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the kineticTheoryModel of OpenFOAM v1912
    (twoPhaseEulerFoam/phaseCompressibleTurbulenceModels/kineticTheoryModels/
    kineticTheoryModel):
    Copyright (C) 2011-2016 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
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

#define mktFamily_WithPhaseSystem
#include "mktFamily.H"

#include "ChialvoSundaresanModel.H"
#include "ChialvoSundaresanClosures.H"
#include "noneFrictionalStress.H"
#include "mktFieldMap.H"
#include "mktKeywords.H"
#include "mathematicalConstants.H"
#include "fvOptions.H"
#include "fvm.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
#include "phaseSystem.H"
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

// Registered in the RAS table of the family's stock turbulence library (the
// table itself is defined there, by its makeBaseTurbulenceModel)
namespace Foam
{
namespace RASModels
{
    typedef RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        mktRASPhaseCompressibleTurbulenceModel;

    defineTypeNameAndDebug(ChialvoSundaresanModel, 0);

    addToRunTimeSelectionTable
    (
        mktRASPhaseCompressibleTurbulenceModel,
        ChialvoSundaresanModel,
        dictionary
    );
}
}


namespace
{
    // The volScalarField of a registered diagnostic (written if asked)
    Foam::IOobject diagIO
    (
        const Foam::word& name,
        const Foam::phaseModel& phase,
        const Foam::fvMesh& mesh,
        const bool write
    )
    {
        return Foam::IOobject
        (
            Foam::IOobject::groupName(name, phase.name()),
            mesh.time().timeName(),
            mesh,
            Foam::IOobject::NO_READ,
            write ? Foam::IOobject::AUTO_WRITE : Foam::IOobject::NO_WRITE
        );
    }

    bool readWriteDiagnostics(const Foam::dictionary& dict)
    {
        return dict.getOrDefault<Foam::Switch>("writeDiagnostics", false);
    }
}


const Foam::Enum
<
    Foam::RASModels::ChialvoSundaresanModel::ThetaPressureCouplingType
>
Foam::RASModels::ChialvoSundaresanModel::ThetaPressureCouplingNames
({
    {ThetaPressureCouplingType::explicitCoupling, "explicit"},
    {ThetaPressureCouplingType::implicitCoupling, "implicit"}
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::RASModels::ChialvoSundaresanModel::readCoeffs()
{
    const dictionary& dict = coeffDict_;

    equilibrium_ = dict.getOrDefault<Switch>("equilibrium", false);
    ThetaPressureGradient_ =
        dict.getOrDefault<Switch>("ThetaPressureGradient", false);
    ThetaPressureImplicit_ =
        mkt::getEnumOrDefault
        (
            dict,
            "ThetaPressureCoupling",
            ThetaPressureCouplingNames,
            ThetaPressureCouplingType::explicitCoupling
        )
     == ThetaPressureCouplingType::implicitCoupling;
    if (ThetaPressureImplicit_ && !ThetaPressureGradient_)
    {
        mkt::fatalKeyword
        (
            dict,
            "ThetaPressureCoupling",
            "ThetaPressureCoupling implicit needs ThetaPressureGradient on"
            " (it is the implicit part of that force); valid with"
            " ThetaPressureGradient off is explicit"
        );
    }
    // zetaTheta.<phase> is written (writeDiagnostics on) only where it is used
    zetaTheta_.writeOpt() =
        (writeDiagnostics_ && ThetaPressureImplicit_)
      ? IOobject::AUTO_WRITE
      : IOobject::NO_WRITE;
    coeffs_.readConductivityCorrection(dict);

    // The packing limit and the onset of the frictional stress model:
    // required with a frictional stress model (as for kineticTheory),
    // phic(mu) by default without one
    const bool frictionless =
        isA<kineticTheoryModels::frictionalStressModels::none>
        (
            frictionalStressModel_()
        );
    const std::string withFriction("with a frictionalStressModel, the");

    const mkt::range alphaMaxRange(0, false, 1, true);
    alphaMax_.value() =
        frictionless
      ? mkt::getScalarOrDefault(dict, "alphaMax", coeffs_.phic(), alphaMaxRange)
      : mkt::getScalar
        (
            dict, "alphaMax", alphaMaxRange, withFriction + " packing limit"
        );

    const mkt::range alphaMinFrictionRange
    (
        0, true, alphaMax_.value(), true, "alphaMax"
    );
    alphaMinFriction_.value() =
        frictionless
      ? mkt::getScalarOrDefault
        (
            dict, "alphaMinFriction", alphaMax_.value(), alphaMinFrictionRange
        )
      : mkt::getScalar
        (
            dict,
            "alphaMinFriction",
            alphaMinFrictionRange,
            withFriction + " onset of friction"
        );

    residualAlpha_.value() =
        mkt::getScalarOrDefault
        (
            dict, "residualAlpha", 1e-4, mkt::range(0, true, 1, false)
        );
    maxNut_.value() =
        mkt::getScalarOrDefault
        (
            dict,
            "maxNut",
            1000,
            mkt::range::above(0),
            dimViscosity,
            " [m^2/s]"
        );
}


bool Foam::RASModels::ChialvoSundaresanModel::checkPhasePressureScheme() const
{
    const word pPrimeName(IOobject::groupName("pPrime", phase_.name()));
    const word plainKey("interpolate(" + pPrimeName + ')');
#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    // twoPhaseEulerFoam (pUf/pEqn.H) interpolates D + pPrime, by that name
    const word solverKey
    (
        "interpolate((turbulentDispersionModel:D+" + pPrimeName + "))"
    );
#else
    // the reacting families (MomentumTransferPhaseSystem::phiFfs)
    const word solverKey(plainKey);
#endif

    const dictionary& schemes = mesh_.schemesDict().subOrEmptyDict
    (
        "interpolationSchemes"
    );
    auto selects = [&schemes](const word& key)
    {
        const entry* e = schemes.findEntry(key, keyType::REGEX);
        if (!e || !e->isStream())
        {
            return false;
        }
        ITstream& is = e->stream();
        is.rewind();
        const word scheme(is);
        return scheme == "phasePressureSecant";
    };

    const bool forSolver = selects(solverKey);
    if (!forSolver && selects(plainKey))
    {
        FatalIOErrorInFunction(schemes)
            << "interpolation scheme phasePressureSecant for " << plainKey
            << ": " MKT_FAMILY_NAME " interpolates pPrime as " << solverKey
            << "; select the scheme for that name, e.g. "
            << "\"interpolate\\(.*pPrime\\." << phase_.name()
            << ".*\\)\" phasePressureSecant " << phase_.name() << ';'
            << nl << exit(FatalIOError);
    }
    if (forSolver)
    {
        const dictionary& pimple =
            mesh_.solutionDict().subOrEmptyDict("PIMPLE");
        if (!pimple.lookupOrDefault<Switch>("faceMomentum", false))
        {
            FatalIOErrorInFunction(pimple)
                << "interpolation scheme phasePressureSecant for " << solverKey
                << " needs PIMPLE { faceMomentum yes; }: without it the "
                << "solver interpolates rAU pPrime, not pPrime, and the "
                << "scheme would not be used" << nl << exit(FatalIOError);
        }
    }
    return forSolver;
}


void Foam::RASModels::ChialvoSundaresanModel::calcGammaDot
(
    const volSymmTensorField& D
)
{
    // gammaDot = sqrt(2 dev(D):dev(D))
    mkt::forEach
    (
        mkt::cellsAndFaces,
        [](scalar& gammaDot, const symmTensor& Di)
        {
            gammaDot = std::sqrt(2.0*magSqr(dev(Di)));
        },
        gammaDot_,
        D
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::solidsFraction
(
    const volScalarField& alpha
) const
{
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    return continuous_.solidsFraction();
#else
    return tmp<volScalarField>::New(alpha);
#endif
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::share
(
    const volScalarField& alpha,
    const volScalarField& phiS
) const
{
    tmp<volScalarField> tw
    (
        volScalarField::New
        (
            IOobject::groupName("share", phase_.name()),
            mesh_,
            dimensionedScalar("one", dimless, 1)
        )
    );
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    // w = alpha/phi; where there are no solids (phi = 0) the closures are
    // those at the floor phiMin, shared equally by the n granular phases,
    // w = 1/n: then the phases together carry the one-phase closures there
    // as everywhere else (n identical phases are exactly the one-phase bed,
    // docs/cpp.md), and one granular phase keeps w = 1
    const scalar wEmpty = 1.0/max(continuous_.granularPhases().size(), 1);
    mkt::forEach
    (
        mkt::cellsAndFaces,
        [wEmpty](scalar& w, const scalar a, const scalar p)
        {
            w = p > 0 ? max(a, 0.0)/p : wEmpty;
        },
        tw.ref(),
        alpha,
        phiS
    );
#else
    (void)alpha;
    (void)phiS;
#endif
    return tw;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::rhoH() const
{
    using namespace ChialvoSundaresanClosures;
    const Constants& c = coeffs_.constants();

    // w rho_s H(phi): the phase's share of the solids' kinetic pressure;
    // H of the cell state (with shearCorrection shearRatio it depends on
    // Theta and on gammaDot, that of the last correct())
    const volScalarField phiS(solidsFraction(alpha_));
    const volScalarField w(share(alpha_, phiS));
    tmp<volScalarField> tda(phase_.d());

    return mkt::fieldMap
    (
        IOobject::groupName("rhoH", phase_.name()),
        dimDensity,
        [&c]
        (
            const scalar a, const scalar wi, const scalar rho, const scalar T,
            const scalar gd, const scalar d
        )
        {
            return rho*wi*evaluateCellStatic(c, max(a, 0.0), T, gd, d).s.H;
        },
        phiS,
        w,
        rho_,
        Theta_,
        gammaDot_,
        tda()
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::evaluateClosures
(
    const volScalarField& alpha,
    const volScalarField& w,
    const volScalarField& da,
    volScalarField& psCoeff,
    volScalarField& gammaCoeff
)
{
    using namespace ChialvoSundaresanClosures;
    const Constants& c = coeffs_.constants();

    // the inputs, read only
    const volScalarField& Theta = Theta_;
    const volScalarField& gammaDot = gammaDot_;
    const volScalarField& rho = rho_;
    // Theta_r: read by the closures with shearRatioRoughSpheres only (Theta
    // stands in, unread, otherwise)
    const volScalarField& Tr = Theta_r_.valid() ? Theta_r_() : Theta_;

    tmp<volScalarField> tnuI
    (
        volScalarField::New
        (
            IOobject::groupName("nuInertial", phase_.name()),
            mesh_,
            dimViscosity
        )
    );

    mkt::forEach
    (
        mkt::cellsAndFaces,
        [&c]
        (
            const scalar a, const scalar wi, const scalar T, const scalar gd,
            const scalar d, const scalar rhoi, const scalar Tri,
            scalar& nuI, scalar& lambda, scalar& kappa, scalar& g0,
            scalar& chi, scalar& ps, scalar& Gamma, scalar& Jvis,
            scalar& nuYield, scalar& psC, scalar& GammaC, scalar& GammaR,
            scalar& GammaRC
        )
        {
            // The one entry point for a cell state (Table I, or with the
            // shear correction of the constants)
            const Cell cell = evaluateCell(c, a, T, gd, d, Tri);
            const Static& s = cell.s;
            const Local& l = cell.l;

            // The phase's share wi = alpha/phi of the solids' closures
            // (wi = 1 with two phases; N phases: docs/cpp.md)
            nuI = wi*l.nuInertial;
            lambda = wi*l.lambda;
            kappa = wi*rhoi*l.kappa;
            g0 = s.g0;
            chi = l.chi;
            ps = wi*rhoi*l.pByRho;
            Gamma = wi*rhoi*l.GammaCoeff*max(T, 0.0);
            Jvis = wi*rhoi*l.JvisByRho;
            nuYield = wi*l.nuYield;
            psC = wi*rhoi*s.H;
            GammaC = wi*rhoi*l.GammaCoeff;
            GammaR = wi*rhoi*l.GammaRByRho;
            GammaRC = wi*rhoi*l.GammaRCoeffByRho;
        },
        alpha, w, Theta, gammaDot, da, rho, Tr,
        tnuI.ref(), lambda_, kappa_, gs0_, chi_, ps_, Gamma_, Jvis_, nuYield_,
        psCoeff, gammaCoeff, GammaR_, GammaRCoeff_
    );

    return tnuI;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::RASModels::ChialvoSundaresanModel::ChialvoSundaresanModel
(
    const volScalarField& alpha,
    const volScalarField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const phaseModel& phase,
    const word& propertiesName,
    const word& type
)
:
    eddyViscosity
    <
        RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
    >
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        phase,
        propertiesName
    ),

    phase_(phase),

#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    continuous_(phase, coeffDict_),
#endif

    coeffs_(coeffDict_, coeffDict_),

    frictionalStressModel_(nullptr),

    equilibrium_(false),
    ThetaPressureGradient_(false),
    ThetaPressureImplicit_(false),
    alphaMax_("alphaMax", dimless, 1),
    alphaMinFriction_("alphaMinFriction", dimless, 1),
    residualAlpha_("residualAlpha", dimless, 1e-4),
    maxNut_("maxNut", dimViscosity, 1000),
    writeDiagnostics_(readWriteDiagnostics(coeffDict_)),

    Theta_
    (
        IOobject
        (
            IOobject::groupName("Theta", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh()
    ),

    lambda_
    (
        diagIO("lambda", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),

    gs0_
    (
        diagIO("gs0", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),

    kappa_
    (
        diagIO("kappa", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimDensity*dimViscosity, Zero)
    ),

    nuFric_
    (
        IOobject
        (
            IOobject::groupName("nuFric", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),

    gammaDot_
    (
        diagIO("gammaDot", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimless/dimTime, Zero)
    ),

    chi_
    (
        diagIO("chi", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimless, Zero)
    ),

    ps_
    (
        diagIO("ps", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimPressure, Zero)
    ),

    Gamma_
    (
        diagIO("Gamma", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimPressure/dimTime, Zero)
    ),

    Jvis_
    (
        diagIO("Jvis", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimPressure/dimTime, Zero)
    ),

    nuYield_
    (
        diagIO("nuYield", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    ),

    phasePressureForce_
    (
        diagIO("phasePressureForce", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedVector(dimPressure/dimLength, Zero)
    ),

    zetaTheta_
    (
        diagIO("zetaTheta", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimDensity*dimViscosity, Zero)
    ),

    Theta_r_(nullptr),

    GammaR_
    (
        diagIO("Gamma_r", phase, U.mesh(), writeDiagnostics_),
        U.mesh(),
        dimensionedScalar(dimPressure/dimTime, Zero)
    ),

    GammaRCoeff_
    (
        diagIO("Gamma_rCoeff", phase, U.mesh(), false),
        U.mesh(),
        dimensionedScalar(dimDensity/dimTime, Zero)
    )
{
    if (coeffs_.rotation())
    {
        // shearCorrection shearRatioRoughSpheres: the rotational temperature
        // is a field of the case, read and written like Theta; without a
        // file it starts at Theta (equipartition), with Theta's boundary
        // conditions
        IOobject io
        (
            IOobject::groupName("Theta_r", phase.name()),
            U.time().timeName(),
            U.mesh(),
            IOobject::MUST_READ,
            IOobject::AUTO_WRITE
        );
        const bool found = io.typeHeaderOk<volScalarField>(true);
        if (found)
        {
            Theta_r_.reset(new volScalarField(io, U.mesh()));
        }
        else
        {
            io.readOpt() = IOobject::NO_READ;
            Theta_r_.reset(new volScalarField(io, Theta_));
        }
        Info<< "    transporting the rotational temperature "
            << Theta_r_().name() << " (shearCorrection shearRatioRoughSpheres; "
            << (found ? "read" : "initialised to " + Theta_.name()) << ")"
            << endl;
    }

    {
        // The frictional stress model (none unless selected); the selection
        // of frictionalStressModel::New, with a default
        typedef kineticTheoryModels::frictionalStressModel fsm;
        const word modelType
        (
            coeffDict_.getOrDefault<word>("frictionalStressModel", "none")
        );
        Info<< "Selecting frictionalStressModel " << modelType << endl;

        auto cstrIter = fsm::dictionaryConstructorTablePtr_->cfind(modelType);
        if (!cstrIter.found())
        {
            FatalIOErrorInLookup
            (
                coeffDict_,
                "frictionalStressModel",
                modelType,
                *fsm::dictionaryConstructorTablePtr_
            ) << exit(FatalIOError);
        }
        frictionalStressModel_.reset(cstrIter()(coeffDict_).ptr());
    }

    readCoeffs();
    const bool secant = checkPhasePressureScheme();

    if (type == typeName)
    {
        printCoeffs(type);
        Info<< "ChialvoSundaresan (" MKT_FAMILY_NAME ") constants:" << nl;
        coeffs_.write(Info);
        Info<< "    equilibrium " << equilibrium_
            << ", conductivityCorrection "
            << coeffs_.conductivityCorrectionNames
               [
                   coeffs_.conductivityCorrection()
               ]
            << ", ThetaPressureGradient " << ThetaPressureGradient_
            << ", ThetaPressureCoupling "
            << ThetaPressureCouplingNames
               [
                   ThetaPressureImplicit_
                 ? ThetaPressureCouplingType::implicitCoupling
                 : ThetaPressureCouplingType::explicitCoupling
               ]
            << ", alphaMax " << alphaMax_.value()
            << ", alphaMinFriction " << alphaMinFriction_.value()
            << ", residualAlpha " << residualAlpha_.value()
            << ", maxNut " << maxNut_.value() << nl
            << "    phase pressure on the faces: "
            << (secant ? "phasePressureSecant" : "interpolate(pPrime)") << nl;
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
        Info<< "    continuousPhase " << continuous_.name()
            << " (drag pair " << phase.name() << '-' << continuous_.name()
            << "); closures at the summed solids fraction, share alpha/phi"
            << nl;
#endif
        Info<< endl;
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::RASModels::ChialvoSundaresanModel::~ChialvoSundaresanModel()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::RASModels::ChialvoSundaresanModel::read()
{
    if
    (
        eddyViscosity
        <
            RASModel<EddyDiffusivity<phaseCompressibleTurbulenceModel>>
        >::read()
    )
    {
        coeffs_.read(coeffDict_, coeffDict_);
        readCoeffs();
        frictionalStressModel_->read();

        return true;
    }

    return false;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::k() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::epsilon() const
{
    NotImplemented;
    return nut_;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ChialvoSundaresanModel::R() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject
            (
                IOobject::groupName("R", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
          - (nut_)*dev(twoSymm(fvc::grad(U_)))
          - (lambda_*fvc::div(phi_))*symmTensor::I
        )
    );
}


Foam::tmp<Foam::volScalarField>
Foam::RASModels::ChialvoSundaresanModel::pPrime() const
{
    using namespace ChialvoSundaresanClosures;
    const Constants& c = coeffs_.constants();

    // pPrime = rho_s Theta dH/dphi (exact derivative, g0' of Eq. 31, or of
    // the blended g0 with shearCorrection shearRatio at the cell's Theta and
    // gammaDot, that of the last correct()); with N granular phases at the
    // summed fraction phi, without the share and with the share-weighted
    // Theta of the granular phases (beyond the paper), so that
    // sum_k pPrime_k grad(alpha_k) = d(p_mixture)/d(phi) grad(phi), the
    // one-phase pPrime grad(phi) for phases of one material at one Theta
    // (docs/cpp.md)
    const volScalarField phiS(solidsFraction(alpha_));
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    tmp<volScalarField> tTheta(continuous_.mixtureTheta(phiS, Theta_));
#else
    tmp<volScalarField> tTheta(Theta_);
#endif
    tmp<volScalarField> tda(phase_.d());
    tmp<volScalarField> tpPrime
    (
        mkt::fieldMap
        (
            IOobject::groupName("pPrime", phase_.name()),
            dimPressure,
            [&c]
            (
                const scalar a, const scalar T, const scalar rho,
                const scalar gd, const scalar d
            )
            {
                return
                    rho*max(T, 0.0)
                   *evaluateCellStatic(c, a, T, gd, d).s.dHdphi;
            },
            phiS,
            tTheta(),
            rho_,
            gammaDot_,
            tda()
        )
    );
    volScalarField& pPrime = tpPrime.ref();

    // The enduring-contact part, as in kineticTheory
    tmp<volScalarField> tfpp
    (
        frictionalStressModel_->frictionalPressurePrime
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        )
    );
    pPrime.primitiveFieldRef() += tfpp().primitiveField();

    // Zero on the non-coupled patches, as in kineticTheory
    volScalarField::Boundary& bpPrime = pPrime.boundaryFieldRef();
    forAll(bpPrime, patchi)
    {
        if (bpPrime[patchi].coupled())
        {
            bpPrime[patchi] += tfpp().boundaryField()[patchi];
        }
        else
        {
            scalarField& pp = bpPrime[patchi];
            pp = 0;
        }
    }

    return tpPrime;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSundaresanModel::pPrimef() const
{
    return fvc::interpolate(pPrime());
}


Foam::tmp<Foam::surfaceScalarField>
Foam::RASModels::ChialvoSundaresanModel::pPrimeSecant() const
{
    using namespace ChialvoSundaresanClosures;
    const Constants& c = coeffs_.constants();

    // The particle pressure as a function of the solids fraction phi the
    // closures see, p(phi) = rho_s Theta H(phi) + pf(phi) (Eqs. 1, 4; pf the
    // enduring-contact part), and on each face the secant
    // (p(phi_N) - p(phi_P))/(phi_N - phi_P) between the face's two cells,
    // the kinetic part at the face's Theta, gammaDot, d and rho_s (means of
    // the two cells): then pPrime_f snGrad(phi) = snGrad(p) at those exactly,
    // where interpolate(pPrime) snGrad(phi) is not where pPrime is steep
    // (docs/cpp.md, "The phase-pressure secant"). Beyond the paper: a
    // discretisation of the solvers' phase-pressure term.
    const volScalarField phiS(solidsFraction(alpha_));
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    tmp<volScalarField> tTheta(continuous_.mixtureTheta(phiS, Theta_));

    // The solids' frictional pressure: the phases' shares summed
    // (frictionalStressModel JohnsonJacksonSummed: w F(phi) each, so the sum
    // is F(phi); with one granular phase its own pressure)
    const word& fType = frictionalStressModel_->type();
    if
    (
        continuous_.granularPhases().size() > 1
     && fType != "JohnsonJacksonSummed"
     && fType != "none"
    )
    {
        FatalErrorInFunction
            << "phasePressureSecant: the secant of the frictional pressure "
            << "over the summed solids fraction needs a frictionalStressModel "
            << "that shares one F(phi) among the granular phases "
            << "(JohnsonJacksonSummed or none); phase " << phase_.name()
            << " has " << fType << nl << exit(FatalError);
    }
    tmp<volScalarField> tpf;
    for (const word& n : continuous_.granularPhases())
    {
        tmp<volScalarField> tpfk
        (
            frictionalStressModel_->frictionalPressure
            (
                phase_.fluid().phases()[n],
                alphaMinFriction_,
                alphaMax_
            )
        );
        if (tpf.valid())
        {
            tpf.ref() += tpfk();
        }
        else
        {
            tpf = tmp<volScalarField>::New(tpfk());
        }
    }
#else
    tmp<volScalarField> tTheta(Theta_);
    tmp<volScalarField> tpf
    (
        frictionalStressModel_->frictionalPressure
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        )
    );
#endif
    tmp<volScalarField> tpfPrime
    (
        frictionalStressModel_->frictionalPressurePrime
        (
            phase_,
            alphaMinFriction_,
            alphaMax_
        )
    );
    tmp<volScalarField> tda(phase_.d());

    // The two cells of every face, and the face's Theta, gammaDot, d, rho_s
    const auto phiSides(mkt::sideValues(phiS));
    const auto pfSides(mkt::sideValues(tpf()));
    const auto pfPrimeSides(mkt::sideValues(tpfPrime()));
    const tmp<surfaceScalarField> Thetaf(mkt::faceMean(tTheta()));
    const tmp<surfaceScalarField> gammaDotf(mkt::faceMean(gammaDot_));
    const tmp<surfaceScalarField> df(mkt::faceMean(tda()));
    const tmp<surfaceScalarField> rhof(mkt::faceMean(rho_));

    tmp<surfaceScalarField> tres
    (
        surfaceScalarField::New
        (
            IOobject::groupName("pPrimeSecant", phase_.name()),
            mesh_,
            dimensionedScalar("zero", dimPressure, 0)
        )
    );

    // Below dphiSecant the secant is the derivative at the face's mean phi
    // (the difference quotient would be round-off); a negative slope (not
    // met with Table I's g0 or JohnsonJackson) is clipped, as pPrime is the
    // diffusivity of the implicit phase pressure
    const scalar dphiSecant = 1e-10;
    mkt::forEach
    (
        mkt::cellsAndFaces,
        [&c, dphiSecant]
        (
            scalar& res,
            const scalar aO, const scalar aN,
            const scalar pO, const scalar pN,
            const scalar ppO, const scalar ppN,
            const scalar T, const scalar gd, const scalar d, const scalar rho
        )
        {
            const scalar da = aN - aO;
            if (mag(da) > dphiSecant)
            {
                const scalar HO = evaluateCellStatic(c, aO, T, gd, d).s.H;
                const scalar HN = evaluateCellStatic(c, aN, T, gd, d).s.H;
                res = (rho*max(T, 0.0)*(HN - HO) + (pN - pO))/da;
            }
            else
            {
                res =
                    rho*max(T, 0.0)
                   *evaluateCellStatic(c, 0.5*(aO + aN), T, gd, d).s.dHdphi
                  + 0.5*(ppO + ppN);
            }
            res = max(res, 0.0);
        },
        tres.ref(),
        phiSides.first(), phiSides.second(),
        pfSides.first(), pfSides.second(),
        pfPrimeSides.first(), pfPrimeSides.second(),
        Thetaf(), gammaDotf(), df(), rhof()
    );

    // Zero on the non-coupled patches, as pPrime there (kineticTheory)
    surfaceScalarField::Boundary& bres = tres.ref().boundaryFieldRef();
    forAll(bres, patchi)
    {
        if (!mesh_.boundary()[patchi].coupled())
        {
            bres[patchi] = 0;
        }
    }

    return tres;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::RASModels::ChialvoSundaresanModel::devRhoReff() const
{
    return tmp<volSymmTensorField>
    (
        new volSymmTensorField
        (
            IOobject
            (
                IOobject::groupName("devRhoReff", U_.group()),
                runTime_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
          - (rho_*nut_)
           *dev(twoSymm(fvc::grad(U_)))
          - ((rho_*lambda_)*fvc::div(phi_))*symmTensor::I
        )
    );
}


Foam::tmp<Foam::fvVectorMatrix>
Foam::RASModels::ChialvoSundaresanModel::divDevRhoReff
(
    volVectorField& U
) const
{
    tmp<fvVectorMatrix> tEqn
    (
      - fvm::laplacian(rho_*nut_, U)
      - fvc::div
        (
            (rho_*nut_)*dev2(T(fvc::grad(U)))
          + ((rho_*lambda_)*fvc::div(phi_))
           *dimensioned<symmTensor>("I", dimless, symmTensor::I)
        )
    );

    if (ThetaPressureGradient_)
    {
        // The Euler-Euler solvers apply the particle pressure as
        // pPrime grad(alpha) (pPrime = dp/dalpha at fixed Theta, the phase
        // pressure of the alpha and pressure equations). The kinetic pressure
        // p = rho_s H(alpha) Theta of Eq. (1) also varies with Theta: its
        // gradient has the further part rho_s H grad(Theta), added here
        // explicitly (on the left-hand side, like the stress divergence).
        tEqn.ref() += rhoH()*fvc::grad(Theta_);

        if (ThetaPressureImplicit_)
        {
            // ThetaPressureCoupling implicit: the force above holds Theta
            // of the last step, and so the rise of Theta that the last
            // step's compression made: a bulk viscosity zetaTheta applied
            // explicitly. Where zetaTheta deltaT/(alpha rho_s dx^2) exceeds
            // about 1/2 (dense cells above phic, rho_s H 1e7-1e8 kg/m^3)
            // that explicit viscosity amplifies the velocity from step to
            // step. The same viscosity on the velocity's change over this
            // step, implicit, makes the step a backward-Euler one for it;
            // it vanishes where U does not change (a steady state as it
            // was, to the solver's tolerance). The explicit force is
            // grad(zetaTheta div(u)); v1912 has no implicit grad-div of a
            // vector, so the implicit part is the Laplacian
            // div(zetaTheta grad(dU)), which holds grad(div(dU)) and damps
            // the change's rotational part as well. Both are small changes
            // of the step only where zetaTheta deltaT/(alpha rho_s dx^2) is
            // small (in reactingFluidisedBed it reaches 2e4: docs/cpp.md)
            tEqn.ref() +=
              - fvm::laplacian(zetaTheta_, U, "laplacian(zetaTheta,U)")
              + fvc::laplacian(zetaTheta_, U.oldTime(), "laplacian(zetaTheta,U)");
        }
    }

    return tEqn;
}


void Foam::RASModels::ChialvoSundaresanModel::solveThetaR
(
    const volScalarField& alpha,
    const dimensionedScalar& ThetaSmall,
    const volScalarField& beta,
    const volScalarField& continuity
)
{
    // (3/2) [d(alpha rho Theta_r)/dt + div(alphaRhoPhi Theta_r)
    //        - (continuity) Theta_r] = -Gamma_r - 10 beta Theta_r
    // (docs/model.md, "Unsheared states with spin"; no production by the
    // mean flow and no conduction of spin). Gamma_r is linearised about
    // Theta_r^n, Gamma_r ~ Gamma_r^n + k (Theta_r^(n+1) - Theta_r^n), with
    // k = max(GammaRCoeff, max(Gamma_r^n, 0)/(Theta_r^n + ThetaSmall))
    // implicit: GammaRCoeff is the larger of the table's slope and the
    // secant to the spin balance rho0 (Local::GammaRCoeffByRho), the second
    // the Picard coefficient of a loss. So k >= 0, the explicit part
    // k Theta_r^n - Gamma_r^n is >= 0 (up to ThetaSmall), and a step moves
    // Theta_r towards rho0 Theta without crossing it, at any time step (the
    // explicit gain of before 2026-12-24 overshot it, docs/model.md). Any
    // k is consistent: the steady state is Gamma_r = 0. The gas damps spin
    // as it damps Theta (J1 = 3 beta): the Stokes torque pi mu_g d^3 omega on
    // a solid sphere takes 10 beta Theta_r per unit volume for the Stokes
    // drag coefficient beta = 18 mu_g alpha/d^2, used here with the case's
    // beta (and it keeps the matrix diagonal positive where alpha -> 0, as
    // J1 does for Theta).
    // python/mkt/validation/foam_cooling.py replicates this step.
    volScalarField& Tr = Theta_r_.ref();
    const volScalarField& rho = rho_;
    const surfaceScalarField& alphaRhoPhi = alphaRhoPhi_;
    const dimensionedScalar zero(GammaR_.dimensions(), Zero);
    const volScalarField k
    (
        max(GammaRCoeff_, max(GammaR_, zero)/(Tr + ThetaSmall))
    );
    const volScalarField explicitPart(k*Tr - GammaR_);

    // convected with Theta's scheme (no new fvSchemes entry); its solver is
    // the fvSolution entry matching Theta_r.<phase> (the tutorials' "Theta.*")
    const word divScheme
    (
        "div(" + alphaRhoPhi.name() + ',' + Theta_.name() + ')'
    );

    fv::options& fvOptions(fv::options::New(mesh_));
    fvScalarMatrix TrEqn
    (
        1.5*
        (
            fvm::ddt(alpha, rho, Tr)
          + fvm::div(alphaRhoPhi, Tr, divScheme)
          - fvc::Sp(continuity, Tr)
        )
     ==
        fvm::Sp(-k, Tr)
      + explicitPart
      + fvm::Sp(-10.0*beta, Tr)
      + fvOptions(alpha, rho, Tr)
    );
    TrEqn.relax();
    fvOptions.constrain(TrEqn);
    TrEqn.solve();
    fvOptions.correct(Tr);
    Tr.max(0);
}


void Foam::RASModels::ChialvoSundaresanModel::correct()
{
    // Local references
    const volScalarField alpha(max(alpha_, scalar(0)));
    const volScalarField& rho = rho_;
    const surfaceScalarField& alphaRhoPhi = alphaRhoPhi_;
    const volVectorField& U = U_;

    const scalar sqrtPi = sqrt(constant::mathematical::pi);
    const dimensionedScalar ThetaSmall("ThetaSmall", Theta_.dimensions(), 1e-6);
    const dimensionedScalar ThetaSmallSqrt(sqrt(ThetaSmall));

    tmp<volScalarField> tda(phase_.d());
    const volScalarField& da = tda();

    // The solids fraction the closures see and the phase's share of it
    const volScalarField phiS(solidsFraction(alpha));
    const volScalarField w(share(alpha, phiS));

    tmp<volTensorField> tgradU(fvc::grad(U_));
    const volTensorField& gradU(tgradU());
    volSymmTensorField D(symm(gradU));

    calcGammaDot(D);

    // rho_s H and Gamma/Theta, Eq. (50), filled by evaluateClosures
    volScalarField PsCoeff
    (
        volScalarField::New("PsCoeff", mesh_, dimDensity)
    );
    volScalarField gammaCoeff
    (
        volScalarField::New("gammaCoeff", mesh_, dimDensity/dimTime)
    );

    if (!equilibrium_)
    {
        // Closures at the current Theta
        tmp<volScalarField> tnuI
        (
            evaluateClosures(phiS, w, da, PsCoeff, gammaCoeff)
        );
        const volScalarField& nuI = tnuI();

        // The inertial stress, the only one producing fluctuation energy,
        // Eq. (47): tau_i && grad(U) = rho nuI gammaDot^2 + rho lambda tr(D)^2
        volSymmTensorField tau
        (
            rho*(2.0*nuI*D + (lambda_ - (2.0/3.0)*nuI)*tr(D)*I)
        );

        // Drag
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
        volScalarField beta(continuous_.K());
        tmp<volVectorField> tUc(continuous_.U());
#else
        volScalarField beta(mkt::dragCoeff(phase_));
        tmp<volVectorField> tUc(mkt::otherPhaseU(phase_));
#endif
        const volVectorField& Uc = tUc();

        volScalarField ThetaSqrt("sqrtTheta", sqrt(Theta_));

        // Drag damping and production, as in kineticTheory (Gidaspow)
        volScalarField J1("J1", 3*beta);
        volScalarField J2
        (
            "J2",
            0.25*sqr(beta)*da*magSqr(U - Uc)
           /(
               max(alpha, residualAlpha_)*rho
              *sqrtPi*(ThetaSqrt + ThetaSmallSqrt)
            )
        );

        fv::options& fvOptions(fv::options::New(mesh_));

        // The phase's continuity residual, subtracted from the convective
        // form of Theta's equation and of Theta_r's
        const volScalarField continuity
        (
            fvc::ddt(alpha, rho) + fvc::div(alphaRhoPhi)
        );

        // The granular temperature equation
        fvScalarMatrix ThetaEqn
        (
            1.5*
            (
                fvm::ddt(alpha, rho, Theta_)
              + fvm::div(alphaRhoPhi, Theta_)
              - fvc::Sp(continuity, Theta_)
            )
          - fvm::laplacian(kappa_, Theta_, "laplacian(kappa,Theta)")
         ==
          - fvm::SuSp((PsCoeff*I) && gradU, Theta_)
          + (tau && gradU)
            // Gamma = gammaCoeff Theta: implicit where it dissipates, explicit where it
            // is a gain (gammaCoeff < 0: shearRatioRoughSpheres with spin much hotter
            // than translation, docs/model.md), so the diagonal never loses the term
            // (for gammaCoeff >= 0 the same matrix as Sp(-gammaCoeff), bit for bit)
          - fvm::SuSp(gammaCoeff, Theta_)
          + fvm::Sp(-J1, Theta_)
          + fvm::Sp(J2/(Theta_ + ThetaSmall), Theta_)
          + fvOptions(alpha, rho, Theta_)
#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
            // collisional exchange with the other granular phases: none
          + continuous_.thetaExchange(Theta_)
#endif
        );

        ThetaEqn.relax();
        fvOptions.constrain(ThetaEqn);
        ThetaEqn.solve();
        fvOptions.correct(Theta_);

        // Theta_r with the Gamma_r of the closures at the old Theta, Theta_r
        if (Theta_r_.valid())
        {
            solveThetaR(alpha, ThetaSmall, beta, continuity);
        }
    }
    else
    {
        // Equilibrium: the steady simple shear temperature T = M (gammaDot d)^2,
        // Eqs. (29), (30), with Table I's M whatever shearCorrection (the
        // steady state has r = 1, where the correction is Table I)
        using namespace ChialvoSundaresanClosures;
        const Constants& c = coeffs_.constants();
        const volScalarField& gammaDot = gammaDot_;

        mkt::forEach
        (
            mkt::cells,
            [&c](scalar& T, const scalar a, const scalar gd, const scalar d)
            {
                const scalar gdd = gd*d;
                T = M(evaluateStatic(c, a))*gdd*gdd;
            },
            Theta_,
            phiS,
            gammaDot,
            da
        );
        Theta_.correctBoundaryConditions();
    }

    Theta_.max(0);
    Theta_.min(100);

    {
        // Closures at the new Theta
        tmp<volScalarField> tnuI
        (
            evaluateClosures(phiS, w, da, PsCoeff, gammaCoeff)
        );

        nut_ = tnuI() + nuYield_;

        if (ThetaPressureImplicit_)
        {
            // ThetaPressureCoupling implicit (beyond the paper): Theta's
            // equation over one step with the compression work
            // -rho_s H Theta div(u) of Eq. (47) explicit and the dissipation
            // gammaCoeff Theta implicit gives
            //   (1.5 alpha rho_s + gammaCoeff deltaT) dTheta
            //       = -rho_s H Theta div(u) deltaT,
            // so the pressure rho_s H dTheta of the next step is
            // -zetaTheta div(u): a bulk viscosity (docs/cpp.md "The implicit
            // Theta coupling")
            const volScalarField alphaR(max(alpha, residualAlpha_));
            const dimensionedScalar deltaT(runTime_.deltaT());
            const dimensionedScalar gammaCoeff0(gammaCoeff.dimensions(), Zero);
            zetaTheta_ =
                sqr(PsCoeff)*max(Theta_, 0*ThetaSmall)*deltaT
               /(1.5*rho*alphaR + max(gammaCoeff, gammaCoeff0)*deltaT);
        }

        // Frictional pressure and viscosity, as in kineticTheory
        volScalarField pf
        (
            frictionalStressModel_->frictionalPressure
            (
                phase_,
                alphaMinFriction_,
                alphaMax_
            )
        );

        nuFric_ = frictionalStressModel_->nu
        (
            phase_,
            alphaMinFriction_,
            alphaMax_,
            pf/rho,
            D
        );

        // Limit viscosity and add frictional viscosity
        nut_.min(maxNut_);
        nuFric_ = min(nuFric_, maxNut_ - nut_);
        nut_ += nuFric_;
    }

    if (writeDiagnostics_)
    {
        // pPrime as the solvers' phase-pressure term uses it (kinetic and
        // frictional parts), and the force that term puts on the phase: the
        // solvers subtract rAUf interpolate(pPrime) snGrad(alpha) |Sf| from
        // the phase's predicted flux with faceMomentum (reacting families:
        // MomentumTransferPhaseSystem::phiFfs; twoPhaseEulerFoam:
        // pUf/pEqn.H), interpolate(rAU pPrime) snGrad(alpha) |Sf| without
        // (phiFs, pU/pEqn.H), i.e. the face force -pPrime_f snGrad(alpha)
        // |Sf| (exactly with faceMomentum), reconstructed to the cells. On a
        // uniform Cartesian mesh its volume integral is the solvers' total
        // force, -A sum_faces pPrime_f (alpha_N - alpha_P); in the continuum
        // it would be -int grad(p) dV, the particle pressure on the
        // boundary. The difference is the part of the bed's weight that
        // this term carries (docs/cpp.md "The phase-pressure force").
        // Computed from the alpha and pPrime of this correct(): one alpha
        // solve behind the solver's own, which time averages do not see.
        // The face value is the solvers' own: fvc::interpolate with the
        // scheme fvSchemes names for interpolate(pPrime.<phase>) (linear,
        // or phasePressureSecant), written as pPrimef.<phase>.
        const tmp<volScalarField> tpPrime(pPrime());
        surfaceScalarField pPrimef(fvc::interpolate(tpPrime()));
        phasePressureForce_ = -fvc::reconstruct
        (
            pPrimef*fvc::snGrad(alpha_)*mesh_.magSf()
        );

        if (mesh_.time().writeTime())
        {
            tpPrime().write();
            pPrimef.rename(IOobject::groupName("pPrimef", phase_.name()));
            pPrimef.write();
        }
    }

    if (debug)
    {
        Info<< typeName << ':' << nl
            << "    max(Theta) = " << max(Theta_).value() << nl
            << "    max(nut) = " << max(nut_).value() << endl;
    }
}


// ************************************************************************* //
