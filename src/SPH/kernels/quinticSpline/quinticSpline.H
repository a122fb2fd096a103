/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernels::quinticSpline

Description
    Quintic B-spline kernel (M6), support 3h.

        W(r; h) = sigma_D / h^D  w(q),   q = r/h,   support q < 3.0

        w(q)  = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5 (terms present where positive);  sigma_2 = 7/(478 pi), sigma_3 = 1/(120 pi)

    Reference:
        J.P. Morris, P.J. Fox & Y. Zhu, J. Comput. Phys. 136 (1997) 214-226.

Usage
    \verbatim
    kernel { type quinticSpline; hdx 2.0; }
    \endverbatim
    See Foam::SPH::kernel for the entries.

SourceFiles
    quinticSpline.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernels_quinticSpline_H
#define SPH_kernels_quinticSpline_H

#include "kernelModel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Shape function of the quinticSpline kernel (see kernelModel.H for the interface)
struct quinticSplineFunction
{
    static constexpr kernelKind kind = kernelKind::quinticSpline;
    static constexpr double qMax = 3.0;

    template<int D>
    static inline double sigma()
    {
        return D == 2 ? 7.0/(478.0*M_PI) : 1.0/(120.0*M_PI);
    }

    template<class T>
    static inline T w(const T q)
    {
        if (q >= T(3)) return 0;
        const T a = T(3) - q, b = T(2) - q, c = T(1) - q;
        T s = a*a*a*a*a;
        if (q < T(2)) s -= T(6)*b*b*b*b*b;
        if (q < T(1)) s += T(15)*c*c*c*c*c;
        return s;
    }

    template<class T>
    static inline T dwdqOverQ(const T q)
    {
        if (q >= T(3)) return 0;
        const T a = T(3) - q, b = T(2) - q;
        if (q < T(1))
        {
            // (3-q)^4 - 6(2-q)^4 + 15(1-q)^4 = 24q - 24q^3 + 10q^4 for q < 1:
            // expanded so that the q -> 0 limit is finite
            return T(-5)*(T(24) - T(24)*q*q + T(10)*q*q*q);
        }
        T s = a*a*a*a;
        if (q < T(2)) s -= T(6)*b*b*b*b;
        return T(-5)*s/q;
    }
};


namespace kernels
{

class quinticSpline
:
    public kernelModel<quinticSplineFunction>
{
public:

    TypeName("quinticSpline");

    quinticSpline(const dictionary& dict, const label dim)
    :
        kernelModel<quinticSplineFunction>(dict, dim)
    {}
};

} // End namespace kernels
} // End namespace SPH
} // End namespace Foam

#endif
