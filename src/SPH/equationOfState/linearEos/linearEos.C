// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "linearEos.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace equationsOfState
{
    defineTypeNameAndDebug(linearEos, 0);
    addToRunTimeSelectionTable(equationOfState, linearEos, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::equationsOfState::linearEos::linearEos(const dictionary& dict)
:
    equationOfState(dict)
{}
