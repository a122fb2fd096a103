/*---------------------------------------------------------------------------*\
Description
    Periodic directions by halo images.  wrapPeriodic() maps owned positions
    back into [lo, hi) along each periodic direction; makePeriodicHalos()
    appends, direction after direction (so edges and corners get their
    images too), a copy shifted by +-L of every entry within R of a periodic
    face.  Pair loops then need no minimum-image test.  Requires L > 2R.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_periodicHalos_H
#define SPH_periodicHalos_H

#include "particleSet.H"
#include "error.H"

namespace Foam
{
namespace SPH
{

template<int D>
struct periodicBox
{
    Vec<D> lo, hi;
    bool periodic[D];

    bool any() const
    {
        for (int d = 0; d < D; ++d) if (periodic[d]) return true;
        return false;
    }

    double length(const int d) const { return hi[d] - lo[d]; }

    //- Outside the bounds along a non-periodic direction
    bool outside(const Vec<D>& x) const
    {
        bool out = false;
        for (int d = 0; d < D; ++d)
        {
            out = out || (!periodic[d] && (x[d] < lo[d] || x[d] > hi[d]));
        }
        return out;
    }
};


template<int D>
inline void wrapPeriodic(particleSet<D>& ps, const periodicBox<D>& box)
{
    for (int d = 0; d < D; ++d)
    {
        if (!box.periodic[d]) continue;
        const double L = box.length(d);
        for (label i = 0; i < ps.nOwned; ++i)
        {
            double& xd = ps.x[i][d];
            while (xd < box.lo[d]) xd += L;
            while (xd >= box.hi[d]) xd -= L;
        }
    }
}


template<int D>
inline void makePeriodicHalos
(
    particleSet<D>& ps,
    const periodicBox<D>& box,
    const double R
)
{
    ps.clearHalos();
    for (int d = 0; d < D; ++d)
    {
        if (!box.periodic[d]) continue;
        const double L = box.length(d);
        if (!(L > 2*R))
        {
            FatalErrorInFunction
                << "Periodic length " << L << " in direction " << d
                << " must exceed twice the support radius " << R
                << exit(FatalError);
        }
        const label n = ps.size();
        for (label e = 0; e < n; ++e)
        {
            Vec<D> s = Vec<D>::zero();
            if (ps.x[e][d] < box.lo[d] + R)
            {
                s[d] = L;
                ps.addHaloOf(e, s);
            }
            else if (ps.x[e][d] >= box.hi[d] - R)
            {
                s[d] = -L;
                ps.addHaloOf(e, s);
            }
        }
    }
}

} // End namespace SPH
} // End namespace Foam

#endif
