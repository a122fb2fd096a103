/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernels::wendlandC2

Description
    Wendland C2 kernel, the default: smooth, positive Fourier transform (no pairing instability at large h/dx).

        W(r; h) = sigma_D / h^D  w(q),   q = r/h,   support q < 2.0

        w(q)  = (1 - q/2)^4 (2q + 1);  sigma_2 = 7/(4 pi), sigma_3 = 21/(16 pi)

    Reference:
        H. Wendland, Adv. Comput. Math. 4 (1995) 389-396; normalisation as in Dehnen & Aly, MNRAS 425 (2012) 1068.

Usage
    \verbatim
    kernel { type wendlandC2; hdx 2.0; }
    \endverbatim
    See Foam::SPH::kernel for the entries.

SourceFiles
    wendlandC2.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernels_wendlandC2_H
#define SPH_kernels_wendlandC2_H

#include "kernelModel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Shape function of the wendlandC2 kernel (see kernelModel.H for the interface)
struct wendlandC2Function
{
    static constexpr kernelKind kind = kernelKind::wendlandC2;
    static constexpr double qMax = 2.0;

    template<int D>
    static inline double sigma()
    {
        return D == 2 ? 7.0/(4.0*M_PI) : 21.0/(16.0*M_PI);
    }

    template<class T>
    static inline T w(const T q)
    {
        if (q >= T(2)) return 0;
        const T a = T(1) - T(0.5)*q;
        const T a2 = a*a;
        return a2*a2*(T(2)*q + T(1));
    }

    template<class T>
    static inline T dwdqOverQ(const T q)
    {
        // dw/dq = -5 q (1 - q/2)^3
        if (q >= T(2)) return 0;
        const T a = T(1) - T(0.5)*q;
        return T(-5)*a*a*a;
    }
};


namespace kernels
{

class wendlandC2
:
    public kernelModel<wendlandC2Function>
{
public:

    TypeName("wendlandC2");

    wendlandC2(const dictionary& dict, const label dim)
    :
        kernelModel<wendlandC2Function>(dict, dim)
    {}
};

} // End namespace kernels
} // End namespace SPH
} // End namespace Foam

#endif
