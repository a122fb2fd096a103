/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftCorrectionTerm

Description
    The gradients a consistent shift needs (particleShifting with
    'consistent yes', and the transport velocity), gathered in the rate loop
    of the step's last evaluation:

        grad u_i   = sum_j (u_j - u_i) (x) grad_i W_ij V_j
        grad rho_i = sum_j (rho_j - rho_i) grad_i W_ij V_j

    multiplied by L_i of the renormalisation (exact for linear fields) where
    the kernel correction forms it (kernelCorrection continuity or momentum)
    (u_j of a wall neighbour: the wall model's velocity Uw_j, no-slip ghost
    or free-slip average; rho_j its extrapolated density).  Stored as the
    particle fields shiftGradU<k> (grad of the component k of u) and
    shiftGradRho of the fluid particles; the shift then interpolates the
    fields to the shifted position to first order (particleShiftingI.H):

        u_i += (grad u_i) . dr_i,   rho_i += grad rho_i . dr_i

    which is what the ALE terms of Sun, Colagrossi, Marrone, Antuono & Zhang
    (CMAME 348 (2019) 912-934), "A consistent approach to particle shifting
    in the delta-plus-SPH model", add over a step to first order in dt:
    without them a shift carries a particle's velocity and density to a
    place where the flow has others, a diffusion of momentum of order
    |dr|^2/dt that, in a sheared internal flow (the lid-driven cavity),
    adds to the physical viscosity.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftCorrectionTerm_H
#define SPH_shiftCorrectionTerm_H

#include "evaluationState.H"
#include "pairTerm.H"
#include "renormalisationTerm.H"
#include <array>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The field names of the gradients of the velocity components
inline const char* shiftGradUName(const int k)
{
    static const char* names[3] = {"shiftGradU0", "shiftGradU1", "shiftGradU2"};
    return names[k];
}


template<int D>
class shiftCorrectionTerm
{
    typedef Vec<D> vec;

    const vec* __restrict__ Uw_;
    const double* __restrict__ rho_;
    const std::uint8_t* __restrict__ type_;
    std::array<vec*, D> gradU_;
    vec* __restrict__ gradRho_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        vec ui;
        double rhoi;
        std::array<vec, D> gradU;
        vec gradRho;
    };

    template<class P>
    struct laneAccumulator
    {
        P gradU[D][D];
        P gradRho[D];
    };

    template<class Model, class Kernel>
    shiftCorrectionTerm
    (
        const Model&,
        const evaluationState<D>& s,
        const Kernel&
    )
    :
        Uw_(s.ps.Uw.data()),
        rho_(s.ps.rho.data()),
        type_(s.ps.type.data()),
        gradRho_(s.ps.addVector("shiftGradRho").data())
    {
        for (int k = 0; k < D; ++k)
        {
            gradU_[k] = s.ps.addVector(shiftGradUName(k)).data();
        }
    }

    inline void begin(const label i, accumulator& acc) const
    {
        // Uw_i = U_i for a fluid particle (set every evaluation)
        acc.ui = Uw_[i];
        acc.rhoi = rho_[i];
        for (int k = 0; k < D; ++k) acc.gradU[k] = vec::zero();
        acc.gradRho = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        const label j = g.j;
        const vec gW = g.FV*g.rij;
        const vec du = Uw_[j] - acc.ui;
        for (int k = 0; k < D; ++k) acc.gradU[k] += du[k]*gW;
        acc.gradRho += (rho_[j] - acc.rhoi)*gW;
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
        P gW[D];
        for (int d = 0; d < D; ++d) gW[d] = g.FV*g.rij[d];
        for (int k = 0; k < D; ++k)
        {
            const P du = laneGatherDiff(Uw_, g, k, acc.ui[k]);
            for (int d = 0; d < D; ++d) la.gradU[k][d] += du*gW[d];
        }
        const P dRho = laneGatherDiff(rho_, g, acc.rhoi);
        for (int d = 0; d < D; ++d) la.gradRho[d] += dRho*gW[d];
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int k = 0; k < D; ++k)
        {
            for (int d = 0; d < D; ++d) acc.gradU[k][d] += laneSum(la.gradU[k][d]);
        }
        for (int d = 0; d < D; ++d) acc.gradRho[d] += laneSum(la.gradRho[d]);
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
        if (type_[i] != fluidParticle) return;
        if constexpr (Sums::template has<renormalisationTerm<D>>())
        {
            const auto* R = sums.template find<renormalisationTerm<D>>();
            if (R->corrected)
            {
                for (int k = 0; k < D; ++k) acc.gradU[k] = R->apply(acc.gradU[k]);
                acc.gradRho = R->apply(acc.gradRho);
            }
        }
        for (int k = 0; k < D; ++k) gradU_[k][i] = acc.gradU[k];
        gradRho_[i] = acc.gradRho;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
