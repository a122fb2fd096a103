/*---------------------------------------------------------------------------*\
Description
    The neighbours' records of the rate loop's lanes (pairLanes.H): one
    record of laneRecord<D>::width doubles per particle (owned and halo),
    the fields most pair terms read of j:

        2D: u_x u_y  u_w,x u_w,y  rho  p  m (sign bit set: not fluid)
        3D: u_x u_y u_z  u_w,x u_w,y u_w,z  rho  p

    built once per rate evaluation (buildLaneRecords) and read by every
    block of 8 pairs whole: 8 loads of 8 doubles, transposed into 8 packs
    (loadRecords), in place of a lane-by-lane gather of every field by every
    term (8 scalar loads and 8 index loads per field and block).  The
    transpose is written for the CPU the lanes run on: AVX-512 (one 8x8
    transpose of 512-bit packs), AVX2 (four 4x4 transposes of 256-bit
    halves), otherwise the lane-by-lane reads of the records; the lanes are
    compiled for the three (target_clones), each running its own branch.
    The values are the fields' own, bitwise: |m| and the sign bit are
    exact.

    Memory: 56 (2D) or 64 (3D) bytes per particle.

SourceFiles
    laneRecords.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_laneRecords_H
#define SPH_laneRecords_H

#include "pairLanes.H"
#include "particleSet.H"
#include <cstring>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The records of the particles [0, ps.size()) into rec (resized; room
//  for a whole 8-double load of the last record)
template<int D>
void buildLaneRecords(const particleSet<D>& ps, std::vector<double>& rec);

//- The transpose the CPU runs: 2 AVX-512 (x86-64-v4), 1 AVX2
//  (x86-64-v3), 0 other (decided once, as the lanes' clones are)
int laneRecordIsa();


namespace detail
{

typedef double laneHalf __attribute__((vector_size(laneBytes/2)));

SPH_LANE_INLINE laneHalf laneLoadHalf(const double* p)
{
    laneHalf v;
    std::memcpy(&v, p, sizeof(v));
    return v;
}

//- Columns o of the 4x4 block of rows a, b, c, d
SPH_LANE_INLINE void laneTranspose4
(
    const laneHalf a, const laneHalf b, const laneHalf c, const laneHalf d,
    laneHalf o[4]
)
{
    const laneHalf t0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);
    const laneHalf t1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
    const laneHalf t2 = __builtin_shufflevector(c, d, 0, 4, 2, 6);
    const laneHalf t3 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
    o[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    o[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    o[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    o[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

//- The records of the 8 neighbours j of a block as 8 packs (slot s of
//  lane l in out[s][l]; slots from W on are not the particles': unused)
template<int W>
SPH_LANE_INLINE void loadRecords
(
    const double* __restrict__ rec,
    const label* __restrict__ j,
    const int isa,
    lanePack out[laneRecordSlots]
)
{
    static_assert(pairLanes == 8 && laneRecordSlots == 8, "8x8 blocks");
    const double* p[8];
    for (int l = 0; l < 8; ++l) p[l] = rec + std::ptrdiff_t(W)*j[l];

    if (isa == 2)
    {
        // 8x8 in 512-bit packs: pairs of lanes, pairs of pairs, halves
        lanePack r[8], t[8], u[8];
        for (int l = 0; l < 8; ++l) r[l] = laneLoad(p[l]);
        for (int l = 0; l < 8; l += 2)
        {
            t[l] = __builtin_shufflevector(r[l], r[l+1], 0, 8, 2, 10, 4, 12, 6, 14);
            t[l+1] = __builtin_shufflevector(r[l], r[l+1], 1, 9, 3, 11, 5, 13, 7, 15);
        }
        for (int l = 0; l < 8; l += 4)
        {
            for (int k = 0; k < 2; ++k)
            {
                u[l+k] = __builtin_shufflevector(t[l+k], t[l+k+2], 0, 1, 8, 9, 4, 5, 12, 13);
                u[l+k+2] = __builtin_shufflevector(t[l+k], t[l+k+2], 2, 3, 10, 11, 6, 7, 14, 15);
            }
        }
        for (int k = 0; k < 4; ++k)
        {
            out[k] = __builtin_shufflevector(u[k], u[k+4], 0, 1, 2, 3, 8, 9, 10, 11);
            out[k+4] = __builtin_shufflevector(u[k], u[k+4], 4, 5, 6, 7, 12, 13, 14, 15);
        }
    }
    else if (isa == 1)
    {
        // Four 4x4 blocks of 256-bit halves (slots 0-3, 4-7 of lanes
        // 0-3, 4-7), each pack put together from two halves in memory
        // (no 512-bit shuffles: AVX2 has none)
        laneHalf o[4][4];
        for (int h = 0; h < 2; ++h)
        {
            for (int s = 0; s < 2; ++s)
            {
                laneTranspose4
                (
                    laneLoadHalf(p[4*h] + 4*s), laneLoadHalf(p[4*h+1] + 4*s),
                    laneLoadHalf(p[4*h+2] + 4*s), laneLoadHalf(p[4*h+3] + 4*s),
                    o[2*s + h]
                );
            }
        }
        for (int s = 0; s < 2; ++s)
        {
            for (int k = 0; k < 4; ++k)
            {
                double both[8];
                std::memcpy(both, &o[2*s][k], sizeof(laneHalf));
                std::memcpy(both + 4, &o[2*s + 1][k], sizeof(laneHalf));
                out[4*s + k] = laneLoad(both);
            }
        }
    }
    else
    {
        for (int s = 0; s < W; ++s)
        {
            for (int l = 0; l < 8; ++l) out[s][l] = p[l][s];
        }
    }
}

} // End namespace detail

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
