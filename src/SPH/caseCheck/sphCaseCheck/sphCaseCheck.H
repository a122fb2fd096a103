/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::sphCaseCheck

Description
    A check of an sphFoam case before it runs, from the case alone
    (constant/sphProperties, constant/g, system/controlDict and the
    particles of the start time, read with Foam::SPH::cloudIO).  It prints
    what the scene will ask of the model and flags, with a line that starts
    with "WARNING", what will go wrong:

    1. The largest speed and the Mach number.  The estimates, along the
       upward direction s = -g.x/|g|:

           free fall         U_ff = sqrt(2 |g| dH), dH = s_top - s_low
                             (highest fluid particle to the lowest point
                             the fluid can reach)
           dam-break front   U_f = 2 sqrt(|g| H)  (Ritter 1892; Stoker
                             1957, "Water waves", ch. 10), where the fluid
                             can spread (empty space it can reach below its
                             top); H = fluid depth along g
           impact jet        U_j = sqrt(U_f^2 + 2 |g| 3H) = sqrt(10 |g| H),
                             where the front hits a wall: its head
                             U_f^2/(2|g|) = 2H and the impulse of the impact
                             throw a jet up the wall (the jets overtop walls
                             of 2H).  Martin & Moyce dam break (tutorial
                             damBreak2D): 3.35 m/s against 3.31 m/s reached
                             by the jet at the foot of the downstream wall;
                             Lobovsky's (damBreakLobovsky): 5.42 against
                             4.9 m/s.
           initial speeds    the largest particle speed of the start time
                             and the largest wall particle speed (the
                             no-slip velocity of a moving wall); libSPH has
                             no inflow boundary

       U_max is the largest of them, Ma = U_max/c0 with c0 of the equation
       of state (given, or derived from Ma: the model's own rule, see
       Foam::SPH::equationOfState).  Flagged when Ma > 0.1; recommended
       c0 = 10 U_max + 10 % (the estimates are not bounds: damBreak2D
       reaches 3.31 m/s against the 3.35 m/s of the impact jet).

    2. The wall layers: the number of wall particle layers behind each wall
       particle the fluid can touch, counted along the wall normal (towards
       the cells the fluid can reach), against the layers the kernel needs:
       a fluid particle on the wall surface needs wall particles to the
       depth of its support R = qMax hdx dx, i.e. round(R/dx) layers (4 for
       Wendland C2 with h = 2 dx; 3 for h = 1.414 dx).  Flagged when fewer.

    3. Particles that can leave the domain: the voxels of side dx (wall
       and fluid particles marked within 0.9 dx) give the rim of the
       container, the lowest height s_rim over which a path through
       non-wall cells leads from the fluid to an open face of the domain
       (the domain of sphProperties, or the particles' box + 25 %, as
       sphFoam uses).  The splash height is the ballistic reach of the
       largest speed, s_low + U_max^2/(2|g|) (5H above the floor for a dam
       break: the jet of damBreak2D still rises at 2.8 m/s through 2.9H at
       the end of its run; the fluid's top where it is at rest).  Flagged when the
       fluid's top lies above the rim (walls lower than the fluid column)
       or the splash height does (walls not high enough: add height or a
       lid); particles that leave the domain are removed and the fluid
       mass is no longer exact.  Without gravity: flagged when the fluid is
       not enclosed and U_max endTime exceeds its distance to an open face.

    4. The expected run time: fluid particles x steps x throughput, with
       steps = (endTime - startTime)/dt, dt = min(maxCo h/(c0 + U_max),
       0.25 sqrt(h/|g|), maxDeltaT) and the throughput in ns per fluid
       particle-step measured in doc/benchmark.md (80k particles: 2D 253.1
       / 137.2 ns on 1 / 2 threads, 3D 2384 / 1232 ns) scaled by the cost
       of the switches in use (doc/benchmark.md, 'Cost of each switch').

    5. The switches the scene needs (doc/switches.md): density diffusion
       for a free surface with gravity (Fourtakas' form, +10 %), the
       surfaceFade for a long run at rest, shifting and a background
       pressure for internal flows with negative pressure, TIC and
       delta-plus shifting for a free surface under tension, no-slip walls
       with laminar viscosity; and which switches in use the scene does not
       need, with what they cost.

Usage
    Utility: sphCheckCase [-case dir] [-time t] (exit status 1 when a
    WARNING was printed).

    From a solver, after its settings are checked and before its particles
    are read (the check's arrays are freed before the run's are taken, so
    that the start-up peak of memory is the larger of the two, not their
    sum):
    \verbatim
    #include "sphCaseCheck.H"
    ...
    SPH::sphCaseCheck::report(runTime);
    \endverbatim

    Optional entry of constant/sphProperties:
    \table
        Property  | Description                               | Required | Default
        caseCheck | run the check at the start of sphFoam     | no  | yes
    \endtable

SourceFiles
    sphCaseCheck.C
    sphCaseCheckScene.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_sphCaseCheck_H
#define SPH_sphCaseCheck_H

#include "Time.H"
#include "IOdictionary.H"
#include "DynamicList.H"
#include "vectorField.H"
#include "labelField.H"
#include "boundBox.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class equationOfState;

class sphCaseCheck
{
public:

    //- One line of the verdict
    struct finding
    {
        //- mach, walls, domain, switches
        word topic;
        //- A WARNING (something will go wrong) or a recommendation
        bool warning;
        string text;
    };

    //- What the voxel analysis of the particles gives (sphCaseCheckScene.C)
    struct sceneData
    {
        bool gravity = false;
        scalar sTop = 0, sBottom = 0, H = 0, sLow = 0;
        scalar sRim = GREAT;
        point rimAt = Zero;
        bool enclosed = false;
        bool freeSurface = false;
        bool spreads = false;
        label nEmptyBelowTop = 0;
        scalar openDistance = GREAT;
        scalar cell = 0;
        label nCells = 0;
        label layersMin = labelMax;
        label nWet = 0;
        label nThin = 0;
        point thinAt = Zero;
    };


private:

    // Settings

        const Time& runTime_;
        word instance_;
        fileName cloudDir_;
        label dim_;
        scalar dx_;
        word kernelType_;
        scalar hdx_;
        scalar h_;
        scalar R_;
        scalar rho0_;
        word eosType_;
        scalar c0_;
        string c0Source_;
        vector g_;
        word viscosityType_;
        scalar nu_;
        word diffusionType_;
        bool surfaceFade_;
        word wallType_;
        word wallSlip_;
        word timeScheme_;
        word shiftingType_;
        bool tic_;
        bool kgc_;
        boundBox domain_;
        bool userDomain_;
        FixedList<bool, 3> periodic_;
        scalar startTime_;
        scalar endTime_;
        scalar maxCo_;
        scalar maxDeltaT_;
        bool adjustTimeStep_;
        scalar deltaT_;

    // Particles

        label nFluid_;
        label nWall_;

    // Results

        sceneData scene_;
        scalar Uff_;
        scalar Ufront_;
        scalar Ujet_;
        scalar U0_;
        scalar Uwall_;
        scalar Umax_;
        word UmaxFrom_;
        scalar sReach_;
        label layersNeeded_;
        scalar dt_;
        scalar nSteps_;
        scalar ns1_;
        scalar ns2_;
        scalar switchFactor_;
        string switchCosts_;
        DynamicList<finding> findings_;


    // Private Member Functions

        // Reading the case

            void readSettings(const IOdictionary& dict);

            //- h and the support R of the kernel sphFoam selects
            void readKernel(const dictionary& dict);

            //- Positions, types and velocities of the particles of the
            //  current time; counts the fluid and wall particles
            void readParticles
            (
                const dictionary& dict,
                vectorField& x,
                labelField& type,
                vectorField& U
            );

            //- sphFoam's domain without one in sphProperties
            void defaultDomain(const vectorField& x);


        // The estimates (sphCaseCheckScene.C: the voxel analysis)

            void analyse(const vectorField& x, const labelField& type);
            void speeds(const vectorField& U, const labelField& type);

            //- c0, given or derived by the equation of state from Ma
            void soundSpeed(equationOfState& eos);

            void runTimeEstimate();


        // The checks, each adding its findings

            void checkMach(const bool c0FromMa);
            void checkWallLayers();
            void checkDomain();

            //- The switches the scene needs or does not need
            void switches();
            void switchesDiffusion(const bool moving);
            void switchesNegativePressure(const bool moving);
            void switchesWalls();
            void switchesCostly();

            void add(const word& topic, const bool warning, const string& text);


        // Writing the sections of the check

            void writeCase(Ostream& os) const;
            void writeScene(Ostream& os) const;
            void writeSpeeds(Ostream& os) const;
            void writeWallLayers(Ostream& os) const;
            void writeDomain(Ostream& os) const;
            void writeRunTime(Ostream& os) const;
            void writeVerdict(Ostream& os) const;


public:

    // Constructors

        //- Check the case of runTime with the particles of its current time
        explicit sphCaseCheck(const Time& runTime);


    // Member Functions

        //- Number of WARNINGs
        label nWarnings() const;

        //- Estimated largest speed [m/s]
        scalar maxSpeed() const { return Umax_; }

        //- Speed of sound of the case [m/s] (derived when given by Ma)
        scalar c0() const { return c0_; }

        //- Estimated Mach number U_max/c0
        scalar Mach() const { return Umax_/c0_; }

        //- Recommended speed of sound 10 U_max + 10 %, rounded up [m/s]
        scalar recommendedC0() const { return std::ceil(11*Umax_ - 1e-9); }

        const sceneData& scene() const { return scene_; }

        const UList<finding>& findings() const { return findings_; }

        //- Print the check
        void write(Ostream& os) const;

        //- The one-line call of a solver: check the case at the current
        //  time and print the result to Info; returns the number of
        //  WARNINGs (0 without printing anything when sphProperties says
        //  'caseCheck no').  Input the check cannot read is left to the
        //  solver's own reading, which names the entry and the file: the
        //  check then prints one line saying that it did not run.
        static label report(const Time& runTime);
};


} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
