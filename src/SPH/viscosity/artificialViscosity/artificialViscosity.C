// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "artificialViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{
    defineTypeNameAndDebug(artificialViscosity, 0);
    addToRunTimeSelectionTable(viscosityModel, artificialViscosity, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModels::artificialViscosity::artificialViscosity(const dictionary& dict)
:
    viscosityModel(dict),
    alpha_(dict.get<scalar>("alpha"))
{
    if (!(alpha_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'alpha' must be positive, found " << alpha_
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::viscosityModels::artificialViscosity::entries() const
{
    wordList names(viscosityModel::entries());
    names.append(wordList({"alpha"}));
    return names;
}
