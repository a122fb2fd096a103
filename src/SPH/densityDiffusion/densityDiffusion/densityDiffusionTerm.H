/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusionTerm

Description
    The pair term shared by the delta-SPH density diffusions (formula in
    densityDiffusion.H): between fluid particles

        drho_i/dt += delta h c0 f_i sum_j psi_ij F_ij V_j,
        psi_ij = -2 (rho_j - rho_i) - c_ij

    where psi_ij.grad_i W_ij = psi_ij F_ij with the vector form's x_ji/r^2
    folded in, c_ij the model's correction (Correction::correction: the
    renormalised gradients of Antuono et al., the hydrostatic part of
    Fourtakas et al.; none for Molteni & Colagrossi) and f_i the free-surface
    fade (1 without surfaceFade; it reads Gamma_i of kernelSumsTerm, which
    the dispatch puts in the list when the fade is on).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusionTerm_H
#define SPH_densityDiffusionTerm_H

#include "densityDiffusion.H"
#include "kernelSumsTerm.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D, class Correction>
class densityDiffusionTerm
{
    const double* __restrict__ rho_;
    const std::uint8_t* __restrict__ type_;
    double deltaHc0_;
    bool fade_;
    double fade0_;
    double fadeInvWidth_;
    Correction correction_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = hasLaneForm<Correction>::value;

    struct accumulator
    {
        double rhoi;
        double diff;
        typename Correction::iValues ci;
    };

    template<class P>
    struct laneAccumulator
    {
        P diff;
    };

    template<class Model>
    densityDiffusionTerm(const Model& model, const evaluationState<D>& s)
    :
        rho_(s.ps.rho.data()),
        type_(s.ps.type.data()),
        deltaHc0_(model.delta()*s.h*s.c0),
        fade_(model.surfaceFade()),
        fade0_(model.fadeFrom()),
        fadeInvWidth_(fade_ ? 1.0/(model.fadeTo() - model.fadeFrom()) : 0.0),
        correction_(model, s)
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        acc.rhoi = rho_[i];
        acc.diff = 0;
        correction_.begin(i, acc.ci);
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        double psi = -2.0*(rho_[g.j] - acc.rhoi);
        if constexpr (Correction::corrects)
        {
            psi -= correction_.value(acc.ci, g);
        }
        // Between fluid particles only
        acc.diff += (type_[g.j] == fluidParticle) ? psi*g.FV : 0.0;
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
        P psi = -2.0*laneGatherDiff(rho_, g, acc.rhoi);
        if constexpr (Correction::corrects)
        {
            psi -= correction_.valueLanes(acc.ci, g);
        }
        la.diff += psi*g.FV*laneIs(type_, g, fluidParticle);
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        acc.diff += laneSum(la.diff);
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums& sums,
        particleRates<D>& out
    ) const
    {
        if constexpr (Sums::template has<kernelSumsTerm<D>>())
        {
            if (fade_)
            {
                const double Gamma =
                    sums.template find<kernelSumsTerm<D>>()->Gamma;
                acc.diff *=
                    std::min(std::max((Gamma - fade0_)*fadeInvWidth_, 0.0), 1.0);
            }
        }
        if (type_[i] == fluidParticle) out.dRhodt += deltaHc0_*acc.diff;
    }
};


//- No correction (Molteni & Colagrossi)
template<int D>
struct noDiffusionCorrection
{
    static constexpr bool corrects = false;
    static constexpr bool hasLanes = true;
    struct iValues {};
    template<class Model>
    noDiffusionCorrection(const Model&, const evaluationState<D>&) {}
    inline void begin(const label, iValues&) const {}
    inline double value(const iValues&, const pairGeometry<D>&) const
    {
        return 0;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
