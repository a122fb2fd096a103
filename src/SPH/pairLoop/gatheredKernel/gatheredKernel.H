/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::gatheredKernel

Description
    The run's kernel as the pair loops see it: the loops gather the
    neighbours of a particle into a compact list (neighbourGather.H), and
    one call per particle fills r, F(r), V_j, F V_j (and W(r)) of the whole
    list (pass<needsW>()), in double or, for the mixed pair arithmetic
    (pairPrecision mixed), in single precision into the list's float
    arrays (pass<needsW, float>(): x_ij and r^2 are formed in double by the
    gather and rounded once, so a pair far from the origin keeps the
    resolution of its separation).  That call goes to the shape's own pass, compiled
    with the shape inlined for generic x86-64, x86-64-v3 and v4 (chosen by
    the CPU at load time); everything after it, the pair terms, reads only
    the list, so the loops over the terms are compiled once per dimension
    and not once per kernel.

        grad_i W_ij = F(r_ij) (x_i - x_j),  F = sigma/h^(D+2) (1/q) dw/dq

    with the constants of kernelEval (kernelModel.H), so that the values
    are bitwise those of the inline evaluator.

    W(r) and W0() are for the terms' set-up values (not per pair); visit(fn)
    calls fn with the inline evaluator of the shape, for the few loops that
    are not over a gathered list (the wall mirror points, the wall guard).

SourceFiles
    gatheredKernel.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_gatheredKernel_H
#define SPH_gatheredKernel_H

#include "kernelDispatch.H"
#include "neighbourGather.H"
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class gatheredKernel
{
public:

    //- Fills r, F, V_j, F V_j (and W) of the gathered pairs [0, nb) and
    //  zeroes the null pairs [nb, padded)
    typedef void (*passFunction)
    (
        const kernelScale&, const double* V, label nb, label padded,
        pairBuffer<D>& buf
    );

    //- Fills r, F (and W) of the row path's slots [0, m) from their r^2,
    //  F = W = 0 where r^2 >= R^2 (its masked lanes)
    typedef void (*rowPassFunction)
    (
        const kernelScale&, label m, pairBuffer<D>& buf
    );

private:

    const kernel& model_;
    kernelScale scale_;
    double (*W_)(const kernelScale&, double);
    //- The passes [single precision][needsW]
    passFunction pass_[2][2];
    //- The row path's passes [needsW]
    rowPassFunction rowPass_[2];

    //- The pair arithmetic in single precision
    bool single_;

public:

    //- The run-time selected kernel at smoothing length h; single: the
    //  pair arithmetic in single precision (pairPrecision mixed)
    gatheredKernel(const kernel& model, const double h, const bool single = false);

    //- Whether the lanes run in single precision
    bool single() const { return single_; }

    //- Support radius
    double R() const { return scale_.R; }

    //- Smoothing length
    double h() const { return scale_.h; }

    //- W(r), as kernelEval's
    double W(const double r) const { return W_(scale_, r); }

    //- W(0)
    double W0() const { return W_(scale_, 0); }

    //- The kernel pass of a gathered list in precision T (double: the
    //  list's own arrays; float: its single-precision copy buf.single,
    //  padded to whole float blocks)
    template<bool needsW, class T = double>
    void pass
    (
        const double* V,
        const label nb,
        const label padded,
        pairBuffer<D>& buf
    ) const
    {
        pass_[std::is_same<T, float>::value][needsW](scale_, V, nb, padded, buf);
    }

    //- The kernel pass of the row path's slots [0, m) (fusedLoop.H: x_ij
    //  and V_j are the loop's, r^2 = R^2 in a masked lane)
    template<bool needsW>
    void rowPass(const label m, pairBuffer<D>& buf) const
    {
        rowPass_[needsW](scale_, m, buf);
    }

    //- fn(K) with the inline evaluator K of the shape
    template<class Fn>
    void visit(Fn&& fn) const
    {
        visitKernel<D>(model_, scale_.h, fn);
    }
};


//- Whether libSPH's pair loops have the single-precision lanes (built with
//  SPH_MIXED_PRECISION=1 ./Allwmake; fusedLoop.H).  Without them the loops
//  run double whatever the kernel's precision.
bool singleLanesBuilt();

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
