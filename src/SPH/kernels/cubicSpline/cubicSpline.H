/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernels::cubicSpline

Description
    Cubic B-spline kernel (M4).

        W(r; h) = sigma_D / h^D  w(q),   q = r/h,   support q < 2.0

        w(q)  = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), 1/4 (2 - q)^3 (1 <= q < 2);  sigma_2 = 10/(7 pi), sigma_3 = 1/pi

    Reference:
        J.J. Monaghan & J.C. Lattanzio, Astron. Astrophys. 149 (1985) 135-143.

Usage
    \verbatim
    kernel { type cubicSpline; hdx 2.0; }
    \endverbatim
    See Foam::SPH::kernel for the entries.

SourceFiles
    cubicSpline.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernels_cubicSpline_H
#define SPH_kernels_cubicSpline_H

#include "kernelModel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Shape function of the cubicSpline kernel (see kernelModel.H for the interface)
struct cubicSplineFunction
{
    static constexpr kernelKind kind = kernelKind::cubicSpline;
    static constexpr double qMax = 2.0;

    template<int D>
    static inline double sigma()
    {
        return D == 2 ? 10.0/(7.0*M_PI) : 1.0/M_PI;
    }

    template<class T>
    static inline T w(const T q)
    {
        if (q >= T(2)) return 0;
        if (q < T(1)) return T(1) - T(1.5)*q*q + T(0.75)*q*q*q;
        const T a = T(2) - q;
        return T(0.25)*a*a*a;
    }

    template<class T>
    static inline T dwdqOverQ(const T q)
    {
        if (q >= T(2)) return 0;
        if (q < T(1)) return T(-3) + T(2.25)*q;
        const T a = T(2) - q;
        return T(-0.75)*a*a/q;
    }
};


namespace kernels
{

class cubicSpline
:
    public kernelModel<cubicSplineFunction>
{
public:

    TypeName("cubicSpline");

    cubicSpline(const dictionary& dict, const label dim)
    :
        kernelModel<cubicSplineFunction>(dict, dim)
    {}
};

} // End namespace kernels
} // End namespace SPH
} // End namespace Foam

#endif
