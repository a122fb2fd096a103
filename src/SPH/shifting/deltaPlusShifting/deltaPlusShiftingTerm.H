/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::deltaPlusShifting::term

Description
    The anti-clustering sums of delta-plus shifting (formula in
    deltaPlusShifting.H), after kernelSumsTerm in the list:

        G_i   = sum_j (W_ij/W(dx))^4 grad_i W_ij V_j
        G_c,i = sum_j max((W_ij/W(dx))^4 - (W(rc)/W(dx))^4, 0) grad_i W_ij V_j

    stored as shiftGradient = grad Gamma_i + R G_i and shiftCloseGradient
    = R G_c,i (only with closePairRadius > 0).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_deltaPlusShiftingTerm_H
#define SPH_shiftingModels_deltaPlusShiftingTerm_H

#include "deltaPlusShifting.H"
#include "kernelSumsTerm.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

template<int D>
class deltaPlusShifting::term
{
    typedef Vec<D> vec;

    double R_;
    double invWdx_;
    bool closeOn_;
    double wc4_;
    vec* __restrict__ shiftGradient_;
    vec* __restrict__ closeGradient_;

public:

    static constexpr bool needsW = true;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        vec gC;
        vec gCc;
    };

    template<class P>
    struct laneAccumulator
    {
        P gC[D];
        P gCc[D];
    };

    template<class Kernel>
    term
    (
        const deltaPlusShifting& model,
        const evaluationState<D>& s,
        const Kernel& kern
    )
    :
        R_(model.R()),
        invWdx_(1.0/kern.W(s.dx)),
        closeOn_(model.closePairRadius() > 0),
        wc4_
        (
            closeOn_
          ? std::pow(kern.W(model.closePairRadius()*s.dx)*invWdx_, 4)
          : 0.0
        ),
        shiftGradient_(s.ps.addVector("shiftGradient").data()),
        closeGradient_
        (
            closeOn_ ? s.ps.addVector("shiftCloseGradient").data() : nullptr
        )
    {}

    inline void begin(const label, accumulator& acc) const
    {
        acc.gC = vec::zero();
        acc.gCc = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        const double w2 = g.W*invWdx_*g.W*invWdx_;
        acc.gC += (w2*w2*g.FV)*g.rij;
        // Pairs closer than rc: the part above the value at rc (zero on a
        // lattice)
        if (closeOn_)
        {
            acc.gCc += (std::max(w2*w2 - wc4_, 0.0)*g.FV)*g.rij;
        }
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator&,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        typedef typename G::scalar T;
        const P w2 = g.W*T(invWdx_)*g.W*T(invWdx_);
        const P s = w2*w2*g.FV;
        for (int d = 0; d < D; ++d) la.gC[d] += s*g.rij[d];
        if (closeOn_)
        {
            const P c = laneMax(w2*w2 - T(wc4_), laneSplat<P>(0.0))*g.FV;
            for (int d = 0; d < D; ++d) la.gCc[d] += c*g.rij[d];
        }
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int d = 0; d < D; ++d)
        {
            acc.gC[d] += laneSum(la.gC[d]);
            acc.gCc[d] += laneSum(la.gCc[d]);
        }
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums& sums,
        particleRates<D>&
    ) const
    {
        static_assert
        (
            Sums::template has<kernelSumsTerm<D>>(),
            "deltaPlusShifting::term comes after kernelSumsTerm"
        );
        shiftGradient_[i] =
            sums.template find<kernelSumsTerm<D>>()->gradGamma + R_*acc.gC;
        if (closeOn_) closeGradient_[i] = R_*acc.gCc;
    }
};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
