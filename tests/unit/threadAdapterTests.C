/*---------------------------------------------------------------------------*\
Description
    threadAdapter (the thread count of a run that shares its machine), fed
    with modelled windows: each thread count has a throughput and the
    cores it obtains, as measured with tests/benchmark/benchmark.py --busy
    on 2 cores (quiet: 2 threads 1.8x one, 1.9 cores; one busy process:
    2 threads 0.5x one, 1.1 cores):
      - quiet, cores above 0.85 per thread: 2 threads throughout, no probe;
      - quiet with serial parts (1.5 cores on 2 threads): the probes on one
        thread lose, and take under 3 % of 1000 windows;
      - a busy process from the start: one thread from the first probe
        (window 5), and the probes back on two under 3 % of the windows;
      - the busy process leaves at window 300: two threads again within
        65 windows;
      - a slow window now and then (a write: rate 0.5x, 1.2 cores): no
        change;
      - 4 threads, one core taken (4 threads 1.0, 3 threads 2.5, 2 threads
        1.9): settles on 3.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "threadAdapter.H"
#include <functional>
#include <vector>

using namespace Foam::SPH;

namespace
{

struct window { double rate; double cores; };

//- Run nWindows windows of the model (threads, window index) -> window;
//  the thread count of every window
std::vector<int> simulate
(
    const int maxThreads,
    const int nWindows,
    const std::function<window(int, int)>& model,
    threadAdapter& a
)
{
    std::vector<int> used;
    for (int w = 0; w < nWindows; ++w)
    {
        const int n = a.threads();
        used.push_back(n);
        const window m = model(n, w);
        a.endWindow(m.rate, m.cores);
    }
    return used;
}

double fractionOn(const std::vector<int>& used, const int n, const int from)
{
    int k = 0;
    for (size_t w = from; w < used.size(); ++w) k += used[w] == n;
    return double(k)/(used.size() - from);
}

window quiet2(const int n) { return n == 2 ? window{1.8, 1.9} : window{1.0, 1.0}; }
window busy2(const int n) { return n == 2 ? window{0.5, 1.1} : window{1.0, 1.0}; }

} // End anonymous namespace


TEST(threadAdapter, quietMachineKeepsEveryThread)
{
    threadAdapter a(2);
    const auto used = simulate(2, 1000, [](int n, int) { return quiet2(n); }, a);
    EXPECT_EQ(fractionOn(used, 2, 0), 1.0);
    EXPECT_EQ(a.changes(), 0);
}

TEST(threadAdapter, serialPartsProbeRarely)
{
    threadAdapter a(2);
    const auto used = simulate
    (
        2, 1000,
        [](int n, int) { return n == 2 ? window{1.8, 1.5} : window{1.0, 1.0}; },
        a
    );
    EXPECT_LT(fractionOn(used, 1, 0), 0.03) << "probes on one thread";
    EXPECT_EQ(a.changes(), 0);
    EXPECT_EQ(a.threads(), 2);
}

TEST(threadAdapter, busyCoreOneThread)
{
    threadAdapter a(2);
    const auto used = simulate(2, 1000, [](int n, int) { return busy2(n); }, a);
    EXPECT_EQ(used[4], 1) << "the first probe (window 5) on one thread";
    EXPECT_EQ(used[5], 1) << "kept";
    EXPECT_EQ(a.changes(), 1);
    EXPECT_LT(fractionOn(used, 2, 5), 0.03) << "probes back on two threads";
}

TEST(threadAdapter, busyProcessLeaves)
{
    threadAdapter a(2);
    const auto used = simulate
    (
        2, 600,
        [](int n, int w) { return w < 300 ? busy2(n) : quiet2(n); },
        a
    );
    EXPECT_EQ(used[299], 1);
    int back = -1;
    for (int w = 300; w < 600 && back < 0; ++w)
    {
        if (used[w] == 2 && used[w + 1] == 2) back = w;
    }
    EXPECT_GE(back, 300);
    EXPECT_LE(back, 300 + threadAdapter::maxProbeWindows + 1);
    EXPECT_EQ(a.threads(), 2);
    EXPECT_EQ(a.changes(), 2);
}

TEST(threadAdapter, slowWindowsDoNotSwitch)
{
    threadAdapter a(2);
    simulate
    (
        2, 1000,
        [](int n, int w)
        {
            if (n == 2 && w % 10 == 3) return window{0.9, 1.2};
            return quiet2(n);
        },
        a
    );
    EXPECT_EQ(a.changes(), 0);
    EXPECT_EQ(a.threads(), 2);
}

TEST(threadAdapter, fourThreadsOneCoreTaken)
{
    threadAdapter a(4);
    const auto used = simulate
    (
        4, 1000,
        [](int n, int)
        {
            switch (n)
            {
                case 4: return window{1.0, 3.0};
                case 3: return window{2.5, 2.9};
                case 2: return window{1.9, 2.0};
                default: return window{1.0, 1.0};
            }
        },
        a
    );
    EXPECT_EQ(a.threads(), 3);
    EXPECT_EQ(a.changes(), 1);
    EXPECT_GT(fractionOn(used, 3, 10), 0.97);
}

TEST(threadAdapter, oneThreadNeverProbes)
{
    threadAdapter a(1);
    const auto used = simulate(1, 100, [](int, int) { return window{1.0, 0.5}; }, a);
    EXPECT_EQ(fractionOn(used, 1, 0), 1.0);
}


// ************************************************************************* //
