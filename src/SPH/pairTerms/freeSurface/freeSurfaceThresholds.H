/*---------------------------------------------------------------------------*\
Description
    The free-surface thresholds of the scheme, named once.

    Two indicators (Wendland C2 at h/dx 2 on a lattice; about the same for
    the other kernels):
      - the kernel sum Gamma_i = sum_j W_ij V_j (kernelSumsTerm): 1 inside,
        0.69 on a plane surface's top row, 0.93 on the second, 0.997 on the
        third;
      - the smallest eigenvalue lambda_i of the renormalisation matrix
        (renormalisationTerm; Marrone et al., J. Comput. Phys. 229 (2010)
        3652-3663): about 1 inside, about 0.5 at a plane surface, below
        0.75 within about one support of it.

    kernelSumInterior (0.95): shifting applies the full shift above it and
    only its tangential part below (the outer two rows); kernelSumSurface
    (0.75): the Fickian shifting leaves the top row (below it) alone;
    matrixEigenvalue (0.75): the tensile instability control keeps the
    (p_i + p_j) form below it.  The density diffusion's surfaceFade and
    shifting's gammaInterior/gammaSurface entries override them per case.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_freeSurfaceThresholds_H
#define SPH_freeSurfaceThresholds_H

namespace Foam
{
namespace SPH
{
namespace freeSurface
{

//- Kernel sum above which a particle is inside the fluid
static constexpr double kernelSumInterior = 0.95;

//- Kernel sum below which a particle is on the free surface (top row)
static constexpr double kernelSumSurface = 0.75;

//- Smallest eigenvalue of the renormalisation matrix below which a
//  particle is within about one support of a free surface
static constexpr double matrixEigenvalue = 0.75;

} // End namespace freeSurface
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
