/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernels::wendlandC4

Description
    Wendland C4 kernel: smoother than C2, for larger h/dx.

        W(r; h) = sigma_D / h^D  w(q),   q = r/h,   support q < 2.0

        w(q)  = (1 - q/2)^6 (35/12 q^2 + 3q + 1);  sigma_2 = 9/(4 pi), sigma_3 = 495/(256 pi)

    Reference:
        H. Wendland 1995; Dehnen & Aly, MNRAS 425 (2012) 1068.

Usage
    \verbatim
    kernel { type wendlandC4; hdx 2.0; }
    \endverbatim
    See Foam::SPH::kernel for the entries.

SourceFiles
    wendlandC4.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernels_wendlandC4_H
#define SPH_kernels_wendlandC4_H

#include "kernelModel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Shape function of the wendlandC4 kernel (see kernelModel.H for the interface)
struct wendlandC4Function
{
    static constexpr kernelKind kind = kernelKind::wendlandC4;
    static constexpr double qMax = 2.0;

    template<int D>
    static inline double sigma()
    {
        return D == 2 ? 9.0/(4.0*M_PI) : 495.0/(256.0*M_PI);
    }

    static inline double w(const double q)
    {
        if (q >= 2.0) return 0;
        const double a = 1.0 - 0.5*q;
        const double a3 = a*a*a;
        return a3*a3*(35.0/12.0*q*q + 3.0*q + 1.0);
    }

    static inline double dwdqOverQ(const double q)
    {
        // dw/dq = -(14/3) q (1 + 5q/2) (1 - q/2)^5
        if (q >= 2.0) return 0;
        const double a = 1.0 - 0.5*q;
        const double a2 = a*a;
        return -(14.0/3.0)*(1.0 + 2.5*q)*a2*a2*a;
    }
};


namespace kernels
{

class wendlandC4
:
    public kernelModel<wendlandC4Function>
{
public:

    TypeName("wendlandC4");

    wendlandC4(const dictionary& dict, const label dim)
    :
        kernelModel<wendlandC4Function>(dict, dim)
    {}
};

} // End namespace kernels
} // End namespace SPH
} // End namespace Foam

#endif
