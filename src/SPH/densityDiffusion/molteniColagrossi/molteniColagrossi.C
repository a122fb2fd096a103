// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "molteniColagrossi.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{
    defineTypeNameAndDebug(molteniColagrossi, 0);
    addToRunTimeSelectionTable(densityDiffusion, molteniColagrossi, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::densityDiffusions::molteniColagrossi::molteniColagrossi(const dictionary& dict)
:
    densityDiffusion(dict)
{}
