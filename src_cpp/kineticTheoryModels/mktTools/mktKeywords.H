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
    Reading and validating keywords, shared by every class of the plug-in
    that reads a dictionary. Every invalid value stops the run with a
    FatalIOError that names the keyword, its value, the valid range (or the
    valid names) and the dictionary file with the line:

        Invalid keyword 'e' in dictionary "<file>.RAS.ChialvoSundaresanCoeffs"
        (line 10):
            e: e = 1.2 must be in (0, 1]

    Scalars are read as dimensionedScalar (a value may carry its dimensions,
    which are checked). dictionary::getCheckOrDefault and Enum::getOrDefault
    of v1912 validate too, but their messages name neither the value nor the
    valid range ("Entry 'e' with invalid input"; "linear is not in
    enumeration: (error clamp)" without the keyword), so the checks are made
    here; word options are Foam::Enum tables.

SourceFiles
    mktKeywords.C

\*---------------------------------------------------------------------------*/

#ifndef mktKeywords_H
#define mktKeywords_H

#include "dictionary.H"
#include "dimensionedScalar.H"
#include "scalarList.H"
#include "Enum.H"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

/*---------------------------------------------------------------------------*\
                           Class range Declaration
\*---------------------------------------------------------------------------*/

//- The valid values of a scalar keyword: an interval, open or closed at each
//  end; an infinite upper end means no upper bound (a NaN or an infinite
//  value is never valid)
class range
{
    scalar lo_;
    bool loIncluded_;
    scalar hi_;
    bool hiIncluded_;

    //- The name of the upper end in messages (e.g. "alphaMax"), if any
    std::string hiName_;

public:

    //- Construct from the two ends
    range
    (
        const scalar lo,
        const bool loIncluded,
        const scalar hi,
        const bool hiIncluded,
        const std::string& hiName = ""
    );

    //- > lo
    static range above(const scalar lo);

    //- >= lo
    static range atLeast(const scalar lo);

    //- Is v valid
    bool contains(const scalar v) const;

    //- As text: "> 0", ">= 0", "in (0, 1]", "in [0, alphaMax = 0.6]"
    std::string str() const;
};


// * * * * * * * * * * * * * * * Text for messages  * * * * * * * * * * * * //

//- A scalar as the shortest text that reads back as the same double
std::string toString(const scalar v);

//- A list of scalars, each as toString: (a b c)
std::string toString(const scalarList& v);

//- A list of words: (a b c)
std::string toString(const wordList& v);


// * * * * * * * * * * * * * * * * * Errors  * * * * * * * * * * * * * * * * //

//- Stop with a FatalIOError on keyword of dict (naming the keyword, the
//  dictionary and the line of the entry if present)
void fatalKeyword
(
    const dictionary& dict,
    const word& keyword,
    const std::string& message
);


// * * * * * * * * * * * * * * * * * Readers * * * * * * * * * * * * * * * * //

//- A required scalar in valid; missing: "<what> <keyword> is required (a
//  value <valid>)"
scalar getScalar
(
    const dictionary& dict,
    const word& keyword,
    const range& valid,
    const std::string& what,
    const dimensionSet& dims = dimless
);

//- A scalar with default deflt, in valid; note is appended to the message
scalar getScalarOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const range& valid,
    const dimensionSet& dims = dimless,
    const std::string& note = ""
);

//- A list of scalars with default deflt, each in valid; what names one
//  element in messages ("each <what> must be ...")
scalarList getListOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const scalarList& deflt,
    const range& valid,
    const std::string& what
);

//- A scalar of the paper with default deflt, > 0 (strict) or >= 0; the
//  message names the paper's value
scalar getPaperConstant
(
    const dictionary& dict,
    const word& keyword,
    const scalar deflt,
    const bool strict
);

//- A word option of names with default deflt; an unknown word stops with
//  "<keyword> <word> is not one of (<names>)"
template<class EnumType>
EnumType getEnumOrDefault
(
    const dictionary& dict,
    const word& keyword,
    const Enum<EnumType>& names,
    const EnumType deflt
)
{
    const word w(dict.getOrDefault<word>(keyword, names[deflt]));
    if (!names.found(w))
    {
        fatalKeyword
        (
            dict,
            keyword,
            keyword + " " + w + " is not one of " + toString(names.names())
        );
    }
    return names[w];
}


// * * * * * * * * * * * * * Keywords of the model  * * * * * * * * * * * * //

//- The restitution coefficient e, required, in (0, 1]
scalar readE(const dictionary& dict);

//- The floor of phi inside the closures, phiMin in (0, 0.01], default 1e-6
scalar readPhiMin(const dictionary& dict);

//- The dense regularisation deltaPhiReg in (0, upper), default 1e-3;
//  upperName names the upper end in messages
scalar readDeltaPhiReg
(
    const dictionary& dict,
    const scalar upper,
    const std::string& upperName
);


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mkt
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
