// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes for the wendlandC4 kernel in 3D (one translation unit per kernel
// and dimension: they compile in parallel)
#include "ratePassesI.H"
#include "wendlandC4.H"

namespace Foam
{
namespace SPH
{
    typedef kernelEval<wendlandC4Function, 3> wendlandC43D;
    template void evaluatePasses<3, wendlandC43D>
    (
        const wendlandC43D&, const schemeModels&, const evaluationState<3>&,
        cellList<3>&, const bool
    );
    template void wallGuardPass<3, wendlandC43D>
    (
        const wendlandC43D&, const schemeModels&, particleSet<3>&,
        const cellList<3>&, const double
    );
}
}
