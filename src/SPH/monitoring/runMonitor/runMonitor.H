/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::runMonitor

Description
    The statistics and log lines of a run: the OpenMP threads (fewer than
    OMP_NUM_THREADS for a small system: a thread's share of a step is then
    shorter than waking it costs), steps and particle-steps, the log line
    every logInterval steps (time step, largest speed and Mach number,
    density range, throughput, the cores the run obtained, the ETA), a
    "Starved" note when the threads obtain well under one core each, the
    Mach-number warnings (above 0.1, and each further 25 %), and the final
    Summary (fluid mass balance, particles removed, wall-guard
    corrections, largest Mach number).

    Adaptive threads (adaptThreads yes, the default): the steps are timed
    in windows of at least 0.2 s and the thread count of the next window
    comes from Foam::SPH::threadAdapter (fewer threads while another
    process holds a core); each change is logged.

SourceFiles
    runMonitor.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_runMonitor_H
#define SPH_runMonitor_H

#include "Time.H"
#include "clockTime.H"
#include "threadAdapter.H"
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class runMonitor
{
public:

    //- The state of the particles a log line shows
    struct snapshot
    {
        label nParticles;
        scalar maxSpeed;
        scalar c0;
        scalar rhoMin;
        scalar rhoMax;
        label wallGuard;
        scalar fluidMass;
    };

private:

    // Private Data

        const Time& runTime_;
        const label logInterval_;

        label step_;
        label particleSteps_;
        label nRemoved_;
        clockTime clock_;
        scalar startTime_;
        scalar startWall_;
        scalar lastReportWall_;
        label lastReportParticleSteps_;
        //- Process CPU time at the last report (the cores a run obtains)
        scalar lastReportCpu_;
        //- Wall and CPU time where the starvation check's interval began:
        //  reports closer than 0.1 s apart add up to one interval (a
        //  short one is not timed reliably)
        scalar starveWall_;
        scalar starveCpu_;
        int nThreads_;
        int maxThreads_;
        //- Best throughput seen (particle-steps/s), for the starvation note
        scalar bestRate_;
        // Adaptive threads (null: off)
            std::unique_ptr<threadAdapter> adapter_;
            //- Steps per timing window (grown to last >= 0.2 s)
            label windowSteps_;
            label windowStep_;
            scalar windowWall_;
            scalar windowCpu_;
            label windowParticleSteps_;

        //- Mach number of the last warning (0: none yet)
        scalar machWarned_;
        scalar startFluidMass_;

    // Private Member Functions

        //- The OpenMP threads of the next parallel loops
        void useThreads(const int n);

public:

    runMonitor(const Time& runTime, const label logInterval);


    // Member Functions

        //- Limit the OpenMP threads to one per minPerThread particles;
        //  adapt: the count follows the cores obtained
        void setThreads
        (
            const label nParticles,
            const label minPerThread,
            const bool adapt
        );

        //- Threads used and available
        int nThreads() const { return nThreads_; }
        int maxThreads() const { return maxThreads_; }

        //- The run starts (after the initial evaluation)
        void start(const scalar fluidMass);

        //- A step of nFluid fluid particles is done
        void stepDone(const label nFluid);

        //- n particles left the domain
        void removed(const label n);
        label nRemoved() const { return nRemoved_; }

        //- Warn when Ma passes 0.1, and each time it grows by 25 % more
        void checkMach(const scalar Ma);

        //- A log line is due (every logInterval steps, or forced)
        bool due(const bool force) const
        {
            return force || step_ % logInterval_ == 0;
        }

        //- The log line (every logInterval steps, or forced; forced also
        //  prints the Summary)
        void report(const snapshot& now, const bool force);

        //- Steps and wall time since start()
        label steps() const { return step_; }
        double wallTime() const { return clock_.elapsedTime() - startWall_; }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
