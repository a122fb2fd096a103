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

    The symmetric pressure term conserves linear and angular momentum.

    Tensile instability control (Sun, Colagrossi, Marrone, Antuono & Zhang,
    CMAME 348 (2019) 912-934, "A consistent approach to particle shifting in
    the delta-Plus-SPH model"; TIC of Sun et al. 2018): where p_i < 0 and
    particle i is inside the fluid, the pressure term is

        du_i/dt = -1/rho_i sum_j (p_j - p_i) grad_i W_ij V_j

    which does not push particles into clumps under tension (the
    (p_i + p_j) form does, through its p_i grad Gamma_i part), and keeps the
    conservative (p_i + p_j) form where p_i >= 0 and in the free-surface
    region, where (p_j - p_i) would not hold the surface together.  The
    free-surface region is where the smallest eigenvalue of the
    renormalisation matrix M_i = sum_j grad_i W_ij (x) (x_j - x_i) V_j is
    below 0.75 (Marrone et al. 2010: about one support from the surface).
    Both forms share the neighbour sums: (p_j - p_i) = (p_i + p_j) - 2 p_i,
    so the switch is applied after the pair loop.

    The settings (constant/sphProperties, constant/g, system/controlDict
    entries) and their Usage tables: Foam::SPH::sphSettings.

SourceFiles
    sphSystem.C
    sphSystemD.H

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphSystem_H
#define SPH_sphSystem_H

#include "Time.H"
#include "IOdictionary.H"
#include "regIOobject.H"
#include "autoPtr.H"
#include "boundBox.H"
#include "scalarField.H"
#include "vectorField.H"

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

    //- The IOobject of constant/sphProperties (MUST_READ, NO_WRITE), for
    //  every reader of the case's model dictionary
    static IOobject propertiesIO
    (
        const Time& runTime,
        const bool registerObject = false
    );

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

        //- Total mass of the fluid particles [kg]
        virtual scalar fluidMass() const = 0;

        //- Kernel interpolation of the fluid particles at points: the
        //  kernel sum gamma = sum_j W(x - x_j) V_j over fluid j (1 inside
        //  the fluid, about 1/2 on a free surface, 0 outside), and the
        //  Shepard-normalised p, rho, U = sum_j f_j W V_j / gamma (0 where
        //  gamma = 0)
        virtual void sampleFluid
        (
            const UList<point>& points,
            scalarField& gamma,
            scalarField& p,
            scalarField& rho,
            vectorField& U
        ) const = 0;

        //- Force of the fluid on the wall particles inside box: the sum over
        //  those walls w and their fluid neighbours f of the pair force of
        //  the momentum equation of f on w (minus the force of w on f),
        //  split into the pressure and the viscous parts, and the moments
        //  (x_w - CofR) ^ F_w of both; returns the number of wall particles
        //  in the box.  Uses the wall pressure and velocity of the last
        //  rate evaluation.
        virtual label wallForce
        (
            const boundBox& box,
            const point& CofR,
            vector& pressureForce,
            vector& viscousForce,
            vector& pressureMoment,
            vector& viscousMoment
        ) const = 0;

        //- Energies of the fluid particles [J, or J/m in 2D]: kinetic
        //  sum m |u|^2/2, gravitational sum -m g.x (absolute, full g), and
        //  internal sum m e(rho), e = integral from rho0 to rho of p/rho^2
        //  (exact for the linear and the Tait equation of state)
        virtual void fluidEnergies
        (
            scalar& kinetic,
            scalar& potential,
            scalar& internal
        ) const = 0;


    // regIOobject

        //- Nothing to write through the registry (writeParticles writes)
        virtual bool writeData(Ostream&) const { return true; }
};


} // End namespace SPH
} // End namespace Foam

#endif
