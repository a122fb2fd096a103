/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::laminarViscosity::term

Description
    The pair term of the laminar viscosity (Morris et al. 1997, formula in
    laminarViscosity.H):

        a_i += sum_j m_j nu (rho_i + rho_j)/(rho_i rho_j)
               F_ij |x_ij|^2/(|x_ij|^2 + eta^2) (u_i - u_j)

    (x_ij.grad_i W_ij = F_ij |x_ij|^2); u_j is the wall velocity Uw_j of a
    wall neighbour.  With 'normalise yes' the sum is divided by N_i =
    (1/D) sum_j -F_ij |x_ij|^2 V_j where N_i > 0.9.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_laminarViscosityTerm_H
#define SPH_viscosityModels_laminarViscosityTerm_H

#include "laminarViscosity.H"
#include "viscosityTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

template<int D>
class laminarViscosity::term
:
    public viscosityTerm<D, typename laminarViscosity::template term<D>>
{
    typedef viscosityTerm<D, term> base;
    typedef Vec<D> vec;
    using base::Uw_;
    using base::rho_;
    using base::m_;
    using base::type_;

    double nu_;
    double eta2_;
    bool normalise_;

public:

    //- The base's, with the moment N_i (normalise)
    struct accumulator
    :
        public base::accumulator
    {
        double N;
    };

    static constexpr bool hasLanes = true;

    template<class P>
    struct laneAccumulator
    :
        public base::template laneAccumulator<P>
    {
        P N;
    };

    term(const laminarViscosity& model, const evaluationState<D>& s)
    :
        base(s),
        nu_(model.nu()),
        eta2_(eta2OverH2*s.h*s.h),
        normalise_(model.normalise())
    {}

    inline void begin(const label i, accumulator& acc) const
    {
        base::begin(i, acc);
        acc.N = 0;
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        base::pair(acc, g);
        if (normalise_) acc.N -= g.F*g.r2*g.Vj;
    }

    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>& la,
        const accumulator& acc,
        const G& g
    ) const
    {
        base::pairLanes(la, acc, g);
        if (normalise_) la.N -= g.F*g.r2*g.Vj;
    }

    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator& acc,
        const laneAccumulator<P>& la
    ) const
    {
        base::reduceLanes(acc, la);
        if (normalise_) acc.N += laneSum(la.N);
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
        if (normalise_)
        {
            const double N = acc.N/D;
            if (N > normaliseAbove) acc.accV *= 1.0/N;
        }
        base::finish(i, acc, sums, out);
    }

    //- Acceleration of i by neighbour j (velocity ui, density rhoi)
    inline vec pairAcceleration
    (
        const vec& ui,
        const double rhoi,
        const pairGeometry<D>& g
    ) const
    {
        const label j = g.j;
        const vec vij = ui - Uw_[j];
        const double c =
            m_[j]*nu_*(rhoi + rho_[j])/(rhoi*rho_[j])*g.F*g.r2/(g.r2 + eta2_);
        return c*vij;
    }

    //- The same on a block of pairs
    template<class G>
    SPH_LANE_INLINE void pairAccelerationLanes
    (
        const vec& ui,
        const double rhoi,
        const G& g,
        typename G::pack a[D]
    ) const
    {
        typedef typename G::pack P;
        typedef typename G::scalar T;
        const P rhoj = laneGather(rho_, g);
        const P c =
            laneGather(m_, g)*T(nu_)*(T(rhoi) + rhoj)/(T(rhoi)*rhoj)*g.F*g.r2
           /(g.r2 + T(eta2_));
        for (int d = 0; d < D; ++d)
        {
            a[d] = c*laneGatherDiffFrom(ui[d], Uw_, g, d);
        }
    }
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
