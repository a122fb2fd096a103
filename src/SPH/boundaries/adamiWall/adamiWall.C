// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "adamiWall.H"
#include "addToRunTimeSelectionTable.H"
#include "dictionaryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{
    defineTypeNameAndDebug(adamiWall, 0);
    addToRunTimeSelectionTable(wallBoundary, adamiWall, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::wallBoundaries::adamiWall::adamiWall(const dictionary& dict)
:
    wallBoundary(dict),
    noSlip_
    (
        !dictionaryCheck::isAlternative(dict, "slip", "noSlip", "freeSlip")
    ),
    noTension_(dict.getOrDefault<bool>("noTension", false)),
    mirror_
    (
        dictionaryCheck::isAlternative
        (
            dict, "velocityExtrapolation", "shepard", "mirror"
        )
    ),
    guardCount_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::wallBoundaries::adamiWall::entries() const
{
    wordList names(wallBoundary::entries());
    names.append(wordList({"slip", "noTension", "velocityExtrapolation"}));
    return names;
}
