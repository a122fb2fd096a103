/*---------------------------------------------------------------------------*\
Description
    The compact neighbour list of one particle for the lanes of the fused
    pair loop (pairLanes.H): the points j != i of the cells around x_i with
    |x_i - x_j|^2 < R^2, in the cells' order, as j, x_ij and r^2 arrays,
    padded with null pairs (j = i, x_ij = 0, r^2 = R^2) to a whole number
    of blocks of pairLanes.

    Two implementations give the same list:
    - scalar: every candidate is written and kept by advancing the count
      (no branch per candidate: the in/out pattern of a cell's candidates
      is random, and a mispredicted branch costs more than the test);
    - AVX-512 (where the CPU has AVX-512 F and VL): eight candidates at a
      time from the cell list's sorted copy of the positions (contiguous:
      no gather), the ones inside compressed into registers and stored
      unaligned (a compressing store to memory is slow on some cores).
    gatherNeighbours() takes the AVX-512 one where the CPU has it (decided
    once); the library is built for generic x86-64 and runs on any.

SourceFiles
    neighbourGather.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_neighbourGather_H
#define SPH_neighbourGather_H

#include "cellList.H"
#include "pairLanes.H"
#include <vector>
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The pair arrays of a neighbour list in precision T (structure of
//  arrays)
template<class T, int D>
struct pairArrays
{
    std::vector<T> rij[D];
    std::vector<T> r2, r, F, FV, Vj, W;

    inline void resize(const label m)
    {
        for (int d = 0; d < D; ++d) rij[d].resize(m);
        r2.resize(m);
        r.resize(m);
        F.resize(m);
        FV.resize(m);
        Vj.resize(m);
        W.resize(m);
    }
};


//- One thread's neighbour list of the particle being computed, in
//  structure-of-arrays form, padded to whole blocks of pairLanes; the
//  single-precision copy of its pair arrays for pairPrecision mixed
template<int D>
struct pairBuffer
:
    public pairArrays<double, D>
{
    std::vector<label> j;
    pairArrays<float, D> single;
    //- The entries a filtering term visits (fusedLoop.H)
    std::vector<label> kept;
    //- The first particle of each block of the row path (fusedLoop.H)
    std::vector<label> rowStart;

    //- Room for n candidates, the largest block of padding and a vector's
    //  overrun (grows only)
    inline void reserve(label n)
    {
        n += 2*maxPairLanes;
        if (label(j.size()) >= n) return;
        const label m = std::max<label>(n, 2*label(j.size()));
        j.resize(m);
        this->resize(m);
        single.resize(m);
        kept.resize(m);
        rowStart.resize(m/pairLanes + 1);
    }

    //- More null pairs (j = i, x_ij = 0, r^2 = R2), from padded to a whole
    //  number of blocks of width; returns the new padded count
    inline label padTo
    (
        const label i,
        const label padded,
        const label width,
        const double R2
    )
    {
        const label to = ((padded + width - 1)/width)*width;
        for (label q = padded; q < to; ++q)
        {
            j[q] = i;
            for (int d = 0; d < D; ++d) this->rij[d][q] = 0;
            this->r2[q] = R2;
        }
        return to;
    }
};


//- The list of particle i (positions p, the cell list built on them);
//  returns the count of neighbours, padded: the padded count.  markedOnly:
//  the rows of cells with no marked point (cellList::countMarked) are
//  left out, for a loop that visits only the marked neighbours.
template<int D>
label gatherNeighbours
(
    const cellList<D>& cells,
    const Vec<D>* p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly = false
);

//- The scalar implementation
template<int D>
label gatherNeighboursScalar
(
    const cellList<D>& cells,
    const Vec<D>* p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly = false
);

//- The AVX-512 implementation (only where avx512Gather())
template<int D>
label gatherNeighboursAvx512
(
    const cellList<D>& cells,
    const Vec<D>* p,
    const label i,
    pairBuffer<D>& buf,
    label& padded,
    const bool markedOnly = false
);

//- Whether this CPU runs the AVX-512 implementation
bool avx512Gather();

//- Whether this CPU runs the pair loops' row path (fusedLoop.H: compiled
//  for x86-64-v4 only)
bool rowLanesCpu();

//- Whether the loops may take the row path where it applies (on by
//  default; setRowLanes(false): the gathered lists always, for a
//  comparison)
bool rowLanesEnabled();
void setRowLanes(const bool on);

//- Whether a D-dimensional run can take the row path (single: the pair
//  arithmetic in single precision): 2D, double, switched on, a CPU it is
//  compiled for.  It then needs the points stored in cell order.
inline bool rowPathAvailable(const int D, const bool single)
{
    return D == 2 && !single && rowLanesEnabled() && rowLanesCpu();
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
