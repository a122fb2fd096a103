/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::sphSystemD

Description
    sphSystem for compile-time dimension D.  One rate evaluation is:

      1. neighbours: wrap periodic positions, reorder the particles in cell
         order (cache locality), append periodic halos, build the cell list;
      2. state: p = p(rho) for the owned particles, halos refreshed;
      3.-4. the neighbour passes of src/SPH/pairLoop/ratePasses: the models'
         pre-passes (Adami walls, the antuono gradient) and the fused rate
         loop of the pair terms of the case; the terms switched off are not
         in the instantiation;
      5. the time scheme's step calls 1-4 as it needs; after the step the
         shifting model's displacement, the wall model's guard.

SourceFiles
    sphSystemD.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphSystemD_H
#define SPH_sphSystemD_H

#include "sphSystem.H"
#include "sphSettings.H"
#include "fluidSampling.H"
#include "runMonitor.H"
#include "cellList.H"
#include "stepBackup.H"
#include "movingWalls.H"
#include "bodyContact.H"
#include "dampingZones.H"
#include "openBoundarySet.H"
#include "periodicHalos.H"
#include "parallelDomain.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class sphSystemD
:
    public sphSystem
{
public:

    typedef Vec<D> vec;

private:

    // Settings

        //- The case's settings and models (constant/sphProperties,
        //  constant/g, system/controlDict)
        sphSettings settings_;

        //- Spacing and smoothing length [m]
        const scalar dx_;
        const scalar h_;

        //- Gravity (full value) and the domain, in D components
        vec g_;
        periodicBox<D> box_;

        //- Third coordinate of a 2D case (written back unchanged)
        scalar zPlane_;

        //- The wall regions that move (none: nothing is computed for them)
        movingWalls movingWalls_;

        //- The floating bodies' contact with the walls and each other
        //  (made at the start, once the bodies' masses are known)
        autoPtr<bodyContact<D>> contact_;

        //- Absorbing zones (velocity relaxation after each step)
        dampingZones damping_;

        //- Inflow and outflow boundaries and their buffer particles
        openBoundarySet openBoundaries_;


        //- The subdomains of a parallel run (null in serial)
        autoPtr<parallelDomain<D>> domain_;


    // State

        particleSet<D> ps_;

        //- The state before the current step (written on blow-up): what a
        //  step changes, not a copy of every field
        stepBackup<D> backup_;

        cellList<D> cells_;

        //- Evaluations so far, and how often the particles are reordered in
        //  cell order (memory locality decays slowly: every step is waste),
        //  unless the pair loops' row path needs them in cell order at
        //  every evaluation (updateNeighbours)
        label evaluations_;
        static const label reorderInterval = 10;

        bool ratesFromRestart_;

        //- Largest fluid speed and acceleration of the current state (one
        //  pass after each step, for the time step and the Mach check)
        scalar umax_;
        scalar amax_;

        //- Largest speed of a moving wall (for the time step)
        scalar wallSpeed_;

        //- The floating bodies' states before the current step (written
        //  with the last good state on a blow-up)
        dictionary floatingBackup_;

        //- The open boundaries' own states at the start of the step
        dictionary openBoundaryBackup_;


    // Run

        //- Whether the halos are those of the present positions (a
        //  parallel run makes them again when the function objects sample
        //  after a step)
        bool samplingHalos_;

        //- The function objects' view of the particles
        const fluidSampling<D> sampling_;

        //- Steps, log lines, threads, Mach warnings, the Summary
        runMonitor monitor_;

        //- The start time's name: its files are input, never written over
        word startTimeName_;

        //- Time index of the last write of this run (-1: none yet)
        label lastWriteIndex_;


    // Private Member Functions


        //- Neighbour structures for the current positions
        void updateNeighbours();

        //- p(rho), V and the viscous velocity of the owned particles (called
        //  by updateNeighbours before the halos are made)
        void updateState();

        //- The neighbour passes (ratePasses.H): pre-passes, and the rate
        //  loop when rates
        void passes(const bool rates);

        //- Steps 1-4
        void evaluate();

        //- Returns the owned fluid particle that failed, or -1; sets
        //  anyBad when one failed on any rank
        label checkState(bool& anyBad) const;

        //- A parallel run: the features it does not have yet refused, the
        //  subdomains made and the particles sent to their ranks
        void startParallel();

        void removeEscaped();

        //- The wall model's guard after the step (adamiWall::guard)
        void wallGuard();

        scalar maxSpeed() const;

        //- umax_ and amax_ of the current state
        void updateMaxima();

        //- Gravity at the current time (ramped during gravityRampTime)
        vec gravityNow() const;

        //- The floating bodies' kick-drift-kick: placed at the end of the
        //  step dt before the evaluation there (predictFloating), their
        //  step completed with the fluid's force of that evaluation and
        //  their weight after it (correctFloating; dt 0: the accelerations
        //  of the start)
        void predictFloating(const scalar dt);
        void correctFloating(const scalar dt);

        //- The fluid's force and moment on each floating body, from the
        //  evaluation just made (before the kick changes U and rho)
        void floatingForces();

        //- Those forces and moments (one per floating body)
        List<vector> floatingForce_;
        List<vector> floatingMoment_;

public:

    explicit sphSystemD(Time& runTime);

    virtual ~sphSystemD() = default;


    // Member Functions

        virtual label dim() const { return D; }
        virtual void initialise();
        virtual scalar stableDeltaT() const;
        virtual void evolve();
        virtual void writeParticles();
        virtual void report(const bool force = false);
        virtual label nParticles() const { return ps_.nOwned; }
        virtual label nFluid() const { return ps_.nFluid(); }

        //- Access for tests
        const particleSet<D>& particles() const { return ps_; }
        const equationOfState& eos() const { return settings_.eos(); }
        const vec& g() const { return g_; }


    // Access for function objects (see sphSystem)

        virtual scalar dx() const { return dx_; }
        virtual scalar h() const { return h_; }
        virtual scalar support() const { return settings_.kern().support(h_); }
        virtual scalar rho0() const { return settings_.eos().rho0(); }
        virtual vector gravity() const;
        virtual const particleSampling& sampling() const
        {
            return sampling_;
        }

        virtual std::vector<bodyReport> bodies() const;

        virtual std::vector<openBoundaryReport> openBoundaries
        (
            scalar& domainMass
        ) const;
};


} // End namespace SPH
} // End namespace Foam

#endif
