// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "movingWalls.H"
#include "sphPoint.H"
#include "cloudIO.H"
#include "dictionaryCheck.H"
#include "labelField.H"
#include "wallSpin.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::SPH::movingWalls::bodyField("body");
const Foam::word Foam::SPH::movingWalls::referenceField("xBody");
const Foam::word Foam::SPH::movingWalls::accelerationField("aWall");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::movingWalls::movingWalls
(
    const dictionary& sphDict,
    const label dim,
    const fileName& caseDir
)
:
    sphDict_(sphDict),
    tStart_(0)
{
    if (!sphDict.found("movingWalls")) return;
    // (floating_ is filled below, after each body is read)
    dictionaryCheck::mustBeDict(sphDict, "movingWalls");
    const dictionary& walls = sphDict.subDict("movingWalls");
    for (const entry& e : walls)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(walls)
                << "Entry '" << e.keyword() << "' of movingWalls is not a"
                << " dictionary: give each moving wall as"
                << " name { type prescribed; shape {...}; ... }"
                << exit(FatalIOError);
        }
        const dictionary& bd = e.dict();
        names_.append(e.keyword());
        motions_.append(bodyMotion::New(e.keyword(), bd, dim));
        dictionaryCheck::mustBeDict(bd, "shape");
        shapes_.append
        (
            shape::New(e.keyword(), bd.subDict("shape"), dim, caseDir)
        );
        if (motions_.last().floats()) floating_.append(motions_.size() - 1);
    }
    if (names_.empty())
    {
        FatalIOErrorInFunction(walls)
            << "movingWalls holds no wall: give one sub-dictionary per"
            << " moving wall, or remove the entry" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::movingWalls::initialise
(
    const Time& runTime,
    const word& cloudName,
    particleSet<D>& ps,
    const periodicBox<D>& box,
    const scalar t0,
    const scalar tEnd,
    const scalar dx
)
{
    typedef Vec<D> vec;
    if (!active()) return;
    tStart_ = t0;
    const label n = ps.nOwned;
    const label nBodies = motions_.size();
    std::vector<double>& body = ps.addScalar(bodyField);
    std::vector<vec>& X = ps.addVector(referenceField);
    ps.addVector(accelerationField);
    if (D == 2) ps.addScalar(wallSpinField());
    else ps.addVector(wallSpinField());

    const word instance(runTime.timeName());
    const fileName file
    (
        runTime.path()/instance/cloudIO::cloudDir(cloudName)/bodyField
    );
    labelField b;
    if (cloudIO::readField(runTime, instance, cloudName, bodyField, b, n, false))
    {
        for (label i = 0; i < n; ++i)
        {
            const bool wall = ps.type[i] == wallParticle;
            if (b[i] < -1 || b[i] >= nBodies || (b[i] >= 0 && !wall))
            {
                FatalIOErrorInFunction(sphDict_)
                    << "Field " << file << ": particle " << i << " (a "
                    << (wall ? "wall" : "fluid") << " particle) has body "
                    << b[i] << ", but movingWalls has " << nBodies
                    << " wall(s) " << flatOutput(names_) << " (indices 0 to "
                    << nBodies - 1 << " for wall particles, -1 for the rest)"
                    << exit(FatalIOError);
            }
            body[i] = b[i];
        }
        Info<< "Moving walls: the wall particles' bodies read from " << file
            << endl;
    }
    else
    {
        // Selected by the shapes (the start time of a set-up)
        for (label i = 0; i < n; ++i)
        {
            body[i] = -1;
            if (ps.type[i] != wallParticle) continue;
            const point p(toPoint(ps.x[i]));
            for (label k = 0; k < nBodies; ++k)
            {
                if (!shapes_[k].inside(p)) continue;
                if (body[i] >= 0)
                {
                    FatalIOErrorInFunction(motions_[k].dict())
                        << "Wall particle " << ps.id[i] << " at " << p
                        << " is inside the shapes of the moving walls '"
                        << names_[label(body[i])] << "' and '" << names_[k]
                        << "': a wall particle belongs to one body"
                        << exit(FatalIOError);
                }
                body[i] = k;
            }
        }
    }

    const labelList count(counts(ps));
    forAll(count, k)
    {
        if (count[k] == 0)
        {
            FatalIOErrorInFunction(motions_[k].dict())
                << "The moving wall '" << names_[k] << "' has no wall"
                << " particle inside its shape (its shape's bounds: "
                << shapes_[k].bounds() << ")" << exit(FatalIOError);
        }
        if (motions_[k].floats())
        {
            List<point> pts(count[k]);
            label m = 0;
            for (label i = 0; i < n; ++i)
            {
                if (label(body[i]) == k) pts[m++] = toPoint(ps.x[i]);
            }
            motions_[k].start(runTime, pts, std::pow(dx, D), dx);
        }
        else
        {
            motions_[k].checkTimes(t0, tEnd);
        }
    }

    // Reference positions from those of the start time
    for (label k = 0; k < nBodies; ++k)
    {
        const bodyMotion::rigidState s(motions_[k].state(t0, 0, t0));
        for (label i = 0; i < n; ++i)
        {
            if (label(body[i]) == k)
            {
                X[i] = toVec<D>(s.reference(toPoint(ps.x[i])));
            }
        }
    }

    // No wall particle leaves the domain during the run
    const label nSamples = 1000;
    for (label k = 0; k < nBodies; ++k)
    {
        // (a floating body's path is not known before the run)
        for (label m = 0; m <= (motions_[k].floats() ? -1 : nSamples); ++m)
        {
            const scalar t = t0 + (tEnd - t0)*m/nSamples;
            const bodyMotion::rigidState s(motions_[k].state(t, 0, t0));
            label out = -1;
            #pragma omp parallel for schedule(static) reduction(max: out)
            for (label i = 0; i < n; ++i)
            {
                if
                (
                    label(body[i]) == k
                 && box.outside(toVec<D>(s.position(toPoint(X[i]))))
                )
                {
                    out = std::max(out, i);
                }
            }
            if (out >= 0)
            {
                FatalIOErrorInFunction(motions_[k].dict())
                    << "The moving wall '" << names_[k] << "' takes its"
                    << " particle " << ps.id[out] << " to "
                    << s.position(toPoint(X[out])) << " at t = " << t
                    << ", outside the domain (entry 'domain' of "
                    << sphDict_.name() << "), where it would be removed:"
                    << " enlarge the domain or change the motion"
                    << exit(FatalIOError);
            }
        }
        Info<< "Moving wall " << names_[k] << ": " << count[k]
            << " wall particles, " << motions_[k].type() << " motion" << nl;
    }

    move(ps, t0, runTime.deltaTValue());
}


template<int D>
void Foam::SPH::movingWalls::move
(
    particleSet<D>& ps,
    const scalar t,
    const scalar e,
    const bool forEvaluation
) const
{
    typedef Vec<D> vec;
    if (!active()) return;
    const label nBodies = motions_.size();
    std::vector<bodyMotion::rigidState> states(nBodies);
    for (label k = 0; k < nBodies; ++k)
    {
        states[k] = motions_[k].state(t, e, tStart_);
    }
    const std::vector<double>& body = ps.scalarField(bodyField);
    const std::vector<vec>& X = ps.vectorField(referenceField);
    std::vector<vec>& aw = ps.vectorField(accelerationField);
    double* spin = const_cast<double*>(wallSpinData<D>(ps));
    const label n = ps.nOwned;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label k = label(body[i]);
        if (k < 0) continue;
        const bodyMotion::rigidState& s = states[k];
        const point x(s.position(toPoint(X[i])));
        ps.x[i] = toVec<D>(x);
        ps.U[i] = toVec<D>(s.velocity(x));
        if (forEvaluation) ps.Uw[i] = ps.U[i];
        aw[i] = toVec<D>(s.acceleration(x));
        if (D == 2) spin[i] = s.omega.z();
        else for (int d = 0; d < 3; ++d) spin[3*i + d] = s.omega[d];
    }
}


Foam::dictionary Foam::SPH::movingWalls::floatingState() const
{
    dictionary d;
    for (const label k : floating_) motions_[k].writeState(d);
    return d;
}


template<int D>
Foam::scalar Foam::SPH::movingWalls::maxSpeed(const particleSet<D>& ps) const
{
    if (!active()) return 0;
    const std::vector<double>& body = ps.scalarField(bodyField);
    double u2 = 0;
    #pragma omp parallel for schedule(static) reduction(max: u2)
    for (label i = 0; i < ps.nOwned; ++i)
    {
        if (body[i] >= 0) u2 = std::max(u2, magSqr(ps.U[i]));
    }
    return std::sqrt(u2);
}


template<int D>
Foam::labelList Foam::SPH::movingWalls::counts(const particleSet<D>& ps) const
{
    labelList c(motions_.size(), 0);
    if (!active()) return c;
    const std::vector<double>& body = ps.scalarField(bodyField);
    for (label i = 0; i < ps.nOwned; ++i)
    {
        if (body[i] >= 0) ++c[label(body[i])];
    }
    return c;
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

#define makeMovingWalls(D)                                                     \
    template void Foam::SPH::movingWalls::initialise<D>                        \
    (                                                                          \
        const Time&, const word&, particleSet<D>&, const periodicBox<D>&,      \
        const scalar, const scalar, const scalar                               \
    );                                                                         \
    template void Foam::SPH::movingWalls::move<D>                              \
    (                                                                          \
        particleSet<D>&, const scalar, const scalar, const bool                \
    ) const;                                                                   \
    template Foam::scalar Foam::SPH::movingWalls::maxSpeed<D>                  \
    (                                                                          \
        const particleSet<D>&                                                  \
    ) const;                                                                   \
    template Foam::labelList Foam::SPH::movingWalls::counts<D>                 \
    (                                                                          \
        const particleSet<D>&                                                  \
    ) const;

makeMovingWalls(2)
makeMovingWalls(3)

// ************************************************************************* //
