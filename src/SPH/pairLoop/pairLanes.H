/*---------------------------------------------------------------------------*\
Description
    SIMD lanes of the fused pair loop: a block of pairs (i, j_l), evaluated
    at once, in the pair arithmetic's precision T:
    - double (the default): blocks of 8 pairs, packs of 8 doubles;
    - float (pairPrecision mixed): blocks of 16 pairs, packs of 16 floats.
    A pack is 64 bytes either way (GCC vector extensions: one register on
    AVX-512, two on AVX2, four SSE2 operations on a generic x86-64 build).

    The neighbours of particle i are gathered into a compact list, padded
    to whole blocks with null pairs (j = i, F = FV = W = V_j = 0: every
    term's contribution is a product with F, F V_j or W, so a null pair
    adds exactly zero), and each block is handed to the terms.  Per-j
    fields are gathered lane by lane from the double fields; in single
    precision a difference f_j - f_i (laneGatherDiff) is formed in double
    before it is rounded, so that a field far from zero (a density near
    rho0, a velocity on a moving frame) keeps the digits of its difference.
    The lanes' partial sums are added into double sums per particle
    (laneSum).  In the row path (fusedLoop.H: 2D, the particles stored in
    cell order) a block is 8 particles neighbouring in memory, some masked
    to null pairs (laneRowGeometry), and the helpers read each of its
    fields with one contiguous load.

    A term that has a lane form sets hasLanes and provides

    \verbatim
        //- Pack-valued partial sums (P: the pack), zero per particle
        template<class P>
        struct laneAccumulator { P ...; };

        //- One block (acc holds the i-values set by begin()); G is
        //  laneGeometry<D, T>
        template<class G>
        inline void pairLanes
        (
            laneAccumulator<typename G::pack>& la,
            const accumulator& acc,
            const G& g
        ) const;

        //- Add the lanes' sums into acc (fixed lane order, before finish)
        template<class P>
        inline void reduceLanes
        (
            accumulator& acc,
            const laneAccumulator<P>& la
        ) const;
    \endverbatim

    written once for both precisions with the helpers below (a double
    value enters a pack by laneSplat<P>).  The loop uses the lanes only
    where every term of its list has them; otherwise it visits the
    neighbours one by one in double (fusedLoop.H).  The sums are
    deterministic (the neighbour order and the lane order are those of the
    cell list), so results do not depend on the thread count.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_pairLanes_H
#define SPH_pairLanes_H

#include "sphVector.H"
#include "label.H"
#include <cstdint>
#include <cstring>
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Bytes of a pack
constexpr int laneBytes = 64;

//- Pairs per block of T
template<class T>
constexpr int laneWidth = laneBytes/int(sizeof(T));

//- Pairs per double block (the default precision)
constexpr int pairLanes = laneWidth<double>;

//- The most pairs per block (the padding the gathered list leaves room for)
constexpr int maxPairLanes = laneWidth<float>;

//- The pack of T
template<class T> struct lanePackOf;

template<> struct lanePackOf<double>
{
    typedef double type __attribute__((vector_size(laneBytes)));
};

template<> struct lanePackOf<float>
{
    typedef float type __attribute__((vector_size(laneBytes)));
};

//- pairLanes doubles
typedef lanePackOf<double>::type lanePack;

//- The element type of pack P
template<class P>
using laneElement = std::remove_cv_t<std::remove_reference_t<decltype(P{}[0])>>;

#define SPH_LANE_INLINE __attribute__((always_inline)) inline


//- The geometry and kernel values of one block of pairs, in precision T
template<int D, class T = double>
struct laneGeometry
{
    typedef T scalar;
    typedef typename lanePackOf<T>::type pack;
    static constexpr int width = laneWidth<T>;
    //- The neighbours are listed by index (j), not a run of particles
    static constexpr bool contiguous = false;

    //- Neighbour indices (width of them)
    const label* j;
    pack rij[D];
    pack r2, r, F, FV, Vj, W;
};


//- A block of the row path (fusedLoop.H, double): the neighbours are the
//  particles j0 .. j0 + 7 in storage, some of them masked (F = F V_j = W =
//  0, x_ij = 0, r^2 = R^2: a null pair, whatever particle the lane holds),
//  so that a field of the block is one contiguous load
template<int D>
struct laneRowGeometry
{
    typedef double scalar;
    typedef lanePack pack;
    static constexpr int width = pairLanes;
    static constexpr bool contiguous = true;

    //- The first particle of the block
    label j0;
    pack rij[D];
    pack r2, r, F, FV, Vj, W;
};


template<class T>
SPH_LANE_INLINE typename lanePackOf<T>::type laneLoad(const T* __restrict__ p)
{
    typename lanePackOf<T>::type v;
    std::memcpy(&v, p, sizeof(v));
    return v;
}

//- s in every lane (rounded to the pack's precision)
template<class P = lanePack>
SPH_LANE_INLINE P laneSplat(const double s)
{
    P v = {};
    return v + laneElement<P>(s);
}

namespace detail
{

//- Component d of the vectors f[0 .. 7] (one pack per component: the
//  vectors' components are interleaved in memory)
template<int D>
SPH_LANE_INLINE lanePack laneRowComponent
(
    const Vec<D>* __restrict__ f,
    const int d
)
{
    static_assert(sizeof(Vec<D>) == D*sizeof(double), "packed vectors");
    const double* __restrict__ c = f[0].c;
    if constexpr (D == 2)
    {
        const lanePack lo = laneLoad(c);
        const lanePack hi = laneLoad(c + pairLanes);
        return d == 0
            ? __builtin_shufflevector(lo, hi, 0, 2, 4, 6, 8, 10, 12, 14)
            : __builtin_shufflevector(lo, hi, 1, 3, 5, 7, 9, 11, 13, 15);
    }
    else
    {
        lanePack v;
        for (int l = 0; l < pairLanes; ++l) v[l] = c[D*l + d];
        return v;
    }
}

//- f_j of 8 lanes in double (j: their indices)
template<class Fetch>
SPH_LANE_INLINE lanePack laneFetch(const Fetch& fetch, const label* __restrict__ j)
{
    lanePack v;
    for (int l = 0; l < pairLanes; ++l) v[l] = fetch(j[l]);
    return v;
}

//- Two double packs rounded into one float pack (lanes 0-7, 8-15)
SPH_LANE_INLINE lanePackOf<float>::type laneRound
(
    const lanePack lo,
    const lanePack hi
)
{
    typedef float half __attribute__((vector_size(laneBytes/2)));
    const half a = __builtin_convertvector(lo, half);
    const half b = __builtin_convertvector(hi, half);
    return __builtin_shufflevector
    (
        a, b, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15
    );
}

//- fetch(j) - fi of the block (iMinusJ: fi - fetch(j)): in double, the
//  difference formed in double (8 lanes at a time) and rounded once in
//  single precision
template<bool iMinusJ = false, class G, class Fetch>
SPH_LANE_INLINE typename G::pack laneFetchBlock
(
    const Fetch& fetch,
    const G& g,
    const double fi
)
{
    const auto diff = [&](const lanePack fj)
    {
        if constexpr (iMinusJ) return fi - fj;
        else return fj - fi;
    };
    if constexpr (std::is_same<typename G::scalar, double>::value)
    {
        return diff(laneFetch(fetch, g.j));
    }
    else
    {
        return laneRound
        (
            diff(laneFetch(fetch, g.j)),
            diff(laneFetch(fetch, g.j + pairLanes))
        );
    }
}

} // End namespace detail


//- f_j of the block
template<class G>
SPH_LANE_INLINE typename G::pack laneGather
(
    const double* __restrict__ f,
    const G& g
)
{
    if constexpr (G::contiguous)
    {
        return laneLoad(f + g.j0);
    }
    else if constexpr (std::is_same<typename G::scalar, double>::value)
    {
        return detail::laneFetch([=](const label j) { return f[j]; }, g.j);
    }
    else
    {
        return detail::laneFetchBlock([=](const label j) { return f[j]; }, g, 0.0);
    }
}

//- Component d of a vector field
template<int D, class G>
SPH_LANE_INLINE typename G::pack laneGather
(
    const Vec<D>* __restrict__ f,
    const G& g,
    const int d
)
{
    if constexpr (G::contiguous)
    {
        return detail::laneRowComponent<D>(f + g.j0, d);
    }
    else
    {
        const auto fetch = [=](const label j) { return f[j][d]; };
        if constexpr (std::is_same<typename G::scalar, double>::value)
        {
            return detail::laneFetch(fetch, g.j);
        }
        else
        {
            return detail::laneFetchBlock(fetch, g, 0.0);
        }
    }
}

//- f_j - fi of the block, the difference formed in double
template<class G>
SPH_LANE_INLINE typename G::pack laneGatherDiff
(
    const double* __restrict__ f,
    const G& g,
    const double fi
)
{
    if constexpr (G::contiguous)
    {
        return laneLoad(f + g.j0) - fi;
    }
    else
    {
        return detail::laneFetchBlock([=](const label j) { return f[j]; }, g, fi);
    }
}

//- Component d of f_j - fi, formed in double
template<int D, class G>
SPH_LANE_INLINE typename G::pack laneGatherDiff
(
    const Vec<D>* __restrict__ f,
    const G& g,
    const int d,
    const double fi
)
{
    if constexpr (G::contiguous)
    {
        return detail::laneRowComponent<D>(f + g.j0, d) - fi;
    }
    else
    {
        return detail::laneFetchBlock([=](const label j) { return f[j][d]; }, g, fi);
    }
}

//- Component d of fi - f_j, formed in double
template<int D, class G>
SPH_LANE_INLINE typename G::pack laneGatherDiffFrom
(
    const double fi,
    const Vec<D>* __restrict__ f,
    const G& g,
    const int d
)
{
    if constexpr (G::contiguous)
    {
        return fi - detail::laneRowComponent<D>(f + g.j0, d);
    }
    else
    {
        return detail::laneFetchBlock<true>
        (
            [=](const label j) { return f[j][d]; }, g, fi
        );
    }
}

//- 1 where flag[j_l] == value, else 0
template<class G>
SPH_LANE_INLINE typename G::pack laneIs
(
    const std::uint8_t* __restrict__ flag,
    const G& g,
    const std::uint8_t value
)
{
    // (the test's value converted, not branched on: a wall among the
    // fluid neighbours is not predictable)
    typedef typename G::scalar T;
    if constexpr (G::contiguous)
    {
        // (the 8 flags as one word, each lane shifting its byte down)
        typedef std::uint64_t words __attribute__((vector_size(laneBytes)));
        static_assert(G::width == 8, "a byte per lane of a 64-bit word");
        std::uint64_t b;
        std::memcpy(&b, flag + g.j0, sizeof(b));
        const words shift = {0, 8, 16, 24, 32, 40, 48, 56};
        const words w = ((words{} + b) >> shift) & 0xff;
        return w == words{} + std::uint64_t(value)
            ? laneSplat<typename G::pack>(1.0)
            : laneSplat<typename G::pack>(0.0);
    }
    else
    {
        typename G::pack v;
        for (int l = 0; l < G::width; ++l)
        {
            v[l] = T(flag[g.j[l]] == value);
        }
        return v;
    }
}

template<class P>
SPH_LANE_INLINE P laneMin(const P a, const P b)
{
    return a < b ? a : b;
}

template<class P>
SPH_LANE_INLINE P laneMax(const P a, const P b)
{
    return a > b ? a : b;
}

//- The lanes' sum in double, in a fixed order: halves added pairwise,
//  (0 + 4) + (2 + 6) and (1 + 5) + (3 + 7), then those two (three
//  dependent adds, not eight: it ends every particle's loop); a float
//  pack's halves first added in double
template<class P>
SPH_LANE_INLINE double laneSum(const P v)
{
    if constexpr (std::is_same<laneElement<P>, double>::value)
    {
        static_assert(pairLanes == 8, "the tree is written for 8 lanes");
        typedef double quarter __attribute__((vector_size(4*sizeof(double))));
        typedef double pair __attribute__((vector_size(2*sizeof(double))));
        const quarter h =
            __builtin_shufflevector(v, v, 0, 1, 2, 3)
          + __builtin_shufflevector(v, v, 4, 5, 6, 7);
        const pair q =
            __builtin_shufflevector(h, h, 0, 1)
          + __builtin_shufflevector(h, h, 2, 3);
        return q[0] + q[1];
    }
    else
    {
        typedef float half __attribute__((vector_size(laneBytes/2)));
        const half a = __builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7);
        const half b =
            __builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15);
        return laneSum
        (
            __builtin_convertvector(a, lanePack)
          + __builtin_convertvector(b, lanePack)
        );
    }
}


//- A lane sum already reduced (fusedLoop.H's joint reduction hands the
//  terms' reduceLanes accumulators of doubles)
SPH_LANE_INLINE double laneSum(const double v)
{
    return v;
}

//- Whether term T has a lane form
template<class T, class = void>
struct hasLaneForm : std::false_type {};

template<class T>
struct hasLaneForm<T, std::enable_if_t<T::hasLanes>> : std::true_type {};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
