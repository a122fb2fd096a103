/*---------------------------------------------------------------------------*\
Description
    The viscosity models the pair loops are instantiated for.  A new model
    is its folder, its Make/files line and its line here; a model that is
    selectable but missing here stops the run with an error naming this
    list (and fails the unit test that checks every selectable model).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityTypes_H
#define SPH_viscosityTypes_H

#include "typeList.H"
#include "noViscosity.H"
#include "artificialViscosityTerm.H"
#include "laminarViscosityTerm.H"
#include "monaghanGingoldTerm.H"
#include "monaghanClearyViscosityTerm.H"

namespace Foam
{
namespace SPH
{

typedef typeList
<
    viscosityModels::noViscosity,
    viscosityModels::artificialViscosity,
    viscosityModels::laminarViscosity,
    viscosityModels::monaghanGingold,
    viscosityModels::monaghanClearyViscosity
> viscosityTypes;

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
