// This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
#include "parallelDomain.H"
#include "decompositionMethod.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "PstreamReduceOps.H"
#include "ListOps.H"
#include <chrono>
#include <cmath>
#include <deque>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

double seconds()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<int D>
Foam::SPH::parallelDomain<D>::parallelDomain
(
    const Time& runTime,
    const periodicBox<D>& box,
    const double R,
    const double dx
)
:
    decompDict_
    (
        IOobject
        (
            "decomposeParDict", runTime.system(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    ),
    box_(box),
    R_(R),
    skin_(decompDict_.getOrDefault<scalar>("skin", 0.5*dx)),
    balanceThreshold_(decompDict_.getOrDefault<scalar>("balanceThreshold", 0.1)),
    wallWeight_(decompDict_.getOrDefault<scalar>("wallWeight", 1)),
    nCells_(1),
    scanMove_(0),
    listsValid_(false)
{
    const label nDomains = decompositionMethod::nDomains(decompDict_);
    if (nDomains != Pstream::nProcs())
    {
        FatalIOErrorInFunction(decompDict_)
            << "Entry 'numberOfSubdomains' " << nDomains << " of "
            << decompDict_.objectPath() << " does not match the "
            << Pstream::nProcs() << " ranks of the run (mpirun -np)"
            << exit(FatalIOError);
    }
    if (!(balanceThreshold_ >= 0) || !std::isfinite(balanceThreshold_))
    {
        FatalIOErrorInFunction(decompDict_)
            << "Entry 'balanceThreshold' must be 0 (never re-decompose) or"
            << " a positive fraction, found " << balanceThreshold_
            << exit(FatalIOError);
    }
    if (!(skin_ > 0) || !std::isfinite(skin_))
    {
        FatalIOErrorInFunction(decompDict_)
            << "Entry 'skin' must be a positive length [m] (the halo lists'"
            << " margin), found " << skin_ << exit(FatalIOError);
    }
    if (!(wallWeight_ > 0) || !std::isfinite(wallWeight_))
    {
        FatalIOErrorInFunction(decompDict_)
            << "Entry 'wallWeight' must be positive (a wall particle's load"
            << " against a fluid particle's), found " << wallWeight_
            << exit(FatalIOError);
    }
    const scalar cellSize =
        decompDict_.getOrDefault<scalar>("cellSize", 4*dx);
    if (!(cellSize > 0) || !std::isfinite(cellSize))
    {
        FatalIOErrorInFunction(decompDict_)
            << "Entry 'cellSize' must be a positive length [m], found "
            << cellSize << exit(FatalIOError);
    }
    // Cells of at least R + skin: a particle's halo ranks are those of the
    // 3^D cells around its own
    const double S = std::max(double(cellSize), R_ + skin_);
    for (int d = 0; d < D; ++d)
    {
        const double L = box_.length(d);
        n_[d] = std::max(label(1), label(std::floor(L/S)));
        side_[d] = L/n_[d];
        invSide_[d] = n_[d]/L;
        nCells_ *= n_[d];
    }
    owner_.setSize(nCells_, 0);
    sendIdx_.resize(Pstream::nProcs());
    send_.resize(Pstream::nProcs());
    recv_.resize(Pstream::nProcs());
    sendShift_.resize(Pstream::nProcs());
    recvStart_.assign(Pstream::nProcs(), 0);
    recvCount_.assign(Pstream::nProcs(), 0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<int D>
inline std::array<Foam::label, D>
Foam::SPH::parallelDomain<D>::cellIndices(const vec& x) const
{
    std::array<label, D> c;
    for (int d = 0; d < D; ++d)
    {
        label k = label(std::floor((x[d] - box_.lo[d])*invSide_[d]));
        if (box_.periodic[d])
        {
            k %= n_[d];
            if (k < 0) k += n_[d];
        }
        c[d] = std::min(std::max(k, label(0)), n_[d] - 1);
    }
    return c;
}


template<int D>
inline Foam::label Foam::SPH::parallelDomain<D>::flat
(
    const std::array<label, D>& c
) const
{
    label k = c[D - 1];
    for (int d = D - 2; d >= 0; --d) k = k*n_[d] + c[d];
    return k;
}


template<int D>
void Foam::SPH::parallelDomain<D>::makeTargets()
{
    const label me = Pstream::myProcNo();
    label nStencil = 1;
    for (int d = 0; d < D; ++d) nStencil *= 3;
    targetStart_.setSize(nCells_ + 1);
    targets_.clear();
    std::array<label, D> ci;
    std::vector<target> around;
    for (label c = 0; c < nCells_; ++c)
    {
        targetStart_[c] = label(targets_.size());
        around.clear();
        bool interior = true, nextToMine = owner_[c] == me;
        label cc = c;
        for (int d = 0; d < D; ++d) { ci[d] = cc % n_[d]; cc /= n_[d]; }
        for (label o = 0; o < nStencil; ++o)
        {
            label oo = o;
            std::array<label, D> cn;
            vec s = vec::zero();
            bool inside = true, zero = true;
            for (int d = 0; d < D; ++d)
            {
                cn[d] = ci[d] + oo % 3 - 1;
                oo /= 3;
                if (box_.periodic[d])
                {
                    if (cn[d] < 0) { cn[d] += n_[d]; s[d] = box_.length(d); }
                    else if (cn[d] >= n_[d]) { cn[d] -= n_[d]; s[d] = -box_.length(d); }
                }
                inside = inside && cn[d] >= 0 && cn[d] < n_[d];
                zero = zero && s[d] == 0;
            }
            if (!inside) continue;
            const label k = flat(cn);
            interior = interior && owner_[k] == me && zero;
            nextToMine = nextToMine || owner_[k] == me;
            around.push_back(target{k, owner_[k], s});
        }
        // (the whole stencil where any of it is another's or wraps: a
        // particle beyond a periodic face, not yet wrapped, has an image
        // for its own rank's cells too.  Another rank's cell holds this
        // rank's particles only next to its cells: they move less than the
        // skin, less than a cell, from their rank's cells)
        if (!interior && nextToMine)
        {
            targets_.insert(targets_.end(), around.begin(), around.end());
        }
    }
    targetStart_[nCells_] = label(targets_.size());
}


template<int D>
Foam::label Foam::SPH::parallelDomain<D>::ownerOf(const vec& x) const
{
    return owner_[flat(cellIndices(x))];
}


template<int D>
Foam::label Foam::SPH::parallelDomain<D>::recordSize
(
    const particleSet<D>& ps
)
{
    return 3*D + 5 + label(ps.scalars.size()) + D*label(ps.vectors.size());
}


template<int D>
Foam::SPH::parallelDomain<D>::fieldTable::fieldTable(particleSet<D>& ps)
{
    for (auto& f : ps.scalars) scalars.push_back(f.second.data());
    for (auto& f : ps.vectors) vectors.push_back(f.second.data());
}


template<int D>
void Foam::SPH::parallelDomain<D>::pack
(
    const particleSet<D>& ps,
    const fieldTable& f,
    const label i,
    const vec& shift,
    double* r
)
{
    for (int d = 0; d < D; ++d) *r++ = ps.x[i][d] + shift[d];
    for (int d = 0; d < D; ++d) *r++ = ps.U[i][d];
    for (int d = 0; d < D; ++d) *r++ = ps.Uw[i][d];
    *r++ = ps.rho[i];
    *r++ = ps.p[i];
    *r++ = ps.m[i];
    *r++ = ps.type[i];
    *r++ = ps.id[i];
    for (const double* s : f.scalars) *r++ = s[i];
    for (const vec* v : f.vectors)
    {
        for (int d = 0; d < D; ++d) *r++ = v[i][d];
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::unpack
(
    particleSet<D>& ps,
    const fieldTable& f,
    const label k,
    const double* r
)
{
    for (int d = 0; d < D; ++d) ps.x[k][d] = *r++;
    for (int d = 0; d < D; ++d) ps.U[k][d] = *r++;
    for (int d = 0; d < D; ++d) ps.Uw[k][d] = *r++;
    ps.rho[k] = *r++;
    ps.p[k] = *r++;
    ps.m[k] = *r++;
    ps.type[k] = std::uint8_t(*r++);
    ps.id[k] = label(*r++);
    for (double* s : f.scalars) s[k] = *r++;
    for (vec* v : f.vectors)
    {
        for (int d = 0; d < D; ++d) v[k][d] = *r++;
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::removeOwned
(
    particleSet<D>& ps,
    const std::vector<bool>& keep
)
{
    ps.clearHalos();
    label n = ps.nOwned;
    for (label i = 0; i < n; ++i)
    {
        if (keep[i]) continue;
        // the last kept entry into the hole
        while (n > i + 1 && !keep[n - 1]) --n;
        if (n > i + 1) ps.copyEntry(i, n - 1);
        --n;
    }
    ps.resize(n);
    ps.nOwned = n;
}


template<int D>
void Foam::SPH::parallelDomain<D>::exchange()
{
    const double t0 = seconds();
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    labelList sendSizes(nProcs, 0), recvSizes(nProcs, 0);
    for (label p = 0; p < nProcs; ++p)
    {
        if (p != me) sendSizes[p] = label(send_[p].size());
    }
    UPstream::allToAll(sendSizes, recvSizes);
    // Straight from and into the buffers: no serialisation, no copies
    const label start = UPstream::nRequests();
    for (label p = 0; p < nProcs; ++p)
    {
        recv_[p].resize(p == me ? 0 : recvSizes[p]);
        if (recv_[p].size())
        {
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<char*>(recv_[p].data()),
                recv_[p].size()*sizeof(double)
            );
        }
    }
    for (label p = 0; p < nProcs; ++p)
    {
        if (sendSizes[p])
        {
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, p,
                reinterpret_cast<const char*>(send_[p].data()),
                send_[p].size()*sizeof(double)
            );
            traffic_.haloBytes += send_[p].size()*sizeof(double);
        }
    }
    UPstream::waitRequests(start);
    traffic_.exchanges += 1;
    traffic_.seconds += seconds() - t0;
}


template<int D>
Foam::label Foam::SPH::parallelDomain<D>::append
(
    particleSet<D>& ps,
    const bool owned
)
{
    const std::vector<std::vector<double>>& recv = recv_;
    const label rec = recordSize(ps);
    label total = 0;
    for (label p = 0; p < label(recv.size()); ++p)
    {
        if (label(recv[p].size()) % rec)
        {
            FatalErrorInFunction
                << "Rank " << p << " sent " << recv[p].size() << " values,"
                << " not whole records of " << rec << " (the ranks' particle"
                << " fields differ)" << abort(FatalError);
        }
        total += label(recv[p].size())/rec;
    }
    const label n0 = ps.size();
    ps.resize(n0 + total);
    const fieldTable f(ps);
    label k = n0;
    for (label p = 0; p < label(recv.size()); ++p)
    {
        const label np = label(recv[p].size())/rec;
        if (!owned)
        {
            recvStart_[p] = k;
            recvCount_[p] = np;
        }
        const double* r = recv[p].data();
        #pragma omp parallel for schedule(static)
        for (label e = 0; e < np; ++e) unpack(ps, f, k + e, r + e*rec);
        k += np;
    }
    if (owned) ps.nOwned = n0 + total;
    return total;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<int D>
void Foam::SPH::parallelDomain<D>::decompose(const particleSet<D>& ps)
{
    scalarField count(nCells_, 0);
    for (label i = 0; i < ps.nOwned; ++i)
    {
        count[flat(cellIndices(ps.x[i]))] +=
            ps.type[i] == wallParticle ? wallWeight_ : 1;
    }
    Pstream::listCombineGather(count, plusEqOp<scalar>());

    if (Pstream::master())
    {
        // The cells that hold particles, decomposed on the master alone
        // (the methods' own parallel paths would gather them again)
        labelList index(nCells_, -1);
        DynamicList<label> cells;
        forAll(count, c)
        {
            if (count[c] > 0)
            {
                index[c] = cells.size();
                cells.append(c);
            }
        }
        std::array<label, D> stride;
        stride[0] = 1;
        for (int d = 1; d < D; ++d) stride[d] = stride[d - 1]*n_[d - 1];
        const auto indices = [&](label c)
        {
            std::array<label, D> ci;
            for (int d = 0; d < D; ++d) { ci[d] = c % n_[d]; c /= n_[d]; }
            return ci;
        };
        pointField centres(cells.size(), Zero);
        scalarField weights(cells.size());
        labelListList cellCells(cells.size());
        forAll(cells, k)
        {
            const std::array<label, D> ci(indices(cells[k]));
            for (int d = 0; d < D; ++d)
            {
                centres[k][d] = box_.lo[d] + (ci[d] + 0.5)*side_[d];
            }
            weights[k] = count[cells[k]];
            DynamicList<label> nbrs;
            label nStencil = 1;
            for (int d = 0; d < D; ++d) nStencil *= 3;
            for (label o = 0; o < nStencil; ++o)
            {
                label oo = o, c = 0;
                bool inside = true, self = true;
                for (int d = 0; d < D; ++d)
                {
                    const label off = oo % 3 - 1;
                    oo /= 3;
                    self = self && off == 0;
                    label cd = ci[d] + off;
                    if (box_.periodic[d]) cd = (cd + n_[d]) % n_[d];
                    inside = inside && cd >= 0 && cd < n_[d];
                    c += cd*stride[d];
                }
                if (self || !inside || index[c] < 0) continue;
                if (!nbrs.found(index[c])) nbrs.append(index[c]);
            }
            cellCells[k].transfer(nbrs);
        }

        const bool parRun = UPstream::parRun();
        UPstream::parRun() = false;
        autoPtr<decompositionMethod> method
        (
            decompositionMethod::New(decompDict_)
        );
        const labelList proc(method->decompose(cellCells, centres, weights));
        UPstream::parRun() = parRun;

        // Every cell: its own rank, else the nearest decomposed cell's
        // (breadth first over the faces of the lattice)
        owner_ = -1;
        std::deque<label> front;
        forAll(cells, k)
        {
            owner_[cells[k]] = proc[k];
            front.push_back(cells[k]);
        }
        while (!front.empty())
        {
            const label c = front.front();
            front.pop_front();
            const std::array<label, D> ci(indices(c));
            for (int d = 0; d < D; ++d)
            {
                for (const label off : {-1, 1})
                {
                    label cd = ci[d] + off;
                    if (box_.periodic[d]) cd = (cd + n_[d]) % n_[d];
                    if (cd < 0 || cd >= n_[d]) continue;
                    const label cn = c + (cd - ci[d])*stride[d];
                    if (owner_[cn] < 0)
                    {
                        owner_[cn] = owner_[c];
                        front.push_back(cn);
                    }
                }
            }
        }
        forAll(owner_, c)
        {
            if (owner_[c] < 0) owner_[c] = 0;
        }
    }
    Pstream::scatter(owner_);
    makeTargets();
    listsValid_ = false;
}


template<int D>
Foam::label Foam::SPH::parallelDomain<D>::migrate(particleSet<D>& ps)
{
    ps.clearHalos();
    // Periodic positions wrapped here, not at each evaluation: a particle
    // wrapped within a step would leave the neighbourhood of its rank's
    // cells (its halos)
    if (box_.any()) wrapPeriodic(ps, box_);
    const label me = Pstream::myProcNo();
    const label rec = recordSize(ps);
    for (auto& b : send_) b.clear();
    const fieldTable f(ps);
    std::vector<bool> keep(ps.nOwned, true);
    label nSent = 0;
    for (label i = 0; i < ps.nOwned; ++i)
    {
        const label p = owner_[flat(cellIndices(ps.x[i]))];
        if (p == me) continue;
        keep[i] = false;
        ++nSent;
        std::vector<double>& b = send_[p];
        b.resize(b.size() + rec);
        pack(ps, f, i, vec::zero(), b.data() + b.size() - rec);
    }
    const label moved = returnReduce(nSent, sumOp<label>());
    if (moved)
    {
        exchange();
        // (the few that left replaced by the last ones: not a reordering
        // of every field)
        removeOwned(ps, keep);
        append(ps, true);
        traffic_.migrated += nSent;
    }
    traffic_.migrations += 1;
    xm_.assign(ps.x.begin(), ps.x.begin() + ps.nOwned);
    listsValid_ = false;
    return moved;
}


template<int D>
double Foam::SPH::parallelDomain<D>::imbalance(const scalar load)
{
    const scalar lMax = returnReduce(load, maxOp<scalar>());
    const scalar lSum = returnReduce(load, sumOp<scalar>());
    return lSum > 0 ? lMax*Pstream::nProcs()/lSum - 1 : 0;
}


template<int D>
double Foam::SPH::parallelDomain<D>::loadImbalance
(
    const particleSet<D>& ps
) const
{
    const label nFluid = ps.nFluid();
    return imbalance(nFluid + wallWeight_*(ps.nOwned - nFluid));
}


template<int D>
bool Foam::SPH::parallelDomain<D>::balance
(
    particleSet<D>& ps,
    const label step
)
{
    if (!(balanceThreshold_ > 0)) return false;
    const double before = loadImbalance(ps);
    if (before <= balanceThreshold_) return false;
    decompose(ps);
    const label moved = migrate(ps);
    const double after = loadImbalance(ps);
    ++traffic_.balances;
    Info<< "Load balance at step " << step << ": the largest rank held "
        << 100*before << " % more load than the mean (balanceThreshold "
        << balanceThreshold_ << "): decomposed again, " << moved
        << " particles moved, now " << 100*after << " %" << endl;
    return true;
}


template<int D>
bool Foam::SPH::parallelDomain<D>::update
(
    particleSet<D>& ps,
    const label step,
    const bool force
)
{
    const double A = largestMove(ps);
    if (!force && listsValid_ && 2*A + scanMove_ <= 0.5*skin_) return false;
    // (the loads change only here: the balance is checked here only)
    migrate(ps);
    balance(ps, step);
    return true;
}


template<int D>
double Foam::SPH::parallelDomain<D>::largestMove
(
    const particleSet<D>& ps
) const
{
    const label n = ps.nOwned;
    if (label(xm_.size()) != n)
    {
        FatalErrorInFunction
            << "The owned particles changed (" << n << ", " << xm_.size()
            << " at the last migration) without a migration"
            << abort(FatalError);
    }
    double worst = 0;
    #pragma omp parallel for schedule(static) reduction(max: worst)
    for (label i = 0; i < n; ++i)
    {
        double r2 = 0;
        for (int d = 0; d < D; ++d)
        {
            double s = ps.x[i][d] - xm_[i][d];
            if (box_.periodic[d])
            {
                const double L = box_.length(d);
                s -= L*std::round(s/L);
            }
            r2 += s*s;
        }
        worst = std::max(worst, r2);
    }
    return std::sqrt(returnReduce(worst, maxOp<double>()));
}


template<int D>
void Foam::SPH::parallelDomain<D>::permute(const std::vector<label>& order)
{
    if (order.size() != xm_.size())
    {
        FatalErrorInFunction
            << "A reorder of " << order.size() << " particles, "
            << xm_.size() << " owned" << abort(FatalError);
    }
    std::vector<label> to(order.size());
    std::vector<vec> xm(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
        to[order[k]] = label(k);
        xm[k] = xm_[order[k]];
    }
    xm_.swap(xm);
    for (auto& idx : sendIdx_)
    {
        for (label& i : idx) i = to[i];
    }
    for (label& i : imageIdx_) i = to[i];
}


template<int D>
void Foam::SPH::parallelDomain<D>::updateHalos(particleSet<D>& ps)
{
    ps.clearHalos();
    const double A = largestMove(ps);
    if (!listsValid_ || 2*A + scanMove_ > skin_)
    {
        // A scan sees every neighbour of a particle within the skin of its
        // rank's cells: further, one could be missed
        if (A > skin_)
        {
            FatalErrorInFunction
                << "A particle moved " << A << " m since the last migration"
                << " (at most " << 0.25*skin_ << " m before its step), more"
                << " than the halo skin " << skin_ << " m of a parallel run"
                << " (decomposeParDict entry 'skin', default dx/2): reduce"
                << " maxCo or maxDeltaT, or give a larger skin"
                << exit(FatalError);
        }
        scan(ps);
        scanMove_ = A;
        listsValid_ = true;
    }
    sendHalos(ps);
}


template<int D>
void Foam::SPH::parallelDomain<D>::scan(const particleSet<D>& ps)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label n = ps.nOwned;
    traffic_.scans += 1;
    imageIdx_.clear();
    imageShift_.clear();
    for (label p = 0; p < nProcs; ++p)
    {
        sendIdx_[p].clear();
        sendShift_[p].clear();
    }
    const double reach2 = (R_ + skin_)*(R_ + skin_);
    const bool periodic = box_.any();

    // (rank, shift) pairs of one particle, without repeats
    std::vector<std::pair<label, vec>> targets;
    for (label i = 0; i < n; ++i)
    {
        // The position wrapped into the box (a parallel run wraps at the
        // migration only: a particle that crossed a periodic face within
        // the step is beyond it, and has an image for its own rank too)
        vec y = ps.x[i], wrap = vec::zero();
        for (int d = 0; d < D && periodic; ++d)
        {
            if (!box_.periodic[d]) continue;
            const double L = box_.length(d);
            while (y[d] < box_.lo[d]) { y[d] += L; wrap[d] += L; }
            while (y[d] >= box_.hi[d]) { y[d] -= L; wrap[d] -= L; }
        }
        const label c = flat(cellIndices(y));
        // (a cell inside this rank's region: nothing to send)
        if (targetStart_[c] == targetStart_[c + 1]) continue;
        targets.clear();
        for (label k = targetStart_[c]; k < targetStart_[c + 1]; ++k)
        {
            const target& t = targets_[k];
            // Distance from the shifted particle to the cell's box
            label cc = t.cell;
            double d2 = 0;
            for (int d = 0; d < D; ++d)
            {
                const label cd = cc % n_[d];
                cc /= n_[d];
                const double ys = y[d] + t.shift[d];
                const double lo = box_.lo[d] + cd*side_[d];
                const double e =
                    std::max(std::max(lo - ys, ys - (lo + side_[d])), 0.0);
                d2 += e*e;
            }
            if (d2 >= reach2) continue;
            // The shift from the stored position
            vec s = t.shift;
            s += wrap;
            bool zero = true;
            for (int d = 0; d < D; ++d) zero = zero && s[d] == 0;
            if (t.rank == me && zero) continue;
            bool seen = false;
            for (const auto& u : targets)
            {
                bool same = u.first == t.rank;
                for (int d = 0; d < D; ++d) same = same && u.second[d] == s[d];
                seen = seen || same;
            }
            if (!seen) targets.emplace_back(t.rank, s);
        }
        for (const auto& t : targets)
        {
            if (t.first == me)
            {
                imageIdx_.push_back(i);
                imageShift_.push_back(t.second);
            }
            else
            {
                sendIdx_[t.first].push_back(i);
                sendShift_[t.first].push_back(t.second);
            }
        }
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::packLists(particleSet<D>& ps)
{
    const label rec = recordSize(ps);
    const fieldTable f(ps);
    for (label p = 0; p < Pstream::nProcs(); ++p)
    {
        const label ns = label(sendIdx_[p].size());
        send_[p].resize(ns*rec);
        double* r = send_[p].data();
        const label* idx = sendIdx_[p].data();
        const vec* shift = sendShift_[p].data();
        #pragma omp parallel for schedule(static)
        for (label k = 0; k < ns; ++k)
        {
            pack(ps, f, idx[k], shift[k], r + k*rec);
        }
        traffic_.haloSent += ns;
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::sendHalos(particleSet<D>& ps)
{
    const label nProcs = Pstream::nProcs();
    // Local images first (haloSource), then the other ranks' particles
    for (std::size_t k = 0; k < imageIdx_.size(); ++k)
    {
        ps.addHalo(imageIdx_[k], imageShift_[k]);
    }

    ps.remote = this;
    packLists(ps);
    exchange();
    recvStart_.assign(nProcs, ps.size());
    recvCount_.assign(nProcs, 0);
    append(ps, false);
}


template<int D>
void Foam::SPH::parallelDomain<D>::refresh(particleSet<D>& ps)
{
    const label nProcs = Pstream::nProcs();
    const label rec = recordSize(ps);
    const fieldTable f(ps);
    packLists(ps);
    exchange();
    for (label p = 0; p < nProcs; ++p)
    {
        if
        (
            label(recv_[p].size()) != recvCount_[p]*rec
         || recvStart_[p] + recvCount_[p] > ps.size()
        )
        {
            FatalErrorInFunction
                << "Rank " << p << " refreshed " << recv_[p].size()/rec
                << " halo particles, " << recvCount_[p] << " expected"
                << abort(FatalError);
        }
        const double* r = recv_[p].data();
        const label k0 = recvStart_[p];
        #pragma omp parallel for schedule(static)
        for (label e = 0; e < recvCount_[p]; ++e)
        {
            unpack(ps, f, k0 + e, r + e*rec);
        }
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::reverseOr(std::vector<std::uint8_t>& flags)
{
    const label nProcs = Pstream::nProcs();
    for (label p = 0; p < nProcs; ++p)
    {
        send_[p].resize(recvCount_[p]);
        for (label e = 0; e < recvCount_[p]; ++e)
        {
            send_[p][e] = flags[recvStart_[p] + e];
        }
    }
    exchange();
    const std::vector<std::vector<double>>& recv = recv_;
    for (label p = 0; p < nProcs; ++p)
    {
        const std::vector<label>& idx = sendIdx_[p];
        if (recv[p].size() != idx.size())
        {
            FatalErrorInFunction
                << "Rank " << p << " returned " << recv[p].size()
                << " flags for " << idx.size() << " halo particles"
                << abort(FatalError);
        }
        for (std::size_t k = 0; k < idx.size(); ++k)
        {
            if (recv[p][k] != 0) flags[idx[k]] = 1;
        }
    }
}


template<int D>
void Foam::SPH::parallelDomain<D>::report
(
    const label steps,
    const double runSeconds
) const
{
    const double per = std::max(steps, label(1));
    const double sent = returnReduce(traffic_.haloSent, sumOp<double>());
    const double bytes = returnReduce(traffic_.haloBytes, sumOp<double>());
    const double moved = returnReduce(traffic_.migrated, sumOp<double>());
    const double tMax = returnReduce(traffic_.seconds, maxOp<double>());
    Info<< "Parallel: " << Pstream::nProcs() << " ranks, lattice of "
        << nCells_ << " cells; per step over all ranks: "
        << sent/per << " halo particles sent (" << bytes/per/1024
        << " KiB), " << moved/per << " migrated; "
        << traffic_.migrations << " migration passes and "
        << traffic_.scans << " halo scans in " << steps << " steps; exchanges "
        << traffic_.exchanges/per << " per step, " << tMax/per*1e3
        << " ms per step on the slowest rank ("
        << (runSeconds > 0 ? 100*tMax/runSeconds : 0) << " % of the run); "
        << traffic_.balances << " re-decompositions" << endl;
}


// * * * * * * * * * * * * * * Explicit Instantiation  * * * * * * * * * * //

template class Foam::SPH::parallelDomain<2>;
template class Foam::SPH::parallelDomain<3>;

// ************************************************************************* //
