// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "noDiffusion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{
    defineTypeNameAndDebug(noDiffusion, 0);
    addToRunTimeSelectionTable(densityDiffusion, noDiffusion, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::densityDiffusions::noDiffusion::noDiffusion(const dictionary& dict)
:
    densityDiffusion(dict)
{}
