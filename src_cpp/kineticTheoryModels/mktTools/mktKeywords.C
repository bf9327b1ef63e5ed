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

#include "mktKeywords.H"
#include "error.H"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

// * * * * * * * * * * * * * * * * * range * * * * * * * * * * * * * * * * //

Foam::mkt::range::range
(
    const scalar lo,
    const bool loIncluded,
    const scalar hi,
    const bool hiIncluded,
    const std::string& hiName
)
:
    lo_(lo),
    loIncluded_(loIncluded),
    hi_(hi),
    hiIncluded_(hiIncluded),
    hiName_(hiName)
{}


Foam::mkt::range Foam::mkt::range::above(const scalar lo)
{
    return
        range(lo, false, std::numeric_limits<scalar>::infinity(), false);
}


Foam::mkt::range Foam::mkt::range::atLeast(const scalar lo)
{
    return
        range(lo, true, std::numeric_limits<scalar>::infinity(), false);
}


bool Foam::mkt::range::contains(const scalar v) const
{
    // written so that a NaN fails every comparison
    return
        std::isfinite(v)
     && (loIncluded_ ? v >= lo_ : v > lo_)
     && (hiIncluded_ ? v <= hi_ : v < hi_);
}


std::string Foam::mkt::range::str() const
{
    if (std::isinf(hi_))
    {
        return (loIncluded_ ? ">= " : "> ") + toString(lo_);
    }
    const std::string hi =
        hiName_.empty() ? toString(hi_) : hiName_ + " = " + toString(hi_);
    return
        "in " + std::string(loIncluded_ ? "[" : "(") + toString(lo_) + ", "
      + hi + (hiIncluded_ ? "]" : ")");
}


// * * * * * * * * * * * * * * * Text for messages  * * * * * * * * * * * * //

std::string Foam::mkt::toString(const scalar v)
{
    // the shortest text that reads back as v (at most 17 significant digits)
    char buf[32];
    for (int digits = 1; digits <= 17; ++digits)
    {
        std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
        if (std::strtod(buf, nullptr) == v)
        {
            break;
        }
    }
    // an integer that %g put in exponent form ("9e+01" for 90): as written
    if
    (
        std::strchr(buf, 'e') && std::fabs(v) >= 1 && std::fabs(v) < 1e15
     && v == std::floor(v)
    )
    {
        std::snprintf(buf, sizeof(buf), "%.0f", v);
    }
    return buf;
}


std::string Foam::mkt::toString(const scalarList& v)
{
    std::string s("(");
    forAll(v, i)
    {
        s += (i ? " " : "") + toString(v[i]);
    }
    return s + ")";
}


std::string Foam::mkt::toString(const wordList& v)
{
    std::string s("(");
    forAll(v, i)
    {
        s += (i ? " " : "") + std::string(v[i]);
    }
    return s + ")";
}


// * * * * * * * * * * * * * * * * * Errors  * * * * * * * * * * * * * * * * //

void Foam::mkt::fatalKeyword
(
    const dictionary& dict,
    const word& keyword,
    const std::string& message
)
{
    const entry* eptr = dict.findEntry(keyword, keyType::LITERAL);

    FatalIOErrorInFunction(dict)
        << "Invalid keyword '" << keyword << "' in dictionary "
        << dict.name();
    if (eptr)
    {
        FatalIOError << " (line " << eptr->startLineNumber() << ")";
    }
    FatalIOError
        << ":" << nl << "    " << keyword << ": " << message.c_str() << nl
        << exit(FatalIOError);
}


// * * * * * * * * * * * * * * * * * Readers * * * * * * * * * * * * * * * * //

namespace
{
    Foam::scalar checked
    (
        const Foam::dictionary& dict,
        const Foam::word& keyword,
        const Foam::scalar v,
        const Foam::mkt::range& valid,
        const std::string& note
    )
    {
        if (!valid.contains(v))
        {
            Foam::mkt::fatalKeyword
            (
                dict,
                keyword,
                keyword + " = " + Foam::mkt::toString(v) + " must be "
              + valid.str() + note
            );
        }
        return v;
    }
}


Foam::scalar Foam::mkt::getScalar
(
    const dictionary& dict,
    const word& keyword,
    const range& valid,
    const std::string& what,
    const dimensionSet& dims
)
{
    if (!dict.found(keyword, keyType::LITERAL))
    {
        fatalKeyword
        (
            dict,
            keyword,
            what + " " + keyword + " is required (a value " + valid.str() + ")"
        );
    }
    return
        checked
        (
            dict,
            keyword,
            dimensionedScalar(keyword, dims, dict).value(),
            valid,
            ""
        );
}


Foam::scalar Foam::mkt::getScalarOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const range& valid,
    const dimensionSet& dims,
    const std::string& note
)
{
    return
        checked
        (
            dict,
            keyword,
            dimensionedScalar::getOrDefault(keyword, dict, dims, deflt).value(),
            valid,
            note
        );
}


Foam::scalar Foam::mkt::getPaperConstant
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const bool strict
)
{
    return
        getScalarOrDefault
        (
            dict,
            keyword,
            deflt,
            strict ? range::above(0) : range::atLeast(0),
            dimless,
            " (the paper's value is " + toString(deflt) + ")"
        );
}


Foam::scalarList Foam::mkt::getListOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalarList& deflt,
    const range& valid,
    const std::string& what
)
{
    const scalarList v(dict.getOrDefault<scalarList>(keyword, deflt));
    forAll(v, i)
    {
        if (!valid.contains(v[i]))
        {
            fatalKeyword
            (
                dict,
                keyword,
                keyword + " = " + toString(v) + ": each " + what + " must be "
              + valid.str() + " (node " + std::to_string(i) + ")"
            );
        }
    }
    return v;
}


// * * * * * * * * * * * * * Keywords of the model  * * * * * * * * * * * * //

Foam::scalar Foam::mkt::readE(const dictionary& dict)
{
    return
        getScalar
        (
            dict,
            "e",
            range(0, false, 1, true),
            "the restitution coefficient"
        );
}


Foam::scalar Foam::mkt::readPhiMin(const dictionary& dict)
{
    return
        getScalarOrDefault(dict, "phiMin", 1e-6, range(0, false, 0.01, true));
}


Foam::scalar Foam::mkt::readDeltaPhiReg
(
    const dictionary& dict,
    const scalar upper,
    const std::string& upperName
)
{
    return
        getScalarOrDefault
        (
            dict,
            "deltaPhiReg",
            1e-3,
            range(0, false, upper, false, upperName)
        );
}


// ************************************************************************* //
