/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::equationsOfState::linearEos

Description
    Linear equation of state p = c0^2 (rho - rho0) + pb.

Usage
    equationOfState { type linear; c0 20; }

SourceFiles
    linearEos.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_equationsOfState_linearEos_H
#define SPH_equationsOfState_linearEos_H

#include "equationOfState.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace equationsOfState
{

class linearEos
:
    public equationOfState
{


public:

    //- Runtime type information
    TypeName("linear");

    explicit linearEos(const dictionary& dict);

    //- e = c0^2 (ln(1 + d) - d/(1 + d)) + pb d/(rho0 (1 + d)),
    //  d = rho/rho0 - 1 (log1p: no cancellation near rho0)
    virtual scalar internalEnergy(const scalar rho) const
    {
        const double d = rho/rho0_ - 1;
        return
            c0_*c0_*(std::log1p(d) - d/(1 + d)) + pb_*(d/(rho0_*(1 + d)));
    }

    virtual scalar pressure(const scalar rho) const
    {
        return c0_*c0_*(rho - rho0_) + pb_;
    }

    virtual scalar density(const scalar p) const
    {
        return rho0_ + (p - pb_)/(c0_*c0_);
    }

    virtual void correct
    (
        const double* __restrict__ rho,
        double* __restrict__ p,
        const label b,
        const label e
    ) const
    {
        const double c2 = c0_*c0_, r0 = rho0_, pb = pb_;
        for (label i = b; i < e; ++i) p[i] = c2*(rho[i] - r0) + pb;
    }
};

} // End namespace equationsOfState
} // End namespace SPH
} // End namespace Foam

#endif
