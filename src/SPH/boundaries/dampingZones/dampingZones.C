// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "dampingZones.H"
#include "dictionaryCheck.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::dampingZones::dampingZones
(
    const dictionary& sphDict,
    const label dim
)
{
    if (!sphDict.found("dampingZones")) return;
    dictionaryCheck::mustBeDict(sphDict, "dampingZones");
    const dictionary& zonesDict = sphDict.subDict("dampingZones");
    for (const entry& en : zonesDict)
    {
        if (!en.isDict())
        {
            FatalIOErrorInFunction(zonesDict)
                << "Entry '" << en.keyword() << "' of dampingZones is not a"
                << " dictionary: give each zone as"
                << " name { start (...); end (...); beta ...; }"
                << exit(FatalIOError);
        }
        const dictionary& zd = en.dict();
        dictionaryCheck::allowOnly(zd, {"start", "end", "beta", "min", "max"});
        zone z;
        z.start = zd.get<point>("start");
        const point end(zd.get<point>("end"));
        vector d(end - z.start);
        if (dim == 2) d.z() = 0;
        z.L = mag(d);
        if (!(z.L > VSMALL))
        {
            FatalIOErrorInFunction(zd)
                << "Damping zone '" << en.keyword() << "': 'start' and 'end'"
                << " coincide (" << end << "); the zone needs a length"
                << exit(FatalIOError);
        }
        z.e = d/z.L;
        z.beta = zd.get<scalar>("beta");
        if (!(z.beta > 0))
        {
            FatalIOErrorInFunction(zd)
                << "Entry 'beta' of damping zone '" << en.keyword()
                << "' must be positive [1/s], found " << z.beta
                << exit(FatalIOError);
        }
        z.limited = zd.found("min") || zd.found("max");
        if (z.limited)
        {
            z.lo = zd.get<point>("min");
            z.hi = zd.get<point>("max");
            for (label c = 0; c < dim; ++c)
            {
                if (!(z.hi[c] > z.lo[c]))
                {
                    FatalIOErrorInFunction(zd)
                        << "Damping zone '" << en.keyword() << "': 'max' "
                        << z.hi << " is not above 'min' " << z.lo
                        << " in every direction" << exit(FatalIOError);
                }
            }
        }
        zones_.append(z);
        names_.append(en.keyword());
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::SPH::dampingZones::factor
(
    const point& p,
    const scalar dt
) const
{
    scalar rate = 0;
    for (const zone& z : zones_)
    {
        if (z.limited)
        {
            bool in = true;
            for (label c = 0; c < 3; ++c)
            {
                if (z.hi[c] > z.lo[c])
                {
                    in = in && p[c] >= z.lo[c] && p[c] <= z.hi[c];
                }
            }
            if (!in) continue;
        }
        const scalar s = min(max(((p - z.start) & z.e)/z.L, 0), 1);
        rate += z.beta*s*s;
    }
    return rate > 0 ? std::exp(-rate*dt) : 1;
}


template<int D>
void Foam::SPH::dampingZones::apply(particleSet<D>& ps, const scalar dt) const
{
    if (!active()) return;
    const label n = ps.nOwned;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps.type[i] != fluidParticle) continue;
        point p(Zero);
        for (int d = 0; d < D; ++d) p[d] = ps.x[i][d];
        const scalar f = factor(p, dt);
        if (f < 1) ps.U[i] *= f;
    }
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template void Foam::SPH::dampingZones::apply<2>(particleSet<2>&, const scalar) const;
template void Foam::SPH::dampingZones::apply<3>(particleSet<3>&, const scalar) const;

// ************************************************************************* //
