// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "gatheredKernel.H"
#include <cmath>
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace detail
{

//- The pair arrays of precision T of a list: the buffer's own (double) or
//  its single-precision copy
template<class T, int D>
inline pairArrays<T, D>& pairArraysOf(pairBuffer<D>& buf)
{
    if constexpr (std::is_same<T, double>::value) return buf;
    else return buf.single;
}


//- r, F(r), V_j, F V_j (and W(r)) of the gathered pairs [0, nb) in
//  precision T, the null pairs [nb, padded) zero (their r is the support
//  radius, so that a term dividing by r stays finite).  In float (the
//  list's single-precision copy) r^2 and x_ij, formed in double by the
//  gather, are rounded once.
template<class Function, int D, bool needsW, class T>
__attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
void shapePass
(
    const kernelScale& scale,
    const double* __restrict__ V,
    const label nb,
    const label padded,
    pairBuffer<D>& buf
)
{
    constexpr bool single = !std::is_same<T, double>::value;
    const kernelEval<Function, D> kern(scale);
    pairArrays<T, D>& out = pairArraysOf<T>(buf);
    const label* __restrict__ jb = buf.j.data();
    const double* __restrict__ r2b = buf.r2.data();
    // (the double list's r^2 is the gather's own)
    T* __restrict__ r2o = single ? out.r2.data() : nullptr;
    T* __restrict__ ro = out.r.data();
    T* __restrict__ Fo = out.F.data();
    T* __restrict__ FVo = out.FV.data();
    T* __restrict__ Vo = out.Vj.data();
    T* __restrict__ Wo = out.W.data();

    // Over whole blocks (no scalar remainder), the null pairs (r = R, V_i)
    // set again below
    #pragma omp simd
    for (label q = 0; q < padded; ++q)
    {
        const T r2 = T(r2b[q]);
        const T r = std::sqrt(r2);
        const T F = kern.F(r);
        const T Vj = T(V[jb[q]]);
        if constexpr (single) r2o[q] = r2;
        ro[q] = r;
        Fo[q] = F;
        Vo[q] = Vj;
        FVo[q] = F*Vj;
        if constexpr (needsW) Wo[q] = kern.W(r);
    }
    if constexpr (single)
    {
        // One loop per component: the pointers of an array are not
        // restrict (the null pairs' x_ij are 0)
        for (int d = 0; d < D; ++d)
        {
            const double* __restrict__ rijb = buf.rij[d].data();
            T* __restrict__ rijo = out.rij[d].data();
            #pragma omp simd
            for (label q = 0; q < padded; ++q) rijo[q] = T(rijb[q]);
        }
    }
    for (label q = nb; q < padded; ++q)
    {
        if constexpr (single) r2o[q] = T(kern.R2);
        ro[q] = T(kern.R);
        Fo[q] = 0;
        Vo[q] = 0;
        FVo[q] = 0;
        Wo[q] = 0;
    }
}


template<class Function, int D, bool needsW>
__attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
void shapeRowPass
(
    const kernelScale& scale,
    const label m,
    pairBuffer<D>& buf
)
{
    const kernelEval<Function, D> kern(scale);
    const double R2 = kern.R2;
    const double* __restrict__ r2b = buf.r2.data();
    double* __restrict__ ro = buf.r.data();
    double* __restrict__ Fo = buf.F.data();
    double* __restrict__ Wo = buf.W.data();

    #pragma omp simd
    for (label q = 0; q < m; ++q)
    {
        const double r2 = r2b[q];
        const double r = std::sqrt(r2);
        const bool in = r2 < R2;
        ro[q] = r;
        Fo[q] = in ? kern.F(r) : 0.0;
        if constexpr (needsW) Wo[q] = in ? kern.W(r) : 0.0;
    }
}


template<class Function, int D>
double shapeW(const kernelScale& scale, const double r)
{
    return kernelEval<Function, D>(scale).W(r);
}

} // End namespace detail
} // End namespace SPH
} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

// GCC 12 takes the address of a target_clones function (its ifunc) for that
// of a local variable and warns that it dangles; it is a global symbol
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdangling-pointer"

template<int D>
Foam::SPH::gatheredKernel<D>::gatheredKernel
(
    const kernel& model,
    const double h,
    const bool single
)
:
    model_(model),
    scale_(),
    W_(nullptr),
    pass_{{nullptr, nullptr}, {nullptr, nullptr}},
    rowPass_{nullptr, nullptr},
    single_(single)
{
    visitType<kernelTypes>
    (
        model,
        [&](const auto& shapeModel)
        {
            typedef typename std::decay_t<decltype(shapeModel)>::function shape;
            scale_ = kernelEval<shape, D>(h);
            W_ = &detail::shapeW<shape, D>;
            pass_[0][0] = &detail::shapePass<shape, D, false, double>;
            pass_[0][1] = &detail::shapePass<shape, D, true, double>;
            pass_[1][0] = &detail::shapePass<shape, D, false, float>;
            pass_[1][1] = &detail::shapePass<shape, D, true, float>;
            rowPass_[0] = &detail::shapeRowPass<shape, D, false>;
            rowPass_[1] = &detail::shapeRowPass<shape, D, true>;
        }
    );
}


#pragma GCC diagnostic pop


// * * * * * * * * * * * * * Explicit instantiations * * * * * * * * * * * * //

template class Foam::SPH::gatheredKernel<2>;
template class Foam::SPH::gatheredKernel<3>;

// ************************************************************************* //
