/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::timeSchemes::predictorCorrector

Description
    Predictor-corrector (explicit midpoint) scheme of Monaghan (J. Comput.
    Phys. 110 (1994) 399-406), two rate evaluations per step, self-starting:

        u* = u^n + dt/2 a^n,  rho* = rho^n + dt/2 Drho^n,  x* = x^n + dt/2 u^n
        u^{n+1} = u^n + dt a*,  rho^{n+1} = rho^n + dt Drho*,
        x^{n+1} = x^n + dt (u^n + u^{n+1})/2

Usage
    timeScheme { type predictorCorrector; }

SourceFiles
    predictorCorrector.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_timeSchemes_predictorCorrector_H
#define SPH_timeSchemes_predictorCorrector_H

#include "timeScheme.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace timeSchemes
{

class predictorCorrector
:
    public timeSchemeOf<predictorCorrector>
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
    TypeName("predictorCorrector");

    explicit predictorCorrector(const dictionary& dict);

    virtual label nEvaluations() const { return 2; }
};

} // End namespace timeSchemes
} // End namespace SPH
} // End namespace Foam

#endif
