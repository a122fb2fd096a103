/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::timeSchemes::kickDriftKick

Description
    Symplectic kick-drift-kick (velocity Verlet), one rate evaluation per step:

        u^{n+1/2}   = u^n + dt/2 a^n,        rho^{n+1/2} = rho^n + dt/2 Drho^n
        x^{n+1}     = x^n + dt u^{n+1/2}
        (a, Drho)^{n+1} evaluated at x^{n+1} with the Euler-predicted
                         u^{n+1/2} + dt/2 a^n and rho^{n+1/2} + dt/2 Drho^n
        u^{n+1}     = u^{n+1/2} + dt/2 a^{n+1},  rho^{n+1} likewise

    The rates of the last step are written with the fields (dUdt, dRhodt), as
    OpenFOAM writes old-time fields, so that a restart continues the same
    trajectory.

Usage
    timeScheme { type kickDriftKick; }

SourceFiles
    kickDriftKick.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_timeSchemes_kickDriftKick_H
#define SPH_timeSchemes_kickDriftKick_H

#include "timeScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{

class kickDriftKick
:
    public timeSchemeOf<kickDriftKick>
{
public:

    //- One step for dimension D (timeSchemeOf's step calls it)
    template<int D>
    static void advance
    (
        particleSet<D>& ps,
        const std::function<void(scalar)>& evaluate,
        const scalar dt,
        const bool wallDensity
    );

    //- Runtime type information
    TypeName("kickDriftKick");

    explicit kickDriftKick(const dictionary& dict);

    //- The closing kick's rates start the next step
    virtual bool ratesInState() const { return true; }

    virtual label nEvaluations() const { return 1; }
};

} // End namespace timeSchemes
} // End namespace SPH
} // End namespace Foam

#endif
