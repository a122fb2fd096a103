/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::deltaPlusShifting

Description
    Particle shifting of the delta-plus-SPH model, Sun, Colagrossi, Marrone
    & Zhang (J. Comput. Phys. 350 (2017) 374-398, "The delta plus-SPH model:
    simple procedures for a further improvement of the SPH scheme"; the
    shifting law is that of their CMAME 2017 / Sun et al. 2019 papers):

        dr_i = -CFL Ma (2h)^2 sum_j [1 + R (W_ij/W(dx))^n] grad_i W_ij V_j

    with CFL Ma = U_max dt/h, i.e. dr_i = -A h U_max dt (grad Gamma_i + R
    G_i), A = 4, R = 0.2 and n = 4, G_i = sum_j (W_ij/W(dx))^4 grad_i W_ij V_j.
    The R term is a short-range repulsion that keeps pairs from clumping
    where the pressure is negative (the Fickian term alone only evens out
    the concentration).  Near the free surface (Gamma_i < gammaInterior)
    only the tangential part is applied (normal n from grad Gamma), as in
    Foam::SPH::particleShifting, the surface particles included (gammaSurface
    0 by default), plus the normal part of the repulsion of close pairs

        dr_i,c = -A h U_max dt R sum_{r_ij < rc} [(W_ij/W(dx))^4
                 - (W(rc)/W(dx))^4] grad_i W_ij V_j,   rc = closePairRadius dx

    which vanishes on a lattice and between pairs farther apart than rc.
    Without it a pair aligned with the surface normal is never separated:
    in the stretching arms of the rotating square patch (tests/stability)
    such pairs, pulled together by the negative pressure of the (p_i + p_j)
    form that the surface keeps, closed to 0.02 dx; with it the smallest
    pair distance stays above 0.6 dx to t = 5 (R 0.4).  rc = dx also
    separates them but pushes the surface outward along the normal, which
    costs angular momentum (2.5 % against 0.8 % with rc = 0.8 dx).
    |dr_i| <= maxShift dx.  With 'consistent yes' the velocity and density
    are corrected for the shift (Sun et al. 2019, see particleShifting).  n is fixed at 4 (a power of the kernel already
    evaluated: no pow in the pair loop).

Usage
    shifting { type deltaPlus; A 4; R 0.2; maxShift 0.1; }

    Property      | Description                               | Required | Default
    type          | deltaPlus                                 | yes      |
    A             | coefficient of h U_max dt                 | no       | 4
    R             | anti-clustering weight                    | no       | 0.2
    velocity      | max (U_max) or local (|u_i|)              | no       | max
    maxShift      | largest shift per step over dx            | no       | 0.1
    consistent    | correct u and rho for the shift           | no       | no
    gammaInterior | Gamma above which the full shift applies  | no       | 0.95
    gammaSurface  | Gamma below which nothing is shifted      | no       | 0
    closePairRadius | rc/dx of the close-pair repulsion, [0, 1);
                    0: Sun et al.'s shift alone               | no       | 0.8

SourceFiles
    deltaPlusShifting.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_deltaPlusShifting_H
#define SPH_shiftingModels_deltaPlusShifting_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

class deltaPlusShifting
:
    public particleShifting
{
    // Private Data

        //- Weight R of the anti-clustering term (W_ij/W(dx))^4
        scalar R_;

        //- Pairs closer than this fraction of dx keep the normal part of
        //  their repulsion near the surface (0: none)
        scalar closePairRadius_;

public:

    //- Runtime type information
    TypeName("deltaPlus");

    explicit deltaPlusShifting(const dictionary& dict);

    //- The anti-clustering sums of the rate loop (deltaPlusShiftingTerm.H)
    template<int D>
    class term;

    virtual bool needsKernelSums() const { return true; }

    //- Anti-clustering weight R
    scalar R() const { return R_; }

    //- rc/dx of the close-pair repulsion
    scalar closePairRadius() const { return closePairRadius_; }

    //- dr_i = -A h U dt (grad Gamma_i + R G_i) + close pairs
    virtual void shift(particleSet<2>& ps, const shiftingStep& step) const;
    virtual void shift(particleSet<3>& ps, const shiftingStep& step) const;

    //- The base entries and 'R', 'closePairRadius'
    virtual wordList entries() const;

};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif
