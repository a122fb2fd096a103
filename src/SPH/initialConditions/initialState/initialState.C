// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "initialState.H"
#include "DynamicList.H"
#include "UIndirectList.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::initialState::initialState
(
    const dictionary& setupDict,
    const UPtrList<regionInitialConditions>& regions,
    const UList<point>& pos,
    const labelUList& type,
    const labelUList& region,
    equationOfState& eos,
    const vector& g,
    const scalar dx,
    const label dim
)
:
    hydrostatic_(setupDict.getOrDefault<bool>("hydrostatic", false)),
    anyFluid_(false)
{
    const label n = pos.size();

    // The particles of each region
    List<DynamicList<label>> members(regions.size());
    forAll(pos, i)
    {
        members[region[i]].append(i);
    }

    // Velocities, region by region (an expression is evaluated once over
    // all the particles of its region)
    U_.setSize(n, Zero);
    forAll(regions, ri)
    {
        const labelUList& m = members[ri];
        if (m.empty()) continue;
        const vectorField u(regions[ri].velocity(pointField(UIndirectList<point>(pos, m))));
        forAll(m, k)
        {
            U_[m[k]] = u[k];
        }
    }

    // Free surface and sound speed: the highest and lowest fluid particle
    // along up and the largest fluid speed
    const scalar gMag = mag(g);
    const vector up = gMag > 0 ? -g/gMag : vector(Zero);
    scalar sTop = -GREAT, sBottom = GREAT, U0 = 0;
    forAll(pos, i)
    {
        if (type[i] == 0)
        {
            sTop = max(sTop, pos[i] & up);
            sBottom = min(sBottom, pos[i] & up);
            U0 = max(U0, mag(U_[i]));
        }
    }
    anyFluid_ = (sTop > -GREAT);
    const scalar H =
        setupDict.getOrDefault<scalar>
        (
            "freeSurface", anyFluid_ ? sTop + 0.5*dx : 0
        );
    eos.resolveSoundSpeed
    (
        gMag, (gMag > 0 && anyFluid_) ? sTop - sBottom + dx : 0, U0
    );

    // Pressure: background, hydrostatic, the region's own
    const scalar rho0 = eos.rho0();
    p_.setSize(n);
    const scalar pb = eos.backgroundPressure();
    forAll(pos, i)
    {
        scalar pi = pb;
        if (hydrostatic_ && gMag > 0)
        {
            pi += rho0*gMag*max(H - (pos[i] & up), 0.0);
        }
        p_[i] = pi;
    }

    // The region's own pressure (fluid regions) and the densities, region
    // by region
    rho_.setSize(n, rho0);
    forAll(regions, ri)
    {
        const labelUList& m = members[ri];
        if (m.empty()) continue;
        const pointField x(UIndirectList<point>(pos, m));
        scalarField pr(UIndirectList<scalar>(p_, m));
        regions[ri].addPressure(x, rho0, pr);
        const scalarField rr(regions[ri].density(eos, x, pr));
        forAll(m, k)
        {
            p_[m[k]] = pr[k];
            rho_[m[k]] = rr[k];
        }
    }

    mass_.setSize(n);
    const scalar V = std::pow(dx, dim);
    forAll(pos, i)
    {
        mass_[i] = rho_[i]*V;
    }
}


// ************************************************************************* //
