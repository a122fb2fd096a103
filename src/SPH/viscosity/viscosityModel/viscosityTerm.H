/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityTerm

Description
    What the viscosity pair terms share (CRTP): the particle fields they
    read, the accumulation of Derived::pairAcceleration(u_i, rho_i, pair)
    over the neighbours and its addition to dU/dt of fluid particles.  Each
    model's term (<model>Term.H) has only its formula.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityTerm_H
#define SPH_viscosityTerm_H

#include "evaluationState.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D, class Derived>
class viscosityTerm
{
protected:

    typedef Vec<D> vec;

    const vec* __restrict__ U_;
    //- The velocity seen by the viscous term (walls: the wall model's)
    const vec* __restrict__ Uw_;
    const double* __restrict__ rho_;
    const double* __restrict__ m_;
    const std::uint8_t* __restrict__ type_;

public:

    static constexpr bool needsW = false;

    struct accumulator
    {
        vec ui;
        double rhoi;
        vec accV;
    };

    //- For the derived terms with a lane form (pairAccelerationLanes)
    template<class P>
    struct laneAccumulator
    {
        P accV[D];
    };

    explicit viscosityTerm(const evaluationState<D>& s)
    :
        U_(s.ps.U.data()),
        Uw_(s.ps.Uw.data()),
        rho_(s.ps.rho.data()),
        m_(s.ps.m.data()),
        type_(s.ps.type.data())
    {}

    //- (u_i - u_j) . x_ij on a block of pairs (u_j: Uw)
    template<class G>
    SPH_LANE_INLINE typename G::pack uDotXLanes
    (
        const vec& ui,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        P s = {};
        for (int d = 0; d < D; ++d)
        {
            s += laneGatherDiffFrom(ui[d], Uw_, g, d)*g.rij[d];
        }
        return s;
    }

    inline void begin(const label i, accumulator& acc) const
    {
        acc.ui = U_[i];
        acc.rhoi = rho_[i];
        acc.accV = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.accV += static_cast<const Derived&>(*this).pairAcceleration
        (
            acc.ui, acc.rhoi, g
        );
    }

    template<class LaneAccumulator, class Accumulator, class G>
    SPH_LANE_INLINE void pairLanes
    (
        LaneAccumulator& la,
        const Accumulator& acc,
        const G& g
    ) const
    {
        typename G::pack a[D];
        static_cast<const Derived&>(*this).pairAccelerationLanes
        (
            acc.ui, acc.rhoi, g, a
        );
        for (int d = 0; d < D; ++d) la.accV[d] += a[d];
    }

    template<class Accumulator, class LaneAccumulator>
    SPH_LANE_INLINE void reduceLanes
    (
        Accumulator& acc,
        const LaneAccumulator& la
    ) const
    {
        for (int d = 0; d < D; ++d) acc.accV[d] += laneSum(la.accV[d]);
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums&,
        particleRates<D>& out
    ) const
    {
        if (type_[i] == fluidParticle) out.dUdt += acc.accV;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
