/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::continuityTerm

Description
    The continuity equation of the standard scheme (constant masses):

        drho_i/dt = rho_i sum_j (u_i - u_j).grad_i W_ij V_j = rho_i tr T_i,
        T_i = sum_j (u_i - u_j) (x) grad_i W_ij V_j

    With the kernel correction (kernelCorrection { continuity yes; }) the
    divergence is L_i : T_i (renormalisationTerm before it in the list),
    exact for linear velocity fields, where L_i is formed.  Without the
    matrix in the list (Tensor false) only the diagonal of T_i is summed.  u_j is the
    particle velocity of wall neighbours too (the walls are at rest or move
    with it).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_continuityTerm_H
#define SPH_continuityTerm_H

#include "renormalisationTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D, bool Tensor = true>
class continuityTerm
{
    typedef Vec<D> vec;

    const vec* __restrict__ U_;
    const double* __restrict__ rho_;
    bool corrected_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;
    static constexpr int nB = Tensor ? D : 1;

    struct accumulator
    {
        vec ui;
        double T[D][nB];
    };

    template<class P>
    struct laneAccumulator
    {
        P T[D][nB];
    };

    //- corrected: L_i : T_i where L_i is formed
    continuityTerm(const evaluationState<D>& s, const bool corrected)
    :
        U_(s.ps.U.data()),
        rho_(s.ps.rho.data()),
        corrected_(corrected)
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        acc.ui = U_[i];
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < (Tensor ? D : 1); ++b)
                acc.T[a][b] = 0;
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        const vec uij = acc.ui - U_[g.j];
        for (int a = 0; a < D; ++a)
        {
            if constexpr (Tensor)
            {
                for (int b = 0; b < D; ++b)
                    acc.T[a][b] += uij[a]*g.FV*g.rij[b];
            }
            else
            {
                acc.T[a][0] += uij[a]*g.FV*g.rij[a];
            }
        }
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
        for (int a = 0; a < D; ++a)
        {
            const P uij = laneGatherDiffFrom(acc.ui[a], U_, g, a);
            if constexpr (Tensor)
            {
                for (int b = 0; b < D; ++b)
                    la.T[a][b] += uij*g.FV*g.rij[b];
            }
            else
            {
                la.T[a][0] += uij*g.FV*g.rij[a];
            }
        }
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < nB; ++b)
                acc.T[a][b] += laneSum(la.T[a][b]);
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
        double div = 0;
        bool done = false;
        if constexpr (Tensor && Sums::template has<renormalisationTerm<D>>())
        {
            const auto* R = sums.template find<renormalisationTerm<D>>();
            if (corrected_ && R->corrected)
            {
                for (int a = 0; a < D; ++a)
                    for (int b = 0; b < D; ++b)
                        div += acc.T[a][b]*R->L[a][b];
                done = true;
            }
        }
        if (!done)
        {
            for (int a = 0; a < D; ++a) div += acc.T[a][Tensor ? a : 0];
        }
        out.dRhodt += rho_[i]*div;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
