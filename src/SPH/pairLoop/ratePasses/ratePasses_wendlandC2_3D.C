// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes for the wendlandC2 kernel in 3D (one translation unit per kernel
// and dimension: they compile in parallel)
#include "ratePassesI.H"
#include "wendlandC2.H"

namespace Foam
{
namespace SPH
{
    typedef kernelEval<wendlandC2Function, 3> wendlandC23D;
    template void evaluatePasses<3, wendlandC23D>
    (
        const wendlandC23D&, const schemeModels&, const evaluationState<3>&,
        cellList<3>&, const bool
    );
    template void wallGuardPass<3, wendlandC23D>
    (
        const wendlandC23D&, const schemeModels&, particleSet<3>&,
        const cellList<3>&, const double
    );
}
}
