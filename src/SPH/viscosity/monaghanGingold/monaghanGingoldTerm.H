/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::monaghanGingold::term

Description
    The pair term of the Monaghan & Gingold viscosity (formula in
    monaghanGingold.H):

        a_i += - sum_j m_j Pi_ij F_ij x_ij,
        Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2)/rho_ij,
        mu_ij = h min(u_ij.x_ij, 0)/(|x_ij|^2 + eta^2)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_monaghanGingoldTerm_H
#define SPH_viscosityModels_monaghanGingoldTerm_H

#include "monaghanGingold.H"
#include "viscosityTerm.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

template<int D>
class monaghanGingold::term
:
    public viscosityTerm<D, typename monaghanGingold::template term<D>>
{
    typedef viscosityTerm<D, term> base;
    typedef Vec<D> vec;
    using base::Uw_;
    using base::rho_;
    using base::m_;

    double alphaC0_;
    double beta_;
    double h_;
    double eta2_;

public:

    static constexpr bool hasLanes = true;

    term(const monaghanGingold& model, const evaluationState<D>& s)
    :
        base(s),
        alphaC0_(model.alpha()*s.c0),
        beta_(model.beta()),
        h_(s.h),
        eta2_(eta2OverH2*s.h*s.h)
    {}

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
        // mu_ij <= 0: approaching pairs only, branch-free
        const double mu = h_*std::min(dot(vij, g.rij), 0.0)/(g.r2 + eta2_);
        const double Pi =
            (-alphaC0_*mu + beta_*mu*mu)/(0.5*(rhoi + rho_[j]));
        return (-m_[j]*Pi*g.F)*g.rij;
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
        const P vr = this->uDotXLanes(ui, g);
        const P mu = T(h_)*laneMin(vr, laneSplat<P>(0.0))/(g.r2 + T(eta2_));
        const P Pi =
            (-T(alphaC0_)*mu + T(beta_)*mu*mu)
           /(0.5*(T(rhoi) + laneGather(rho_, g)));
        const P s = -laneGather(m_, g)*Pi*g.F;
        for (int d = 0; d < D; ++d) a[d] = s*g.rij[d];
    }
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
