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

#include "ChialvoSundaresanCoeffs.H"
#include "RoughSpheresTable.H"
#include "mktKeywords.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace kineticTheoryModels
{
    defineTypeNameAndDebug(ChialvoSundaresanCoeffs, 0);
}
}


const Foam::Enum
<
    Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::muExtrapolationType
>
Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::muExtrapolationNames
({
    {muExtrapolationType::error, "error"},
    {muExtrapolationType::clamp, "clamp"}
});


const Foam::Enum
<
    Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::
    conductivityCorrectionType
>
Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::
conductivityCorrectionNames
({
    {conductivityCorrectionType::none, "none"},
    {conductivityCorrectionType::deltaTau, "deltaTau"}
});


const Foam::Enum
<
    Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::shearCorrectionType
>
Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::shearCorrectionNames
({
    {shearCorrectionType::none, "none"},
    {shearCorrectionType::shearRatio, "shearRatio"},
    {shearCorrectionType::shearRatioRoughSpheres, "shearRatioRoughSpheres"}
});


namespace
{
    // Table II of the paper
    const Foam::scalar muTable0[] = {0.0, 0.1, 0.3, 0.5, 1.0};
    const Foam::scalar phicTable0[] = {0.636, 0.613, 0.596, 0.587, 0.581};
    const Foam::scalar etasTable0[] = {0.105, 0.268, 0.357, 0.382, 0.405};

    Foam::scalarList table(const Foam::scalar* v)
    {
        Foam::scalarList l(5);
        for (int i = 0; i < 5; ++i)
        {
            l[i] = v[i];
        }
        return l;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::interpolate
(
    const scalarList& x,
    const scalarList& y,
    const scalar xi
)
{
    // The rule of python/mkt/params.py (Parameters.interpolate): xi clamped
    // to [x[0], x[n-1]]; i = the last node with x[i] <= xi (at most n - 2);
    // w = (xi - x[i])/(x[i+1] - x[i]); (1 - w) y[i] + w y[i+1] (exact at the
    // nodes)
    const label n = x.size();
    const scalar m = min(max(xi, x[0]), x[n - 1]);
    label i = 0;
    while (i + 1 < n - 1 && x[i + 1] <= m)
    {
        ++i;
    }
    const scalar w = (m - x[i])/(x[i + 1] - x[i]);
    return (1.0 - w)*y[i] + w*y[i + 1];
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::ChialvoSundaresanCoeffs
(
    const dictionary& coeffs,
    const dictionary& eDict
)
:
    muTable_(table(muTable0)),
    phicTable_(table(phicTable0)),
    etasTable_(table(etasTable0)),
    muExtrapolation_(muExtrapolationType::error),
    gammaDotMin_("gammaDotMin", dimless/dimTime, 1e-6),
    constants_()
{
    read(coeffs, eDict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::read
(
    const dictionary& dict,
    const dictionary& eDict
)
{
    ChialvoSundaresanClosures::Constants& c = constants_;

    // Restitution coefficient (from eDict; inside stock kineticTheory this is
    // kineticTheoryCoeffs, and an e in ChialvoSundaresanCoeffs must agree)
    c.e = mkt::readE(eDict);
    if (&eDict != &dict && dict.found("e", keyType::LITERAL))
    {
        const scalar e2 = dimensionedScalar("e", dimless, dict).value();
        if (e2 != c.e)
        {
            mkt::fatalKeyword
            (
                dict,
                "e",
                "e = " + mkt::toString(e2) + " differs from e = "
              + mkt::toString(c.e) + " of " + eDict.name()
              + "; inside kineticTheory, e is read from kineticTheoryCoeffs:"
                " remove it here"
            );
        }
    }

    // Table II
    muTable_ =
        mkt::getListOrDefault
        (
            dict, "muTable", table(muTable0), mkt::range::atLeast(0), "node"
        );
    phicTable_ =
        mkt::getListOrDefault
        (
            dict,
            "phicTable",
            table(phicTable0),
            mkt::range(0, false, 1, false),
            "phic"
        );
    etasTable_ =
        mkt::getListOrDefault
        (
            dict, "etasTable", table(etasTable0), mkt::range::atLeast(0), "etas"
        );

    const label n = muTable_.size();
    if (n < 2)
    {
        mkt::fatalKeyword
        (
            dict,
            "muTable",
            "muTable = " + mkt::toString(muTable_)
          + " must have at least 2 nodes"
        );
    }
    auto sameLength = [&dict, n](const word& keyword, const scalarList& l)
    {
        if (l.size() != n)
        {
            mkt::fatalKeyword
            (
                dict,
                keyword,
                keyword + " has " + std::to_string(l.size())
              + " values but muTable has " + std::to_string(n)
              + ": Table II lists must have equal lengths"
            );
        }
    };
    sameLength("phicTable", phicTable_);
    sameLength("etasTable", etasTable_);
    for (label i = 1; i < n; ++i)
    {
        if (!(muTable_[i] > muTable_[i - 1]))
        {
            mkt::fatalKeyword
            (
                dict,
                "muTable",
                "muTable = " + mkt::toString(muTable_)
              + " must be strictly increasing in mu (node "
              + std::to_string(i) + ")"
            );
        }
    }

    // Constants of Sec. IV, f(mu), psi and chi
    c.I0 = mkt::getPaperConstant(dict, "I0", 0.2, true);
    c.alpha = mkt::getPaperConstant(dict, "alpha", 0.36, false);
    c.alpha1 = mkt::getPaperConstant(dict, "alpha1", 0.06, false);
    c.alpha2 = mkt::getPaperConstant(dict, "alpha2", 0.58, false);
    c.fA = mkt::getPaperConstant(dict, "fA", 1.5, false);
    c.fB = mkt::getPaperConstant(dict, "fB", 3.0, false);
    c.psiA = mkt::getPaperConstant(dict, "psiA", 0.3, false);
    c.psiB = mkt::getPaperConstant(dict, "psiB", 2.0/3.0, false);
    c.psiC = mkt::getPaperConstant(dict, "psiC", 8.0, false);
    c.chiExponent = mkt::getPaperConstant(dict, "chiExponent", 1.5, true);

    // Regularisation
    c.deltaPhiReg =
        mkt::readDeltaPhiReg(dict, min(phicTable_), "min(phicTable)");

    // Torquato's g0 (Eq. 12), the unsheared limit of shearCorrection
    // shearRatio and the g0 of the Torquato radial model, needs phic above
    // its freezing point phif (plus the regularisation's width): refused
    // below, rather than a silent fallback (as params.Parameters in NumPy)
    const scalar phif = ChialvoSundaresanClosures::phifTorquato;
    const scalar lim = phif + c.deltaPhiReg;
    forAll(phicTable_, i)
    {
        if (!(phicTable_[i] > lim))
        {
            mkt::fatalKeyword
            (
                dict,
                "phicTable",
                "phicTable = " + mkt::toString(phicTable_) + ": node "
              + std::to_string(i) + " = " + mkt::toString(phicTable_[i])
              + " must be > phif + deltaPhiReg = " + mkt::toString(lim)
              + " (Torquato's g0, Eq. 12, freezing point phif = "
              + mkt::toString(phif) + ")"
            );
        }
    }
    c.phiMin = mkt::readPhiMin(dict);
    gammaDotMin_.value() =
        mkt::getScalarOrDefault
        (
            dict,
            "gammaDotMin",
            1e-6,
            mkt::range::above(0),
            dimless/dimTime,
            " [1/s]"
        );
    c.gammaDotMin = gammaDotMin_.value();

    muExtrapolation_ =
        mkt::getEnumOrDefault
        (
            dict,
            "muExtrapolation",
            muExtrapolationNames,
            muExtrapolationType::error
        );

    // Beyond the paper: the correction of Table I in unsheared states
    // (docs/model.md); the default is defined in ChialvoSundaresanClosures.H
    c.shearCorrection =
        mkt::getEnumOrDefault
        (
            dict,
            "shearCorrection",
            shearCorrectionNames,
            ChialvoSundaresanClosures::shearCorrectionDefault
        );

    // Friction coefficient
    c.mu =
        mkt::getScalar
        (
            dict,
            "mu",
            mkt::range::atLeast(0),
            "the interparticle friction coefficient"
        );
    c.phic = phic(dict, c.mu);
    c.etas = interpolate(muTable_, etasTable_, c.mu);

    // psi is infinite for e = 1 with friction, Eq. (32) (checked before any
    // arithmetic: OpenFOAM traps floating-point exceptions)
    if (c.e == 1 && c.mu > 0)
    {
        mkt::fatalKeyword
        (
            eDict,
            "e",
            "e = 1 with mu = " + mkt::toString(c.mu)
          + " > 0 makes psi of Eq. (32) infinite ((1 - e^2)^(-psiB)):"
            " use e < 1"
        );
    }
    const scalar eeff = c.e - ChialvoSundaresanClosures::f(c.mu, c.fA, c.fB);
    if (!(eeff > -1))
    {
        mkt::fatalKeyword
        (
            dict,
            "fA",
            "eeff = e - fA mu exp(-fB mu) = " + mkt::toString(eeff)
          + " must be > -1"
        );
    }

    ChialvoSundaresanClosures::derive(c);

    c.rotationRho.clear();
    c.rotationAT.clear();
    c.rotationAR.clear();
    c.rotationRho0 = -1;
    if
    (
        c.shearCorrection
     == ChialvoSundaresanClosures::ShearCorrection::shearRatioRoughSpheres
    )
    {
        readRotationTable(dict);
        c.rotationRho0 =
            ChialvoSundaresanClosures::balanceRho(c.rotationRho, c.rotationAR);
    }
}


void Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::readRotationTable
(
    const dictionary& dict
)
{
    // The two-temperature factors a_T(rho), a_R(rho) of the particles' e and
    // mu (python/mkt/rough_spheres.py; written by `mkt tables --rotation`)
    ChialvoSundaresanClosures::Constants& c = constants_;
    if (!dict.found("rotationTable", keyType::LITERAL))
    {
        // computed from the calibration's contact law at the model's e and mu
        // (RoughSpheresTable.H: the algorithm of python/mkt/rough_spheres.py)
        ChialvoSundaresanClosures::roughSpheres::table
        (
            c.e, c.mu, c.rotationRho, c.rotationAT, c.rotationAR
        );
        return;
    }
    if (!dict.isDict("rotationTable"))
    {
        mkt::fatalKeyword
        (
            dict,
            "rotationTable",
            "rotationTable must be a sub-dictionary { e; mu; rho (...); aT (...);"
            " aR (...); } of the particles' e and mu (`mkt tables --rotation`;"
            " without it the library computes the table of the calibration's"
            " contact law)"
        );
    }
    const dictionary& t = dict.subDict("rotationTable");
    for (const word k : {"e", "mu"})
    {
        const scalar v =
            mkt::getScalar(t, k, mkt::range::atLeast(0), "rotationTable's");
        const scalar model = (k == "e") ? c.e : c.mu;
        if (v != model)
        {
            mkt::fatalKeyword
            (
                t,
                k,
                "rotationTable " + k + " = " + mkt::toString(v)
              + " differs from the model's " + k + " = "
              + mkt::toString(model)
              + ": the table is for one particle pair (write it for this"
                " one with `mkt tables --rotation`)"
            );
        }
    }
    const scalarList none;
    const scalarList rho
    (
        mkt::getListOrDefault(t, "rho", none, mkt::range::above(0), "node")
    );
    const scalarList aT
    (
        mkt::getListOrDefault
        (
            t, "aT", none, mkt::range(-GREAT, false, GREAT, false), "a_T"
        )
    );
    const scalarList aR
    (
        mkt::getListOrDefault
        (
            t, "aR", none, mkt::range(-GREAT, false, GREAT, false), "a_R"
        )
    );
    if (rho.size() < 2)
    {
        mkt::fatalKeyword
        (
            t,
            "rho",
            "rho has " + std::to_string(rho.size())
          + " nodes: the rotation table needs at least 2"
        );
    }
    for (const word k : {"aT", "aR"})
    {
        const label m = (k == "aT") ? aT.size() : aR.size();
        if (m != rho.size())
        {
            mkt::fatalKeyword
            (
                t,
                k,
                k + " has " + std::to_string(m) + " values but rho has "
              + std::to_string(rho.size()) + ": equal lengths required"
            );
        }
    }
    for (label i = 1; i < rho.size(); ++i)
    {
        if (!(rho[i] > rho[i - 1]))
        {
            mkt::fatalKeyword
            (
                t,
                "rho",
                "rho must be strictly increasing (node " + std::to_string(i)
              + " = " + mkt::toString(rho[i]) + ")"
            );
        }
    }
    c.rotationRho.assign(rho.begin(), rho.end());
    c.rotationAT.assign(aT.begin(), aT.end());
    c.rotationAR.assign(aR.begin(), aR.end());
}


Foam::scalar Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::phic
(
    const dictionary& dict,
    const scalar mu
) const
{
    // mu >= 0 is checked where it is read
    const label n = muTable_.size();
    if
    (
        muExtrapolation_ == muExtrapolationType::error
     && (mu < muTable_[0] || mu > muTable_[n - 1])
    )
    {
        mkt::fatalKeyword
        (
            dict,
            "mu",
            "mu = " + mkt::toString(mu) + " is outside the table muTable = "
          + mkt::toString(muTable_)
          + " (set muExtrapolation clamp; to use the end values)"
        );
    }
    return interpolate(muTable_, phicTable_, mu);
}


void Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::
readConductivityCorrection
(
    const dictionary& dict
)
{
    constants_.deltaLambdaTau =
        mkt::getEnumOrDefault
        (
            dict,
            "conductivityCorrection",
            conductivityCorrectionNames,
            conductivityCorrectionType::none
        )
     == conductivityCorrectionType::deltaTau;
}


void Foam::kineticTheoryModels::ChialvoSundaresanCoeffs::write
(
    Ostream& os
) const
{
    const ChialvoSundaresanClosures::Constants& c = constants_;
    os  << "    e = " << c.e << ", mu = " << c.mu
        << ", phic(mu) = " << c.phic << ", etas(mu) = " << c.etas << nl
        << "    muTable " << muTable_ << nl
        << "    phicTable " << phicTable_ << nl
        << "    etasTable " << etasTable_ << nl
        << "    I0 " << c.I0 << ", alpha " << c.alpha
        << ", alpha1 " << c.alpha1 << ", alpha2 " << c.alpha2 << nl
        << "    fA " << c.fA << ", fB " << c.fB
        << " (eeff = " << c.eeff << ")"
        << ", psiA " << c.psiA << ", psiB " << c.psiB << ", psiC " << c.psiC
        << " (psi = " << c.psi << ")" << nl
        << "    chiExponent " << c.chiExponent
        << ", deltaPhiReg " << c.deltaPhiReg
        << ", phiMin " << c.phiMin
        << ", gammaDotMin " << c.gammaDotMin
        << ", muExtrapolation " << muExtrapolationNames[muExtrapolation_]
        << nl
        << "    shearCorrection "
        << shearCorrectionNames[c.shearCorrection];
    if (!c.rotationRho.empty())
    {
        os  << " (rotationTable: " << c.rotationRho.size() << " nodes, rho "
            << c.rotationRho.front() << " to " << c.rotationRho.back() << ")";
    }
    os  << endl;
}


// ************************************************************************* //
