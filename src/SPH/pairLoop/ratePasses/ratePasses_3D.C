// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes in 3D, for every kernel (one translation unit per dimension:
// they compile in parallel)
#include "ratePassesI.H"

namespace Foam
{
namespace SPH
{
    template void evaluatePasses<3>
    (
        const gatheredKernel<3>&, const schemeModels&,
        const evaluationState<3>&, cellList<3>&, const bool
    );
    template void wallGuardPass<3>
    (
        const gatheredKernel<3>&, const schemeModels&, particleSet<3>&,
        const cellList<3>&, const double
    );
}
}
