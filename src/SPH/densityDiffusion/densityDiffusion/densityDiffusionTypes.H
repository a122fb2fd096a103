/*---------------------------------------------------------------------------*\
Description
    The density diffusion models the pair loops are instantiated for (see
    viscosityTypes.H for what a missing entry does).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusionTypes_H
#define SPH_densityDiffusionTypes_H

#include "typeList.H"
#include "noDiffusion.H"
#include "molteniColagrossiTerm.H"
#include "antuonoTerm.H"
#include "fourtakasTerm.H"

namespace Foam
{
namespace SPH
{

typedef typeList
<
    densityDiffusions::noDiffusion,
    densityDiffusions::molteniColagrossi,
    densityDiffusions::antuono,
    densityDiffusions::fourtakas
> densityDiffusionTypes;

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
