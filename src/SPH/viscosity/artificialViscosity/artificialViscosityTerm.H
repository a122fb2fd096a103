/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::artificialViscosity::term

Description
    The pair term of the artificial viscosity (formula in
    artificialViscosity.H), for approaching pairs only:

        a_i += sum_j m_j alpha h c0 min(u_ij.x_ij, 0)
               /((|x_ij|^2 + 0.01 h^2) rho_ij) F_ij x_ij

    u_ij uses the wall velocity Uw_j of wall neighbours.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_artificialViscosityTerm_H
#define SPH_viscosityModels_artificialViscosityTerm_H

#include "artificialViscosity.H"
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
class artificialViscosity::term
:
    public viscosityTerm<D, typename artificialViscosity::template term<D>>
{
    typedef viscosityTerm<D, term> base;
    typedef Vec<D> vec;
    using base::Uw_;
    using base::rho_;
    using base::m_;

    double alphaHc0_;
    double eta2_;

public:

    static constexpr bool hasLanes = true;

    term(const artificialViscosity& model, const evaluationState<D>& s)
    :
        base(s),
        alphaHc0_(model.alpha()*s.h*s.c0),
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
        // Pi_ij = -alpha h c0 vr/(r2 + eta2)/rho_ij for approaching pairs
        // (vr < 0): branch-free
        const label j = g.j;
        const vec vij = ui - Uw_[j];
        const double vr = std::min(dot(vij, g.rij), 0.0);
        const double mPiF =
            m_[j]*alphaHc0_*vr*g.F/((g.r2 + eta2_)*0.5*(rhoi + rho_[j]));
        return mPiF*g.rij;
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
        const P vr = laneMin(this->uDotXLanes(ui, g), laneSplat<P>(0.0));
        const P mPiF =
            laneGather(m_, g)*T(alphaHc0_)*vr*g.F
           /((g.r2 + T(eta2_))*0.5*(T(rhoi) + laneGather(rho_, g)));
        for (int d = 0; d < D; ++d) a[d] = mPiF*g.rij[d];
    }
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
