/*---------------------------------------------------------------------------*\
Description
    visitKernel<D>(kernel, h, visitor): calls visitor(kernelEval<F, D>(h))
    with the compile-time shape F of the run-time selected kernel, so that the
    loop inside the visitor is instantiated with the kernel inlined.  This is
    the only place where run-time selection meets the pair loops.

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernelDispatch_H
#define SPH_kernelDispatch_H

#include "wendlandC2.H"
#include "wendlandC4.H"
#include "cubicSpline.H"
#include "quinticSpline.H"
#include "gaussian.H"

namespace Foam
{
namespace SPH
{

template<int D, class Visitor>
inline void visitKernel(const kernel& k, const double h, Visitor&& visitor)
{
    switch (k.kind())
    {
        case kernelKind::wendlandC2:
            visitor(kernelEval<wendlandC2Function, D>(h)); break;
        case kernelKind::wendlandC4:
            visitor(kernelEval<wendlandC4Function, D>(h)); break;
        case kernelKind::cubicSpline:
            visitor(kernelEval<cubicSplineFunction, D>(h)); break;
        case kernelKind::quinticSpline:
            visitor(kernelEval<quinticSplineFunction, D>(h)); break;
        case kernelKind::gaussian:
            visitor(kernelEval<gaussianFunction, D>(h)); break;
    }
}

} // End namespace SPH
} // End namespace Foam

#endif
