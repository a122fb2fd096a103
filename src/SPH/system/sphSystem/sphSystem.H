/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::sphSystem

Description
    The weakly-compressible SPH model of a case: particles, kernel, equation
    of state, viscosity, density diffusion, walls, periodic directions and
    time integration, read from constant/sphProperties, constant/g and the
    particles of the start time.  New() reads 'dimension' and builds the 2D
    or 3D implementation (sphSystemD<D>), so a 2D case runs as 2D.

    The standard scheme of the notes (constant masses, V_j = m_j/rho_j):

        drho_i/dt = rho_i sum_j (u_i - u_j).grad_i W_ij V_j  [+ diffusion]
        du_i/dt   = -1/rho_i sum_j (p_i + p_j) grad_i W_ij V_j
                    [+ viscosity] + g
        p_i       = p(rho_i)  (barotropic equation of state)

    Each term of the scheme is a pair-term class in its model's folder
    (src/SPH/pairTerms: continuity, pressure gradient with the tensile
    instability control, kernel sums, renormalisation; the viscosity,
    density diffusion, shifting and wall folders); one time step as the data
    flows through the classes: doc/architecture.md.

    The settings (constant/sphProperties, constant/g, system/controlDict
    entries) and their Usage tables: Foam::SPH::sphSettings.

SourceFiles
    sphSystem.C
    sphSystemD.H

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphSystem_H
#define SPH_sphSystem_H

#include "Time.H"
#include "IOdictionary.H"
#include "regIOobject.H"
#include "autoPtr.H"
#include "particleSampling.H"
#include "tensor.H"
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class sphSystem
:
    public regIOobject
{
protected:

    Time& runTime_;

    //- constant/sphProperties
    IOdictionary dict_;

public:

    //- Runtime type information; also the name under which the system is
    //  registered in the Time registry
    TypeName("sphSystem");

    explicit sphSystem(Time& runTime);

    //- Read constant/sphProperties and build the 2D or 3D system
    static autoPtr<sphSystem> New(Time& runTime);

    virtual ~sphSystem() = default;


    // Member Functions

        const IOdictionary& dict() const { return dict_; }

        //- Spatial dimension
        virtual label dim() const = 0;

        //- Read the particles of the current time and check the input
        //  before anything is computed or written
        virtual void initialise() = 0;

        //- Largest stable time step of the current state
        virtual scalar stableDeltaT() const = 0;

        //- Advance the particles by runTime.deltaTValue(); on a NaN or a
        //  blow-up writes the last good state and stops with an error
        virtual void evolve() = 0;

        //- Write the particles at the current time (atomic)
        virtual void writeParticles() = 0;

        //- Print a log line (every logInterval steps, and when forced)
        virtual void report(const bool force = false) = 0;

        //- Number of owned particles (fluid and wall)
        virtual label nParticles() const = 0;

        //- Number of fluid particles
        virtual label nFluid() const = 0;


    // Access for function objects (dimension-independent)

        //- The system of a Time registry (sphFoam registers it); a
        //  FatalError naming 'who' when there is none
        static const sphSystem& lookup(const Time& runTime, const word& who);

        //- Particle spacing [m]
        virtual scalar dx() const = 0;

        //- Smoothing length [m] and kernel support radius [m]
        virtual scalar h() const = 0;
        virtual scalar support() const = 0;

        //- Reference density [kg/m^3]
        virtual scalar rho0() const = 0;

        //- Gravity of constant/g (full value, not ramped) [m/s^2]
        virtual vector gravity() const = 0;

        //- Probes, wall forces, energies and the fluid mass of the current
        //  state (Foam::SPH::particleSampling)
        virtual const particleSampling& sampling() const = 0;

        //- The state of a moving wall (Foam::SPH::movingWalls): its
        //  reference point (the centre of mass of a floating body) and
        //  rotation, their rates, and the force and moment (about the
        //  reference point) of the fluid on its particles in the last
        //  evaluation
        struct bodyReport
        {
            word name;
            word motion;
            point centre;
            tensor R;
            vector velocity;
            vector omega;
            vector force;
            vector moment;
        };

        //- The moving walls' states (none without moving walls)
        virtual std::vector<bodyReport> bodies() const
        {
            return std::vector<bodyReport>();
        }

        //- An open boundary (Foam::SPH::openBoundarySet): the mass that
        //  entered the domain through it since the start of the run
        //  (negative: left), and its buffer particles now
        struct openBoundaryReport
        {
            word name;
            word type;
            scalar massIn;
            label nBuffer;
        };

        //- The open boundaries (none without), and the fluid mass in the
        //  domain (buffers excluded)
        virtual std::vector<openBoundaryReport> openBoundaries
        (
            scalar& domainMass
        ) const
        {
            domainMass = 0;
            return std::vector<openBoundaryReport>();
        }


    // regIOobject

        //- Nothing to write through the registry (writeParticles writes)
        virtual bool writeData(Ostream&) const { return true; }
};


} // End namespace SPH
} // End namespace Foam

#endif
