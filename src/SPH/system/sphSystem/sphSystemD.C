// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "sphSystemD.H"
#include "particleStateIO.H"
#include "startChecks.H"
#include "vtkCloudWriter.H"
#include "neighbourGather.H"
#include "PstreamReduceOps.H"
#include <cmath>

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
    movingWalls_(dict_, D, runTime.path()),
    damping_(dict_, D),
    openBoundaries_(dict_, D, dx_, settings_.kern().support(h_)),
    evaluations_(0),
    ratesFromRestart_(false),
    umax_(0),
    amax_(0),
    wallSpeed_(0),
    samplingHalos_(true),
    sampling_
    (
        settings_, ps_, g_, domain_,
        [this]()
        {
            // The halos of the present positions, made when a function
            // object samples (collective: every rank samples)
            if (domain_ && !samplingHalos_)
            {
                domain_->updateHalos(ps_);
                samplingHalos_ = true;
            }
        }
    ),
    monitor_(runTime, settings_.logInterval()),
    startTimeName_(runTime.timeName()),
    lastWriteIndex_(-1)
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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
void Foam::SPH::sphSystemD<D>::updateNeighbours()
{
    const double R = settings_.kern().support(h_);

    // (a parallel run wraps at its migration only: within a step a
    // particle stays next to its rank's cells)
    if (box_.any() && !domain_) wrapPeriodic(ps_, box_);

    // Reorder the owned particles in cell order every reorderInterval
    // evaluations (the cell list is rebuilt every time; between reorders it
    // indexes the nearly sorted particles through its order()), then add the
    // halos
    ps_.clearHalos();
    const bool halos = domain_ || box_.any();
    // The pair loops' row path (fusedLoop.H) reads the neighbours' fields
    // as runs of particles in memory: in 2D, without halos (they are
    // appended after the owned particles), in double, on a CPU it is
    // compiled for, the particles are kept in cell order at every
    // evaluation (the reorder costs less than the gathers it saves:
    // doc/benchmark.md)
    const bool rowLayout =
        !halos && rowPathAvailable(D, settings_.mixedPrecision());
    const bool periodic = (evaluations_++ % reorderInterval == 0);
    const bool reorder = rowLayout || periodic;
    // (with halos the cells are built again after them: the owned
    // particles' cells only for their order)
    if (reorder || !halos) cells_.build(ps_.x, ps_.nOwned, R, ps_.ranges);
    if (reorder)
    {
        const detail::fieldPermutation order(cells_.order());
        ps_.permute(order);
        backup_.permute(order);
        if (domain_) domain_->permute(cells_.order());
    }
    // Each thread's range of the owned particles, for every loop until the
    // next periodic reorder (a serial pass: not at every reorder of the
    // row layout, which moves few particles): the walls weigh what the
    // rate loop gives them (all of a fluid particle's work where it
    // evolves their density, else about a quarter: the wall pre-pass near
    // the fluid only)
    if (periodic || !ps_.ranges.valid(ps_.nOwned))
    {
        ps_.ranges.update
        (
            ps_.type.data(), ps_.nOwned,
            settings_.walls().evolvesDensity() ? 1.0 : 0.25
        );
    }
    // The owned particles' state before the halos are made: the halos
    // then carry it, with no refresh (one exchange less in parallel)
    updateState();
    if (domain_)
    {
        // Local images and the other ranks' particles (from the halo
        // lists while the particles stay within their skin)
        domain_->updateHalos(ps_);
        cells_.build(ps_.x, ps_.size(), R, ps_.ranges);
        samplingHalos_ = true;
    }
    else if (box_.any())
    {
        makePeriodicHalos(ps_, box_, R);
        cells_.build(ps_.x, ps_.size(), R, ps_.ranges);
    }
    else if (reorder)
    {
        cells_.markSorted();
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::updateState()
{
    const equationOfState& eos = settings_.eos();
    const label n = ps_.nOwned;
    std::vector<double>& V = ps_.scalarField("V");
    #pragma omp parallel
    {
        label b, e;
        ps_.ranges.range(n, b, e);
        eos.correct(ps_.rho.data(), ps_.p.data(), b, e);
        for (label i = b; i < e; ++i)
        {
            if (ps_.type[i] == fluidParticle) ps_.Uw[i] = ps_.U[i];
            // Volumes once per evaluation, not a division per pair
            V[i] = ps_.m[i]/ps_.rho[i];
        }
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::passes(const bool rates)
{
    const evaluationState<D> s
    {
        ps_, h_, dx_, settings_.eos().c0(), settings_.eos().rho0(),
        gravityNow(), settings_.walls().evolvesDensity()
    };
    const schemeModels mod(settings_.models());
    evaluatePasses<D>
    (
        gatheredKernel<D>
        (
            settings_.kern(), h_, settings_.mixedPrecision()
        ),
        mod, s, cells_, rates
    );
}


template<int D>
void Foam::SPH::sphSystemD<D>::evaluate()
{
    updateNeighbours();
    passes(true);
    // (buffer particles: values imposed, not integrated)
    openBoundaries_.zeroRates(ps_);
}


template<int D>
Foam::label Foam::SPH::sphSystemD<D>::checkState(bool& anyBad) const
{
    const double rho0 = settings_.eos().rho0();
    const double maxVar = settings_.maxDensityVariation();
    const label n = ps_.nOwned;
    // The first bad particle (lowest index), as the serial scan would give
    label first = n;
    #pragma omp parallel reduction(min: first)
    {
        label b, e;
        ps_.ranges.range(n, b, e);
        for (label i = b; i < e; ++i)
        {
            bool ok = std::isfinite(ps_.rho[i])
                && std::abs(ps_.rho[i]/rho0 - 1) <= maxVar;
            for (int d = 0; d < D; ++d)
            {
                ok = ok
                 && std::isfinite(ps_.x[i][d]) && std::isfinite(ps_.U[i][d]);
            }
            if (!ok) first = std::min(first, i);
        }
    }
    anyBad = first < n;
    if (domain_) reduce(anyBad, orOp<bool>());
    return first < n ? first : -1;
}


template<int D>
void Foam::SPH::sphSystemD<D>::startParallel()
{
    const char* missing =
        movingWalls_.names().size()
      ? "moving walls and floating bodies (entry 'movingWalls')"
      : openBoundaries_.active()
      ? "open boundaries (entry 'openBoundaries')"
      : nullptr;
    if (missing)
    {
        FatalIOErrorInFunction(dict_)
            << "A parallel run does not have " << missing << " yet:"
            << " run this case in serial" << exit(FatalIOError);
    }
    domain_.reset
    (
        new parallelDomain<D>
        (
            runTime_, box_, settings_.kern().support(h_), dx_
        )
    );
    domain_->decompose(ps_);
    const label moved = domain_->migrate(ps_);
    Info<< "Parallel run on " << Pstream::nProcs() << " ranks: a lattice of "
        << domain_->nCells() << " cells of side (";
    for (int d = 0; d < D; ++d) Info<< (d ? " " : "") << domain_->side()[d];
    Info<< "), decomposed with their particle counts; " << moved
        << " particles moved to their cells' ranks; the largest rank holds "
        << 100*parallelDomain<D>::imbalance(ps_.nOwned)
        << " % more than the mean" << endl;
}


template<int D>
void Foam::SPH::sphSystemD<D>::wallGuard()
{
    const schemeModels mod(settings_.models());
    wallGuardPass<D>
    (
        gatheredKernel<D>(settings_.kern(), h_), mod, ps_, cells_, dx_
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
        nOut += box_.outside(ps_.x[i]);
    }
    if (nOut)
    {
        std::vector<bool> keep(n, true);
        for (label i = 0; i < n; ++i) keep[i] = !box_.outside(ps_.x[i]);
        ps_.compact(keep);
    }
    // (a parallel run: over every rank, each calling the same reductions)
    if (domain_) reduce(nOut, sumOp<label>());
    // (the owned particles changed: the halo lists are made again)
    if (nOut && domain_) domain_->migrate(ps_);
    if (nOut)
    {
        monitor_.removed(nOut);
        const label nFluidAll =
            domain_ ? returnReduce(ps_.nFluid(), sumOp<label>()) : ps_.nFluid();
        if (nFluidAll == 0)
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
std::vector<Foam::SPH::sphSystem::bodyReport>
Foam::SPH::sphSystemD<D>::bodies() const
{
    std::vector<bodyReport> out;
    const wordList& names = movingWalls_.names();
    forAll(names, k)
    {
        const bodyMotion& m = movingWalls_.motion(k);
        const bodyMotion::rigidState s
        (
            m.state(runTime_.value(), runTime_.deltaTValue(), runTime_.startTime().value())
        );
        bodyReport b;
        b.name = names[k];
        b.motion = m.type();
        b.centre = s.origin + s.d;
        b.R = s.R;
        b.velocity = s.v;
        b.omega = s.omega;
        sampling_.bodyForce(k, b.centre, b.force, b.moment);
        if (D == 2)
        {
            b.force.z() = 0;
            b.moment.x() = 0;
            b.moment.y() = 0;
        }
        out.push_back(b);
    }
    return out;
}


template<int D>
std::vector<Foam::SPH::sphSystem::openBoundaryReport>
Foam::SPH::sphSystemD<D>::openBoundaries(scalar& domainMass) const
{
    std::vector<openBoundaryReport> out;
    const labelList n(openBoundaries_.counts(ps_, domainMass));
    forAll(n, k)
    {
        out.push_back
        (
            openBoundaryReport
            {
                openBoundaries_.names()[k], openBoundaries_.boundary(k).type(),
                openBoundaries_.massIn()[k], n[k]
            }
        );
    }
    return out;
}


template<int D>
void Foam::SPH::sphSystemD<D>::predictFloating(const scalar dt)
{
    const labelList& bodies = movingWalls_.floating();
    if (bodies.empty()) return;
    floatingBackup_ = movingWalls_.floatingState();
    for (const label k : bodies) movingWalls_.motion(k).predict(dt);
}


template<int D>
void Foam::SPH::sphSystemD<D>::floatingForces()
{
    const labelList& bodies = movingWalls_.floating();
    floatingForce_.setSize(bodies.size());
    floatingMoment_.setSize(bodies.size());
    forAll(bodies, b)
    {
        // (the evaluation's own cell list: no second one per step)
        sampling_.bodyForce
        (
            bodies[b], movingWalls_.motion(bodies[b]).centreOfRotation(),
            floatingForce_[b], floatingMoment_[b], &cells_
        );
    }
    if (contact_)
    {
        List<point> centres(bodies.size());
        forAll(bodies, b)
        {
            centres[b] = movingWalls_.motion(bodies[b]).centreOfRotation();
        }
        contact_->add(ps_, cells_, centres, floatingForce_, floatingMoment_);
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::correctFloating(const scalar dt)
{
    const vector g(settings_.gravityAt(runTime_.value()));
    const labelList& bodies = movingWalls_.floating();
    forAll(bodies, i)
    {
        bodyMotion& b = movingWalls_.motion(bodies[i]);
        if (dt == 0 && !b.needsStartForces()) continue;
        vector F(floatingForce_[i]), M(floatingMoment_[i]);
        vector W(b.mass()*g);
        if (D == 2)
        {
            F.z() = 0;
            M.x() = 0;
            M.y() = 0;
            W.z() = 0;
        }
        b.correct(F + W, M, dt);
    }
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
    if (domain_) reduce(umax, maxOp<double>());
    return std::sqrt(umax);
}


template<int D>
void Foam::SPH::sphSystemD<D>::updateMaxima()
{
    const std::vector<vec>& a = ps_.vectorField("dUdt");
    double u2 = 0, a2 = 0;
    #pragma omp parallel reduction(max: u2, a2)
    {
        label b, e;
        ps_.ranges.range(ps_.nOwned, b, e);
        for (label i = b; i < e; ++i)
        {
            if (ps_.type[i] == fluidParticle)
            {
                u2 = std::max(u2, magSqr(ps_.U[i]));
                a2 = std::max(a2, magSqr(a[i]));
            }
        }
    }
    if (domain_)
    {
        reduce(u2, maxOp<double>());
        reduce(a2, maxOp<double>());
    }
    umax_ = std::sqrt(u2);
    amax_ = std::sqrt(a2);
    wallSpeed_ = movingWalls_.maxSpeed(ps_);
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
    if (Pstream::parRun()) startParallel();
    // The bodies of the moving walls, placed at the start time
    movingWalls_.initialise
    (
        runTime_, settings_.cloudName(), ps_, box_, runTime_.value(),
        runTime_.endTime().value(), dx_
    );
    if
    (
        movingWalls_.floating().size()
     && settings_.scheme().type() != "kickDriftKick"
    )
    {
        FatalIOErrorInFunction(settings_.scheme().dict())
            << "Floating bodies need timeScheme kickDriftKick (a body is"
            << " advanced once per step, to the time of the scheme's one"
            << " evaluation); found " << settings_.scheme().type()
            << exit(FatalIOError);
    }
    const bool buffersRead = openBoundaries_.initialise
    (
        runTime_, settings_.cloudName(), ps_, box_, runTime_.value(),
        runTime_.endTime().value()
    );
    if (openBoundaries_.active() && settings_.summationDensity())
    {
        FatalIOErrorInFunction(dict_)
            << "Open boundaries need densityEquation continuity: with"
            << " summation the buffer particles' density, and so the"
            << " outlet's pressure, would be the kernel sum's, not the"
            << " imposed one" << exit(FatalIOError);
    }
    if (movingWalls_.floating().size())
    {
        contact_.reset
        (
            new bodyContact<D>
            (
                movingWalls_, settings_.kern(), h_,
                dx_, settings_.eos().rho0(), settings_.eos().c0()
            )
        );
    }

    monitor_.setThreads
    (
        ps_.nOwned, settings_.minParticlesPerThread(), settings_.adaptThreads()
    );
    {
        label nAll = ps_.nOwned, nFluidAll = ps_.nFluid();
        if (domain_)
        {
            reduce(nAll, sumOp<label>());
            reduce(nFluidAll, sumOp<label>());
        }
        Info<< "SPH system: " << D << "D, " << nAll << " particles ("
            << nFluidAll << " fluid, " << nAll - nFluidAll << " wall)" << nl;
    }
    settings_.describe(monitor_.nThreads(), monitor_.maxThreads());
    if (damping_.active())
    {
        Info<< "    damping zones " << flatOutput(damping_.names()) << nl;
    }

    // Rates of the initial state (the kickDriftKick scheme needs them)
    if (ratesFromRestart_)
    {
        updateNeighbours();
        passes(false);
        Info<< "    rates of the last step read from the restart time" << endl;
    }
    else
    {
        evaluate();
        if (openBoundaries_.active() && !buffersRead)
        {
            // The buffers' values of the start, and the rates with them
            openBoundaries_.impose
            (
                ps_, cells_, settings_.kern(), h_, settings_.eos(),
                runTime_.value(), 0
            );
            evaluate();
        }
    }

    // The floating bodies' accelerations of the start
    if (movingWalls_.floating().size())
    {
        floatingForces();
        correctFloating(0);
    }
    updateMaxima();
    monitor_.start(sampling_.fluidMass());
}


template<int D>
Foam::scalar Foam::SPH::sphSystemD<D>::stableDeltaT() const
{
    const double c0 = settings_.eos().c0();
    double dt = settings_.maxCo()*h_/(c0 + std::max(umax_, wallSpeed_));
    dt = std::min(dt, settings_.viscosity().maxDeltaT(h_));
    if (contact_) dt = std::min(dt, contact_->maxDeltaT());
    if (amax_ > 0)
    {
        dt = std::min(dt, 0.25*std::sqrt(h_/amax_));
    }
    return std::min(dt, settings_.maxDeltaT());
}


template<int D>
void Foam::SPH::sphSystemD<D>::evolve()
{
    const scalar dt = runTime_.deltaTValue();

    // Each particle to the rank of its cell (and the cells decomposed
    // again when the ranks' loads have drifted apart) when the halo lists
    // near the end of their skin, and before a write (the positions
    // wrapped into a periodic domain)
    if (domain_)
    {
        domain_->update(ps_, runTime_.timeIndex(), runTime_.writeTime());
    }

    backup_.take
    (
        ps_, runTime_.value() - dt, runTime_.timeIndex() - 1,
        settings_.scheme().ratesInState()
    );
    if (openBoundaries_.active()) openBoundaryBackup_ = openBoundaries_.state();

    // The floating bodies placed at the end of the step; each evaluation
    // at its stage time t0 + f dt with the moving walls there
    predictFloating(dt);
    const scalar t0 = runTime_.value() - dt;
    settings_.scheme().step
    (
        ps_,
        [this, t0, dt](const scalar f)
        {
            movingWalls_.move(ps_, t0 + f*dt, dt);
            evaluate();
            // (floating bodies: kickDriftKick, one evaluation, at f = 1)
            if (movingWalls_.floating().size()) floatingForces();
        },
        dt,
        settings_.walls().evolvesDensity()
    );
    // The floating bodies' closing kick with the forces at the end; a
    // scheme whose last evaluation is before the end (predictorCorrector):
    // the positions and velocities of the end.  The viscous velocities
    // stay those of the last evaluation
    correctFloating(dt);
    movingWalls_.move(ps_, t0 + dt, dt, false);
    if (settings_.shifting().needsKernelSums())
    {
        const shiftingStep step
        {
            dt, h_, dx_,
            settings_.shifting().globalVelocity() ? maxSpeed() : 0,
            settings_.eos().rho0(), settings_.eos().c0()
        };
        // (buffer particles move with their imposed velocity only)
        const auto held(openBoundaries_.hold(ps_));
        settings_.shifting().shift(ps_, step);
        openBoundaries_.release(ps_, held);
    }
    // The buffers' values of the end of the step (the cell list of its
    // evaluation: a shift moves a particle by a tenth of dx at most)
    openBoundaries_.impose
    (
        ps_, cells_, settings_.kern(), h_, settings_.eos(), runTime_.value(),
        dt
    );
    damping_.apply(ps_, dt);

    monitor_.stepDone
    (
        domain_ ? returnReduce(ps_.nFluid(), sumOp<label>()) : ps_.nFluid()
    );

    bool anyBad = false;
    const label bad = checkState(anyBad);
    if (anyBad)
    {
        particleSet<D> lastGood(backup_.state(ps_));
        const string where
        (
            particleStateIO<D>(runTime_, settings_, dict_, ps_).keepLastGood
            (
                lastGood, zPlane_, backup_.time(), backup_.timeIndex(), dt,
                startTimeName_, lastWriteIndex_, floatingBackup_,
                openBoundaryBackup_
            )
        );
        // The particle that failed: this rank's, else that of the lowest
        // rank that has one (every rank stops with the same message)
        List<string> failed(Pstream::nProcs());
        if (bad >= 0)
        {
            OStringStream os;
            os  << "particle " << ps_.id[bad] << " has rho = " << ps_.rho[bad]
                << ", U = (" << ps_.U[bad][0] << " " << ps_.U[bad][1]
                << "...), x = (" << ps_.x[bad][0] << " " << ps_.x[bad][1]
                << "...)";
            failed[Pstream::myProcNo()] = os.str();
        }
        if (domain_)
        {
            Pstream::gatherList(failed);
            Pstream::scatterList(failed);
        }
        string which;
        forAll(failed, p)
        {
            if (which.empty()) which = failed[p];
        }
        FatalErrorInFunction
            << "Blow-up at step " << runTime_.timeIndex()
            << " (time " << runTime_.value() << "): " << which.c_str() << nl
            << "    The last good state (time " << backup_.time()
            << ") " << where.c_str() << nl
            << "    Reduce maxCo or check the speed of sound." << nl
            << exit(FatalError);
    }

    wallGuard();
    removeEscaped();
    openBoundaries_.exchange(ps_);

    updateMaxima();
    monitor_.checkMach(umax_/settings_.eos().c0());

    // (the halos of the end of the step are made when sampled)
    samplingHalos_ = false;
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
        runTime_.deltaTValue(),
        movingWalls_.floatingState(),
        openBoundaries_.state()
    );
    lastWriteIndex_ = runTime_.timeIndex();
    Info<< "Wrote "
        << (domain_ ? returnReduce(ps_.nOwned, sumOp<label>()) : ps_.nOwned)
        << " particles to " << runTime_.timeName()
        << (domain_ ? " (processor directories)" : "") << endl;

    if (settings_.writeVTK())
    {
        // Converted from the committed time directory, as sphToVTK does
        vtkCloudWriter::writeTime
        (
            runTime_, settings_.cloudName(), settings_.vtkAscii()
        );
    }
}


template<int D>
void Foam::SPH::sphSystemD<D>::report(const bool force)
{
    if (!monitor_.due(force)) return;

    double rmin = GREAT, rmax = -GREAT;
    for (label i = 0; i < ps_.nOwned; ++i)
    {
        if (ps_.type[i] == fluidParticle)
        {
            rmin = std::min(rmin, ps_.rho[i]);
            rmax = std::max(rmax, ps_.rho[i]);
        }
    }
    label nAll = ps_.nOwned;
    label guarded = settings_.walls().guardCorrections();
    if (domain_)
    {
        reduce(rmin, minOp<double>());
        reduce(rmax, maxOp<double>());
        reduce(nAll, sumOp<label>());
        reduce(guarded, sumOp<label>());
    }
    monitor_.report
    (
        runMonitor::snapshot
        {
            nAll, umax_, settings_.eos().c0(), rmin, rmax,
            guarded, force ? sampling_.fluidMass() : 0
        },
        force
    );
    if (domain_)
    {
        Info<< "    ranks " << Pstream::nProcs() << ": the largest holds "
            << 100*parallelDomain<D>::imbalance(ps_.nOwned)
            << " % more particles than the mean" << endl;
        if (force) domain_->report(monitor_.steps(), monitor_.wallTime());
    }
    if (openBoundaries_.active())
    {
        scalar domainMass;
        const labelList n(openBoundaries_.counts(ps_, domainMass));
        Info<< "    open boundaries: " << openBoundaries_.created()
            << " particles made, " << openBoundaries_.deleted()
            << " deleted; buffers";
        forAll(n, k)
        {
            Info<< ' ' << openBoundaries_.names()[k] << ' ' << n[k];
        }
        Info<< "; mass in the domain " << domainMass << endl;
    }
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::sphSystemD<2>;
template class Foam::SPH::sphSystemD<3>;

// ************************************************************************* //
