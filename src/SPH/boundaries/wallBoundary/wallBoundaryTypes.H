/*---------------------------------------------------------------------------*\
Description
    The wall models the loops are instantiated for (see viscosityTypes.H
    for what a missing entry does).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundaryTypes_H
#define SPH_wallBoundaryTypes_H

#include "typeList.H"
#include "adamiWallTerm.H"
#include "dynamicWall.H"

namespace Foam
{
namespace SPH
{

typedef typeList
<
    wallBoundaries::adamiWall,
    wallBoundaries::dynamicWall
> wallBoundaryTypes;

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
