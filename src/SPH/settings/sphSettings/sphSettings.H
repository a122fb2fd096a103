/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::sphSettings

Description
    The settings of an SPH case, read and checked before anything is
    computed or written: constant/sphProperties (the models of the scheme,
    built by run-time selection, and the switches), constant/g and the
    time-step and output entries of system/controlDict.  An entry that is
    not in the Usage tables, a word where a block is expected, a number out
    of range is a FatalIOError naming the entry and the file; the log lists
    the optional entries that were left out with the defaults used.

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
    shifting        { type none; }  // fickian or deltaPlus
    tensileInstabilityControl no;   // (p_j - p_i) in the tensile interior
    pressureGradient symmetric;     // or difference: (p_j - p_i) everywhere
    densityEquation continuity;     // or summation (internal flows)
    pairPrecision   double;         // or mixed: pair arithmetic in float
    kernelCorrection                // renormalised grad W (Bonet & Lok 1999)
    {
        continuity  no;             // exact divergence of linear velocity
        momentum    no;             // L_i applied to the pressure term
    }                               // (momentum then not exactly conserved)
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
        minParticlesPerThread | fewer particles per thread than
                     this: fewer OpenMP threads than OMP_NUM_THREADS | no | 1000
        adaptThreads | the thread count follows the cores the run
                     obtains (see Foam::SPH::runMonitor)       | no  | yes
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
        tensileInstabilityControl | Sun et al. 2018 pressure term | no | no
        pressureGradient | symmetric: (p_i + p_j), conserves momentum;
                     difference: (p_j - p_i) away from free surfaces,
                     blind to the pressure level, with the momentum
                     kernel correction exact for linear p (the
                     second-order scheme of doc/switches.md)     | no  | symmetric
        densityEquation | continuity (drho/dt of the scheme) or
                     summation (rho_i = sum_j m_j W_ij, every
                     evaluation: no drift of the mean density in a
                     closed or periodic flow; no free surface)   | no  | continuity
        pairPrecision | double, or mixed: the pair loops' kernel
                     and terms in single precision (16 pairs per
                     AVX-512 block; x_ij and the differences f_j - f_i
                     formed in double and rounded once), the sums
                     per particle, the state and the time
                     integration in double.  Measured slower than
                     double (the loop is bound by the neighbours'
                     reads, not the arithmetic) and, in flows whose
                     disorder grows, not within 1 % of double's
                     errors: for comparisons (doc/benchmark.md).
                     Needs a libSPH built with
                     SPH_MIXED_PRECISION=1 ./Allwmake           | no  | double
        domain     | min, max [m], periodic (directions)       | no  | particle box + 25 %
        movingWalls | wall bodies and their motions (see
                     Foam::SPH::movingWalls, Foam::SPH::bodyMotion) | no | none
        dampingZones | absorbing zones (see Foam::SPH::dampingZones) | no | none
    \endtable

    Probes, wave gauges, wall forces and the energy budget are function
    objects (system/controlDict 'functions', libs (SPH)): sphProbes,
    sphWaveGauges, sphForces, sphEnergy (src/SPH/functionObjects).  The
    former 'probes' entry of sphProperties is an error that says so.

    For them the system is registered in the Time registry under the name
    sphSystem::typeName ("sphSystem"), as a regIOobject that writes nothing
    itself; sphSystem::sampling() (Foam::SPH::particleSampling) serves the
    function objects.

    Gravity is read from constant/g (OpenFOAM's uniformDimensionedVectorField
    format), which every case needs: value (0 0 0) for a scene without
    gravity (a missing, empty or misnamed file is an error, not g = 0).

    Input checks (before anything is written): an entry of sphProperties, of
    its blocks or of a model's dictionary that is not in the Usage tables is
    an error listing the valid ones; a word where a block is expected, a
    number beyond double precision (1e999), hdx below the kernel's stable
    range (a support of 2.4 dx), dx that does not match the particles'
    spacing (median nearest-neighbour distance within 25 % of dx), two
    particles at one position, a fluid density farther from rho0 than
    maxDensityVariation, a particle outside the domain are errors naming the
    entry and the file (the particle checks: Foam::SPH::startChecks).  The log lists the optional entries that were left
    out with the default used.

    Particle fields of the start time, <time>/lagrangian/<cloudName>/
    (read and written by Foam::SPH::particleStateIO):
    \table
        Field     | Description                            | Required | Default
        positions | OpenFOAM legacy Cloud positions         | yes |
        type      | 0 fluid, 1 wall                         | yes |
        rho       | density [kg/m^3] (p is derived: p(rho)) | yes |
        U         | velocity [m/s]                          | no  | 0
        mass      | [kg]                                    | no  | rho dx^D
        origId    | particle id                             | no  | index
        dUdt, dRhodt | rates of the last step (exact restart of
                    kickDriftKick)                           | no  | evaluated
    \endtable
    A time directory written by sphFoam (it has uniform/time) must hold
    every field it wrote; p is written for post-processing and not read.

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
    sphSettings.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphSettings_H
#define SPH_sphSettings_H

#include "Time.H"
#include "IOdictionary.H"
#include "FixedList.H"
#include "kernel.H"
#include "equationOfState.H"
#include "viscosityModel.H"
#include "densityDiffusion.H"
#include "wallBoundary.H"
#include "timeScheme.H"
#include "particleShifting.H"
#include "ratePasses.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class sphSettings
{
    // Private Data

        const Time& runTime_;

        //- constant/sphProperties (absent model blocks are added to it
        //  with their default type: the models keep references)
        dictionary& dict_;

        //- Spatial dimension
        label dim_;

        scalar dx_;
        word cloudName_;
        label logInterval_;
        label minParticlesPerThread_;
        bool adaptThreads_;
        scalar maxDensityVariation_;

        autoPtr<kernel> kernel_;
        autoPtr<equationOfState> eos_;
        autoPtr<viscosityModel> viscosity_;
        autoPtr<densityDiffusion> diffusion_;
        autoPtr<wallBoundary> walls_;
        autoPtr<timeScheme> timeScheme_;
        autoPtr<particleShifting> shifting_;

        bool kgcContinuity_;
        bool kgcMomentum_;

        //- Density by summation instead of the continuity equation
        bool summationDensity_;

        //- The (p_j - p_i) pressure gradient away from free surfaces
        bool pressureDifference_;

        //- The pair arithmetic in single precision (pairPrecision mixed)
        bool mixedPrecision_;
        bool tic_;

        vector g_;
        scalar gravityRampTime_;

        //- Domain given by the user (else the particles' box + 25 %)
        bool userDomain_;
        vector domainMin_;
        vector domainMax_;
        FixedList<bool, 3> periodic_;

        bool adjustTimeStep_;
        scalar maxCo_;
        scalar maxDeltaT_;
        bool writeVTK_;
        bool vtkAscii_;


    // Private Member Functions

        //- Every entry known, every block a block
        void checkEntries() const;

        //- dx, cloudName, logInterval, ... (positive where they must be)
        void readScalars();

        //- The models of the scheme and its switches
        void readModels();

        //- constant/g (required: a missing file must not turn gravity off)
        void readGravity();

        //- Entry 'domain': bounds and periodic directions
        void readDomain();

        //- adjustTimeStep, maxCo, maxDeltaT, writeVTK, vtkFormat of
        //  system/controlDict
        void readControls();

public:

    //- Read and check the settings of a dim-dimensional case
    sphSettings(const Time& runTime, dictionary& dict, const label dim);


    //- The IOobject of constant/sphProperties (MUST_READ, NO_WRITE), for
    //  every reader of the case's model dictionary
    static IOobject propertiesIO
    (
        const Time& runTime,
        const bool registerObject = false
    );


    // Member Functions

        const dictionary& dict() const { return dict_; }
        label dim() const { return dim_; }

        scalar dx() const { return dx_; }
        //- Smoothing length hdx dx [m]
        scalar h() const { return kernel_->hdx()*dx_; }
        const word& cloudName() const { return cloudName_; }
        label logInterval() const { return logInterval_; }
        label minParticlesPerThread() const { return minParticlesPerThread_; }
        bool adaptThreads() const { return adaptThreads_; }
        scalar maxDensityVariation() const { return maxDensityVariation_; }

        const kernel& kern() const { return kernel_(); }
        const equationOfState& eos() const { return eos_(); }
        equationOfState& eos() { return eos_(); }
        const viscosityModel& viscosity() const { return viscosity_(); }
        const densityDiffusion& diffusion() const { return diffusion_(); }
        const wallBoundary& walls() const { return walls_(); }
        const timeScheme& scheme() const { return timeScheme_(); }
        const particleShifting& shifting() const { return shifting_(); }

        bool kgcContinuity() const { return kgcContinuity_; }
        bool kgcMomentum() const { return kgcMomentum_; }

        bool summationDensity() const { return summationDensity_; }
        bool pressureDifference() const { return pressureDifference_; }
        bool mixedPrecision() const { return mixedPrecision_; }
        bool tic() const { return tic_; }

        //- Log the models and switches (and the threads used)
        void describe(const int nThreads, const int maxThreads) const;

        //- The models and switches, as the neighbour passes see them
        schemeModels models() const;

        //- Gravity of constant/g, full value [m/s^2]
        const vector& g() const { return g_; }

        //- Gravity at time t: ramped up smoothly during gravityRampTime,
        //  g (sin((t/tr - 1/2) pi) + 1)/2 (Adami, Hu & Adams 2012)
        vector gravityAt(const scalar t) const;

        bool userDomain() const { return userDomain_; }
        const vector& domainMin() const { return domainMin_; }
        const vector& domainMax() const { return domainMax_; }
        const FixedList<bool, 3>& periodic() const { return periodic_; }

        bool adjustTimeStep() const { return adjustTimeStep_; }
        scalar maxCo() const { return maxCo_; }
        scalar maxDeltaT() const { return maxDeltaT_; }
        bool writeVTK() const { return writeVTK_; }
        bool vtkAscii() const { return vtkAscii_; }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
