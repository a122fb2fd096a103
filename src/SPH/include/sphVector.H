/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::Vec

Description
    Fixed-size spatial vector of compile-time dimension D (2 or 3) used by the
    particle storage and the pair loops.  A plain aggregate of D doubles, so a
    std::vector<Vec<D>> is one contiguous array (x0 y0 x1 y1 ...) and the
    pair loops vectorise; a 2D run carries no third component.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphVector_H
#define SPH_sphVector_H

#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
struct Vec
{
    double c[D];

    inline double& operator[](int d) { return c[d]; }
    inline double operator[](int d) const { return c[d]; }

    static inline Vec zero()
    {
        Vec v;
        for (int d = 0; d < D; ++d) v.c[d] = 0;
        return v;
    }

    inline Vec& operator+=(const Vec& b)
    { for (int d = 0; d < D; ++d) c[d] += b.c[d]; return *this; }
    inline Vec& operator-=(const Vec& b)
    { for (int d = 0; d < D; ++d) c[d] -= b.c[d]; return *this; }
    inline Vec& operator*=(double s)
    { for (int d = 0; d < D; ++d) c[d] *= s; return *this; }
};

template<int D>
inline Vec<D> operator+(Vec<D> a, const Vec<D>& b) { return a += b; }
template<int D>
inline Vec<D> operator-(Vec<D> a, const Vec<D>& b) { return a -= b; }
template<int D>
inline Vec<D> operator*(double s, Vec<D> a) { return a *= s; }
template<int D>
inline Vec<D> operator*(Vec<D> a, double s) { return a *= s; }
template<int D>
inline Vec<D> operator-(Vec<D> a) { return a *= -1.0; }

template<int D>
inline double dot(const Vec<D>& a, const Vec<D>& b)
{
    double s = 0;
    for (int d = 0; d < D; ++d) s += a.c[d]*b.c[d];
    return s;
}

template<int D>
inline double magSqr(const Vec<D>& a) { return dot(a, a); }

template<int D>
inline double mag(const Vec<D>& a) { return std::sqrt(dot(a, a)); }

} // End namespace SPH
} // End namespace Foam

#endif
