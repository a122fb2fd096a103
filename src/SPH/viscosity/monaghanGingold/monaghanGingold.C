// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "monaghanGingold.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{
    defineTypeNameAndDebug(monaghanGingold, 0);
    addToRunTimeSelectionTable(viscosityModel, monaghanGingold, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModels::monaghanGingold::monaghanGingold
(
    const dictionary& dict
)
:
    viscosityModel(dict),
    alpha_(dict.get<scalar>("alpha")),
    beta_(dict.getOrDefault<scalar>("beta", 0))
{
    if (!(alpha_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alpha' must be positive, found " << alpha_
            << exit(FatalIOError);
    }
    if (!(beta_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'beta' must be >= 0, found " << beta_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList
Foam::SPH::viscosityModels::monaghanGingold::entries() const
{
    wordList names(viscosityModel::entries());
    names.append(wordList({"alpha", "beta"}));
    return names;
}


// ************************************************************************* //
