/*---------------------------------------------------------------------------*\
Description
    evaluationState<D>: what the pair terms of one rate evaluation read,
    bound once per evaluation: the particles (owned and halo entries), the
    smoothing length, the spacing, the speed of sound, the reference
    density, gravity at the current time and the kind of wall particles.
    The terms take raw pointers to the fields they use when they are built
    from it, and register (addScalar/addVector) the fields they produce.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_evaluationState_H
#define SPH_evaluationState_H

#include "particleSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
struct evaluationState
{
    typedef Vec<D> vec;

    //- The particles (owned entries [0, nOwned), halos after)
    particleSet<D>& ps;

    //- Smoothing length and particle spacing [m]
    double h;
    double dx;

    //- Speed of sound [m/s], reference density [kg/m^3]
    double c0;
    double rho0;

    //- Gravity at the current time (ramped) [m/s^2]
    vec g;

    //- Wall particles evolve their density by the continuity equation
    //  (dynamic walls): the rate loop computes them too
    bool wallRates;

    //- Volumes V = m/rho, computed once per evaluation
    const double* V() const { return ps.scalarField("V").data(); }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
