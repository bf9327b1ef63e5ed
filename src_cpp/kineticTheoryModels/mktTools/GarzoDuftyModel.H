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
    Foam::mkt::GarzoDuftyModel

Description
    What the three Garzo-Dufty sub-models of stock kineticTheory
    (viscosityModels::GarzoDufty, conductivityModels::GarzoDufty,
    granularPressureModels::GarzoDufty) share: construction from the
    kineticTheoryCoeffs dictionary and the reading of their one coefficient,

        phiMin  the floor of phi inside the closures, (0, 0.01], default
                1e-6, from kineticTheoryCoeffs.ChialvoSundaresanCoeffs if
                present, else from kineticTheoryCoeffs;

    e (used through the argument of each closure) is checked in
    kineticTheoryCoeffs as well, so that e outside (0, 1] stops the run with
    the keyword named.

    BaseModel is the stock sub-model base class (viscosityModel,
    conductivityModel or granularPressureModel), which holds dict_.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef mktGarzoDuftyModel_H
#define mktGarzoDuftyModel_H

#include "mktKeywords.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mkt
{

/*---------------------------------------------------------------------------*\
                       Class GarzoDuftyModel Declaration
\*---------------------------------------------------------------------------*/

template<class BaseModel>
class GarzoDuftyModel
:
    public BaseModel
{
    //- Check e and read phiMin from the kineticTheoryCoeffs dictionary
    static scalar readPhiMin(const dictionary& dict)
    {
        mkt::readE(dict);
        return
            mkt::readPhiMin(dict.optionalSubDict("ChialvoSundaresanCoeffs"));
    }


protected:

    // Protected data

        //- Floor of phi inside the closure
        scalar phiMin_;


public:

    // Constructors

        //- Construct from the kineticTheoryCoeffs dictionary
        explicit GarzoDuftyModel(const dictionary& dict)
        :
            BaseModel(dict),
            phiMin_(readPhiMin(dict))
        {}


    //- Destructor
    virtual ~GarzoDuftyModel() = default;


    // Member Functions

        //- Re-read the coefficients
        virtual bool read()
        {
            phiMin_ = readPhiMin(this->dict_);
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace mkt
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
