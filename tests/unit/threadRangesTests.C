/*---------------------------------------------------------------------------*\
Description
    The threads' ranges of the owned particles (threadRanges), which every
    per-particle loop of a step shares:
      - for 1 to 4 threads and any count the ranges are contiguous, in
        thread order, and cover [0, n) once; so do the even split used for
        another count or team size and the parts with halos after the
        owned particles;
      - the ranges hold equal sums of the weights (1 per fluid particle,
        otherWeight per other), to one particle;
      - after the threads report their times (addBusy), the next split
        follows them: a range that took twice the time of the other for
        the same weight shrinks to where the predicted times are equal;
        without times, or for a changed count, the weights alone;
      - the cell list built on 2 to 4 threads (each thread the cells and
        sorted positions of its range and the points of a range of cells,
        with or without the ranges, with and without halos, the points
        nearly in cell order as between reorders or in random order) is
        the one 1 thread builds: the same order, sorted positions and
        candidate ranges, bit for bit; and that order is the points
        stably sorted by their cells.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "threadRanges.H"
#include "cellList.H"
#include <random>
#include <numeric>
#include <algorithm>

using namespace sphTest;

namespace
{

//- Restores the thread count of the process on leaving
struct threadCount
{
    const int saved = omp_get_max_threads();
    explicit threadCount(const int T) { omp_set_num_threads(T); }
    ~threadCount() { omp_set_num_threads(saved); }
};

//- Each thread's range [b, e) of n in a team of T
std::vector<std::pair<label, label>> ranges
(
    const threadRanges& r,
    const label n,
    const int T
)
{
    std::vector<std::pair<label, label>> out(T, {-1, -1});
    #pragma omp parallel num_threads(T)
    {
        label b, e;
        r.range(n, b, e);
        out[omp_get_thread_num()] = {b, e};
    }
    return out;
}

//- Contiguous, in thread order, covering [0, n)
void expectCover
(
    const std::vector<std::pair<label, label>>& rs,
    const label n,
    const std::string& what
)
{
    label next = 0;
    for (std::size_t t = 0; t < rs.size(); ++t)
    {
        EXPECT_EQ(rs[t].first, next) << what << ", thread " << t;
        EXPECT_LE(rs[t].first, rs[t].second) << what << ", thread " << t;
        next = rs[t].second;
    }
    EXPECT_EQ(next, n) << what;
}

std::vector<std::uint8_t> randomTypes(const label n, std::mt19937& gen)
{
    std::bernoulli_distribution wall(0.3);
    std::vector<std::uint8_t> type(n);
    for (auto& t : type) t = wall(gen) ? 1 : 0;
    return type;
}

} // End anonymous namespace


TEST(threadRanges, coverEveryParticleOnce)
{
    std::mt19937 gen(7);
    for (const int T : {1, 2, 3, 4})
    {
        const threadCount count(T);
        for (const label n : {0, 1, 3, 7, 1000, 12345})
        {
            const std::vector<std::uint8_t> type(randomTypes(n, gen));
            threadRanges r;
            const std::string what =
                std::to_string(T) + " threads, n " + std::to_string(n);

            // Before any update, and for another count: the even split
            expectCover(ranges(r, n, T), n, what + ", no partition");
            r.update(type.data(), n, 0.25);
            EXPECT_TRUE(r.valid(n)) << what;
            EXPECT_FALSE(r.valid(n + 1)) << what;
            expectCover(ranges(r, n, T), n, what);
            expectCover(ranges(r, n + 5, T), n + 5, what + ", count changed");
            // A team of another size
            expectCover(ranges(r, n, T + 1), n, what + ", team of T + 1");

            // Halos after the owned particles: the owned ranges, then an
            // even share of the rest each
            const label nh = n + 17;
            std::vector<int> seen(nh, 0);
            std::vector<std::pair<label, label>> own(T);
            #pragma omp parallel num_threads(T)
            {
                label b, e, hb, he;
                r.parts(nh, b, e, hb, he);
                own[omp_get_thread_num()] = {b, e};
                for (label i = b; i < e; ++i)
                {
                    #pragma omp atomic
                    ++seen[i];
                }
                for (label i = hb; i < he; ++i)
                {
                    #pragma omp atomic
                    ++seen[i];
                }
            }
            expectCover(own, n, what + ", owned part");
            for (label i = 0; i < nh; ++i)
            {
                EXPECT_EQ(seen[i], 1) << what << ", with halos: entry " << i;
            }
        }
    }
}


TEST(threadRanges, equalWeights)
{
    // 600 walls, then 400 fluid particles: with weight 1/4 for the walls
    // the first thread takes the walls and 125 fluid particles
    const label n = 1000;
    std::vector<std::uint8_t> type(n, 0);
    for (label i = 0; i < 600; ++i) type[i] = 1;
    const threadCount count(2);
    threadRanges r;
    r.update(type.data(), n, 0.25);
    const auto rs = ranges(r, n, 2);
    EXPECT_EQ(rs[0].second, 725);

    // Random types, 4 threads: each range's weight within one particle of
    // a quarter of the total
    std::mt19937 gen(11);
    const label m = 20000;
    const std::vector<std::uint8_t> t4(randomTypes(m, gen));
    const threadCount count4(4);
    threadRanges r4;
    r4.update(t4.data(), m, 0.25);
    double total = 0;
    for (label i = 0; i < m; ++i) total += t4[i] == 0 ? 1 : 0.25;
    for (const auto& be : ranges(r4, m, 4))
    {
        double w = 0;
        for (label i = be.first; i < be.second; ++i) w += t4[i] == 0 ? 1 : 0.25;
        EXPECT_NEAR(w, total/4, 1.0);
    }
}


TEST(threadRanges, followTheThreadsTimes)
{
    const label n = 1000;
    const std::vector<std::uint8_t> type(n, 0);
    const threadCount count(2);
    threadRanges r;
    r.update(type.data(), n, 0.25);
    ASSERT_EQ(ranges(r, n, 2)[0].second, 500);

    // Thread 0 took 2 s for its 500 particles, thread 1 took 1 s: a
    // particle of the first range costs 4/3 of the mean, one of the second
    // 2/3; equal predicted times at 375
    #pragma omp parallel num_threads(2)
    {
        r.addBusy(n, omp_get_thread_num() == 0 ? 2.0 : 1.0);
    }
    r.update(type.data(), n, 0.25);
    EXPECT_EQ(ranges(r, n, 2)[0].second, 375);

    // Each update uses the times reported since the one before: with none
    // reported, the weights alone
    r.update(type.data(), n, 0.25);
    EXPECT_EQ(ranges(r, n, 2)[0].second, 500);

    // Times reported for another count are not used
    #pragma omp parallel num_threads(2)
    {
        r.addBusy(n + 1, omp_get_thread_num() == 0 ? 5.0 : 1.0);
    }
    r.update(type.data(), n, 0.25);
    EXPECT_EQ(ranges(r, n, 2)[0].second, 500);
}


TEST(threadRanges, cellListTheSameWithRanges)
{
    // Points nearly in cell order (sorted, then moved a little, as between
    // reorders) and halos after them in any order
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(0, 1), jitter(-0.004, 0.004);
    const label nOwned = 5000, n = 5600;
    const double R = 0.05;
    std::vector<Vec<2>> x(n);
    for (auto& p : x) p = Vec<2>{u(gen), u(gen)};
    {
        const threadCount one(1);
        cellList<2> sorter;
        sorter.build(x, nOwned, R);
        std::vector<Vec<2>> y(x);
        for (label k = 0; k < nOwned; ++k)
        {
            y[k] = x[sorter.order()[k]]
              + Vec<2>{jitter(gen), jitter(gen)};
        }
        x = y;
    }
    const std::vector<std::uint8_t> type(randomTypes(nOwned, gen));
    // The same points in random order: the threads' first cells are then
    // in no order
    std::vector<Vec<2>> shuffled(x);
    std::shuffle(shuffled.begin(), shuffled.end(), gen);

    for (const auto* points : {&x, &shuffled})
    for (const label m : {nOwned, n})
    {
        const std::vector<Vec<2>>& pts = *points;
        const bool inRandomOrder = (points == &shuffled);
        // The reference: one thread, whose order is the points stably
        // sorted by their cells
        cellList<2> serial;
        {
            const threadCount one(1);
            serial.build(pts, m, R);
        }
        {
            std::vector<label> expected(m);
            std::iota(expected.begin(), expected.end(), 0);
            std::stable_sort
            (
                expected.begin(), expected.end(),
                [&](const label a, const label b)
                {
                    return serial.cellIndex(pts[a]) < serial.cellIndex(pts[b]);
                }
            );
            EXPECT_EQ(expected, serial.order())
                << m << " points" << (inRandomOrder ? ", shuffled" : "");
        }
        for (const int T : {2, 3, 4})
        {
            const threadCount count(T);
            threadRanges r;
            r.update(type.data(), nOwned, 0.25);
            cellList<2> plain, ranged;
            plain.build(pts, m, R);
            ranged.build(pts, m, R, r);
            const std::string what =
                std::to_string(m) + " points, "
              + (inRandomOrder ? "shuffled, " : "")
              + std::to_string(T) + " threads";
            for (const cellList<2>* c : {&plain, &ranged})
            {
                EXPECT_EQ(serial.order(), c->order()) << what;
                for (int d = 0; d < 2; ++d)
                {
                    EXPECT_EQ
                    (
                        std::vector<double>
                        (serial.sortedCoord(d), serial.sortedCoord(d) + m),
                        std::vector<double>
                        (c->sortedCoord(d), c->sortedCoord(d) + m)
                    ) << what << ", component " << d;
                }
                // The same cells: the same candidate ranges
                for (label i = 0; i < m; i += 97)
                {
                    label b0[5], e0[5], b1[5], e1[5];
                    const int n0 = serial.candidateRanges(pts[i], b0, e0);
                    const int n1 = c->candidateRanges(pts[i], b1, e1);
                    ASSERT_EQ(n0, n1) << what;
                    for (int k = 0; k < n0; ++k)
                    {
                        EXPECT_EQ(b0[k], b1[k]) << what << ", point " << i;
                        EXPECT_EQ(e0[k], e1[k]) << what << ", point " << i;
                    }
                }
            }
        }
    }
}

// ************************************************************************* //
