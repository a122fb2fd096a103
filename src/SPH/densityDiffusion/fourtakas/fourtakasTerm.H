/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::fourtakas::correction

Description
    The correction of psi_ij of Fourtakas et al. (2019): the hydrostatic
    part of the density difference,

        c_ij = 2 rho^H_ji (as psi F) = (2 rho0/c0^2) g.x_ij

    with g at the current time (ramped), so that the term vanishes for the
    hydrostatic state.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_fourtakasTerm_H
#define SPH_densityDiffusions_fourtakasTerm_H

#include "fourtakas.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

template<int D>
class fourtakas::correction
{
    Vec<D> gHydro_;

public:

    static constexpr bool corrects = true;
    static constexpr bool hasLanes = true;
    struct iValues {};

    correction(const fourtakas&, const evaluationState<D>& s)
    :
        gHydro_((2.0*s.rho0/(s.c0*s.c0))*s.g)
    {}

    inline void begin(const label, iValues&) const {}

    inline double value(const iValues&, const pairGeometry<D>& g) const
    {
        return dot(gHydro_, g.rij);
    }

    template<class G>
    SPH_LANE_INLINE typename G::pack valueLanes
    (
        const iValues&,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        P s = {};
        for (int d = 0; d < D; ++d) s += typename G::scalar(gHydro_[d])*g.rij[d];
        return s;
    }
};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
