// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "antuono.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{
    defineTypeNameAndDebug(antuono, 0);
    addToRunTimeSelectionTable(densityDiffusion, antuono, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::densityDiffusions::antuono::antuono(const dictionary& dict)
:
    densityDiffusion(dict)
{}
