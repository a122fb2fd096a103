/*---------------------------------------------------------------------------*\
Description
    The particle shifting models the pair loops are instantiated for (see
    viscosityTypes.H for what a missing entry does).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleShiftingTypes_H
#define SPH_particleShiftingTypes_H

#include "typeList.H"
#include "noShifting.H"
#include "fickianShifting.H"
#include "deltaPlusShiftingTerm.H"
#include "transportVelocityShiftingTerm.H"

namespace Foam
{
namespace SPH
{

typedef typeList
<
    shiftingModels::noShifting,
    shiftingModels::fickianShifting,
    shiftingModels::deltaPlusShifting,
    shiftingModels::transportVelocityShifting
> particleShiftingTypes;

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
