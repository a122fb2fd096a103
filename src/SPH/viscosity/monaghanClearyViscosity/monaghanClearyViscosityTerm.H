/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::monaghanClearyViscosity::term

Description
    The pair term of the Monaghan & Cleary viscosity (formula in
    monaghanClearyViscosity.H):

        a_i += 2 (D + 2) nu (2 m_j/(rho_i + rho_j))
               (u_ij.x_ij)/(|x_ij|^2 + eta^2) F_ij x_ij

    (grad_i W_ij = F_ij x_ij); u_j is the wall velocity Uw_j of a wall
    neighbour.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_monaghanClearyViscosityTerm_H
#define SPH_viscosityModels_monaghanClearyViscosityTerm_H

#include "monaghanClearyViscosity.H"
#include "viscosityTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

template<int D>
class monaghanClearyViscosity::term
:
    public viscosityTerm<D, typename monaghanClearyViscosity::template term<D>>
{
    typedef viscosityTerm<D, term> base;
    typedef Vec<D> vec;
    using base::Uw_;
    using base::rho_;
    using base::m_;

    //- 2 K nu (the 2 of 2 m_j/(rho_i + rho_j))
    double c_;
    double eta2_;

public:

    static constexpr bool hasLanes = true;

    term(const monaghanClearyViscosity& model, const evaluationState<D>& s)
    :
        base(s),
        c_(2.0*2*(D + 2)*model.nu()),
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
        const double uDotX = dot(ui - Uw_[j], g.rij);
        return
            (c_*m_[j]/(rhoi + rho_[j])*uDotX/(g.r2 + eta2_)*g.F)*g.rij;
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
        const P uDotX = this->uDotXLanes(ui, g);
        const P s =
            T(c_)*laneGather(m_, g)/(T(rhoi) + laneGather(rho_, g))*uDotX
           /(g.r2 + T(eta2_))*g.F;
        for (int d = 0; d < D; ++d) a[d] = s*g.rij[d];
    }
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
