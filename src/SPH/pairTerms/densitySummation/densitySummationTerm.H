/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densitySummationTerm

Description
    The density by summation (densityEquation summation), for the fluid
    particles, over fluid and wall neighbours (i included):

        rho_i = m_i W(0) + sum_j m_j W_ij

    stored in the particle field rhoSum (evaluatePasses then sets rho, p
    and V of the fluid from it).  The mean density of a closed or periodic
    flow cannot drift, as it does with the continuity equation in a long
    sheared run (in the lid-driven cavity at Re 1000 the mean density rose
    by 0.5 % per L/U, and with it the mean pressure: a background pressure
    that makes the particle lattice resist the shear).  This is the density
    of Adami, Hu & Adams (JCP 2013) for internal flows; at a free surface
    the truncated sum is too small, so it is not for free-surface flows.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densitySummationTerm_H
#define SPH_densitySummationTerm_H

#include "evaluationState.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class densitySummationTerm
{
    const double* __restrict__ m_;
    const std::uint8_t* __restrict__ type_;
    double W0_;
    double* __restrict__ rhoSum_;

public:

    static constexpr bool needsW = true;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        double sum;
    };

    template<class P>
    struct laneAccumulator
    {
        P sum;
    };

    densitySummationTerm(const evaluationState<D>& s, const double W0)
    :
        m_(s.ps.m.data()),
        type_(s.ps.type.data()),
        W0_(W0),
        rhoSum_(s.ps.addScalar("rhoSum").data())
    {}

    inline bool selects(const label i) const
    {
        return type_[i] == fluidParticle;
    }

    inline void begin(const label i, accumulator& acc) const
    {
        acc.sum = m_[i]*W0_;
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.sum += m_[g.j]*g.W;
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator&,
        const G& g
    ) const
    {
        la.sum += laneGather(m_, g)*g.W;
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        acc.sum += laneSum(la.sum);
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums&,
        particleRates<D>&
    ) const
    {
        rhoSum_[i] = acc.sum;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
