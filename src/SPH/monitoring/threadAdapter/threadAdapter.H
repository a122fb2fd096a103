/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::threadAdapter

Description
    The thread count of a run that shares its machine (adaptThreads yes).
    When another process takes a core, a run on every core waits at each
    parallel loop for its descheduled thread: on 2 cores with one busy
    process a 2-thread run was 2-4 times slower than a 1-thread one
    (tests/benchmark/benchmark.py --busy).  The run is timed in windows
    (runMonitor: at least 0.2 s each); at the end of each window
    endWindow(rate, cores) returns the thread count of the next one:

      - every probeWindows windows (4, doubling to 64 while nothing
        changes) a probe window runs on one thread fewer when the last
        window's cores obtained (process CPU time over wall time) were
        below 0.85 per thread, or else on one thread more, up to the start
        count;
      - a probe's count is kept when its throughput (particle-steps/s)
        beats the better of the two windows before it by 10 % (a window
        with a write or a serial pass in it does not make a probe win);
        otherwise the settled count comes back.

    The loops' sums do not depend on the thread count, so neither do the
    results; only the time does.

SourceFiles
    threadAdapter.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_threadAdapter_H
#define SPH_threadAdapter_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class threadAdapter
{
    // Private Data

        //- The most threads (the count at the start)
        int maxThreads_;

        //- Threads of the current window, of the settled count
        int current_;
        int settled_;

        //- The settled count's last window rate, and the better of its last
        //  two
        double lastRate_;
        double settledRate_;

        bool probing_;
        int windowsSinceProbe_;
        int probeWindows_;
        int changes_;

        //- The last endWindow settled on a new count, and the rate that
        //  count beat
        bool justChanged_;
        double previousRate_;
        int previousThreads_;

public:

    //- Windows between probes, first and at most
    static constexpr int firstProbeWindows = 4;
    static constexpr int maxProbeWindows = 64;

    explicit threadAdapter(const int maxThreads);

    //- A window ended with this throughput and these cores obtained: the
    //  thread count of the next window
    int endWindow(const double rate, const double cores);

    //- Threads of the next window
    int threads() const { return current_; }

    //- The last endWindow settled on a new count (from a probe)
    bool changed() const { return justChanged_; }

    //- The settled count changes so far
    int changes() const { return changes_; }

    //- The settled count before the last change, and its rate
    int previousThreads() const { return previousThreads_; }
    double previousRate() const { return previousRate_; }
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
