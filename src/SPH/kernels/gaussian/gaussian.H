/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernels::gaussian

Description
    Gaussian kernel truncated at q = 3, shifted to vanish at the cut and renormalised (so it is continuous, non-negative and integrates to 1 on its compact support).

        W(r; h) = sigma_D / h^D  w(q),   q = r/h,   support q < 3.0

        w(q)  = exp(-q^2) - exp(-9);  sigma_D = 1 / integral over the ball of radius 3

    Reference:
        R.A. Gingold & J.J. Monaghan, MNRAS 181 (1977) 375; truncation as in J.J. Monaghan, Rep. Prog. Phys. 68 (2005) 1703.

Usage
    \verbatim
    kernel { type gaussian; hdx 2.0; }
    \endverbatim
    See Foam::SPH::kernel for the entries.

SourceFiles
    gaussian.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernels_gaussian_H
#define SPH_kernels_gaussian_H

#include "kernelModel.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Shape function of the gaussian kernel (see kernelModel.H for the interface)
struct gaussianFunction
{
    static constexpr kernelKind kind = kernelKind::gaussian;
    static constexpr double qMax = 3.0;

    template<int D>
    static inline double sigma()
    {
        return D == 2 ? 1.0/(M_PI*(1.0 - std::exp(-9.0)) - 9.0*M_PI*std::exp(-9.0)) : 1.0/(std::pow(M_PI, 1.5)*std::erf(3.0) - 6.0*M_PI*std::exp(-9.0) - 36.0*M_PI*std::exp(-9.0));
    }

    template<class T>
    static inline T w(const T q)
    {
        if (q >= T(3)) return 0;
        return std::exp(-q*q) - T(std::exp(-9.0));
    }

    template<class T>
    static inline T dwdqOverQ(const T q)
    {
        if (q >= T(3)) return 0;
        return T(-2)*std::exp(-q*q);
    }
};


namespace kernels
{

class gaussian
:
    public kernelModel<gaussianFunction>
{
public:

    TypeName("gaussian");

    gaussian(const dictionary& dict, const label dim)
    :
        kernelModel<gaussianFunction>(dict, dim)
    {}
};

} // End namespace kernels
} // End namespace SPH
} // End namespace Foam

#endif
