/*---------------------------------------------------------------------------*\
Description
    The cell list against the brute-force O(N^2) search: for 10,000 random
    particles in 2D and 3D, with no, some and all directions periodic, the
    neighbour set of every particle (r < R, itself excluded) must equal the
    brute-force set exactly.  With periodic directions the cell list sees
    halo images (makePeriodicHalos), mapped back to their owned sources
    through haloSource; brute force uses the minimum image.  Also a strongly
    clustered cloud (the cell list coarsens its cells) and the error for a
    periodic length not above 2R.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#include "sphTestHelpers.H"
#include "bruteForceNeighbours.H"
#include "neighbourGather.H"
#include <random>
#include <algorithm>

using namespace sphTest;

namespace
{

template<int D>
void checkNeighbours
(
    const std::vector<Vec<D>>& pts,
    const double R,
    const std::array<bool, D>& per,
    const Vec<D>& lo,
    const Vec<D>& hi,
    const char* what
)
{
    const label n = label(pts.size());

    particleSet<D> ps;
    ps.resize(n);
    for (label i = 0; i < n; ++i)
    {
        ps.x[i] = pts[i];
        ps.m[i] = 1;
        ps.rho[i] = 1;
        ps.id[i] = i;
    }
    ps.nOwned = n;

    periodicBox<D> box;
    bool any = false;
    for (int d = 0; d < D; ++d)
    {
        box.lo[d] = lo[d];
        box.hi[d] = hi[d];
        box.periodic[d] = per[d];
        any = any || per[d];
    }
    if (any)
    {
        wrapPeriodic(ps, box);
        makePeriodicHalos(ps, box, R);
    }

    cellList<D> cells;
    cells.build(ps.x, ps.size(), R);

    const std::vector<std::vector<label>> ref =
        bruteForceNeighbours<D>(ps.x, n, R, any ? &box : nullptr);

    label nMismatch = 0, nPairs = 0;
    for (label i = 0; i < n; ++i)
    {
        std::vector<label> got;
        cells.forNeighbours
        (
            ps.x[i], ps.x,
            [&](const label j, const Vec<D>&, const double)
            {
                if (j == i) return;
                got.push_back(j < n ? j : ps.haloSource[j - n]);
            }
        );
        std::sort(got.begin(), got.end());
        nPairs += label(got.size());
        if (got != ref[i])
        {
            if (++nMismatch <= 5)
            {
                ADD_FAILURE()
                    << what << ": particle " << i << " has "
                    << got.size() << " cell-list neighbours, "
                    << ref[i].size() << " brute-force neighbours";
            }
        }
    }
    EXPECT_EQ(nMismatch, 0) << what;
    // A meaningful test: tens of neighbours per particle
    EXPECT_GT(double(nPairs)/n, 10.0) << what;

    // The pair loops' gathered lists (the scalar and, where the CPU has
    // it, the AVX-512 gather) at both cell sizes: the brute-force sets
    for (int reach = 1; reach <= 2; ++reach)
    {
        cellList<D> near;
        near.setReach(reach);
        near.build(ps.x, ps.size(), R);
        pairBuffer<D> buf;
        label nWrong = 0;
        // Every third point (by its source) marked: the lists of the
        // marked rows only (markedOnly) hold every marked neighbour
        const auto source = [&](const label j)
        {
            return j < n ? j : ps.haloSource[j - n];
        };
        std::vector<std::uint8_t> flag(ps.size());
        for (label j = 0; j < ps.size(); ++j) flag[j] = source(j) % 3 == 0;
        near.countMarked(flag.data(), 1);
        label nMarked = 0;
        for (label i = 0; i < n; ++i)
        {
            std::vector<label> want;
            for (const label j : ref[i]) if (j % 3 == 0) want.push_back(j);
            label padded = 0;
            const label nb =
                gatherNeighbours<D>(near, ps.x.data(), i, buf, padded, true);
            std::vector<label> got;
            for (label q = 0; q < nb; ++q)
            {
                if (flag[buf.j[q]]) got.push_back(source(buf.j[q]));
            }
            std::sort(got.begin(), got.end());
            nMarked += label(want.size());
            nWrong += got != want;
        }
        EXPECT_GT(nMarked, 3*n) << what;
        for (label i = 0; i < n; ++i)
        {
            for (int impl = 0; impl < 1 + int(avx512Gather()); ++impl)
            {
                label padded = 0;
                const label nb = impl
                    ? gatherNeighboursAvx512<D>(near, ps.x.data(), i, buf, padded)
                    : gatherNeighboursScalar<D>(near, ps.x.data(), i, buf, padded);
                std::vector<label> got;
                for (label q = 0; q < nb; ++q)
                {
                    const label j = buf.j[q];
                    got.push_back(j < n ? j : ps.haloSource[j - n]);
                }
                std::sort(got.begin(), got.end());
                nWrong += got != ref[i];
                nWrong += padded % pairLanes != 0 || padded < nb;
            }
        }
        EXPECT_EQ(nWrong, 0) << what << ": gathered lists, reach " << reach;
    }
}


template<int D>
std::vector<Vec<D>> randomPoints
(
    const label n,
    const Vec<D>& lo,
    const Vec<D>& hi,
    const unsigned seed
)
{
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec<D>> x(n);
    for (auto& p : x)
    {
        for (int d = 0; d < D; ++d) p[d] = lo[d] + (hi[d] - lo[d])*u(gen);
    }
    return x;
}

template<int D>
Vec<D> filled(const double v)
{
    Vec<D> a;
    for (int d = 0; d < D; ++d) a[d] = v;
    return a;
}

} // End anonymous namespace


TEST(cellList, matchesBruteForce2D)
{
    const label n = 10000;
    // ~30 neighbours each
    const double R = std::sqrt(30.0/(M_PI*n));
    Vec<2> lo, hi;
    lo[0] = -0.3; lo[1] = 0.1;
    hi[0] = 0.7; hi[1] = 1.1;
    const auto x = randomPoints<2>(n, lo, hi, 12345u);

    checkNeighbours<2>(x, R, {{false, false}}, lo, hi, "2D, not periodic");
    checkNeighbours<2>(x, R, {{true, false}}, lo, hi, "2D, periodic x");
    checkNeighbours<2>(x, R, {{false, true}}, lo, hi, "2D, periodic y");
    checkNeighbours<2>(x, R, {{true, true}}, lo, hi, "2D, periodic x y");
}


TEST(cellList, matchesBruteForce3D)
{
    const label n = 10000;
    const double R = std::cbrt(30.0/(4.0/3.0*M_PI*n));
    const Vec<3> lo = filled<3>(0.0), hi = filled<3>(1.0);
    const auto x = randomPoints<3>(n, lo, hi, 777u);

    checkNeighbours<3>(x, R, {{false, false, false}}, lo, hi, "3D, not periodic");
    checkNeighbours<3>(x, R, {{true, false, true}}, lo, hi, "3D, periodic x z");
    checkNeighbours<3>(x, R, {{true, true, true}}, lo, hi, "3D, periodic x y z");

    // A flat cloud (one layer of cells along z, of zero thickness)
    std::vector<Vec<3>> flat = randomPoints<3>(4000, lo, hi, 778u);
    for (auto& p : flat) p[2] = 0.5;
    checkNeighbours<3>
    (
        flat, std::sqrt(30.0/(M_PI*4000)), {{false, false, false}}, lo, hi,
        "3D, flat"
    );
}


TEST(cellList, supportRangesCutTheCandidates3D)
{
    // The ranges within R hold every neighbour (matchesBruteForce3D, by
    // the gathered lists), and in 3D a third fewer candidates than the
    // 5 x 5 x 5 cells around each point; in 2D the same ranges
    const label n = 10000;
    const double R = std::cbrt(30.0/(4.0/3.0*M_PI*n));
    const auto x = randomPoints<3>(n, filled<3>(0.0), filled<3>(1.0), 779u);
    cellList<3> cells;
    cells.setReach(2);
    cells.build(x, n, R);
    label b[cellList<3>::maxRanges], e[cellList<3>::maxRanges];
    double all = 0, cut = 0;
    label lost = 0;
    // The neighbours within R in a set of ranges (sorted positions)
    const auto within = [&](const label i, const int nr)
    {
        std::vector<label> in;
        for (int r = 0; r < nr; ++r)
        {
            for (label k = b[r]; k < e[r]; ++k)
            {
                const label j = cells.order()[k];
                if (magSqr(x[j] - x[i]) < R*R) in.push_back(j);
            }
        }
        return in;
    };
    for (label i = 0; i < n; ++i)
    {
        const int nAll = cells.candidateRanges(x[i], b, e);
        for (int r = 0; r < nAll; ++r) all += e[r] - b[r];
        const std::vector<label> want = within(i, nAll);
        const int nCut = cells.supportRanges(x[i], b, e);
        EXPECT_LE(nCut, nAll);
        for (int r = 0; r < nCut; ++r) cut += e[r] - b[r];
        // (the same neighbours in the same order)
        lost += within(i, nCut) != want;
    }
    EXPECT_EQ(lost, 0) << "points whose cut ranges lose neighbours";
    EXPECT_LT(cut, 0.8*all) << cut/n << " candidates per point, against " << all/n;

    const auto y = randomPoints<2>(n, filled<2>(0.0), filled<2>(1.0), 780u);
    cellList<2> flat;
    flat.setReach(2);
    flat.build(y, n, R);
    label b2[cellList<2>::maxRanges], e2[cellList<2>::maxRanges];
    label bb[cellList<2>::maxRanges], ee[cellList<2>::maxRanges];
    for (label i = 0; i < n; ++i)
    {
        const int nr = flat.candidateRanges(y[i], b2, e2);
        ASSERT_EQ(flat.supportRanges(y[i], bb, ee), nr);
        for (int r = 0; r < nr; ++r)
        {
            EXPECT_EQ(bb[r], b2[r]);
            EXPECT_EQ(ee[r], e2[r]);
        }
    }
}


TEST(cellList, matchesBruteForceClustered)
{
    // Half the particles in a tiny cluster, half spread over a box 100
    // times larger: the cell list must coarsen (cell count O(N)) and stay
    // exact
    const label n = 4000;
    const double R = 0.02;
    std::vector<Vec<2>> x = randomPoints<2>(n/2, filled<2>(0.0), filled<2>(0.2), 99u);
    const auto far = randomPoints<2>(n/2, filled<2>(-10.0), filled<2>(10.0), 98u);
    x.insert(x.end(), far.begin(), far.end());
    checkNeighbours<2>(x, R, {{false, false}}, filled<2>(-10), filled<2>(10), "2D clustered");

    std::vector<Vec<3>> y = randomPoints<3>(n/2, filled<3>(0.0), filled<3>(0.2), 97u);
    const auto far3 = randomPoints<3>(n/2, filled<3>(-10.0), filled<3>(10.0), 96u);
    y.insert(y.end(), far3.begin(), far3.end());
    checkNeighbours<3>(y, 0.05, {{false, false, false}}, filled<3>(-10), filled<3>(10), "3D clustered");
}


TEST(cellList, periodicLengthMustExceedTwiceSupport)
{
    particleSet<2> ps;
    ps.resize(10);
    ps.nOwned = 10;
    for (label i = 0; i < 10; ++i)
    {
        ps.x[i][0] = 0.1*i;
        ps.x[i][1] = 0.05*i;
    }
    periodicBox<2> box;
    box.lo = filled<2>(0);
    box.hi = filled<2>(1);
    box.periodic[0] = true;
    box.periodic[1] = false;

    try
    {
        makePeriodicHalos(ps, box, 0.5);
        ADD_FAILURE() << "no error for periodic length 1 with R = 0.5";
    }
    catch (const Foam::error& e)
    {
        EXPECT_NE(e.message().find("twice the support radius"), std::string::npos)
            << e.message();
    }
}
