// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "fickianShifting.H"
#include "particleShiftingI.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(fickianShifting, 0);
    addToRunTimeSelectionTable(particleShifting, fickianShifting, dictionary);
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::fickianShifting::fickianShifting(const dictionary& dict)
:
    particleShifting(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::shiftingModels::fickianShifting::shift
(
    particleSet<2>& ps,
    const shiftingStep& step
) const
{
    displace<2>(ps, step, ps.vectorField("gradGamma"), nullptr);
}


void Foam::SPH::shiftingModels::fickianShifting::shift
(
    particleSet<3>& ps,
    const shiftingStep& step
) const
{
    displace<3>(ps, step, ps.vectorField("gradGamma"), nullptr);
}
