// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "dynamicWall.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{
    defineTypeNameAndDebug(dynamicWall, 0);
    addToRunTimeSelectionTable(wallBoundary, dynamicWall, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::wallBoundaries::dynamicWall::dynamicWall(const dictionary& dict)
:
    wallBoundary(dict)
{}
