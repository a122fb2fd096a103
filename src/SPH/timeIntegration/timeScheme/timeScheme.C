// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "timeScheme.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(timeScheme, 0);
    defineRunTimeSelectionTable(timeScheme, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::timeScheme::timeScheme(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::timeScheme::entries() const
{
    return wordList({"type"});
}


