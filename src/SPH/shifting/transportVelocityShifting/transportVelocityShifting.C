// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "transportVelocityShifting.H"
#include "particleShiftingI.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{
    defineTypeNameAndDebug(transportVelocityShifting, 0);
    addToRunTimeSelectionTable
    (
        particleShifting, transportVelocityShifting, dictionary
    );
}
}
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::shiftingModels::transportVelocityShifting::transportVelocityShifting
(
    const dictionary& dict
)
:
    particleShifting
    (
        dict, 0, freeSurface::kernelSumSurface, true
    ),
    pb_(-1)
{
    if (dict.found("backgroundPressure"))
    {
        pb_ = dict.get<scalar>("backgroundPressure");
        if (!(pb_ >= 0) || !std::isfinite(pb_))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'backgroundPressure' must be finite and >= 0,"
                << " found " << pb_ << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList
Foam::SPH::shiftingModels::transportVelocityShifting::entries() const
{
    return wordList
    (
        {
            "type", "backgroundPressure", "consistent", "maxShift",
            "gammaInterior", "gammaSurface"
        }
    );
}


template<int D>
void Foam::SPH::shiftingModels::transportVelocityShifting::shiftD
(
    particleSet<D>& ps,
    const shiftingStep& step
) const
{
    const double C =
        0.5*step.dt*step.dt*backgroundPressure(step.rho0, step.c0);
    displace<D>
    (
        ps, step, ps.vectorField("shiftGradient"), nullptr,
        [=](const label) { return C; }
    );
}


void Foam::SPH::shiftingModels::transportVelocityShifting::shift
(
    particleSet<2>& ps,
    const shiftingStep& step
) const
{
    shiftD<2>(ps, step);
}


void Foam::SPH::shiftingModels::transportVelocityShifting::shift
(
    particleSet<3>& ps,
    const shiftingStep& step
) const
{
    shiftD<3>(ps, step);
}
