// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "runMonitor.H"
#include <sys/resource.h>
#include <algorithm>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- CPU time of the process, all threads [s]
double processCpuTime()
{
    struct rusage ru;
    ::getrusage(RUSAGE_SELF, &ru);
    return
        ru.ru_utime.tv_sec + 1e-6*ru.ru_utime.tv_usec
      + ru.ru_stime.tv_sec + 1e-6*ru.ru_stime.tv_usec;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::runMonitor::runMonitor(const Time& runTime, const label logInterval)
:
    runTime_(runTime),
    logInterval_(logInterval),
    step_(0),
    particleSteps_(0),
    nRemoved_(0),
    startTime_(runTime.value()),
    startWall_(0),
    lastReportWall_(0),
    lastReportParticleSteps_(0),
    lastReportCpu_(0),
    starveWall_(0),
    starveCpu_(0),
    nThreads_(1),
    maxThreads_(1),
    bestRate_(0),
    adapter_(),
    windowSteps_(1),
    windowStep_(0),
    windowWall_(0),
    windowCpu_(0),
    windowParticleSteps_(0),
    machWarned_(0),
    startFluidMass_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::SPH::runMonitor::setThreads
(
    const label nParticles,
    const label minPerThread,
    const bool adapt
)
{
    #ifdef _OPENMP
    // A thread's share of a small system's step is shorter than waking it
    // costs, and with a busy core one descheduled thread stalls every
    // parallel loop (a hundredfold slow-down measured on 2000 particles)
    maxThreads_ = omp_get_max_threads();
    nThreads_ = std::max
    (
        1,
        std::min(maxThreads_, int(nParticles/minPerThread))
    );
    if (nThreads_ < maxThreads_)
    {
        omp_set_num_threads(nThreads_);
    }
    #endif
    if (adapt && nThreads_ > 1)
    {
        adapter_.reset(new threadAdapter(nThreads_));
    }
}


void Foam::SPH::runMonitor::useThreads(const int n)
{
    #ifdef _OPENMP
    omp_set_num_threads(n);
    #endif
    nThreads_ = n;
}


void Foam::SPH::runMonitor::start(const scalar fluidMass)
{
    startFluidMass_ = fluidMass;
    startWall_ = clock_.elapsedTime();
    lastReportWall_ = startWall_;
    lastReportCpu_ = processCpuTime();
    starveWall_ = startWall_;
    starveCpu_ = lastReportCpu_;
    windowWall_ = startWall_;
    windowCpu_ = lastReportCpu_;
}


void Foam::SPH::runMonitor::stepDone(const label nFluid)
{
    ++step_;
    particleSteps_ += nFluid;

    if (!adapter_ || ++windowStep_ < windowSteps_) return;
    const double now = clock_.elapsedTime();
    const double dtWall = now - windowWall_;
    if (dtWall < 0.2)
    {
        // Too short to time: a longer window
        windowSteps_ *= 2;
        return;
    }
    const double cpu = processCpuTime();
    const double rate = (particleSteps_ - windowParticleSteps_)/dtWall;
    const double cores = (cpu - windowCpu_)/dtWall;
    windowStep_ = 0;
    windowWall_ = now;
    windowCpu_ = cpu;
    windowParticleSteps_ = particleSteps_;
    useThreads(adapter_->endWindow(rate, cores));
    if (adapter_->changed() && adapter_->changes() <= 10)
    {
        Info<< "    Threads: " << adapter_->previousThreads() << " -> "
            << nThreads_ << " (" << rate << " particle-steps/s against "
            << adapter_->previousRate() << "; cores obtained " << cores
            << (adapter_->changes() == 10 ? "; further changes not logged" : "")
            << ")" << endl;
    }
}


void Foam::SPH::runMonitor::removed(const label n)
{
    nRemoved_ += n;
    Info<< "Removed " << n << " particles that left the domain"
        << " (total removed " << nRemoved_ << ")" << endl;
}


void Foam::SPH::runMonitor::checkMach(const scalar Ma)
{
    if (Ma > max(0.1, 1.25*machWarned_))
    {
        WarningInFunction
            << "Mach number " << Ma << " exceeds 0.1 at time "
            << runTime_.value() << ": the flow is no longer weakly"
            << " compressible; raise c0" << endl;
        machWarned_ = Ma;
    }
}


void Foam::SPH::runMonitor::report(const snapshot& s, const bool force)
{
    if (!force && step_ % logInterval_ != 0) return;

    const double now = clock_.elapsedTime();
    const double dtWall = std::max(now - lastReportWall_, 1e-9);
    const double rate = (particleSteps_ - lastReportParticleSteps_)/dtWall;
    lastReportWall_ = now;
    lastReportParticleSteps_ = particleSteps_;

    const double t = runTime_.value();
    const double done =
        (t - startTime_)/max(runTime_.endTime().value() - startTime_, SMALL);
    const double eta = done > 0 ? (now - startWall_)*(1 - done)/done : 0;

    // The cores the run obtained over the interval: process CPU time over
    // wall time.  Well below the thread count, another process holds the
    // cores and every parallel loop waits for a descheduled thread
    const double cpu = processCpuTime();
    const double cores = (cpu - lastReportCpu_)/dtWall;
    lastReportCpu_ = cpu;
    // Starvation over at least 0.1 s of wall time, the reports since the
    // last check together (frequent reports of a fast run would otherwise
    // each be too short to judge)
    bool starved = false;
    double starvedCores = cores;
    const double dtStarve = now - starveWall_;
    if (dtStarve >= 0.1)
    {
        starvedCores = (cpu - starveCpu_)/dtStarve;
        starved = nThreads_ > 1 && starvedCores < 0.75*nThreads_;
        starveWall_ = now;
        starveCpu_ = cpu;
    }
    bestRate_ = std::max(bestRate_, rate);

    Info<< "Time = " << runTime_.timeName()
        << "  deltaT = " << runTime_.deltaTValue()
        << "  step " << runTime_.timeIndex()
        << "  particles " << s.nParticles
        << "  max|U| = " << s.maxSpeed
        << "  Ma = " << s.maxSpeed/s.c0
        << "  rho [" << s.rhoMin << ", " << s.rhoMax << "]"
        << "  " << rate << " particle-steps/s"
        << "  threads " << nThreads_ << " (" << cores << " cores)"
        << "  ETA " << eta << " s";
    if (s.wallGuard)
    {
        Info<< "  wall guard " << s.wallGuard;
    }
    Info<< endl;
    if (starved)
    {
        Info<< "    Starved: " << nThreads_ << " threads obtained "
            << starvedCores << " cores over the last " << dtStarve << " s ("
            << rate
            << " particle-steps/s, best so far " << bestRate_
            << "): another process competes for the cores; "
            << (adapter_
              ? "the thread count adapts (adaptThreads)"
              : "fewer threads (OMP_NUM_THREADS) run faster on a busy machine")
            << endl;
    }

    if (force)
    {
        const scalar m = s.fluidMass;
        Info<< nl << "Summary: " << step_ << " steps, "
            << particleSteps_/std::max(now - startWall_, 1e-9)
            << " particle-steps/s on " << nThreads_ << " threads";
        if (adapter_)
        {
            Info<< " (" << adapter_->changes() << " thread-count changes)";
        }
        Info<< nl
            << "    fluid mass " << m << " (start " << startFluidMass_
            << ", relative change " << (m - startFluidMass_)/startFluidMass_
            << ")" << nl
            << "    particles removed (left the domain) " << nRemoved_ << nl
            << "    wall guard corrections " << s.wallGuard
            << " (fluid particles put back onto the wall surface)" << nl
            << "    largest Mach number warned about "
            << (machWarned_ > 0 ? Foam::name(machWarned_) : word("none"))
            << endl;
    }
}


// ************************************************************************* //
