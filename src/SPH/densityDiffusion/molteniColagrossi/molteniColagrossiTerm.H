/*---------------------------------------------------------------------------*\
Description
    The pair term of the Molteni & Colagrossi diffusion is
    densityDiffusionTerm with no correction: psi_ij = -2 (rho_j - rho_i).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_molteniColagrossiTerm_H
#define SPH_densityDiffusions_molteniColagrossiTerm_H

#include "molteniColagrossi.H"

#endif

// ************************************************************************* //
