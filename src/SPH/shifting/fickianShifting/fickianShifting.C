#include "fickianShifting.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(fickianShifting, 0);
    addToRunTimeSelectionTable(particleShifting, fickianShifting, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::fickianShifting::fickianShifting(const dictionary& dict)
:
    particleShifting(dict)
{}
