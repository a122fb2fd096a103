/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernelEval

Description
    Inline evaluator of a kernel shape function for a fixed smoothing length
    h and compile-time dimension D.  Function supplies:
        qMax            support radius over h
        sigma<D>()      normalisation of the shape for h = 1
        w(q)            shape,            W(r) = sigma/h^D w(r/h)
        dwdqOverQ(q)    (1/q) dw/dq, so that grad_i W_ij = F(r) (x_i - x_j)
                        with F = sigma/h^(D+2) dwdqOverQ(q), no division by r
    Pair loops test r^2 < R^2 before evaluating anything.

    Foam::SPH::kernelModel<Function> implements the virtual interface of
    Foam::SPH::kernel with the same shape, so that set-up code and tests see
    exactly what the hot loops use.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernelModel_H
#define SPH_kernelModel_H

#include "kernel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The constants of a kernel at one smoothing length: h, 1/h, the support
//  radius R and R^2, the prefactors of W and F
struct kernelScale
{
    double h, invH, R, R2, aW, aF;
};


template<class Function, int D>
struct kernelEval
:
    public kernelScale
{
    static kernelScale scale(const double hh)
    {
        const double R = Function::qMax*hh;
        return
        {
            hh,
            1.0/hh,
            R,
            R*R,
            Function::template sigma<D>()/std::pow(hh, D),
            Function::template sigma<D>()/std::pow(hh, D + 2)
        };
    }

    explicit kernelEval(const double hh)
    :
        kernelScale(scale(hh))
    {}

    //- From the constants of the same shape and dimension
    explicit kernelEval(const kernelScale& s)
    :
        kernelScale(s)
    {}

    //- W(r), in the precision of r (double; float for the mixed pair
    //  arithmetic, pairPrecision mixed)
    template<class T>
    inline T W(const T r) const
    {
        return T(aW)*Function::w(r*T(invH));
    }

    //- (1/r) dW/dr: grad_i W_ij = F(r) (x_i - x_j)
    template<class T>
    inline T F(const T r) const
    {
        return T(aF)*Function::dwdqOverQ(r*T(invH));
    }

    //- W(0)
    inline double W0() const
    {
        return aW*Function::w(0.0);
    }
};


template<class Function>
class kernelModel
:
    public kernel
{
public:

    //- The shape function (kernelEval<function, D> in the pair loops)
    typedef Function function;

    kernelModel(const dictionary& dict, const label dim)
    :
        kernel(dict, dim)
    {}

    virtual kernelKind kind() const { return Function::kind; }

    virtual scalar qMax() const { return Function::qMax; }

    virtual scalar W(const scalar r, const scalar h) const
    {
        const double s =
            dim_ == 2 ? Function::template sigma<2>() : Function::template sigma<3>();
        return s/std::pow(h, dim_)*Function::w(r/h);
    }

    virtual scalar dWdr(const scalar r, const scalar h) const
    {
        const double s =
            dim_ == 2 ? Function::template sigma<2>() : Function::template sigma<3>();
        const double q = r/h;
        return s/std::pow(h, dim_ + 1)*q*Function::dwdqOverQ(q);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
