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

    #pragma omp simd
    for (label q = 0; q < nb; ++q)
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
    const double h
)
:
    model_(model),
    scale_(),
    W_(nullptr),
    passF_(nullptr),
    passFW_(nullptr)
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
        }
    );
}


#pragma GCC diagnostic pop


// * * * * * * * * * * * * * Explicit instantiations * * * * * * * * * * * * //

template class Foam::SPH::gatheredKernel<2>;
template class Foam::SPH::gatheredKernel<3>;

// ************************************************************************* //
