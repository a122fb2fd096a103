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

Usage
    constant/sphProperties:
    \verbatim
    dimension       2;              // 2 or 3
    dx              0.01;           // particle spacing [m]
    cloudName       particles;      // <time>/lagrangian/<cloudName>
    logInterval     100;            // steps between log lines
    maxDensityVariation 0.5;        // |rho/rho0 - 1| above this: blow-up
    gravityRampTime 0;              // ramp g up smoothly over this time [s]
    kernel          { type wendlandC2; hdx 2.0; }
    fluid
    {
        rho0            1000;       // [kg/m^3]
        equationOfState { type tait; gamma 7; c0 30; }
        viscosity       { type artificial; alpha 0.02; }
    }
    densityDiffusion { type antuono; delta 0.1; }
    walls           { type adami; slip noSlip; }
    timeScheme      { type kickDriftKick; }
    shifting        { type none; }  // or fickian
    kernelCorrection                // renormalised grad W (Bonet & Lok 1999)
    {
        continuity  no;             // exact divergence of linear velocity
        momentum    no;             // L_i applied to the pressure term
    }                               // (momentum then not exactly conserved)
    probes          // optional: postProcessing/probes/<startTime>/<field>
    {
        fields      (p);            // p, rho, U
        points      ((1.61 0.015 0));
        writeInterval 0.0005;       // [s]; 0: every step
    }
    domain          // optional: particles leaving it are removed
    {
        min         (0 0 0);
        max         (1 1 0);
        periodic    (x);            // periodic directions, period max - min
    }
    \endverbatim

    \table
        Property   | Description                               | Required | Default
        dimension  | 2 or 3                                    | yes |
        dx         | particle spacing [m], > 0                 | yes |
        cloudName  | name of the cloud directory               | no  | particles
        logInterval | steps between log lines                  | no  | 100
        maxDensityVariation | blow-up threshold on rho/rho0    | no  | 0.5
        gravityRampTime | g(t) = g (sin((t/tr - 1/2) pi) + 1)/2 for t < tr
                     (Adami et al. 2012), settles a tank at rest  | no  | 0
        kernel     | see Foam::SPH::kernel                     | no  | wendlandC2
        fluid      | rho0, equationOfState, viscosity          | yes |
        densityDiffusion | see Foam::SPH::densityDiffusion     | no  | none
        walls      | see Foam::SPH::wallBoundary               | no  | adami
        timeScheme | see Foam::SPH::timeScheme                 | no  | kickDriftKick
        shifting   | see Foam::SPH::particleShifting           | no  | none
        kernelCorrection | continuity, momentum (switches)     | no  | no, no
        domain     | min, max [m], periodic (directions)       | no  | particle box + 25 %
        probes     | fields, points [m], writeInterval [s]     | no  |

    Probe values are Shepard-normalised kernel interpolations of the fluid
    particles, sum_j f_j W_pj V_j / sum_j W_pj V_j, written in the text
    format of OpenFOAM's probes function object.
    \endtable

    Gravity is read from constant/g (OpenFOAM's uniformDimensionedVectorField
    format); without that file g = 0.

    system/controlDict entries used besides the usual ones: adjustTimeStep,
    maxCo (acoustic Courant number, default 0.2), maxDeltaT, and the VTK
    output (no mesh needed; see Foam::SPH::vtkCloudWriter):
    \verbatim
    writeVTK        yes;    // at every write time also write
                            // VTK/lagrangian/<cloud>/<cloud>_<timeIndex>.vtp
                            // and <cloud>.vtp.series, as foamToVTK lays out
                            // a cloud (default no)
    vtkFormat       binary; // binary (zlib-compressed, default) or ascii
    \endverbatim

SourceFiles
    sphSystem.C
    sphSystemD.H

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphSystem_H
#define SPH_sphSystem_H

#include "Time.H"
#include "IOdictionary.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class sphSystem
{
protected:

    Time& runTime_;

    //- constant/sphProperties
    IOdictionary dict_;

public:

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
        virtual void write() = 0;

        //- Print a log line (every logInterval steps, and when forced)
        virtual void report(const bool force = false) = 0;

        //- Number of owned particles (fluid and wall)
        virtual label nParticles() const = 0;

        //- Number of fluid particles
        virtual label nFluid() const = 0;
};


} // End namespace SPH
} // End namespace Foam

#endif
