// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "noViscosity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{
    defineTypeNameAndDebug(noViscosity, 0);
    addToRunTimeSelectionTable(viscosityModel, noViscosity, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::viscosityModels::noViscosity::noViscosity(const dictionary& dict)
:
    viscosityModel(dict)
{}
