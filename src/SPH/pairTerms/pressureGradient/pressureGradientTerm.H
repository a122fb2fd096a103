/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::pressureGradientTerm

Description
    The pressure term of the momentum equation, symmetric form (conserves
    linear and angular momentum):

        du_i/dt -= 1/rho_i sum_j (p_i + p_j) grad_i W_ij V_j

    Tensile instability control (Sun, Colagrossi, Marrone, Antuono & Zhang,
    CMAME 348 (2019) 912-934, TIC of Sun et al. 2018; entry
    tensileInstabilityControl): where p_i < 0 and particle i is away from
    the free surface (renormalisationTerm::nearSurface false) the term is

        du_i/dt -= 1/rho_i sum_j (p_j - p_i) grad_i W_ij V_j

    which does not pull particles into clumps under tension; the (p_i + p_j)
    form is kept where p_i >= 0 and near the surface, which (p_j - p_i)
    would not hold together.  Both share the sums: (p_j - p_i) = (p_i + p_j)
    - 2 p_i, with sum_j grad_i W_ij V_j = grad Gamma_i of kernelSumsTerm.
    TIC is compiled in only with both renormalisationTerm and kernelSumsTerm
    in the list (the dispatch puts them there when it is on).

    The difference form (pressureGradient difference) uses (p_j - p_i) at
    every particle away from the free surface, whatever the sign of p:

        du_i/dt -= 1/rho_i sum_j (p_j - p_i) grad_i W_ij V_j

    It does not see the pressure level (a uniform p exerts no force on a
    disordered lattice, where the (p_i + p_j) form pushes the particles
    by p sum_j grad_i W_ij V_j), and with the momentum kernel correction
    it is exact for linear p: the first-order consistent gradient that
    Negi & Ramachandran (Phys. Fluids 34 (2022) 087125, "Techniques for
    second order convergent weakly compressible smoothed particle
    hydrodynamics schemes without boundaries") need for second-order
    convergence.  Momentum is conserved only to the order of the error.

    With the momentum kernel correction (kernelCorrection { momentum yes; })
    the sum is multiplied by L_i where L_i is formed (momentum is then not
    exactly conserved).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_pressureGradientTerm_H
#define SPH_pressureGradientTerm_H

#include "renormalisationTerm.H"
#include "kernelSumsTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class pressureGradientTerm
{
    typedef Vec<D> vec;

    const double* __restrict__ p_;
    const double* __restrict__ rho_;
    const std::uint8_t* __restrict__ type_;
    bool tic_;
    bool corrected_;
    bool difference_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        double pi;
        vec accP;
    };

    template<class P>
    struct laneAccumulator
    {
        P accP[D];
    };

    //- The pair sum (p_i + p_j) F V_j x_ij of i and j (sphForces uses it
    //  for the force on walls)
    static inline vec pairSum
    (
        const double pi,
        const double pj,
        const double FV,
        const vec& rij
    )
    {
        return ((pi + pj)*FV)*rij;
    }

    //- tic: tensile instability control; corrected: L_i applied;
    //  difference: (p_j - p_i) away from the free surface
    pressureGradientTerm
    (
        const evaluationState<D>& s,
        const bool tic,
        const bool corrected,
        const bool difference = false
    )
    :
        p_(s.ps.p.data()),
        rho_(s.ps.rho.data()),
        type_(s.ps.type.data()),
        tic_(tic),
        corrected_(corrected),
        difference_(difference)
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        acc.pi = p_[i];
        acc.accP = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.accP += pairSum(acc.pi, p_[g.j], g.FV, g.rij);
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
        const P s = (laneSplat<P>(acc.pi) + laneGather(p_, g))*g.FV;
        for (int d = 0; d < D; ++d) la.accP[d] += s*g.rij[d];
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int d = 0; d < D; ++d) acc.accP[d] += laneSum(la.accP[d]);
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
        const bool fluid = (type_[i] == fluidParticle);
        constexpr bool matrix = Sums::template has<renormalisationTerm<D>>();
        constexpr bool kernelSums = Sums::template has<kernelSumsTerm<D>>();
        if constexpr (matrix && kernelSums)
        {
            const auto* R = sums.template find<renormalisationTerm<D>>();
            if
            (
                (difference_ || (tic_ && acc.pi < 0))
             && fluid && !R->nearSurface()
            )
            {
                const auto* G = sums.template find<kernelSumsTerm<D>>();
                acc.accP -= (2.0*acc.pi)*G->gradGamma;
            }
        }
        if constexpr (matrix)
        {
            const auto* R = sums.template find<renormalisationTerm<D>>();
            if (corrected_ && R->corrected) acc.accP = R->apply(acc.accP);
        }
        if (fluid) out.dUdt -= (1.0/rho_[i])*acc.accP;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
