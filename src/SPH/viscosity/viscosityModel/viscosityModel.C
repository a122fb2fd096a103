// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "viscosityModel.H"
#include "error.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
    defineTypeNameAndDebug(viscosityModel, 0);
    defineRunTimeSelectionTable(viscosityModel, dictionary);
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModel::viscosityModel(const dictionary& dict)
:
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::SPH::viscosityModel::entries() const
{
    return wordList({"type"});
}


Foam::scalar Foam::SPH::viscosityModel::maxDeltaT(const scalar) const
{
    return GREAT;
}
