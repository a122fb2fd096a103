// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
// The passes for the quinticSpline kernel in 2D (one translation unit per kernel
// and dimension: they compile in parallel)
#include "ratePassesI.H"
#include "quinticSpline.H"

namespace Foam
{
namespace SPH
{
    typedef kernelEval<quinticSplineFunction, 2> quinticSpline2D;
    template void evaluatePasses<2, quinticSpline2D>
    (
        const quinticSpline2D&, const schemeModels&, const evaluationState<2>&,
        cellList<2>&, const bool
    );
    template void wallGuardPass<2, quinticSpline2D>
    (
        const quinticSpline2D&, const schemeModels&, particleSet<2>&,
        const cellList<2>&, const double
    );
}
}
