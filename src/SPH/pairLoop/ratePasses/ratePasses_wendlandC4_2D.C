// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes for the wendlandC4 kernel in 2D (one translation unit per kernel
// and dimension: they compile in parallel)
#include "ratePassesI.H"
#include "wendlandC4.H"

namespace Foam
{
namespace SPH
{
    typedef kernelEval<wendlandC4Function, 2> wendlandC42D;
    template void evaluatePasses<2, wendlandC42D>
    (
        const wendlandC42D&, const schemeModels&, const evaluationState<2>&,
        cellList<2>&, const bool
    );
    template void wallGuardPass<2, wendlandC42D>
    (
        const wendlandC42D&, const schemeModels&, particleSet<2>&,
        const cellList<2>&, const double
    );
}
}
