// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "gatheredKernel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace detail
{

//- r, F(r), V_j, F V_j (and W(r)) of the gathered pairs [0, nb), the null
//  pairs [nb, padded) zero (their r is the support radius, so that a term
//  dividing by r stays finite)
template<class Function, int D, bool needsW>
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
    const kernelEval<Function, D> kern(scale);
    const label* __restrict__ jb = buf.j.data();
    const double* __restrict__ r2b = buf.r2.data();
    double* __restrict__ rb = buf.r.data();
    double* __restrict__ Fb = buf.F.data();
    double* __restrict__ FVb = buf.FV.data();
    double* __restrict__ Vb = buf.Vj.data();
    double* __restrict__ Wb = buf.W.data();

    // Over whole blocks (no scalar remainder), the null pairs (r = R, V_i)
    // set again below
    #pragma omp simd
    for (label q = 0; q < padded; ++q)
    {
        const double r = std::sqrt(r2b[q]);
        const double F = kern.F(r);
        const double Vj = V[jb[q]];
        rb[q] = r;
        Fb[q] = F;
        Vb[q] = Vj;
        FVb[q] = F*Vj;
        if constexpr (needsW) Wb[q] = kern.W(r);
    }
    for (label q = nb; q < padded; ++q)
    {
        rb[q] = kern.R;
        Fb[q] = 0;
        Vb[q] = 0;
        FVb[q] = 0;
        Wb[q] = 0;
    }
}


//- The same in single precision into buf.single: r^2 and x_ij (formed in
//  double by the gather) rounded once, r, F, V_j, F V_j (and W) in float
template<class Function, int D, bool needsW>
__attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
void shapePassSingle
(
    const kernelScale& scale,
    const double* __restrict__ V,
    const label nb,
    const label padded,
    pairBuffer<D>& buf
)
{
    const kernelEval<Function, D> kern(scale);
    pairArrays<float, D>& s = buf.single;
    const label* __restrict__ jb = buf.j.data();
    const double* __restrict__ r2b = buf.r2.data();
    float* __restrict__ r2s = s.r2.data();
    float* __restrict__ rs = s.r.data();
    float* __restrict__ Fs = s.F.data();
    float* __restrict__ FVs = s.FV.data();
    float* __restrict__ Vs = s.Vj.data();
    float* __restrict__ Ws = s.W.data();

    #pragma omp simd
    for (label q = 0; q < padded; ++q)
    {
        const float r2 = float(r2b[q]);
        const float r = std::sqrt(r2);
        const float F = kern.F(r);
        const float Vj = float(V[jb[q]]);
        r2s[q] = r2;
        rs[q] = r;
        Fs[q] = F;
        Vs[q] = Vj;
        FVs[q] = F*Vj;
        if constexpr (needsW) Ws[q] = kern.W(r);
    }
    // (one loop per component: the pointers of an array are not restrict)
    for (int d = 0; d < D; ++d)
    {
        const double* __restrict__ rijb = buf.rij[d].data();
        float* __restrict__ rijs = s.rij[d].data();
        // (the null pairs' x_ij are 0)
        #pragma omp simd
        for (label q = 0; q < padded; ++q) rijs[q] = float(rijb[q]);
    }
    for (label q = nb; q < padded; ++q)
    {
        r2s[q] = float(kern.R2);
        rs[q] = float(kern.R);
        Fs[q] = 0;
        Vs[q] = 0;
        FVs[q] = 0;
        Ws[q] = 0;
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
    passF_(nullptr),
    passFW_(nullptr),
    passSingleF_(nullptr),
    passSingleFW_(nullptr),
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
            passF_ = &detail::shapePass<shape, D, false>;
            passFW_ = &detail::shapePass<shape, D, true>;
            passSingleF_ = &detail::shapePassSingle<shape, D, false>;
            passSingleFW_ = &detail::shapePassSingle<shape, D, true>;
        }
    );
}


#pragma GCC diagnostic pop


// * * * * * * * * * * * * * Explicit instantiations * * * * * * * * * * * * //

template class Foam::SPH::gatheredKernel<2>;
template class Foam::SPH::gatheredKernel<3>;

// ************************************************************************* //
