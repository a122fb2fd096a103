// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "adamiWall.H"
#include "addToRunTimeSelectionTable.H"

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
    noSlip_(true),
    noTension_(dict.getOrDefault<bool>("noTension", false)),
    mirror_(false),
    guardCount_(0)
{
    const word slip(dict.getOrDefault<word>("slip", "noSlip"));
    if (slip == "noSlip")
    {
        noSlip_ = true;
    }
    else if (slip == "freeSlip")
    {
        noSlip_ = false;
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'slip' must be noSlip or freeSlip, found " << slip
            << exit(FatalIOError);
    }
    const word extrapolation
    (
        dict.getOrDefault<word>("velocityExtrapolation", "shepard")
    );
    if (extrapolation != "shepard" && extrapolation != "mirror")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'velocityExtrapolation' must be shepard or mirror,"
            << " found " << extrapolation << exit(FatalIOError);
    }
    mirror_ = extrapolation == "mirror";
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::wallBoundaries::adamiWall::entries() const
{
    wordList names(wallBoundary::entries());
    names.append(wordList({"slip", "noTension", "velocityExtrapolation"}));
    return names;
}
