/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::noShifting

Description
    No particle shifting (the standard scheme).

Usage
    shifting { type none; }

SourceFiles
    noShifting.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_noShifting_H
#define SPH_shiftingModels_noShifting_H

#include "particleShifting.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

class noShifting
:
    public particleShifting
{


public:

    //- Runtime type information
    TypeName("none");

    explicit noShifting(const dictionary& dict);

    //- Adds nothing to the rate loop
    template<int D>
    using term = emptyTerm<D>;

};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif
