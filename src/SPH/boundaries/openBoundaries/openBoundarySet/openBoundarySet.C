// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

#include "openBoundarySet.H"
#include "IFstream.H"
#include "sphPoint.H"
#include "cloudIO.H"
#include "setupChecks.H"
#include "dictionaryCheck.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::SPH::openBoundarySet::field("openBoundary");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::SPH::openBoundarySet::openBoundarySet
(
    const dictionary& sphDict,
    const label dim,
    const scalar dx,
    const scalar support
)
:
    sphDict_(sphDict),
    created_(0),
    deleted_(0)
{
    if (!sphDict.found("openBoundaries")) return;
    dictionaryCheck::mustBeDict(sphDict, "openBoundaries");
    const dictionary* dict = sphDict.findDict("openBoundaries");
    setupChecks::allSubDicts(*dict, "open boundary");
    for (const entry& e : *dict)
    {
        names_.append(e.keyword());
        bounds_.append(openBoundary::New(e.keyword(), e.dict(), dim, dx, support));
    }
    massIn_.setSize(bounds_.size(), 0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
bool Foam::SPH::openBoundarySet::initialise
(
    const Time& runTime,
    const word& cloudName,
    particleSet<D>& ps,
    const periodicBox<D>& box,
    const scalar t0,
    const scalar tEnd
)
{
    if (!active()) return false;
    const dictionary& obDict = sphDict_.subDict("openBoundaries");
    const label n = ps.nOwned;
    std::vector<double>& flag = ps.addScalar(field);

    forAll(bounds_, k)
    {
        const openBoundary& b = bounds_[k];
        b.checkTimes(t0, tEnd);
        // The plane and the buffer's back inside the domain (particles made
        // there would be removed as lost)
        for (const scalar s : {0.0, -b.thickness()})
        {
            const point x(b.origin() + s*b.normal());
            if (box.outside(toVec<D>(x)))
            {
                FatalIOErrorInFunction(b.dict())
                    << "The open boundary '" << b.name() << "' "
                    << (s == 0 ? "has its plane" : "has the back of its buffer")
                    << " at " << x << ", outside the domain (domain in "
                    << sphDict_.name() << "): move 'origin' or the domain"
                    << exit(FatalIOError);
            }
        }
    }

    // A restart: the field written with the particles
    const word instance(runTime.timeName());
    labelField f;
    const bool restart =
        cloudIO::readField(runTime, instance, cloudName, field, f, n, false);
    if (restart)
    {
        // The models' own states (a non-reflecting outlet's invariants)
        const fileName stateFile
        (
            runTime.path()/instance/"uniform"/"sphOpenBoundaries"
        );
        if (isFile(stateFile))
        {
            IFstream is(stateFile);
            const dictionary all(is);
            forAll(bounds_, k)
            {
                if (all.found(names_[k]))
                {
                    bounds_[k].readState(all.subDict(names_[k]));
                }
            }
        }
        for (label i = 0; i < n; ++i)
        {
            flag[i] = f[i];
            if (f[i] < -1 || f[i] >= bounds_.size())
            {
                FatalIOErrorInFunction(obDict)
                    << "The field " << field << " of time " << instance
                    << " gives particle " << i << " the open boundary "
                    << f[i] << "; there are " << bounds_.size()
                    << exit(FatalIOError);
            }
        }
    }
    else
    {
        for (label i = 0; i < n; ++i)
        {
            flag[i] = -1;
            if (ps.type[i] != fluidParticle) continue;
            const point x(toPoint<D>(ps.x[i]));
            forAll(bounds_, k)
            {
                if (!bounds_[k].inBuffer(x)) continue;
                if (flag[i] >= 0)
                {
                    FatalIOErrorInFunction(obDict)
                        << "The fluid particle at " << x << " lies in the"
                        << " buffers of the open boundaries '"
                        << names_[label(flag[i])] << "' and '" << names_[k]
                        << "': buffers may not overlap" << exit(FatalIOError);
                }
                flag[i] = k;
            }
        }
    }

    // Fluid in (inflow) or next to (outflow) every buffer
    forAll(bounds_, k)
    {
        const openBoundary& b = bounds_[k];
        label nBuffer = 0, nNear = 0;
        for (label i = 0; i < n; ++i)
        {
            if (ps.type[i] != fluidParticle) continue;
            if (label(flag[i]) == k) ++nBuffer;
            const point x(toPoint<D>(ps.x[i]));
            const scalar s = b.distance(x);
            if (flag[i] < 0 && s >= 0 && s < b.thickness() && b.across(x)) ++nNear;
        }
        if (nBuffer == 0 && (b.inflow() || nNear == 0))
        {
            FatalIOErrorInFunction(b.dict())
                << "The open boundary '" << b.name() << "' has no fluid"
                << " particle in its buffer (" << b.thickness() << " m behind"
                << " the plane through " << b.origin() << " with the normal "
                << b.normal() << ")" << (b.inflow() ? "" : " nor next to it")
                << ": fill the buffer with fluid (the fluid region of"
                << " sphSetParticles covers it) or move the plane"
                << exit(FatalIOError);
        }
        Info<< "Open boundary " << b.name() << " (" << b.type() << "): "
            << nBuffer << " buffer particles, " << b.thickness()
            << " m thick" << endl;
    }
    return restart;
}


template<int D>
void Foam::SPH::openBoundarySet::zeroRates(particleSet<D>& ps) const
{
    if (!active()) return;
    const std::vector<double>& flag = ps.scalarField(field);
    std::vector<Vec<D>>& a = ps.vectorField("dUdt");
    std::vector<double>& dr = ps.scalarField("dRhodt");
    const label n = ps.nOwned;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (flag[i] >= 0)
        {
            a[i] = Vec<D>::zero();
            dr[i] = 0;
        }
    }
}


template<int D>
void Foam::SPH::openBoundarySet::impose
(
    particleSet<D>& ps,
    const cellList<D>& cells,
    const kernel& kern,
    const scalar h,
    const equationOfState& eos,
    const scalar t,
    const scalar dt
)
{
    if (!active()) return;
    typedef Vec<D> vec;
    typedef Eigen::Matrix<double, D + 1, D + 1> matrix;
    typedef Eigen::Matrix<double, D + 1, D + 1> rhs;   // p and U's D parts
    const std::vector<double>& flag = ps.scalarField(field);
    const label n = ps.nOwned;

    std::vector<label> buffer;
    for (label i = 0; i < n; ++i)
    {
        if (flag[i] >= 0) buffer.push_back(i);
    }
    const label nb = label(buffer.size());
    List<openBoundary::mirrorState> m(nb);

    #pragma omp parallel for schedule(dynamic, 32)
    for (label a = 0; a < nb; ++a)
    {
        const label i = buffer[a];
        const openBoundary& b = bounds_[label(flag[i])];
        const point xm(b.mirror(toPoint<D>(ps.x[i])));
        const vec xv(toVec<D>(xm));
        matrix A(matrix::Zero());
        rhs B(rhs::Zero());
        label nj = 0;
        // The range of the neighbours' values (p, U)
        Eigen::Matrix<double, 1, D + 1> lo, hi;
        lo.setConstant(GREAT);
        hi.setConstant(-GREAT);
        cells.forNeighbours
        (
            xv, ps.x,
            [&](const label j, const vec& rmj, const double r2)
            {
                if (ps.type[j] != fluidParticle || flag[j] >= 0) return;
                const double r = std::sqrt(r2);
                const double V = ps.m[j]/ps.rho[j];
                const double W = V*kern.W(r, h);
                // grad_m W(x_m - x_j) = W'(r) (x_m - x_j)/r
                const double F = r > 0 ? V*kern.dWdr(r, h)/r : 0;
                Eigen::Matrix<double, D + 1, 1> row, col;
                row(0) = W;
                col(0) = 1;
                for (int d = 0; d < D; ++d)
                {
                    row(d + 1) = F*rmj[d];
                    col(d + 1) = -rmj[d];          // x_j - x_m
                }
                A += row*col.transpose();
                Eigen::Matrix<double, D + 1, 1> f;
                f(0) = ps.p[j];
                for (int d = 0; d < D; ++d) f(d + 1) = ps.U[j][d];
                B += row*f.transpose();
                if (W > 0)
                {
                    lo = lo.cwiseMin(f.transpose());
                    hi = hi.cwiseMax(f.transpose());
                }
                ++nj;
            }
        );
        openBoundary::mirrorState& s = m[a];
        s.x = xm;
        s.p = 0;
        s.gradP = Zero;
        s.U = Zero;
        s.gradU = Zero;
        s.found = nj > 0;
        if (!nj) continue;
        Eigen::FullPivLU<matrix> lu(A);
        bool consistent =
            nj >= 2*D && lu.isInvertible() && lu.rcond() > 1e-6;
        rhs X;
        if (consistent)
        {
            // Bounded by the neighbours' values: where the fluid covers a
            // fraction of the support only (a corner of a wall and the
            // plane) the first-order fit extrapolates, and its noise
            // would set a buffer particle's density far from rho0
            X = lu.solve(B);
            consistent = (X.row(0).array() >= lo.array()).all()
                && (X.row(0).array() <= hi.array()).all();
        }
        if (consistent)
        {
            s.p = X(0, 0);
            for (int d = 0; d < D; ++d)
            {
                s.gradP[d] = X(d + 1, 0);
                s.U[d] = X(0, d + 1);
                for (int e = 0; e < D; ++e) s.gradU(d, e) = X(d + 1, e + 1);
            }
        }
        else
        {
            // Shepard: the first row's sums
            const double sW = A(0, 0);
            s.p = B(0, 0)/sW;
            for (int d = 0; d < D; ++d) s.U[d] = B(0, d + 1)/sW;
        }
    }

    // Each boundary's model on its particles
    forAll(bounds_, k)
    {
        DynamicList<label> idx;
        DynamicList<point> xs;
        DynamicList<openBoundary::mirrorState> ms;
        for (label a = 0; a < nb; ++a)
        {
            const label i = buffer[a];
            if (label(flag[i]) != k) continue;
            idx.append(i);
            xs.append(toPoint<D>(ps.x[i]));
            // No fluid near the mirror point (an empty domain next to an
            // outlet): the particle keeps its values
            ms.append(m[a]);
        }
        if (idx.empty()) continue;
        vectorField U(idx.size());
        scalarField p(idx.size());
        bounds_[k].impose(xs, t, dt, eos.rho0(), eos.c0(), ms, U, p);
        forAll(idx, a)
        {
            const label i = idx[a];
            if (!ms[a].found && !bounds_[k].inflow()) continue;
            ps.U[i] = toVec<D>(U[a]);
            ps.Uw[i] = ps.U[i];
            if (ms[a].found || !bounds_[k].inflow())
            {
                ps.p[i] = p[a];
                ps.rho[i] = eos.density(p[a]);
            }
        }
    }
}


template<int D>
std::vector<std::pair<Foam::label, std::array<double, 2*D + 1>>>
Foam::SPH::openBoundarySet::hold(const particleSet<D>& ps) const
{
    std::vector<std::pair<label, std::array<double, 2*D + 1>>> held;
    if (!active()) return held;
    const std::vector<double>& flag = ps.scalarField(field);
    for (label i = 0; i < ps.nOwned; ++i)
    {
        if (flag[i] < 0) continue;
        std::array<double, 2*D + 1> s;
        for (int d = 0; d < D; ++d)
        {
            s[d] = ps.x[i][d];
            s[D + d] = ps.U[i][d];
        }
        s[2*D] = ps.rho[i];
        held.push_back({i, s});
    }
    return held;
}


template<int D>
void Foam::SPH::openBoundarySet::release
(
    particleSet<D>& ps,
    const std::vector<std::pair<label, std::array<double, 2*D + 1>>>& held
) const
{
    for (const auto& h : held)
    {
        const label i = h.first;
        for (int d = 0; d < D; ++d)
        {
            ps.x[i][d] = h.second[d];
            ps.U[i][d] = h.second[D + d];
        }
        ps.rho[i] = h.second[2*D];
    }
}


template<int D>
void Foam::SPH::openBoundarySet::exchange(particleSet<D>& ps)
{
    if (!active()) return;
    ps.clearHalos();
    std::vector<double>& flag = ps.scalarField(field);
    const label n0 = ps.nOwned;
    std::vector<bool> keep(n0, true);

    const label deletedBefore = deleted_;

    // The particles to make: (source, boundary)
    std::vector<std::pair<label, label>> births;
    for (label i = 0; i < n0; ++i)
    {
        if (ps.type[i] != fluidParticle) continue;
        const point x(toPoint<D>(ps.x[i]));
        const label k = label(flag[i]);
        if (k >= 0)
        {
            const openBoundary& b = bounds_[k];
            const scalar s = b.distance(x);
            if (s >= 0)
            {
                // Into the domain: fluid, and at an inflow a new buffer
                // particle a buffer thickness behind
                flag[i] = -1;
                massIn_[k] += ps.m[i];
                if (b.inflow()) births.push_back({i, k});
            }
            else if (s < -b.thickness())
            {
                keep[i] = false;
                ++deleted_;
            }
        }
        else
        {
            forAll(bounds_, b)
            {
                if (bounds_[b].inBuffer(x))
                {
                    // Out of the domain: into an outflow's buffer; an
                    // inflow's buffer is a fixed pattern that makes a
                    // particle for each one that leaves it, and one more
                    // there would be made twice: deleted
                    massIn_[b] -= ps.m[i];
                    if (bounds_[b].inflow())
                    {
                        keep[i] = false;
                        ++deleted_;
                    }
                    else
                    {
                        flag[i] = b;
                    }
                    break;
                }
            }
        }
    }

    // (every field grows: no reference into one is kept across)
    label nextId = 0;
    if (!births.empty())
    {
        for (label i = 0; i < n0; ++i) nextId = std::max(nextId, ps.id[i] + 1);
    }
    for (const auto& bk : births)
    {
        const label i = bk.first;
        const openBoundary& b = bounds_[bk.second];
        const label e = ps.nOwned;
        ps.resize(e + 1);
        ps.copyEntry(e, i);
        ps.nOwned = e + 1;
        ps.x[e] = toVec<D>(toPoint<D>(ps.x[i]) - b.thickness()*b.normal());
        ps.id[e] = nextId++;
        ps.scalarField(field)[e] = bk.second;
        keep.push_back(true);
        ++created_;
    }
    // (most steps delete nothing: no reordering pass then)
    if (deleted_ > deletedBefore) ps.compact(keep);
}


template<int D>
Foam::labelList Foam::SPH::openBoundarySet::counts
(
    const particleSet<D>& ps,
    scalar& domainMass
) const
{
    labelList c(bounds_.size(), 0);
    domainMass = 0;
    const bool any = ps.hasScalar(field);
    for (label i = 0; i < ps.nOwned; ++i)
    {
        if (ps.type[i] != fluidParticle) continue;
        const label k = any ? label(ps.scalarField(field)[i]) : -1;
        if (k >= 0) ++c[k];
        else domainMass += ps.m[i];
    }
    return c;
}


Foam::dictionary Foam::SPH::openBoundarySet::state() const
{
    dictionary all;
    forAll(bounds_, k)
    {
        dictionary d;
        bounds_[k].writeState(d);
        if (!d.empty()) all.add(names_[k], d);
    }
    return all;
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

#define makeOpenBoundarySet(D)                                                 \
    template bool Foam::SPH::openBoundarySet::initialise<D>                    \
    (                                                                          \
        const Time&, const word&, particleSet<D>&, const periodicBox<D>&,      \
        const scalar, const scalar                                             \
    );                                                                         \
    template void Foam::SPH::openBoundarySet::zeroRates<D>                     \
    (                                                                          \
        particleSet<D>&                                                        \
    ) const;                                                                   \
    template void Foam::SPH::openBoundarySet::impose<D>                        \
    (                                                                          \
        particleSet<D>&, const cellList<D>&, const kernel&, const scalar,      \
        const equationOfState&, const scalar, const scalar                     \
    );                                                                         \
    template void Foam::SPH::openBoundarySet::exchange<D>(particleSet<D>&);    \
    template                                                                   \
    std::vector<std::pair<Foam::label, std::array<double, 2*D + 1>>>           \
    Foam::SPH::openBoundarySet::hold<D>(const particleSet<D>&) const;          \
    template void Foam::SPH::openBoundarySet::release<D>                       \
    (                                                                          \
        particleSet<D>&,                                                       \
        const std::vector<std::pair<label, std::array<double, 2*D + 1>>>&      \
    ) const;                                                                   \
    template Foam::labelList Foam::SPH::openBoundarySet::counts<D>             \
    (                                                                          \
        const particleSet<D>&, scalar&                                         \
    ) const;

makeOpenBoundarySet(2)
makeOpenBoundarySet(3)

// ************************************************************************* //
