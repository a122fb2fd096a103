#include "deltaPlusShifting.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(deltaPlusShifting, 0);
    addToRunTimeSelectionTable(particleShifting, deltaPlusShifting, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::deltaPlusShifting::deltaPlusShifting(const dictionary& dict)
:
    particleShifting(dict, 4, true)
{}
