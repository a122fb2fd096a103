// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "noShifting.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(noShifting, 0);
    addToRunTimeSelectionTable(particleShifting, noShifting, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::noShifting::noShifting(const dictionary& dict)
:
    particleShifting(dict)
{}
