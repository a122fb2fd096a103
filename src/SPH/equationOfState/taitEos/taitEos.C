// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "taitEos.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace equationsOfState
{
    defineTypeNameAndDebug(taitEos, 0);
    addToRunTimeSelectionTable(equationOfState, taitEos, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::equationsOfState::taitEos::taitEos(const dictionary& dict)
:
    equationOfState(dict),
    gamma_(dict.getOrDefault<scalar>("gamma", 7))
{
    if (!(gamma_ >= 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gamma' must be >= 1, found " << gamma_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::equationsOfState::taitEos::entries() const
{
    wordList names(equationOfState::entries());
    names.append(wordList({"gamma"}));
    return names;
}
