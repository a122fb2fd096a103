// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes for the gaussian kernel in 3D (one translation unit per kernel
// and dimension: they compile in parallel)
#include "ratePassesI.H"
#include "gaussian.H"

namespace Foam
{
namespace SPH
{
    typedef kernelEval<gaussianFunction, 3> gaussian3D;
    template void evaluatePasses<3, gaussian3D>
    (
        const gaussian3D&, const schemeModels&, const evaluationState<3>&,
        cellList<3>&, const bool
    );
    template void wallGuardPass<3, gaussian3D>
    (
        const gaussian3D&, const schemeModels&, particleSet<3>&,
        const cellList<3>&, const double
    );
}
}
