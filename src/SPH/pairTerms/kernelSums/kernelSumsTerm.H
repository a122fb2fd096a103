/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::kernelSumsTerm

Description
    The kernel sum and its gradient (fluid and wall neighbours, i included):

        Gamma_i      = W(0) V_i + sum_j W_ij V_j
        grad Gamma_i = sum_j grad_i W_ij V_j

    Gamma is about 1 inside the fluid and falls to about 1/2 on a free
    surface; grad Gamma points into the fluid (away from a free
    surface), so shifting moves particles down it.  Particle shifting
    (the Fickian law and delta-plus), the free-surface fade of the density
    diffusion and the tensile instability control read them; stored as the
    particle fields Gamma and gradGamma of the particles the loop computes.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_kernelSumsTerm_H
#define SPH_kernelSumsTerm_H

#include "evaluationState.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class kernelSumsTerm
{
    typedef Vec<D> vec;

    const double* __restrict__ V_;
    double W0_;
    vec* __restrict__ gradGamma_;
    double* __restrict__ Gamma_;

public:

    static constexpr bool needsW = true;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        vec gradGamma;
        double Gamma;
    };

    template<class P>
    struct laneAccumulator
    {
        P gradGamma[D];
        P Gamma;
    };

    //- W0: the kernel's W(0)
    kernelSumsTerm(const evaluationState<D>& s, const double W0)
    :
        V_(s.V()),
        W0_(W0),
        gradGamma_(s.ps.addVector("gradGamma").data()),
        Gamma_(s.ps.addScalar("Gamma").data())
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        acc.gradGamma = vec::zero();
        acc.Gamma = W0_*V_[i];
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.gradGamma += g.FV*g.rij;
        acc.Gamma += g.W*g.Vj;
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator&,
        const G& g
    ) const
    {
        for (int d = 0; d < D; ++d) la.gradGamma[d] += g.FV*g.rij[d];
        la.Gamma += g.W*g.Vj;
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int d = 0; d < D; ++d) acc.gradGamma[d] += laneSum(la.gradGamma[d]);
        acc.Gamma += laneSum(la.Gamma);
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
        gradGamma_[i] = acc.gradGamma;
        Gamma_[i] = acc.Gamma;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
