// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes in 2D, for every kernel (one translation unit per dimension:
// they compile in parallel)
#include "ratePassesI.H"

namespace Foam
{
namespace SPH
{
    template void evaluatePasses<2>
    (
        const gatheredKernel<2>&, const schemeModels&,
        const evaluationState<2>&, cellList<2>&, const bool
    );
    template void wallGuardPass<2>
    (
        const gatheredKernel<2>&, const schemeModels&, particleSet<2>&,
        const cellList<2>&, const double
    );

    // Here, with the loops: a change of SPH_MIXED_PRECISION (Allwmake
    // touches fusedLoop.H) rebuilds this with them
    bool singleLanesBuilt()
    {
        return singleLanesCompiled;
    }
}
}
