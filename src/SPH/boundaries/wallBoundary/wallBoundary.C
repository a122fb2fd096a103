// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "wallBoundary.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(wallBoundary, 0);
    defineRunTimeSelectionTable(wallBoundary, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::wallBoundary::wallBoundary(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::wallBoundary::entries() const
{
    return wordList({"type"});
}


