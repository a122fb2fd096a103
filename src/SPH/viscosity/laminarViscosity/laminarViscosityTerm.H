/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::laminarViscosity::term

Description
    The pair term of the laminar viscosity (Morris et al. 1997, formula in
    laminarViscosity.H):

        a_i += sum_j m_j nu (rho_i + rho_j)/(rho_i rho_j)
               F_ij |x_ij|^2/(|x_ij|^2 + eta^2) (u_i - u_j)

    (x_ij.grad_i W_ij = F_ij |x_ij|^2); u_j is the wall velocity Uw_j of a
    wall neighbour.

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_laminarViscosityTerm_H
#define SPH_viscosityModels_laminarViscosityTerm_H

#include "laminarViscosity.H"
#include "evaluationState.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

template<int D>
class laminarViscosity::term
{
    typedef Vec<D> vec;

    const vec* __restrict__ U_;
    const vec* __restrict__ Uw_;
    const double* __restrict__ rho_;
    const double* __restrict__ m_;
    const std::uint8_t* __restrict__ type_;
    double nu_;
    double eta2_;

public:

    static constexpr bool needsW = false;

    struct accumulator
    {
        vec ui;
        double rhoi;
        vec accV;
    };

    term(const laminarViscosity& model, const evaluationState<D>& s)
    :
        U_(s.ps.U.data()),
        Uw_(s.ps.Uw.data()),
        rho_(s.ps.rho.data()),
        m_(s.ps.m.data()),
        type_(s.ps.type.data()),
        nu_(model.nu()),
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
        const double c =
            m_[j]*nu_*(rhoi + rho_[j])/(rhoi*rho_[j])*g.F*g.r2/(g.r2 + eta2_);
        return c*vij;
    }

    inline void begin(const label i, accumulator& acc) const
    {
        acc.ui = U_[i];
        acc.rhoi = rho_[i];
        acc.accV = vec::zero();
    }

    inline void pair(accumulator& acc, const pairGeometry<D>& g) const
    {
        acc.accV += pairAcceleration(acc.ui, acc.rhoi, g);
    }

    template<class Sums>
    inline void finish
    (
        const label i,
        accumulator& acc,
        const Sums&,
        particleRates<D>& out
    ) const
    {
        if (type_[i] == fluidParticle) out.dUdt += acc.accV;
    }
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
