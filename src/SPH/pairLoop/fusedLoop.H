/*---------------------------------------------------------------------------*\
Description
    fusedLoop: one gathered pass over the neighbours of each selected
    particle, folding a compile-time list of pair terms (pairTerm.H).

        for each owned i (OpenMP: each thread its range of threadRanges):
            select(i) false: skip(i), next
            accumulators of every term value-initialised, begin(i)
            scan(i) true, the row path (2D, double, the points stored in
            cell order, a CPU with x86-64-v4; particleRowLanes): no list,
                each row of cells around x_i cut into blocks of 8 particles
                neighbouring in memory, the others masked to null pairs,
                one kernel pass over the blocks, the terms' lanes with each
                per-j field read by one contiguous load
            scan(i) true, otherwise:
                the neighbours j != i within the support gathered into a
                compact list (neighbourGather.H), r, F, F V_j (and W) in
                one vectorised pass of the kernel (gatheredKernel.H), then
                every term has a lane form (pairLanes.H):
                    pairLanes() of every term on blocks of 8 pairs in
                    double, or of 16 in float where the kernel's pass is
                    single precision (pairPrecision mixed, in a build
                    with SPH_MIXED_PRECISION: see below), reduceLanes()
                    into double sums (compiled for generic x86-64,
                    x86-64-v3 and v4, chosen by the CPU at load time)
                otherwise: pair() of every term for each pair of the
                    list, in list order (a term alone that filters its
                    neighbours, the wall pre-pass: for those it visits,
                    kept first; one that visits only the cell list's
                    marked points: the rows without any not gathered)
            finish() of every term in list order into the rates,
            store(i, rates)

    The loop does not depend on the kernel (only the pass that fills the
    list does), so it is compiled once per term list and dimension.  The
    instantiation has no virtual calls and no branches on options: a term
    that is off is not in the list.

    The float lanes are compiled only where SPH_MIXED_PRECISION is defined
    (SPH_MIXED_PRECISION=1 ./Allwmake for libSPH; the unit tests always):
    they double the library's build time, and run slower than double on
    the machines measured (doc/benchmark.md).  singleLanesBuilt() says
    whether libSPH has them; without, sphSettings refuses pairPrecision
    mixed.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_fusedLoop_H
#define SPH_fusedLoop_H

#include "pairTerm.H"
#include "cellList.H"
#include "pairLanes.H"
#include "neighbourGather.H"
#include "gatheredKernel.H"
#include "threadRanges.H"
#include <tuple>
#include <cmath>
#include <utility>
#include <vector>
#include <algorithm>
#include <immintrin.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Whether this translation unit compiles the single-precision lanes
#ifdef SPH_MIXED_PRECISION
constexpr bool singleLanesCompiled = true;
#else
constexpr bool singleLanesCompiled = false;
#endif

//- Whether a loop with lanes takes the row path (particleRowLanes): 2D,
//  double, the points stored in cell order, on a CPU it is compiled for
template<int D>
inline bool rowPathApplies(const cellList<D>& cells, const bool single)
{
    return
        rowPathAvailable(D, singleLanesCompiled && single)
     && cells.inStorageOrder() && cells.nPoints() >= pairLanes;
}

//- Selects every particle, scans every neighbour list
struct everyParticle
{
    inline bool operator()(const label) const { return true; }
};

//- Stores nothing
struct noStore
{
    template<class Rates>
    inline void operator()(const label, const Rates&) const {}
    inline void operator()(const label) const {}
};


namespace detail
{

template<int D, class Sums, class... Terms, std::size_t... I>
inline void beginAll
(
    const label i,
    Sums& sums,
    std::index_sequence<I...>,
    const Terms&... terms
)
{
    (terms.begin(i, sums.template at<I>()), ...);
}

template<int D, class Sums, class... Terms, std::size_t... I>
__attribute__((always_inline)) inline void pairAll
(
    Sums& sums,
    const pairGeometry<D>& g,
    std::index_sequence<I...>,
    const Terms&... terms
)
{
    (terms.pair(sums.template at<I>(), g), ...);
}

template<int D, class Sums, class... Terms, std::size_t... I>
inline void finishAll
(
    const label i,
    Sums& sums,
    particleRates<D>& out,
    std::index_sequence<I...>,
    const Terms&... terms
)
{
    (terms.finish(i, sums.template at<I>(), sums, out), ...);
}

} // End namespace detail


namespace detail
{

template
<
    int D, class Sums, class LaneSums, class Geometry, class... Terms,
    std::size_t... I
>
SPH_LANE_INLINE void pairLanesAll
(
    LaneSums& lanes,
    const Sums& sums,
    const Geometry& g,
    std::index_sequence<I...>,
    const Terms&... terms
)
{
    (terms.pairLanes(std::get<I>(lanes), sums.template at<I>(), g), ...);
}

template<class Sums, class LaneSums, class... Terms, std::size_t... I>
SPH_LANE_INLINE void reduceLanesAll
(
    Sums& sums,
    const LaneSums& lanes,
    std::index_sequence<I...>,
    const Terms&... terms
)
{
    (terms.reduceLanes(sums.template at<I>(), std::get<I>(lanes)), ...);
}

//- The lanes of a and b (0-7: a's, 8-15: b's) picked by the first eight
//  indices plus those picked by the last eight: one level of the joint
//  reduction below
template<int... Pick>
SPH_LANE_INLINE lanePack laneAddPicked(const lanePack a, const lanePack b)
{
    static_assert(sizeof...(Pick) == 2*pairLanes, "two picks of 8 lanes");
    constexpr int p[] = {Pick...};
    return
        __builtin_shufflevector
        (
            a, b, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]
        )
      + __builtin_shufflevector
        (
            a, b, p[8], p[9], p[10], p[11], p[12], p[13], p[14], p[15]
        );
}

//- The packs of a lane accumulator (all its members are packs P)
template<class Term, class P>
constexpr int lanePacksOf()
{
    typedef typename Term::template laneAccumulator<P> packs;
    typedef typename Term::template laneAccumulator<double> sums;
    if constexpr (std::is_empty<packs>::value)
    {
        return 0;
    }
    else
    {
        static_assert
        (
            sizeof(packs)/sizeof(P) == sizeof(sums)/sizeof(double)
         && sizeof(packs) % sizeof(P) == 0
         && sizeof(sums) % sizeof(double) == 0,
            "a lane accumulator holds packs only"
        );
        return int(sizeof(packs)/sizeof(P));
    }
}

//- The double lanes of every term reduced together: the packs of all the
//  lane accumulators, eight at a time, transposed and summed in three
//  levels (7 pairs of shuffles and 7 adds for 8 packs, against 3 adds and
//  their shuffles per pack), each sum laneSum's own tree, bitwise; then
//  every term's reduceLanes on accumulators of doubles (laneSum of a
//  double is itself)
template<class Sums, class LaneSums, class... Terms, std::size_t... I>
SPH_LANE_INLINE void reduceDoubleLanesAll
(
    Sums& sums,
    const LaneSums& lanes,
    std::index_sequence<I...> seq,
    const Terms&... terms
)
{
    constexpr int counts[] = {lanePacksOf<Terms, lanePack>()..., 0};
    constexpr int K = (0 + ... + lanePacksOf<Terms, lanePack>());
    if constexpr (K == 0)
    {
        reduceLanesAll(sums, lanes, seq, terms...);
    }
    else
    {
        constexpr int K8 = (K + pairLanes - 1)/pairLanes*pairLanes;
        lanePack flat[K8];
        int offsets[sizeof...(Terms) + 1] = {};
        for (std::size_t t = 0; t < sizeof...(Terms); ++t)
        {
            offsets[t + 1] = offsets[t] + counts[t];
        }
        (
            (
                counts[I] > 0
              ? (void)std::memcpy
                (
                    flat + offsets[I], &std::get<I>(lanes),
                    counts[I]*sizeof(lanePack)
                )
              : (void)0
            ),
            ...
        );
        for (int k = K; k < K8; ++k) flat[k] = lanePack{};

        double total[K8];
        for (int k = 0; k < K8; k += pairLanes)
        {
            const lanePack* v = flat + k;
            lanePack h[4], q[2];
            for (int t = 0; t < 4; ++t)
            {
                h[t] = laneAddPicked
                <
                    0, 1, 2, 3, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15
                >(v[2*t], v[2*t + 1]);
            }
            for (int t = 0; t < 2; ++t)
            {
                q[t] = laneAddPicked
                <
                    0, 1, 4, 5, 8, 9, 12, 13, 2, 3, 6, 7, 10, 11, 14, 15
                >(h[2*t], h[2*t + 1]);
            }
            const lanePack s = laneAddPicked
            <
                0, 2, 4, 6, 8, 10, 12, 14, 1, 3, 5, 7, 9, 11, 13, 15
            >(q[0], q[1]);
            std::memcpy(total + k, &s, sizeof(s));
        }

        std::tuple<typename Terms::template laneAccumulator<double>...>
            reduced{};
        (
            (
                counts[I] > 0
              ? (void)std::memcpy
                (
                    &std::get<I>(reduced), total + offsets[I],
                    counts[I]*sizeof(double)
                )
              : (void)0
            ),
            ...
        );
        reduceLanesAll(sums, reduced, seq, terms...);
    }
}

//- The lanes of one particle's gathered list [0, padded) in precision T
//  (the pair arrays a, the neighbours j): blocks, reduction.  Compiled for
//  the generic x86-64 and for x86-64-v3 (AVX2, FMA) and v4 (AVX-512), the
//  loader choosing by the CPU (the distributed library runs on any x86-64).
template<int D, class T, class Sums, class... Terms>
__attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
void particleLanes
(
    const pairArrays<T, D>& a,
    const label* j,
    const label padded,
    Sums& sums,
    const Terms&... terms
)
{
    constexpr bool needsW = (false || ... || Terms::needsW);
    typedef laneGeometry<D, T> geometry;
    typedef typename geometry::pack pack;

    std::tuple<typename Terms::template laneAccumulator<pack>...> lanes{};
    const auto seq = std::index_sequence_for<Terms...>();

    for (label q = 0; q < padded; q += geometry::width)
    {
        geometry g;
        g.j = j + q;
        for (int d = 0; d < D; ++d) g.rij[d] = laneLoad(a.rij[d].data() + q);
        g.r2 = laneLoad(a.r2.data() + q);
        g.r = laneLoad(a.r.data() + q);
        g.F = laneLoad(a.F.data() + q);
        g.FV = laneLoad(a.FV.data() + q);
        g.Vj = laneLoad(a.Vj.data() + q);
        if constexpr (needsW) g.W = laneLoad(a.W.data() + q);
        pairLanesAll<D>(lanes, sums, g, seq, terms...);
    }
    if constexpr (std::is_same<T, double>::value)
    {
        reduceDoubleLanesAll(sums, lanes, seq, terms...);
    }
    else
    {
        reduceLanesAll(sums, lanes, seq, terms...);
    }
}


// The row path: compiled for x86-64-v4 only (rowLanesCpu(); a target
// attribute on a template does not reach its instances with this compiler,
// the pragma does)
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")

//- The neighbours of particle i in blocks of 8 particles that are
//  neighbours in memory (points stored in cell order: sorted position k
//  is particle k), not gathered into a list.  Each row of cells around
//  x_i, [b, e), is cut into blocks [k, k + 8) (the last block of the cloud
//  moved back to end at n, its lanes before k masked); a lane is a pair
//  where b <= j < e, j != i and r^2 < R^2, else a null pair.  A block's
//  x_ij and r^2 go to the slots of buf, one kernel pass fills r, F (and W)
//  of every slot, and the terms' lanes read each per-j field of a block
//  with one contiguous load (laneRowGeometry).  More pairs are evaluated
//  than the gathered list's (the candidates, not the neighbours), with no
//  list to compact and no field read lane by lane: in 2D that pays,
//  in 3D (5 times as many candidates as neighbours) it does not
//  (doc/benchmark.md).
template<int D, class Sums, class... Terms>
void particleRowLanes
(
    const cellList<D>& cells,
    const label i,
    const double* __restrict__ V,
    const gatheredKernel<D>& kern,
    pairBuffer<D>& buf,
    Sums& sums,
    const Terms&... terms
)
{
    constexpr bool needsW = (false || ... || Terms::needsW);
    constexpr int w = pairLanes;
    typedef laneRowGeometry<D> geometry;
    const auto seq = std::index_sequence_for<Terms...>();

    const label n = cells.nPoints();
    const double R2 = kern.R()*kern.R();
    const double* xs[D];
    Vec<D> xi;
    for (int d = 0; d < D; ++d)
    {
        xs[d] = cells.sortedCoord(d);
        xi[d] = xs[d][i];
    }
    label b[cellList<D>::maxRanges], e[cellList<D>::maxRanges];
    const int nr = cells.candidateRanges(xi, b, e);

    // The slots and their count (a block per rowStart entry but the last)
    double* __restrict__ rb[D];
    double* __restrict__ r2b;
    label* __restrict__ sb;
    label slots;
    const auto view = [&]()
    {
        slots = buf.rowStart.empty() ? 0 : label(buf.rowStart.size() - 1)*w;
        for (int d = 0; d < D; ++d) rb[d] = buf.rij[d].data();
        r2b = buf.r2.data();
        sb = buf.rowStart.data();
    };
    view();
    // Grown where a row could overrun them (rarely: the buffer is kept
    // between particles), checked row by row: no pass over the rows
    // before (the ranges' stores are then read back as scalars)
    const auto grow = [&](const label need)
    {
        if (need > slots)
        {
            buf.reserve(need);
            view();
        }
    };
    const lanePack lane = {0, 1, 2, 3, 4, 5, 6, 7};
    lanePack xiv[D];
    for (int d = 0; d < D; ++d) xiv[d] = laneSplat(xi[d]);
    const lanePack zero = laneSplat(0.0);
    const lanePack R2v = laneSplat(R2);

    label m = 0;
    for (int r = 0; r < nr; ++r)
    {
        grow(m + e[r] - b[r] + w);
        const double er = double(e[r]);
        for (label k = b[r]; k < e[r]; k += w)
        {
            const label s0 = std::min<label>(k, n - w);
            const lanePack L = lane + double(s0);
            const auto live = (L >= double(k)) & (L < er) & (L != double(i));
            lanePack rij[D];
            lanePack r2 = zero;
            for (int d = 0; d < D; ++d)
            {
                rij[d] = xiv[d] - laneLoad(xs[d] + s0);
                r2 += rij[d]*rij[d];
            }
            const auto in = live & (r2 < R2v);
            for (int d = 0; d < D; ++d)
            {
                const lanePack v = in ? rij[d] : zero;
                std::memcpy(rb[d] + m, &v, sizeof(v));
            }
            const lanePack r2m = in ? r2 : R2v;
            std::memcpy(r2b + m, &r2m, sizeof(r2m));
            sb[m/w] = s0;
            // A block with no pair is dropped (its slots written over by
            // the next): a quarter of a row's blocks in 2D, the outer
            // rows' ends.  With no branch (which blocks are empty is not
            // predictable)
            m += _mm512_test_epi64_mask(__m512i(in), __m512i(in)) ? w : 0;
        }
    }
    kern.template rowPass<needsW>(m, buf);

    std::tuple<typename Terms::template laneAccumulator<lanePack>...> lanes{};
    for (label q = 0; q < m; q += w)
    {
        geometry g;
        g.j0 = sb[q/w];
        for (int d = 0; d < D; ++d) g.rij[d] = laneLoad(buf.rij[d].data() + q);
        g.r2 = laneLoad(buf.r2.data() + q);
        g.r = laneLoad(buf.r.data() + q);
        g.F = laneLoad(buf.F.data() + q);
        g.Vj = laneLoad(V + g.j0);
        g.FV = g.F*g.Vj;
        if constexpr (needsW) g.W = laneLoad(buf.W.data() + q);
        pairLanesAll<D>(lanes, sums, g, seq, terms...);
    }
    reduceDoubleLanesAll(sums, lanes, seq, terms...);
}

#pragma GCC pop_options


//- The pairs [0, nb) of one particle's gathered list one by one, in the
//  list's order (the terms without a lane form); a term alone in its list
//  that filters its neighbours (pairTerm.H) gets those it visits
template<int D, class Sums, class... Terms>
void particlePairs
(
    pairBuffer<D>& buf,
    label nb,
    Sums& sums,
    const Terms&... terms
)
{
    constexpr bool needsW = (false || ... || Terms::needsW);
    constexpr bool filter =
        sizeof...(Terms) == 1 && (true && ... && filtersNeighbours<Terms>::value);
    const auto seq = std::index_sequence_for<Terms...>();

    // The entries visited: kept first, every entry written and the count
    // advanced by the test (which neighbours pass is unpredictable)
    label* __restrict__ kept = buf.kept.data();
    if constexpr (filter)
    {
        const auto& term = std::get<0>(std::forward_as_tuple(terms...));
        label m = 0;
        for (label q = 0; q < nb; ++q)
        {
            kept[m] = q;
            m += label(term.visits(buf.j[q]));
        }
        nb = m;
    }

    for (label k = 0; k < nb; ++k)
    {
        const label q = filter ? kept[k] : k;
        pairGeometry<D> g;
        g.j = buf.j[q];
        for (int d = 0; d < D; ++d) g.rij[d] = buf.rij[d][q];
        g.r2 = buf.r2[q];
        g.r = buf.r[q];
        g.F = buf.F[q];
        g.Vj = buf.Vj[q];
        g.FV = buf.FV[q];
        if constexpr (needsW) g.W = buf.W[q];
        pairAll<D>(sums, g, seq, terms...);
    }
}

} // End namespace detail


//- The fused loop over the owned particles [0, n).
//  select(i): compute particle i; scan(i): visit its neighbours (else the
//  terms finish on empty sums); skip(i): for an unselected particle;
//  store(i, rates): the rates of a finished one; init(i): the rates'
//  start value (body forces).
//  Where every term has a lane form (pairLanes.H) the neighbours are
//  gathered into a compact list and evaluated in blocks of pairLanes;
//  otherwise one by one in the cells' order.  Each thread computes the
//  particles of its range in ranges (threadRanges.H).
template
<
    int D,
    class Select, class Scan, class Init, class Store, class Skip,
    class... Terms
>
void fusedLoop
(
    const cellList<D>& cells,
    const std::vector<Vec<D>>& x,
    const double* __restrict__ V,
    const label n,
    const threadRanges& ranges,
    const gatheredKernel<D>& kern,
    const Select& select,
    const Scan& scan,
    const Init& init,
    const Store& store,
    const Skip& skip,
    const Terms&... terms
)
{
    typedef termSums<Terms...> sumsType;
    constexpr bool needsW = (false || ... || Terms::needsW);
    constexpr bool lanes = (true && ... && hasLaneForm<Terms>::value);
    // (a term alone that visits only the marked points: the rows without
    // any are not gathered)
    constexpr bool markedOnly =
        sizeof...(Terms) == 1 && (true && ... && visitsMarkedOnly<Terms>::value);
    const auto seq = std::index_sequence_for<Terms...>();
    const Vec<D>* __restrict__ p = x.data();
    // (a list without lanes is evaluated pair by pair, in double)
    const bool single = kern.single();
    const double R2 = kern.R()*kern.R();
    const bool rows = lanes && rowPathApplies(cells, single);

    #pragma omp parallel
    {
        // One list per thread, kept between loops
        static thread_local pairBuffer<D> buf;

        // The thread's own range, the same as the other loops of the step
        label b, e;
        ranges.range(n, b, e);
        const double start = omp_get_wtime();
        for (label i = b; i < e; ++i)
        {
            if (!select(i))
            {
                skip(i);
                continue;
            }
            sumsType sums;
            detail::beginAll<D>(i, sums, seq, terms...);

            const bool visit = scan(i);
            bool rowDone = false;
            if constexpr (lanes && D == 2)
            {
                if (visit && rows)
                {
                    detail::particleRowLanes<D>
                    (
                        cells, i, V, kern, buf, sums, terms...
                    );
                    rowDone = true;
                }
            }
            if (visit && !rowDone)
            {
                label padded = 0;
                const label nb =
                    gatherNeighbours<D>(cells, p, i, buf, padded, markedOnly);
                if constexpr (lanes)
                {
                    // (a build without the float lanes runs double)
                    if (singleLanesCompiled && single)
                    {
                        padded = buf.padTo(i, padded, laneWidth<float>, R2);
                        kern.template pass<needsW, float>(V, nb, padded, buf);
                        if constexpr (singleLanesCompiled)
                        {
                            detail::particleLanes<D, float>
                            (
                                buf.single, buf.j.data(), padded, sums,
                                terms...
                            );
                        }
                    }
                    else
                    {
                        kern.template pass<needsW>(V, nb, padded, buf);
                        detail::particleLanes<D, double>
                        (
                            buf, buf.j.data(), padded, sums, terms...
                        );
                    }
                }
                else
                {
                    kern.template pass<needsW>(V, nb, padded, buf);
                    detail::particlePairs<D>(buf, nb, sums, terms...);
                }
            }

            particleRates<D> out;
            init(i, out);
            detail::finishAll<D>(i, sums, out, seq, terms...);
            store(i, out);
        }
        // (the next split of the ranges follows the times)
        ranges.addBusy(n, omp_get_wtime() - start);
    }
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
