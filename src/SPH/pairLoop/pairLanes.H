/*---------------------------------------------------------------------------*\
Description
    SIMD lanes of the fused pair loop: a block of pairLanes pairs (i, j_l),
    l = 0 .. pairLanes - 1, evaluated at once.

    The neighbours of particle i are gathered into a compact list, padded
    to whole blocks with null pairs (j = i, F = FV = W = V_j = 0: every
    term's contribution is a product with F, F V_j or W, so a null pair
    adds exactly zero), and each block is handed to the terms as packs of
    doubles (GCC vector extensions: one register on AVX-512, two on AVX2,
    four SSE2 operations on a generic x86-64 build).  Per-j fields are
    gathered lane by lane.

    A term that has a lane form sets hasLanes and provides

    \verbatim
        //- Pack-valued partial sums, zero-initialised per particle
        struct laneAccumulator { lanePack ...; };

        //- One block (acc holds the i-values set by begin())
        inline void pairLanes
        (
            laneAccumulator& la,
            const accumulator& acc,
            const laneGeometry<D>& g
        ) const;

        //- Add the lanes' sums into acc (fixed lane order, before finish)
        inline void reduceLanes
        (
            accumulator& acc,
            const laneAccumulator& la
        ) const;
    \endverbatim

    The loop uses the lanes only where every term of its list has them;
    otherwise it visits the neighbours one by one (fusedLoop.H).  The sums
    are deterministic (the neighbour order and the lane order are those of
    the cell list), so results do not depend on the thread count.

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

//- Pairs per block
constexpr int pairLanes = 8;

//- pairLanes doubles
typedef double lanePack __attribute__((vector_size(8*pairLanes)));

#define SPH_LANE_INLINE __attribute__((always_inline)) inline


//- The geometry and kernel values of one block of pairs
template<int D>
struct laneGeometry
{
    //- Neighbour indices (pairLanes of them)
    const label* j;
    lanePack rij[D];
    lanePack r2, r, F, FV, Vj, W;
};


SPH_LANE_INLINE lanePack laneLoad(const double* __restrict__ p)
{
    lanePack v;
    std::memcpy(&v, p, sizeof(v));
    return v;
}

SPH_LANE_INLINE lanePack laneSplat(const double s)
{
    lanePack v = {};
    return v + s;
}

SPH_LANE_INLINE lanePack laneGather
(
    const double* __restrict__ f,
    const label* __restrict__ j
)
{
    lanePack v;
    for (int l = 0; l < pairLanes; ++l) v[l] = f[j[l]];
    return v;
}

//- Component d of a vector field
template<int D>
SPH_LANE_INLINE lanePack laneGather
(
    const Vec<D>* __restrict__ f,
    const label* __restrict__ j,
    const int d
)
{
    lanePack v;
    for (int l = 0; l < pairLanes; ++l) v[l] = f[j[l]][d];
    return v;
}

//- 1 where flag[j_l] == value, else 0
SPH_LANE_INLINE lanePack laneIs
(
    const std::uint8_t* __restrict__ flag,
    const label* __restrict__ j,
    const std::uint8_t value
)
{
    lanePack v;
    for (int l = 0; l < pairLanes; ++l) v[l] = flag[j[l]] == value ? 1.0 : 0.0;
    return v;
}

SPH_LANE_INLINE lanePack laneMin(const lanePack a, const lanePack b)
{
    return a < b ? a : b;
}

SPH_LANE_INLINE lanePack laneMax(const lanePack a, const lanePack b)
{
    return a > b ? a : b;
}

//- The lanes' sum, in lane order
SPH_LANE_INLINE double laneSum(const lanePack v)
{
    double s = 0;
    for (int l = 0; l < pairLanes; ++l) s += v[l];
    return s;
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
