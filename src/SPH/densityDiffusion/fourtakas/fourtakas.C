// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "fourtakas.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{
    defineTypeNameAndDebug(fourtakas, 0);
    addToRunTimeSelectionTable(densityDiffusion, fourtakas, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::densityDiffusions::fourtakas::fourtakas(const dictionary& dict)
:
    densityDiffusion(dict)
{}
