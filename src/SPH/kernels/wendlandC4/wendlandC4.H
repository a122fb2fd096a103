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

    template<class T>
    static inline T w(const T q)
    {
        if (q >= T(2)) return 0;
        const T a = T(1) - T(0.5)*q;
        const T a3 = a*a*a;
        return a3*a3*(T(35.0/12.0)*q*q + T(3)*q + T(1));
    }

    template<class T>
    static inline T dwdqOverQ(const T q)
    {
        // dw/dq = -(14/3) q (1 + 5q/2) (1 - q/2)^5
        if (q >= T(2)) return 0;
        const T a = T(1) - T(0.5)*q;
        const T a2 = a*a;
        return -T(14.0/3.0)*(T(1) + T(2.5)*q)*a2*a2*a;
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
