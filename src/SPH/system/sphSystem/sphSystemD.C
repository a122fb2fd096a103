#include "sphSystemD.H"
#include "particleStateIO.H"
#include "startChecks.H"
#include "cloudIO.H"
#include "dictionaryCheck.H"
#include "vtkCloudWriter.H"
#include "kernelDispatch.H"
#include "ratePasses.H"
#include "viscosityTypes.H"
#include "pressureGradientTerm.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"
#include "OSspecific.H"
#include "StringStream.H"
#include "FlatOutput.H"
#include <cmath>
#include <limits>
#include <algorithm>
#include <sys/resource.h>
#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::sphSystemD<D>::sphSystemD(Time& runTime)
:
    sphSystem(runTime),
    settings_(runTime, dict_, D),
    dx_(settings_.dx()),
    h_(settings_.h()),
    g_(vec::zero()),
    zPlane_(0),
    backupTime_(0),
    evaluations_(0),
    ratesFromRestart_(false),
    step_(0),
    nRemoved_(0),
    particleSteps_(0),
    lastReportWall_(0),
    lastReportParticleSteps_(0),
    startTime_(runTime.value()),
    startWall_(0),
    machWarned_(0),
    startTimeName_(runTime.timeName()),
    lastWriteIndex_(-1),
    startFluidMass_(0),
    lastReportCpu_(0),
    nThreads_(1),
    bestRate_(0)
{
    for (int d = 0; d < D; ++d)
    {
        g_[d] = settings_.g()[d];
        box_.lo[d] = settings_.domainMin()[d];
        box_.hi[d] = settings_.domainMax()[d];
        box_.periodic[d] = settings_.periodic()[d];
    }
    // Cells of side R/2 (5^D stencil): fewer candidates per particle
    cells_.setReach(2);
}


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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
void Foam::SPH::sphSystemD<D>::updateNeighbours()
{
    const double R = settings_.kern().support(h_);

    if (box_.any()) wrapPeriodic(ps_, box_);

    // Reorder the owned particles in cell order, then add the halos
    // Reorder the owned particles in cell order every reorderInterval
    // evaluations (the cell list is rebuilt every time; between reorders it
    // indexes the nearly sorted particles through its order()), then add the
    // halos
    ps_.clearHalos();
    cells_.build(ps_.x, ps_.nOwned, R);
    const bool reorder = (evaluations_++ % reorderInterval == 0);
    if (reorder) ps_.permute(cells_.order());
    if (box_.any())
    {
        makePeriodicHalos(ps_, box_, R);
        cells_.build(ps_.x, ps_.size(), R);
    }
    else if (reorder)
    {
        cells_.markSorted();
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::updateState()
{
    settings_.eos().correct(ps_.rho, ps_.p, ps_.nOwned);

    const label n = ps_.nOwned;
    std::vector<double>& V = ps_.scalarField("V");
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (ps_.type[i] == fluidParticle) ps_.Uw[i] = ps_.U[i];
        // Volumes once per evaluation, not a division per pair
        V[i] = ps_.m[i]/ps_.rho[i];
    }
    if (ps_.size() > ps_.nOwned) ps_.updateHalos();
}


template<int D>
Foam::SPH::evaluationState<D> Foam::SPH::sphSystemD<D>::state()
{
    return evaluationState<D>
    {
        ps_, h_, dx_, settings_.eos().c0(), settings_.eos().rho0(), gravityNow(),
        settings_.walls().evolvesDensity()
    };
}


template<int D>
void Foam::SPH::sphSystemD<D>::passes(const bool rates)
{
    const evaluationState<D> s(state());
    const schemeModels mod(settings_.models());
    visitKernel<D>
    (
        settings_.kern(), h_,
        [&](const auto& K) { evaluatePasses<D>(K, mod, s, cells_, rates); }
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::evaluate()
{
    updateNeighbours();
    updateState();
    passes(true);
}


template<int D>
Foam::label Foam::SPH::sphSystemD<D>::checkState() const
{
    const double rho0 = settings_.eos().rho0();
    const double maxVar = settings_.maxDensityVariation();
    const label n = ps_.nOwned;
    // The first bad particle (lowest index), as the serial scan would give
    label first = n;
    #pragma omp parallel for schedule(static) reduction(min: first)
    for (label i = 0; i < n; ++i)
    {
        bool ok = std::isfinite(ps_.rho[i])
            && std::abs(ps_.rho[i]/rho0 - 1) <= maxVar;
        for (int d = 0; d < D; ++d)
        {
            ok = ok && std::isfinite(ps_.x[i][d]) && std::isfinite(ps_.U[i][d]);
        }
        if (!ok) first = std::min(first, i);
    }
    return first < n ? first : -1;
}


template<int D>
void Foam::SPH::sphSystemD<D>::wallGuard()
{
    const schemeModels mod(settings_.models());
    visitKernel<D>
    (
        settings_.kern(), h_,
        [&](const auto& K) { wallGuardPass<D>(K, mod, ps_, cells_, dx_); }
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::removeEscaped()
{
    const label n = ps_.nOwned;
    label nOut = 0;
    #pragma omp parallel for schedule(static) reduction(+: nOut)
    for (label i = 0; i < n; ++i)
    {
        nOut += escaped(ps_.x[i]);
    }
    if (nOut)
    {
        std::vector<bool> keep(n, true);
        for (label i = 0; i < n; ++i) keep[i] = !escaped(ps_.x[i]);
        ps_.compact(keep);
        nRemoved_ += nOut;
        Info<< "Removed " << nOut << " particles that left the domain"
            << " (total removed " << nRemoved_ << ")" << endl;
        if (ps_.nFluid() == 0)
        {
            FatalErrorInFunction
                << "Every fluid particle has left the domain"
                << exit(FatalError);
        }
    }
}


template<int D>
Foam::vector Foam::SPH::sphSystemD<D>::gravity() const
{
    vector g(Zero);
    for (int d = 0; d < D; ++d) g[d] = g_[d];
    return g;
}


template<int D>
typename Foam::SPH::sphSystemD<D>::vec
Foam::SPH::sphSystemD<D>::gravityNow() const
{
    const vector g(settings_.gravityAt(runTime_.value()));
    vec gD;
    for (int d = 0; d < D; ++d) gD[d] = g[d];
    return gD;
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::maxSpeed() const
{
    double umax = 0;
    #pragma omp parallel for schedule(static) reduction(max: umax)
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle)
        {
            umax = std::max(umax, magSqr(ps_.U[i]));
        }
    }
    return std::sqrt(umax);
}


// * * * * * * * * * * * * Access for function objects * * * * * * * * * * //

template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::fluidMass() const
{
    return fluidSampling<D>(settings_, ps_, g_).fluidMass();
}


template<int D>
void Foam::SPH::sphSystemD<D>::sampleFluid
(
    const UList<point>& points,
    scalarField& gamma,
    scalarField& p,
    scalarField& rho,
    vectorField& U
) const
{
    fluidSampling<D>(settings_, ps_, g_).sampleFluid(points, gamma, p, rho, U);
}


template<int D>
Foam::label Foam::SPH::sphSystemD<D>::wallForce
(
    const boundBox& box,
    const point& CofR,
    vector& pressureForce,
    vector& viscousForce,
    vector& pressureMoment,
    vector& viscousMoment
) const
{
    return fluidSampling<D>(settings_, ps_, g_).wallForce
    (
        box, CofR, pressureForce, viscousForce, pressureMoment, viscousMoment
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::fluidEnergies
(
    scalar& kinetic,
    scalar& potential,
    scalar& internal
) const
{
    fluidSampling<D>(settings_, ps_, g_).fluidEnergies
    (
        kinetic, potential, internal
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::sphSystemD<D>::initialise()
{
    {
        particleStateIO<D> io(runTime_, settings_, dict_, ps_);
        io.read();
        zPlane_ = io.zPlane();
        ratesFromRestart_ = io.ratesRead();
    }
    startChecks<D>(runTime_, settings_, dict_, ps_, box_, g_).run();

    #ifdef _OPENMP
    // A thread's share of a small system's step is shorter than waking it
    // costs, and with a busy core one descheduled thread stalls every
    // parallel loop (a hundredfold slow-down measured on 2000 particles)
    const int maxThreads = omp_get_max_threads();
    const int nThreads = std::max
    (
        1,
        std::min(maxThreads, int(ps_.nOwned/settings_.minParticlesPerThread()))
    );
    if (nThreads < maxThreads)
    {
        omp_set_num_threads(nThreads);
    }
    #else
    const int maxThreads = 1, nThreads = 1;
    #endif

    Info<< "SPH system: " << D << "D, " << ps_.nOwned << " particles ("
        << ps_.nFluid() << " fluid, " << ps_.nOwned - ps_.nFluid()
        << " wall)" << nl
        << "    kernel " << settings_.kern().type() << ", h = " << h_
        << " m (h/dx = " << settings_.kern().hdx() << "), support "
        << settings_.kern().support(h_) << " m" << nl
        << "    equation of state " << settings_.eos().type() << ", rho0 = "
        << settings_.eos().rho0() << ", c0 = " << settings_.eos().c0() << nl
        << "    viscosity " << settings_.viscosity().type()
        << ", density diffusion " << settings_.diffusion().type()
        << ", walls " << settings_.walls().type()
        << ", time scheme " << settings_.scheme().type()
        << ", shifting " << settings_.shifting().type()
        << ", kernel correction (continuity " << settings_.kgcContinuity()
        << ", momentum " << settings_.kgcMomentum() << ")"
        << ", tensile instability control " << settings_.tic() << nl
        << "    gravity (";
    for (int d = 0; d < D; ++d) Info<< (d ? " " : "") << g_[d];
    Info<< ")" << nl
        << "    threads " << nThreads << " of " << maxThreads;
    if (nThreads < maxThreads)
    {
        Info<< " (fewer than minParticlesPerThread "
            << settings_.minParticlesPerThread() << " particles per thread)";
    }
    Info<< endl;

    // Rates of the initial state (the kickDriftKick scheme needs them)
    if (ratesFromRestart_)
    {
        updateNeighbours();
        updateState();
        passes(false);
        Info<< "    rates of the last step read from the restart time" << endl;
    }
    else
    {
        evaluate();
    }

    nThreads_ = nThreads;
    startFluidMass_ = fluidMass();
    startWall_ = clock_.elapsedTime();
    lastReportWall_ = startWall_;
    lastReportCpu_ = processCpuTime();
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::stableDeltaT() const
{
    const double c0 = settings_.eos().c0();
    const double umax = maxSpeed();
    const auto ia = ps_.vectors.find("dUdt");
    double amax = 0;
    if (ia != ps_.vectors.end())
    {
        for (label i = 0; i < ps_.nOwned; ++i)
        {
            if (ps_.type[i] == fluidParticle)
            {
                amax = std::max(amax, magSqr(ia->second[i]));
            }
        }
    }
    amax = std::sqrt(amax);

    double dt = settings_.maxCo()*h_/(c0 + umax);
    dt = std::min(dt, settings_.viscosity().maxDeltaT(h_));
    if (amax > 0)
    {
        dt = std::min(dt, 0.25*std::sqrt(h_/amax));
    }
    return std::min(dt, settings_.maxDeltaT());
}


template<int D>
void Foam::SPH::sphSystemD<D>::evolve()
{
    const scalar dt = runTime_.deltaTValue();

    backup_.copyFrom(ps_);
    backupTime_ = runTime_.value() - dt;

    settings_.scheme().step
    (
        ps_, [this]() { evaluate(); }, dt, settings_.walls().evolvesDensity()
    );

    if (settings_.shifting().needsKernelSums())
    {
        const shiftingStep step
        {
            dt, h_, dx_, settings_.shifting().globalVelocity() ? maxSpeed() : 0
        };
        settings_.shifting().shift(ps_, step);
    }

    ++step_;
    particleSteps_ += ps_.nFluid();

    const label bad = checkState();
    if (bad >= 0)
    {
        // The state before this step is the last good one.  It is written
        // to its own time directory, unless that is the start time (whose
        // files are the run's input and stay untouched) or this run wrote
        // it already at a write time
        const word tn(runTime_.timeName(backupTime_));
        const label backupIndex = runTime_.timeIndex() - 1;
        OStringStream where;
        if (tn == startTimeName_ || backupIndex == runTime_.startTimeIndex())
        {
            where
                << "is the start time " << startTimeName_
                << ", whose files are unchanged";
        }
        else if (backupIndex == lastWriteIndex_)
        {
            where << "was written at the last write time, " << runTime_.path()/tn;
        }
        else
        {
            backup_.clearHalos();
            particleStateIO<D>(runTime_, settings_, dict_, ps_).write
            (
                backup_, zPlane_, backupTime_, tn, backupIndex, dt
            );
            where << "was written to " << runTime_.path()/tn;
        }
        FatalErrorInFunction
            << "Blow-up at step " << runTime_.timeIndex()
            << " (time " << runTime_.value() << "): particle "
            << ps_.id[bad] << " has rho = " << ps_.rho[bad] << ", U = ("
            << ps_.U[bad][0] << " " << ps_.U[bad][1] << "...), x = ("
            << ps_.x[bad][0] << " " << ps_.x[bad][1] << "...)" << nl
            << "    The last good state (time " << backupTime_
            << ") " << where.str().c_str() << nl
            << "    Reduce maxCo or check the speed of sound." << nl
            << exit(FatalError);
    }

    wallGuard();
    removeEscaped();

    // Warn when the Mach number passes 0.1, and again each time it grows by
    // a further 25 %
    const scalar Ma = maxSpeed()/settings_.eos().c0();
    if (Ma > max(0.1, 1.25*machWarned_))
    {
        WarningInFunction
            << "Mach number " << Ma << " exceeds 0.1 at time "
            << runTime_.value() << ": the flow is no longer weakly"
            << " compressible; raise c0" << endl;
        machWarned_ = Ma;
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::writeParticles()
{
    if (runTime_.timeName() == startTimeName_)
    {
        // A time step too small for the time name's precision: the start
        // time's files are input and are not written over
        FatalIOErrorInFunction(runTime_.controlDict())
            << "The write at time " << runTime_.value() << " (step "
            << runTime_.timeIndex() << ") would go to the start time's"
            << " directory " << startTimeName_ << ": raise 'writePrecision'"
            << " or the time step" << exit(FatalIOError);
    }
    particleStateIO<D>(runTime_, settings_, dict_, ps_).write
    (
        ps_,
        zPlane_,
        runTime_.value(),
        runTime_.timeName(),
        runTime_.timeIndex(),
        runTime_.deltaTValue()
    );
    lastWriteIndex_ = runTime_.timeIndex();
    Info<< "Wrote " << ps_.nOwned << " particles to "
        << runTime_.timeName() << endl;

    if (settings_.writeVTK())
    {
        // Converted from the committed time directory, as sphToVTK does:
        // the same fields, and the values exactly as written
        vtkCloudWriter vtk(runTime_.path()/"VTK", settings_.cloudName(), settings_.vtkAscii());
        vtk.readCloud(runTime_, runTime_.timeName());
        const fileName file
        (
            vtk.write
            (
                vtkCloudWriter::timeValue(runTime_.timeName()),
                runTime_.timeIndex()
            )
        );
        Info<< "Wrote " << file.relative(runTime_.path()) << endl;
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::report(const bool force)
{
    if (!force && step_ % settings_.logInterval() != 0) return;

    const double now = clock_.elapsedTime();
    const double dtWall = std::max(now - lastReportWall_, 1e-9);
    const double rate = (particleSteps_ - lastReportParticleSteps_)/dtWall;
    lastReportWall_ = now;
    lastReportParticleSteps_ = particleSteps_;

    double rmin = GREAT, rmax = -GREAT;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle)
        {
            rmin = std::min(rmin, ps_.rho[i]);
            rmax = std::max(rmax, ps_.rho[i]);
        }
    }
    const double umax = maxSpeed();
    const double t = runTime_.value();
    const double done = (t - startTime_)/max(runTime_.endTime().value() - startTime_, SMALL);
    const double eta = done > 0 ? (now - startWall_)*(1 - done)/done : 0;

    // The cores the run obtained over the interval: process CPU time over
    // wall time.  Well below the thread count, another process holds the
    // cores and every parallel loop waits for a descheduled thread
    const double cpu = processCpuTime();
    const double cores = (cpu - lastReportCpu_)/dtWall;
    lastReportCpu_ = cpu;
    const bool starved =
        nThreads_ > 1 && dtWall > 0.1 && cores < 0.75*nThreads_;
    bestRate_ = std::max(bestRate_, rate);

    Info<< "Time = " << runTime_.timeName()
        << "  deltaT = " << runTime_.deltaTValue()
        << "  step " << runTime_.timeIndex()
        << "  particles " << ps_.nOwned
        << "  max|U| = " << umax
        << "  Ma = " << umax/settings_.eos().c0()
        << "  rho [" << rmin << ", " << rmax << "]"
        << "  " << rate << " particle-steps/s"
        << "  threads " << nThreads_ << " (" << cores << " cores)"
        << "  ETA " << eta << " s";
    if (settings_.walls().guardCorrections())
    {
        Info<< "  wall guard " << settings_.walls().guardCorrections();
    }
    Info<< endl;
    if (starved)
    {
        Info<< "    Starved: " << nThreads_ << " threads obtained " << cores
            << " cores since the last report (" << rate
            << " particle-steps/s, best so far " << bestRate_
            << "): another process competes for the cores; fewer threads"
            << " (OMP_NUM_THREADS) run faster on a busy machine" << endl;
    }

    if (force)
    {
        const scalar m = fluidMass();
        Info<< nl << "Summary: " << step_ << " steps, "
            << particleSteps_/std::max(now - startWall_, 1e-9)
            << " particle-steps/s on " << nThreads_ << " threads" << nl
            << "    fluid mass " << m << " (start " << startFluidMass_
            << ", relative change " << (m - startFluidMass_)/startFluidMass_
            << ")" << nl
            << "    particles removed (left the domain) " << nRemoved_ << nl
            << "    wall guard corrections " << settings_.walls().guardCorrections()
            << " (fluid particles put back onto the wall surface)" << nl
            << "    largest Mach number warned about "
            << (machWarned_ > 0 ? Foam::name(machWarned_) : word("none"))
            << endl;
    }
}


// ************************************************************************* //
