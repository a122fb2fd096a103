// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "monaghanClearyViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{
    defineTypeNameAndDebug(monaghanClearyViscosity, 0);
    addToRunTimeSelectionTable
    (
        viscosityModel, monaghanClearyViscosity, dictionary
    );
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModels::monaghanClearyViscosity::monaghanClearyViscosity
(
    const dictionary& dict
)
:
    laminarViscosity(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList
Foam::SPH::viscosityModels::monaghanClearyViscosity::entries() const
{
    wordList names(viscosityModel::entries());
    names.append(wordList({"nu"}));
    return names;
}
