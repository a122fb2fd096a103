// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "laminarViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{
    defineTypeNameAndDebug(laminarViscosity, 0);
    addToRunTimeSelectionTable(viscosityModel, laminarViscosity, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModels::laminarViscosity::laminarViscosity(const dictionary& dict)
:
    viscosityModel(dict),
    nu_(dict.get<scalar>("nu")),
    normalise_(dict.getOrDefault<bool>("normalise", false))
{
    if (!(nu_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nu' must be positive, found " << nu_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::viscosityModels::laminarViscosity::entries() const
{
    wordList names(viscosityModel::entries());
    names.append(wordList({"nu", "normalise"}));
    return names;
}


Foam::scalar Foam::SPH::viscosityModels::laminarViscosity::maxDeltaT
(
    const scalar h
) const
{
    return 0.125*h*h/nu_;
}
