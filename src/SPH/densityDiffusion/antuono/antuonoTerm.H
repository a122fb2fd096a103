/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::antuono::correction
    Foam::SPH::densityDiffusions::antuono::prePassTerm

Description
    The terms of the diffusion of Antuono et al. (2010).

    correction: c_ij = (<grad rho>^L_i + <grad rho>^L_j).x_ij, which makes
    the term vanish for a linear (hydrostatic) density field.

    prePassTerm: the renormalised density gradient of the fluid particles,
    from their fluid neighbours, in a neighbour pass before the rate loop:

        <grad rho>^L_i = L_i sum_j (rho_j - rho_i) grad_i W_ij V_j,
        L_i = M_i^-1, M_i = -sum_j grad_i W_ij (x) x_ij V_j

    where |det M_i| > 1e-3 (interior); the plain gradient near a free
    surface.  Stored as the particle field gradRho.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_antuonoTerm_H
#define SPH_densityDiffusions_antuonoTerm_H

#include "antuono.H"
#include <Eigen/Dense>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

template<int D>
class antuono::correction
{
    typedef Vec<D> vec;

    const vec* __restrict__ gradRho_;

public:

    static constexpr bool corrects = true;
    static constexpr bool hasLanes = true;

    struct iValues
    {
        vec gi;
    };

    correction(const antuono&, const evaluationState<D>& s)
    :
        gradRho_(s.ps.vectorField("gradRho").data())
    {}

    inline void begin(const label i, iValues& v) const
    {
        v.gi = gradRho_[i];
    }

    inline double value(const iValues& v, const pairGeometry<D>& g) const
    {
        return dot(v.gi + gradRho_[g.j], g.rij);
    }

    template<class G>
    SPH_LANE_INLINE typename G::pack valueLanes
    (
        const iValues& v,
        const G& g
    ) const
    {
        typedef typename G::pack P;
        P s = {};
        for (int d = 0; d < D; ++d)
        {
            s += (typename G::scalar(v.gi[d]) + laneGather(gradRho_, g, d))*g.rij[d];
        }
        return s;
    }
};


template<int D>
class antuono::prePassTerm
{
    typedef Vec<D> vec;
    typedef Eigen::Matrix<double, D, D> matrix;

    const double* __restrict__ rho_;
    const std::uint8_t* __restrict__ type_;
    vec* __restrict__ gradRho_;

public:

    static constexpr bool needsW = false;
    static constexpr bool hasLanes = true;

    struct accumulator
    {
        double rhoi;
        matrix M;
        vec gr;
    };

    //- The gradient sums and the upper triangle of M (symmetric)
    template<class P>
    struct laneAccumulator
    {
        P gr[D];
        P M[D*(D + 1)/2];
    };

    prePassTerm(const antuono&, const evaluationState<D>& s)
    :
        rho_(s.ps.rho.data()),
        type_(s.ps.type.data()),
        gradRho_(s.ps.addVector("gradRho").data())
    {}

    //- Computed for the fluid particles
    inline bool selects(const label i) const
    {
        return type_[i] == fluidParticle;
    }

    inline void begin(const label i, accumulator& acc) const
    {
        acc.rhoi = rho_[i];
        acc.M.setZero();
        acc.gr = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        if (type_[g.j] != fluidParticle) return;
        acc.gr += ((rho_[g.j] - acc.rhoi)*g.FV)*g.rij;
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b)
                acc.M(a, b) -= g.FV*g.rij[a]*g.rij[b];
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
        // Fluid neighbours only: FV of the others set to zero
        const P FVf = g.FV*laneIs(type_, g, fluidParticle);
        const P dr = laneGatherDiff(rho_, g, acc.rhoi)*FVf;
        for (int a = 0; a < D; ++a) la.gr[a] += dr*g.rij[a];
        int k = 0;
        for (int a = 0; a < D; ++a)
        {
            const P Fa = FVf*g.rij[a];
            for (int b = a; b < D; ++b) la.M[k++] -= Fa*g.rij[b];
        }
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        for (int a = 0; a < D; ++a) acc.gr[a] += laneSum(la.gr[a]);
        int k = 0;
        for (int a = 0; a < D; ++a)
        {
            for (int b = a; b < D; ++b)
            {
                const double m = laneSum(la.M[k++]);
                acc.M(a, b) += m;
                if (b != a) acc.M(b, a) += m;
            }
        }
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
        // Renormalise where the matrix is well conditioned (interior);
        // near a free surface fall back to the plain gradient
        const double det = acc.M.determinant();
        if (std::abs(det) > 1e-3)
        {
            const matrix L = acc.M.inverse();
            vec out = vec::zero();
            for (int a = 0; a < D; ++a)
                for (int b = 0; b < D; ++b)
                    out[a] += L(a, b)*acc.gr[b];
            gradRho_[i] = out;
        }
        else
        {
            gradRho_[i] = acc.gr;
        }
    }
};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
