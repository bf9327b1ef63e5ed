/*---------------------------------------------------------------------------*\
    mkt: the Chialvo & Sundaresan (2013) modified kinetic theory for OpenFOAM
-------------------------------------------------------------------------------
    Copyright (C) 2026 mkt contributors
    Derived from the OpenFOAM v1912 applications and the
    twoPhaseEulerFoam solvers (set-up of the case and the phase system):
    Copyright (C) 2011-2019 OpenFOAM Foundation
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

Application
    mktEvaluateClosures (twoPhaseEulerFoam family)
    mktReactingEvaluateClosures (reactingTwoPhaseEulerFoam family)
    mktMultiphaseEvaluateClosures (reactingMultiphaseEulerFoam family; -ras
        constructs the case's multiphaseSystem and corrects its first phase)

Description
    Evaluates kinetic-theory closures cell by cell on an N-cell mesh for a
    table of local states and writes every quantity with full double
    precision, for point-by-point verification against the NumPy reference
    (python/mkt/verify/, `mkt verify`; docs/verification.md).

    What is evaluated (system/evaluateClosuresDict):

      - stock and plug-in sub-models, selected through the stock run-time
        selectors (kineticTheoryModels::radialModel::New(dict), ...):
        radial g0, g0prime; granular pressure coefficient and its derivative;
        viscosity nu; conductivity kappa. The inputs g0 and g0prime of the
        pressure, viscosity and conductivity models are taken from the state
        table, so that each sub-model is checked on its own;
      - (plug-in builds only) the per-cell closures of the Chialvo &
        Sundaresan RAS model, through ChialvoSundaresanClosures.H (its entry
        point evaluateCell, with the shearCorrection of the set's
        ChialvoSundaresanCoeffs) with the constants read by the library's
        ChialvoSundaresanCoeffs class, and the shear weight w (shearWeight);
      - with -ras: the RAS model itself. The case's two-phase system is
        constructed (its particle phase carries the RAS model of
        constant/turbulenceProperties.<phase>), the particle turbulence is
        corrected once (after one time step of the controlDict's deltaT) and
        the model's fields are written: nut, pPrime and the registered
        Theta, kappa, lambda, gs0, nuFric, gammaDot, chi, ps, Gamma, Jvis,
        nuYield of the phase (columns ras.*; output ras.dat).

    The states (one per cell): alpha, Theta [m2/s2], gammaDot [1/s], e, mu,
    d [m], rho [kg/m3], g0, g0prime and, optionally, Theta_r [m2/s2] (the
    rotational temperature of shearCorrection shearRatioRoughSpheres; 0 if
    absent). e and mu are per cell in the table but
    per model in OpenFOAM (a dimensionedScalar and a coefficient): the cells
    are grouped by (e, mu) and every group is evaluated with its own models.

    Output (written atomically: temporary file, then rename):
        # mktEvaluateClosures <family>
        # rows <N> columns <M>
        # names <name1> <name2> ...
        binary | ascii
    then N rows of M doubles, raw little-endian float64 (binary, default) or
    text with 17 significant digits (-ascii).

Usage
    mktEvaluateClosures [-case dir] [-dict file] [-output file] [-ascii] [-ras]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOdictionary.H"
#include "zeroGradientFvPatchFields.H"

#include "radialModel.H"
#include "granularPressureModel.H"
#include "viscosityModel.H"
#include "conductivityModel.H"

#ifdef MKT_WITH_PLUGIN
    #include "ChialvoSundaresanClosures.H"
    #include "ChialvoSundaresanCoeffs.H"
#endif

#if defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    #include "multiphaseSystem.H"
#else
    #include "twoPhaseSystem.H"
#endif
#include "phaseModel.H"
#include "uniformDimensionedFields.H"
#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    #include "PhaseCompressibleTurbulenceModel.H"
#endif

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <utility>

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    #define MKT_APP_FAMILY "twoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGTWOPHASEEULERFOAM)
    #define MKT_APP_FAMILY "reactingTwoPhaseEulerFoam"
#elif defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    #define MKT_APP_FAMILY "reactingMultiphaseEulerFoam"
#else
    #error "define MKT_FAMILY_TWOPHASEEULERFOAM, MKT_FAMILY_REACTINGTWOPHASEEULERFOAM or MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM"
#endif

using namespace Foam;

// * * * * * * * * * * * * * * * * Helpers * * * * * * * * * * * * * * * * //

namespace
{

//- A table of named columns of N doubles
class resultTable
{
    label n_;
    DynamicList<word> names_;
    DynamicList<scalarField*> cols_;

public:

    explicit resultTable(const label n) : n_(n) {}

    ~resultTable()
    {
        forAll(cols_, i)
        {
            delete cols_[i];
        }
    }

    //- Column by name, created (NaN-filled) on first use
    scalarField& operator()(const word& name)
    {
        forAll(names_, i)
        {
            if (names_[i] == name)
            {
                return *cols_[i];
            }
        }
        names_.append(name);
        cols_.append(new scalarField(n_, std::nan("")));
        return *cols_.last();
    }

    //- Copy the cells of a group from a field
    void set(const word& name, const labelList& cells, const scalarField& v)
    {
        scalarField& c = operator()(name);
        forAll(cells, i)
        {
            c[cells[i]] = v[cells[i]];
        }
    }

    void write(const fileName& path, const bool ascii) const
    {
        const fileName tmp(path + ".tmp");
        {
            std::ofstream os(tmp.c_str(), std::ios::binary | std::ios::trunc);
            if (!os.good())
            {
                FatalErrorInFunction
                    << "Cannot open " << tmp << " for writing" << exit(FatalError);
            }
            os  << "# mktEvaluateClosures " << MKT_APP_FAMILY << '\n'
                << "# rows " << n_ << " columns " << names_.size() << '\n'
                << "# names";
            forAll(names_, i)
            {
                os  << ' ' << names_[i].c_str();
            }
            os  << '\n' << (ascii ? "ascii" : "binary") << '\n';

            if (ascii)
            {
                os  << std::setprecision(17);
                for (label r = 0; r < n_; ++r)
                {
                    forAll(cols_, j)
                    {
                        os  << (j ? " " : "") << (*cols_[j])[r];
                    }
                    os  << '\n';
                }
            }
            else
            {
                List<double> row(names_.size());
                for (label r = 0; r < n_; ++r)
                {
                    forAll(cols_, j)
                    {
                        row[j] = (*cols_[j])[r];
                    }
                    os.write
                    (
                        reinterpret_cast<const char*>(row.cdata()),
                        std::streamsize(sizeof(double)*row.size())
                    );
                }
            }
            os.flush();
            if (!os.good())
            {
                FatalErrorInFunction
                    << "Error writing " << tmp << exit(FatalError);
            }
        }
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
        {
            FatalErrorInFunction
                << "Cannot rename " << tmp << " to " << path
                << exit(FatalError);
        }
    }
};


//- A cell field with the given internal values; zero-gradient patches, so
//  that the models' patch evaluation sees the adjacent cell's state
tmp<volScalarField> makeField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const scalarField& values
)
{
    tmp<volScalarField> tf
    (
        new volScalarField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensionedScalar(dims, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    volScalarField& f = tf.ref();
    f.primitiveFieldRef() = values;
    f.correctBoundaryConditions();
    return tf;
}


//- Read a state column of n values
scalarField readColumn(const dictionary& dict, const word& key, const label n)
{
    scalarField v(dict.get<scalarField>(key));
    if (v.size() != n)
    {
        FatalIOErrorInFunction(dict)
            << "states/" << key << " has " << v.size() << " values but the mesh"
            << " has " << n << " cells" << exit(FatalIOError);
    }
    return v;
}


//- Word list of models of a kind (empty if absent)
wordList modelList(const dictionary& dict, const word& key)
{
    return dict.getOrDefault<wordList>(key, wordList());
}


//- For every type named in the list <key>s of setDict: select the sub-model
//  of that type through the stock selector Model::New (setDict with
//  <key> = type) and call eval(type, model)
template<class Model, class Eval>
void forEachModel
(
    const dictionary& setDict,
    const word& key,
    const Eval& eval
)
{
    for (const word& type : modelList(setDict, key + "s"))
    {
        dictionary d(setDict);
        d.set(key, type);
        autoPtr<Model> m(Model::New(d));
        eval(type, m());
    }
}


//- The RAS model itself: construct the case's two-phase system (its particle
//  phase carries the RAS model of constant/turbulenceProperties.<phase>),
//  correct the particle turbulence once and write the model's fields
int evaluateRAS(const argList& args, Time& runTime, fvMesh& mesh)
{
    #include "readGravitationalAcceleration.H"

#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    twoPhaseSystem fluid(mesh, g);
    phaseModel& phase = fluid.phase1();
#elif defined(MKT_FAMILY_REACTINGMULTIPHASEEULERFOAM)
    // the first phase of phases (...) carries the RAS model
    (void)g;
    #include "readhRef.H"
    autoPtr<multiphaseSystem> fluidPtr(multiphaseSystem::New(mesh));
    phaseModel& phase = fluidPtr->phases()[0];
#else
    // g (and hRef) are looked up from the registry by the phase system
    (void)g;
    #include "readhRef.H"
    autoPtr<twoPhaseSystem> fluidPtr(twoPhaseSystem::New(mesh));
    twoPhaseSystem& fluid = fluidPtr();
    phaseModel& phase = fluid.phase1();
#endif
    Info<< "Particle phase " << phase.name() << nl << endl;

    ++runTime;
#if defined(MKT_FAMILY_TWOPHASEEULERFOAM)
    phase.turbulence().correct();
    tmp<volScalarField> tnut(phase.turbulence().nut());
    tmp<volScalarField> tpPrime(phase.turbulence().pPrime());
#else
    phase.correctTurbulence();
    tmp<volScalarField> tnut(phase.nut());
    tmp<volScalarField> tpPrime(phase.pPrime());
#endif

    const label n = mesh.nCells();
    resultTable table(n);
    const labelList all(identity(n));

    table.set("ras.alpha", all, phase.primitiveField());
    table.set("ras.nut", all, tnut().primitiveField());
    table.set("ras.pPrime", all, tpPrime().primitiveField());

    const char* fields[] =
    {
        "Theta", "kappa", "lambda", "gs0", "nuFric", "gammaDot", "chi", "ps",
        "Gamma", "Jvis", "nuYield", "Theta_r", "Gamma_r"
    };
    for (const char* f : fields)
    {
        const word name(IOobject::groupName(f, phase.name()));
        if (mesh.foundObject<volScalarField>(name))
        {
            table.set
            (
                word("ras.") + f,
                all,
                mesh.lookupObject<volScalarField>(name).primitiveField()
            );
        }
    }

    const fileName output
    (
        args.getOrDefault<fileName>("output", "ras.dat")
    );
    const fileName outPath
    (
        output.isAbsolute() ? output : fileName(runTime.path()/output)
    );
    table.write(outPath, args.found("ascii"));
    Info<< "Wrote " << outPath << nl << "End" << nl << endl;
    return 0;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * Main * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Evaluate kinetic-theory closures cell by cell for a table of states"
        " (" MKT_APP_FAMILY " family) and write them with full precision"
    );
    argList::noParallel();
    argList::addOption
    (
        "dict",
        "file",
        "the evaluation dictionary (default system/evaluateClosuresDict)"
    );
    argList::addOption
    (
        "output",
        "file",
        "the output file (default: entry 'output' of the dictionary)"
    );
    argList::addBoolOption("ascii", "write text (17 digits), not binary");
    argList::addBoolOption
    (
        "ras",
        "construct the two-phase system of the case and its particle RAS model,"
        " correct the model once and write its per-cell fields (ras.*)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    if (args.found("ras"))
    {
        return evaluateRAS(args, runTime, mesh);
    }

    const fileName dictPath
    (
        args.getOrDefault<fileName>
        (
            "dict",
            runTime.system()/"evaluateClosuresDict"
        )
    );

    IOdictionary evalDict
    (
        IOobject
        (
            dictPath.name(),
            dictPath.path(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    const label n = mesh.nCells();
    const dictionary& states = evalDict.subDict("states");

    const scalarField alpha(readColumn(states, "alpha", n));
    const scalarField Theta(readColumn(states, "Theta", n));
    const scalarField gammaDot(readColumn(states, "gammaDot", n));
    const scalarField eCol(readColumn(states, "e", n));
    const scalarField muCol(readColumn(states, "mu", n));
    const scalarField dCol(readColumn(states, "d", n));
    const scalarField rhoCol(readColumn(states, "rho", n));
    const scalarField g0Col(readColumn(states, "g0", n));
    const scalarField g0primeCol(readColumn(states, "g0prime", n));
    // the rotational temperature [m2/s2] (optional: read by the closures with
    // shearCorrection shearRatioRoughSpheres only; 0 if absent)
    const scalarField ThetaR
    (
        states.found("Theta_r")
      ? readColumn(states, "Theta_r", n)
      : scalarField(n, Zero)
    );

    tmp<volScalarField> talpha(makeField(mesh, "alpha", dimless, alpha));
    tmp<volScalarField> tTheta
    (
        makeField(mesh, "Theta", sqr(dimVelocity), Theta)
    );
    tmp<volScalarField> td(makeField(mesh, "d", dimLength, dCol));
    tmp<volScalarField> trho(makeField(mesh, "rho", dimDensity, rhoCol));
    tmp<volScalarField> tg0(makeField(mesh, "g0in", dimless, g0Col));
    tmp<volScalarField> tg0prime
    (
        makeField(mesh, "g0primein", dimless, g0primeCol)
    );

    // Group the cells by (e, mu)
    std::map<std::pair<scalar, scalar>, DynamicList<label>> groups;
    for (label i = 0; i < n; ++i)
    {
        groups[std::make_pair(eCol[i], muCol[i])].append(i);
    }

    resultTable table(n);

    // The inputs, echoed for the reader (and as a check of the parsing)
    labelList all(identity(n));
    table.set("in.alpha", all, alpha);
    table.set("in.Theta", all, Theta);
    table.set("in.gammaDot", all, gammaDot);
    table.set("in.e", all, eCol);
    table.set("in.mu", all, muCol);
    table.set("in.d", all, dCol);
    table.set("in.rho", all, rhoCol);
    table.set("in.g0", all, g0Col);
    table.set("in.g0prime", all, g0primeCol);
    table.set("in.Theta_r", all, ThetaR);

    // The sets of sub-models to evaluate: a list of dictionaries, each the
    // equivalent of a kineticTheoryCoeffs dictionary (alphaMax,
    // alphaMinFriction, model coefficient sub-dictionaries) with lists
    // radialModels, granularPressureModels, viscosityModels,
    // conductivityModels and a prefix for the column names.
    const PtrList<entry> modelSets
    (
        evalDict.lookup("modelSets")
    );

    Info<< "mktEvaluateClosures (" << MKT_APP_FAMILY << "): " << n
        << " cells, " << label(groups.size()) << " (e, mu) groups, "
        << modelSets.size() << " model sets" << nl << endl;

    for (const auto& grp : groups)
    {
        const scalar e = grp.first.first;
        const scalar mu = grp.first.second;
        const labelList cells(grp.second);
        const dimensionedScalar eDim("e", dimless, e);

        forAll(modelSets, seti)
        {
            // The set's dictionary with e and mu of the group
            dictionary setDict(modelSets[seti].dict());
            const word prefix(setDict.getOrDefault<word>("prefix", "stock"));
            setDict.set("e", e);
            if (setDict.found("ChialvoSundaresanCoeffs"))
            {
                setDict.subDict("ChialvoSundaresanCoeffs").set("mu", mu);
            }
            if (setDict.getOrDefault<bool>("setMu", false))
            {
                setDict.set("mu", mu);
            }

            const dimensionedScalar alphaMax
            (
                "alphaMax", dimless, setDict.getOrDefault<scalar>("alphaMax", 0.63)
            );
            const dimensionedScalar alphaMinFriction
            (
                "alphaMinFriction",
                dimless,
                setDict.getOrDefault<scalar>("alphaMinFriction", 0.5)
            );

            namespace ktm = kineticTheoryModels;

            forEachModel<ktm::radialModel>
            (
                setDict,
                "radialModel",
                [&](const word& type, const ktm::radialModel& m)
                {
                    const word base(prefix + ".radial." + type + ".");
                    table.set
                    (
                        base + "g0",
                        cells,
                        m.g0(talpha(), alphaMinFriction, alphaMax)()
                            .primitiveField()
                    );
                    table.set
                    (
                        base + "g0prime",
                        cells,
                        m.g0prime(talpha(), alphaMinFriction, alphaMax)()
                            .primitiveField()
                    );
                }
            );

            forEachModel<ktm::granularPressureModel>
            (
                setDict,
                "granularPressureModel",
                [&](const word& type, const ktm::granularPressureModel& m)
                {
                    const word base(prefix + ".pressure." + type + ".");
                    table.set
                    (
                        base + "coeff",
                        cells,
                        m.granularPressureCoeff(talpha(), tg0(), trho(), eDim)()
                            .primitiveField()
                    );
                    table.set
                    (
                        base + "coeffPrime",
                        cells,
                        m.granularPressureCoeffPrime
                        (
                            talpha(), tg0(), tg0prime(), trho(), eDim
                        )().primitiveField()
                    );
                }
            );

            forEachModel<ktm::viscosityModel>
            (
                setDict,
                "viscosityModel",
                [&](const word& type, const ktm::viscosityModel& m)
                {
                    table.set
                    (
                        prefix + ".viscosity." + type + ".nu",
                        cells,
                        m.nu(talpha(), tTheta(), tg0(), trho(), td(), eDim)()
                            .primitiveField()
                    );
                }
            );

            forEachModel<ktm::conductivityModel>
            (
                setDict,
                "conductivityModel",
                [&](const word& type, const ktm::conductivityModel& m)
                {
                    table.set
                    (
                        prefix + ".conductivity." + type + ".kappa",
                        cells,
                        m.kappa(talpha(), tTheta(), tg0(), trho(), td(), eDim)()
                            .primitiveField()
                    );
                }
            );

#ifdef MKT_WITH_PLUGIN
            // The per-cell closures of the RAS model, through the header the
            // library's models use and the library's coefficient reader
            if (setDict.getOrDefault<bool>("closures", false))
            {
                using namespace ChialvoSundaresanClosures;

                const dictionary& coeffs =
                    setDict.subDict("ChialvoSundaresanCoeffs");
                kineticTheoryModels::ChialvoSundaresanCoeffs csc
                (
                    coeffs,
                    setDict
                );
                csc.readConductivityCorrection(setDict);
                const Constants& c = csc.constants();

                const word base(prefix + ".closures.");
                const char* names[] =
                {
                    "phiE", "g0", "g0prime", "H", "dHdphi", "J", "Kprime",
                    "KprimeM", "beta", "M", "chi", "Iprime", "B", "deltaTau",
                    "p", "pPrime", "tau_s", "tau_inertial", "tau",
                    "nuInertial", "nuYield", "lambda", "kappa", "deltaGamma",
                    "gammaCoeff", "Gamma", "Jvis", "eeff", "psi", "phic",
                    "etas", "shearWeight", "Gamma_r", "Gamma_rCoeff"
                };
                const label nq = sizeof(names)/sizeof(names[0]);
                List<scalarField*> cols(nq);
                for (label q = 0; q < nq; ++q)
                {
                    cols[q] = &table(base + names[q]);
                }

                for (const label i : cells)
                {
                    const scalar rho = rhoCol[i];
                    const scalar d = dCol[i];
                    // the entry point of the RAS model for a cell state
                    // (with the shearCorrection of ChialvoSundaresanCoeffs)
                    const Cell cell =
                        evaluateCell
                        (
                            c, alpha[i], Theta[i], gammaDot[i], d, ThetaR[i]
                        );
                    const Static& s = cell.s;
                    const Local& l = cell.l;
                    const scalar v[] =
                    {
                        s.phi, s.g0, s.g0prime, s.H, s.dHdphi, s.J, s.Kp,
                        s.KpM, s.beta, M(s), l.chi, l.Iprime, l.B,
                        l.deltaTau,
                        rho*l.pByRho,
                        rho*std::max(Theta[i], 0.0)*s.dHdphi,
                        rho*l.tauYieldByRho,
                        rho*l.tauInertialByRho,
                        rho*(l.tauYieldByRho + l.tauInertialByRho),
                        l.nuInertial, l.nuYield, l.lambda, rho*l.kappa,
                        l.deltaGamma,
                        rho*l.GammaCoeff,
                        rho*l.GammaCoeff*std::max(Theta[i], 0.0),
                        rho*l.JvisByRho,
                        c.eeff, c.psi, c.phic, c.etas, cell.w,
                        rho*l.GammaRByRho, rho*l.GammaRCoeffByRho
                    };
                    for (label q = 0; q < nq; ++q)
                    {
                        (*cols[q])[i] = v[q];
                    }
                }
            }
#endif
        }
    }

    const fileName output
    (
        args.getOrDefault<fileName>
        (
            "output",
            evalDict.getOrDefault<fileName>("output", "closures.dat")
        )
    );
    const fileName outPath
    (
        output.isAbsolute() ? output : fileName(runTime.path()/output)
    );
    table.write(outPath, args.found("ascii"));

    Info<< "Wrote " << outPath << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
