/*---------------------------------------------------------------------------*\
Description
    visitKernel<D>(kernel, h, visitor): calls visitor(kernelEval<F, D>(h))
    with the compile-time shape F of the run-time selected kernel (its class
    in kernelTypes), so that the loop inside the visitor is instantiated
    with the kernel inlined.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernelDispatch_H
#define SPH_kernelDispatch_H

#include "wendlandC2.H"
#include "wendlandC4.H"
#include "cubicSpline.H"
#include "quinticSpline.H"
#include "gaussian.H"
#include "typeList.H"

namespace Foam
{
namespace SPH
{

//- The kernels the pair loops are instantiated for
typedef typeList
<
    kernels::wendlandC2,
    kernels::wendlandC4,
    kernels::cubicSpline,
    kernels::quinticSpline,
    kernels::gaussian
> kernelTypes;


template<int D, class Visitor>
inline void visitKernel(const kernel& k, const double h, Visitor&& visitor)
{
    visitType<kernelTypes>
    (
        k,
        [&](const auto& model)
        {
            typedef typename std::decay_t<decltype(model)>::function shape;
            visitor(kernelEval<shape, D>(h));
        }
    );
}

} // End namespace SPH
} // End namespace Foam

#endif
