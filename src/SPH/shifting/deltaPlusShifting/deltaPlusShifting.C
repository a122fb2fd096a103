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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::shiftingModels::deltaPlusShifting::entries() const
{
    wordList names(particleShifting::entries());
    names.append(wordList({"R", "closePairRadius"}));
    return names;
}
