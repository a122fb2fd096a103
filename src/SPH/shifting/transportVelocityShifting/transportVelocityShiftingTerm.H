/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::transportVelocityShifting::term

Description
    The background-pressure sum of the transport velocity (formula in
    transportVelocityShifting.H), over fluid and wall neighbours:

        shiftGradient_i = (1/m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij

    so that a_b,i = -p_b shiftGradient_i.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_transportVelocityShiftingTerm_H
#define SPH_shiftingModels_transportVelocityShiftingTerm_H

#include "transportVelocityShifting.H"
#include "evaluationState.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

template<int D>
class transportVelocityShifting::term
{
    typedef Vec<D> vec;

    const double* __restrict__ V_;
    const double* __restrict__ m_;
    const std::uint8_t* __restrict__ type_;
    vec* __restrict__ shiftGradient_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        double Vi2;
        vec sum;
    };

    template<class P>
    struct laneAccumulator
    {
        P sum[D];
    };

    template<class Kernel>
    term
    (
        const transportVelocityShifting&,
        const evaluationState<D>& s,
        const Kernel&
    )
    :
        V_(s.V()),
        m_(s.ps.m.data()),
        type_(s.ps.type.data()),
        shiftGradient_(s.ps.addVector("shiftGradient").data())
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        acc.Vi2 = V_[i]*V_[i];
        acc.sum = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.sum += ((acc.Vi2 + g.Vj*g.Vj)*g.F)*g.rij;
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator& acc,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        const P c = (typename G::scalar(acc.Vi2) + g.Vj*g.Vj)*g.F;
        for (int d = 0; d < D; ++d) la.sum[d] += c*g.rij[d];
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int d = 0; d < D; ++d) acc.sum[d] += laneSum(la.sum[d]);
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
        if (type_[i] == fluidParticle)
        {
            shiftGradient_[i] = (1.0/m_[i])*acc.sum;
        }
    }
};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
