/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::threadRanges

Description
    One contiguous range of the owned particles [0, n) per OpenMP thread,
    shared by the per-particle loops of a step (the pair loops, the
    integrator, the state updates and checks), so that a thread works on
    the same particles in every loop.

    Why: a particle's fields are written in one loop and read in the next.
    When the loops split the particles differently (a dynamic schedule in
    the pair loop, static halves elsewhere), about half of the fields move
    between the cores' caches every loop.  Two cores need not share a
    cache (on the project's machine a cache line takes about 200 ns from
    one core to the other), and a 2-thread run lost a quarter of its speed
    to that: the neighbour compaction took twice and the integrator three
    times the CPU time of a 1-thread run.

    The ranges balance an estimate of the work, not the particle count:
    weight 1 per fluid particle, otherWeight per other particle (walls:
    skipped by the rate loop, scanned by the wall pre-pass near the fluid
    only), so that a tank whose walls fill the first half of the cell order
    still splits its fluid evenly.  The pair loops time each thread's range
    (addBusy), and the next update scales each old range's weights by the
    time they took: the split then follows the measured cost (fewer
    neighbours at a free surface, a core shared with another process), as
    a parallel run's ranks follow theirs.  Within a range the particles are
    in cell order, so that a thread's neighbours are mostly its own.

    range() inside a parallel region gives the calling thread's range; a
    partition made for another particle count or team size (between a
    removal of particles and the next update(), or after the thread count
    changed) gives way to the even split of schedule(static), which still
    covers [0, n) once.  The results never depend on the ranges: each
    particle's sums are its own.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_threadRanges_H
#define SPH_threadRanges_H

#include "label.H"
#include <cstdint>
#include <vector>
#include <omp.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class threadRanges
{
    //- Start of each thread's range (nThreads + 1 entries: the last is n)
    std::vector<label> start_;

    //- The particle count the ranges were made for (-1: none)
    label n_ = -1;

    //- Seconds each thread spent in its ranges of the timed loops since
    //  the last update (a cache line each: the threads add to them)
    struct alignas(64) seconds { double s = 0; };
    mutable std::vector<seconds> busy_;

    //- The weight of particle i
    static double weight
    (
        const std::uint8_t* type,
        const label i,
        const double otherWeight
    )
    {
        return type[i] == 0 ? 1.0 : otherWeight;
    }


public:

    //- The ranges of [0, n) for a team of omp_get_max_threads() threads.
    //  Each particle weighs 1 (type 0, the fluid) or otherWeight (other
    //  types), times the time per weight that its old range took in the
    //  timed loops since the last update (where the ranges were made for
    //  this n and team: the estimate then follows what the loops cost, a
    //  free surface's particles with fewer neighbours, a core shared with
    //  another process); the ranges hold equal sums
    void update
    (
        const std::uint8_t* type,
        const label n,
        const double otherWeight
    )
    {
        const int T = omp_get_max_threads();

        // The cost per weight of each old range, relative to their mean
        std::vector<double> rate(T, 1.0);
        if (valid(n) && T > 1)
        {
            std::vector<double> w(T, 0.0);
            double time = 0, weightSum = 0;
            for (int t = 0; t < T; ++t)
            {
                for (label i = start_[t]; i < start_[t + 1]; ++i)
                {
                    w[t] += weight(type, i, otherWeight);
                }
                time += busy_[t].s;
                weightSum += w[t];
            }
            bool timed = time > 0 && weightSum > 0;
            for (int t = 0; t < T && timed; ++t)
            {
                timed = busy_[t].s > 0 && w[t] > 0;
            }
            if (timed)
            {
                const double mean = time/weightSum;
                for (int t = 0; t < T; ++t)
                {
                    rate[t] = (busy_[t].s/w[t])/mean;
                }
            }
        }
        const std::vector<label> old(start_);
        const bool follow = valid(n) && T > 1;

        start_.assign(T + 1, n);
        start_[0] = 0;
        n_ = n;
        busy_.assign(T, seconds());
        if (T == 1) return;

        // The cost of particle i: its weight at the rate of its old range
        auto cost = [&](const label i, int& t)
        {
            if (!follow) return weight(type, i, otherWeight);
            while (i >= old[t + 1]) ++t;
            return rate[t]*weight(type, i, otherWeight);
        };
        double total = 0;
        int r = 0;
        for (label i = 0; i < n; ++i) total += cost(i, r);

        // Thread t's range ends where the running sum passes (t + 1)/T of
        // the total
        double sum = 0;
        int t = 1;
        r = 0;
        for (label i = 0; i < n && t < T; ++i)
        {
            sum += cost(i, r);
            while (t < T && sum >= total*t/T)
            {
                start_[t++] = i + 1;
            }
        }
    }

    //- The ranges made for n particles and this thread count
    bool valid(const label n) const
    {
        return n == n_ && label(start_.size()) == omp_get_max_threads() + 1;
    }

    //- The calling thread's range [b, e) of [0, n), inside a parallel
    //  region (or the whole of it outside one)
    inline void range(const label n, label& b, label& e) const
    {
        const int T = omp_get_num_threads();
        const int t = omp_get_thread_num();
        if (n == n_ && label(start_.size()) == T + 1)
        {
            b = start_[t];
            e = start_[t + 1];
        }
        else
        {
            // libgomp's schedule(static): the first n % T threads one more
            const label q = n/T, r = n % T;
            b = t*q + (t < r ? t : r);
            e = b + q + (t < r ? 1 : 0);
        }
    }

    //- The calling thread's parts of [0, n) where n may exceed the count
    //  the ranges were made for (the owned particles and their halos
    //  after them): its range [b, e) of the first ones and an even share
    //  [hb, he) of the rest (else the even split of [0, n), hb = he)
    inline void parts
    (
        const label n,
        label& b,
        label& e,
        label& hb,
        label& he
    ) const
    {
        const int T = omp_get_num_threads();
        const int t = omp_get_thread_num();
        if (n_ >= 0 && n_ <= n && label(start_.size()) == T + 1)
        {
            b = start_[t];
            e = start_[t + 1];
            const label m = n - n_, q = m/T, r = m % T;
            hb = n_ + t*q + (t < r ? t : r);
            he = hb + q + (t < r ? 1 : 0);
        }
        else
        {
            range(n, b, e);
            hb = he = 0;
        }
    }

    //- Add the calling thread's seconds in a loop over its range of
    //  [0, n) (the pair loops: they are most of a step's work)
    inline void addBusy(const label n, const double s) const
    {
        const int t = omp_get_thread_num();
        if (n == n_ && t < int(busy_.size())) busy_[t].s += s;
    }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
