/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::startChecks

Description
    The checks of the start state against the settings, before anything is
    computed or written (sphFoam's initialise): fluid present, masses and
    densities positive and finite, fluid densities within
    maxDensityVariation of rho0; the domain (the default one: the
    particles' box grown by 25 % of its extent) holds every particle; the
    particles' spacing is dx (median nearest-neighbour distance within 25 %),
    no two at one position; no fluid particle inside the wall (closer than
    dx/2 to a wall particle); c0 against the fastest start velocity.  Then
    the equation of state resolves its speed of sound (from the fluid height
    along g and that velocity).  Each failure is an error naming the entry
    or field and the file.

SourceFiles
    startChecks.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_startChecks_H
#define SPH_startChecks_H

#include "particleSet.H"
#include "periodicHalos.H"
#include "sphSettings.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class startChecks
{
    typedef Vec<D> vec;

    // Private Data

        const Time& runTime_;
        sphSettings& settings_;
        const IOdictionary& dict_;
        const particleSet<D>& ps_;
        periodicBox<D>& box_;
        const vec g_;
        const scalar dx_;


    // Private Member Functions

        //- Fluid present; masses, densities, positions, velocities
        void checkValues() const;

        //- The default domain set, printed; every particle inside
        void checkDomain() const;

        //- Spacing dx; no two particles at one position
        void checkSpacing() const;

        //- No fluid particle inside the wall
        void checkWalls() const;

        //- c0 against the start velocity; the equation of state's c0
        void setSoundSpeed() const;

public:

    //- The checks of ps; box: the domain (set here when it is the default)
    startChecks
    (
        const Time& runTime,
        sphSettings& settings,
        const IOdictionary& dict,
        const particleSet<D>& ps,
        periodicBox<D>& box,
        const Vec<D>& g
    );

    //- Run every check (FatalError on the first failure)
    void run() const;
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
