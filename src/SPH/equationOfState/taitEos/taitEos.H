/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::equationsOfState::taitEos

Description
    Tait equation of state (Batchelor 1967; Monaghan, J. Comput. Phys. 110
    (1994) 399-406):  p = rho0 c0^2/gamma ((rho/rho0)^gamma - 1) + pb.

Usage
    equationOfState { type tait; gamma 7; c0 20; }
    \table
        Property | Description          | Required | Default
        gamma    | exponent [-], >= 1   | no       | 7
    \endtable

SourceFiles
    taitEos.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_equationsOfState_taitEos_H
#define SPH_equationsOfState_taitEos_H

#include "equationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace equationsOfState
{

class taitEos
:
    public equationOfState
{
    //- Exponent [-]
    scalar gamma_;

public:

    //- Runtime type information
    TypeName("tait");

    explicit taitEos(const dictionary& dict);

    //- e = B/(rho0 (gamma - 1)) ((1 + d)^(gamma - 1) - 1)
    //      - (B - pb) d/(rho0 (1 + d)),  B = rho0 c0^2/gamma
    //  (gamma = 1: B ln(1 + d)/rho0 - ...), d = rho/rho0 - 1
    virtual scalar internalEnergy(const scalar rho) const
    {
        const double d = rho/rho0_ - 1;
        const double B = rho0_*(c0_*c0_)/gamma_;
        const double inv = d/(rho0_*(1 + d));
        if (std::abs(gamma_ - 1) < 1e-12)
        {
            return B*std::log1p(d)/rho0_ - (B - pb_)*inv;
        }
        return
            B/(rho0_*(gamma_ - 1))*std::expm1((gamma_ - 1)*std::log1p(d))
          - (B - pb_)*inv;
    }

    //- The base entries and 'gamma'
    virtual wordList entries() const;

    virtual scalar pressure(const scalar rho) const
    {
        return rho0_*c0_*c0_/gamma_*(std::pow(rho/rho0_, gamma_) - 1) + pb_;
    }

    virtual scalar density(const scalar p) const
    {
        return rho0_*std::pow
        (
            std::max(1 + gamma_*(p - pb_)/(rho0_*c0_*c0_), 1e-12),
            1/gamma_
        );
    }

    virtual void correct
    (
        const double* __restrict__ rho,
        double* __restrict__ p,
        const label b,
        const label e
    ) const
    {
        const double B = rho0_*c0_*c0_/gamma_, ir0 = 1/rho0_, pb = pb_;
        const double g = gamma_;
        const bool seven = (g == 7);
        for (label i = b; i < e; ++i)
        {
            const double r = rho[i]*ir0;
            double rg;
            if (seven)
            {
                const double r2 = r*r;
                rg = r2*r2*r2*r;
            }
            else
            {
                rg = std::pow(r, g);
            }
            p[i] = B*(rg - 1) + pb;
        }
    }
};

} // End namespace equationsOfState
} // End namespace SPH
} // End namespace Foam

#endif
