/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::cellList

Description
    Cell-linked list for neighbour search: the bounding box of the points is
    cut into cells whose side is at least the support radius R, the points
    are counting-sorted by cell (two passes, O(N)), and the neighbours of a
    point are the points of the (2 reach + 1)^D cells around its own (cells
    of side R/reach, reach 1 or 2) with r^2 < R^2.
    No neighbour list is stored: pair loops gather over the cells directly,
    so memory stays O(N) and OpenMP needs no atomics.

    order() is the cell order of the points; a particleSet permuted with it
    has every cell contiguous in memory (call markSorted() afterwards).
    Periodic directions are handled by halo images (periodicHalos.H) appended
    to the points before build().

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_cellList_H
#define SPH_cellList_H

#include "sphVector.H"
#include "label.H"
#include "threadRanges.H"
#include <vector>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <omp.h>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class cellList
{
public:

    typedef Vec<D> vec;

private:

    double R_ = 0;
    //- Cells per support radius along each axis (1: side R, 3^D stencil;
    //  2: side R/2, 5^D stencil, about 30 % fewer candidates in 2D, 60 %
    //  in 3D)
    int reach_ = 1;
    vec lo_;
    vec invSize_;
    //- The cells' sides (0 along an axis of zero extent)
    vec side_;
    int nc_[D];
    label nCells_ = 0;
    std::vector<label> cellStart_;
    std::vector<label> order_;
    std::vector<label> cellOf_;
    std::vector<label> fill_;
    //- The threads' shares in a parallel pass: each thread's first cell
    //  (and nCells_) in the build's sort; each thread's count (at [t + 1])
    //  in that sort and in countMarked's scan
    std::vector<label> cells_, counts_;
    //- Marked points before sorted position k (countMarked)
    std::vector<label> markedBefore_;
    //- The points' coordinates in sorted order (component d of point
    //  order()[k] at [d][k]): the candidates of a row of cells are
    //  contiguous there
    std::vector<double> sorted_[D];

    //- The points are stored in cell order (markSorted() since build())
    bool storageOrder_ = false;


    // Private Member Functions

        //- The counting sort of cellOf_[0, n) on one thread: cellStart_,
        //  order_ (fill_ its slots)
        void serialSort(const label n)
        {
            std::fill(cellStart_.begin(), cellStart_.end(), 0);
            for (label i = 0; i < n; ++i) ++cellStart_[cellOf_[i] + 1];
            for (label c = 0; c < nCells_; ++c)
            {
                cellStart_[c + 1] += cellStart_[c];
            }
            std::copy(cellStart_.begin(), cellStart_.end() - 1, fill_.begin());
            for (label i = 0; i < n; ++i) order_[fill_[cellOf_[i]]++] = i;
        }

        //- The same sort by the threads of a parallel region, each calling
        //  it with the first point of its range (-1: none).  Each thread
        //  sorts the points of a range of cells, [cells_[t], cells_[t + 1]),
        //  from the cell of its range's first point (the ranges' points are
        //  in about cell order, so that the shares are about even): their
        //  counts, the running sums on from the counts of the cells before
        //  its own, and the points' places.  It scans all points, in their
        //  order, for those in its cells (a predictable test where they are
        //  sorted), so that the order within a cell is the points' order,
        //  as the serial sort's.  (The serial sort took a twentieth of a
        //  2-thread step in 2D.)
        void parallelSort(const label n, const label first)
        {
            const int nt = omp_get_num_threads();
            const int t = omp_get_thread_num();
            #pragma omp single
            {
                cells_.assign(nt + 1, 0);
                counts_.assign(nt + 1, 0);
            }
            if (t > 0 && first >= 0) cells_[t] = cellOf_[first];
            #pragma omp barrier
            #pragma omp single
            {
                // (non-decreasing: points out of cell order give uneven
                // shares, not overlapping ones)
                for (int u = 1; u < nt; ++u)
                {
                    cells_[u] = std::max(cells_[u], cells_[u - 1]);
                }
                cells_[nt] = nCells_;
            }
            const label c0 = cells_[t], c1 = cells_[t + 1];
            label* __restrict__ count = cellStart_.data() + 1;
            const label* __restrict__ cell = cellOf_.data();
            for (label c = c0; c < c1; ++c) count[c] = 0;
            for (label i = 0; i < n; ++i)
            {
                const label c = cell[i];
                if (c >= c0 && c < c1) ++count[c];
            }
            label sum = 0;
            for (label c = c0; c < c1; ++c)
            {
                sum += count[c];
                count[c] = sum;
            }
            counts_[t + 1] = sum;
            #pragma omp barrier
            label before = 0;
            for (int u = 0; u < t; ++u) before += counts_[u + 1];
            for (label c = c0; c < c1; ++c) count[c] += before;
            if (t == 0) cellStart_[0] = 0;
            // (cellStart_[c0] is the previous thread's: before)
            if (c1 > c0) fill_[c0] = before;
            for (label c = c0 + 1; c < c1; ++c) fill_[c] = count[c - 1];
            label* __restrict__ slot = fill_.data();
            label* __restrict__ ord = order_.data();
            for (label i = 0; i < n; ++i)
            {
                const label c = cell[i];
                if (c >= c0 && c < c1) ord[slot[c]++] = i;
            }
        }

public:

    //- Cells per support radius (1 or 2), used by the next build()
    void setReach(const int reach)
    {
        reach_ = std::min(std::max(reach, 1), maxReach);
    }

    int reach() const { return reach_; }

    //- Build for points x[0..n) and support radius R.  The threads take
    //  the points of their ranges (threadRanges.H: those of the particle
    //  loops, so that the sorted positions a thread's pair loop reads are
    //  mostly in its own cache); an even split without
    void build
    (
        const std::vector<vec>& x,
        const label n,
        const double R,
        const threadRanges& ranges = threadRanges()
    )
    {
        R_ = R;
        storageOrder_ = false;
        double lo[D], hi[D];
        for (int d = 0; d < D; ++d)
        {
            lo[d] = std::numeric_limits<double>::max();
            hi[d] = -lo[d];
        }
        #pragma omp parallel reduction(min: lo[:D]) reduction(max: hi[:D])
        {
            label part[4];
            ranges.parts(n, part[0], part[1], part[2], part[3]);
            for (int k = 0; k < 4; k += 2)
            {
                for (label i = part[k]; i < part[k + 1]; ++i)
                {
                    for (int d = 0; d < D; ++d)
                    {
                        lo[d] = std::min(lo[d], x[i][d]);
                        hi[d] = std::max(hi[d], x[i][d]);
                    }
                }
            }
        }
        if (n == 0)
        {
            for (int d = 0; d < D; ++d) lo[d] = hi[d] = 0;
        }

        // Cells of side >= R/reach; a box too sparse for that count is
        // coarsened so that the cell array stays O(N)
        double cellSide = R/reach_;
        for (int pass = 0; pass < 64; ++pass)
        {
            double total = 1;
            for (int d = 0; d < D; ++d)
            {
                nc_[d] = std::max(1, int((hi[d] - lo[d])/cellSide));
                total *= nc_[d];
            }
            if (total <= 8.0*n + 64) break;
            cellSide *= 1.25;
        }

        nCells_ = 1;
        for (int d = 0; d < D; ++d)
        {
            const double side = (hi[d] - lo[d])/nc_[d];
            invSize_[d] = side > 0 ? 1.0/side : 0.0;
            side_[d] = side;
            lo_[d] = lo[d];
            nCells_ *= nc_[d];
        }

        // Counting sort: each thread the cells of its range's points (as
        // the pair loops' ranges, so that they are in its cache), then the
        // sort: serialSort on one thread, parallelSort on more
        cellOf_.resize(n);
        cellStart_.resize(nCells_ + 1);
        order_.resize(n);
        // Slots: a member, so that no large block is allocated (and page
        // faulted in) every step
        fill_.resize(nCells_);
        #pragma omp parallel
        {
            label part[4];
            ranges.parts(n, part[0], part[1], part[2], part[3]);
            for (int k = 0; k < 4; k += 2)
            {
                for (label i = part[k]; i < part[k + 1]; ++i)
                {
                    cellOf_[i] = cellIndex(x[i]);
                }
            }
            #pragma omp barrier
            if (omp_get_num_threads() == 1)
            {
                serialSort(n);
            }
            else
            {
                parallelSort(n, part[0] < part[1] ? part[0] : -1);
            }
        }
        for (int d = 0; d < D; ++d) sorted_[d].resize(n);
        // (in cell order: between reorders position k is about particle k)
        #pragma omp parallel
        {
            label part[4];
            ranges.parts(n, part[0], part[1], part[2], part[3]);
            for (int j = 0; j < 4; j += 2)
            {
                for (label k = part[j]; k < part[j + 1]; ++k)
                {
                    for (int d = 0; d < D; ++d) sorted_[d][k] = x[order_[k]][d];
                }
            }
        }
    }

    //- Component d of the points in sorted order, as they were at build()
    //  (still so after the points are permuted with order())
    const double* sortedCoord(const int d) const { return sorted_[d].data(); }

    //- Whether the points x are all where they were at build(), bitwise:
    //  then sortedCoord() holds their positions, and a gathered list
    //  (neighbourGather.H) has forNeighbours' neighbours, order, rij and
    //  r^2.  (One pass over the points; the loops after the step ask, as
    //  shifting or an open boundary may have moved some.)
    bool unmoved(const std::vector<vec>& x) const
    {
        const label n = label(order_.size());
        if (label(x.size()) < n) return false;
        int same = 1;
        #pragma omp parallel for schedule(static) reduction(&: same)
        for (label k = 0; k < n; ++k)
        {
            for (int d = 0; d < D; ++d)
            {
                same &= int(x[order_[k]][d] == sorted_[d][k]);
            }
        }
        return same;
    }

    //- Points in cell order: entry k of the sorted set is point order()[k]
    const std::vector<label>& order() const { return order_; }

    //- After the points have been permuted with order()
    void markSorted()
    {
        const label n = label(order_.size());
        #pragma omp parallel for schedule(static)
        for (label k = 0; k < n; ++k) order_[k] = k;
        storageOrder_ = true;
    }

    //- Whether the points are stored in cell order (markSorted() after
    //  the last build()): sorted position k is point k, and the candidates
    //  of a row of cells are a run of points in memory
    bool inStorageOrder() const { return storageOrder_; }

    //- Points in the list
    label nPoints() const { return label(order_.size()); }

    label nCells() const { return nCells_; }

    double R() const { return R_; }

    //- Cell coordinate of x along d (clamped into the box)
    inline int cellCoord(const vec& x, const int d) const
    {
        return cellCoordOf(x[d], d);
    }

    //- Cell coordinate of the coordinate xd along d (clamped)
    inline int cellCoordOf(const double xd, const int d) const
    {
        const int c = int((xd - lo_[d])*invSize_[d]);
        return std::min(std::max(c, 0), nc_[d] - 1);
    }

    inline label cellIndex(const vec& x) const
    {
        label c = 0;
        for (int d = D - 1; d >= 0; --d)
        {
            c = c*nc_[d] + cellCoord(x, d);
        }
        return c;
    }

    //- Most cells per support radius (setReach)
    static constexpr int maxReach = 2;

    //- Most ranges candidateRanges() returns
    static constexpr int maxRanges = D == 2 ? 5 : 25;

    //- The ranges [b, e) of sorted positions k (point order()[k]) in the
    //  cells around x: one range per row of cells ((2 reach + 1)^(D-1))
    inline int candidateRanges(const vec& x, label b[], label e[]) const
    {
        int c0[D], c1[D];
        for (int d = 0; d < D; ++d)
        {
            const int c = cellCoord(x, d);
            c0[d] = std::max(c - reach_, 0);
            c1[d] = std::min(c + reach_, nc_[d] - 1);
        }
        int nr = 0;
        const int z0 = D == 3 ? c0[D - 1] : 0;
        const int z1 = D == 3 ? c1[D - 1] : 0;
        for (int cz = z0; cz <= z1; ++cz)
        {
            for (int cy = c0[1]; cy <= c1[1]; ++cy)
            {
                const label row =
                    (D == 3 ? (label(cz)*nc_[1] + cy) : label(cy))*nc_[0];
                b[nr] = cellStart_[row + c0[0]];
                e[nr] = cellStart_[row + c1[0] + 1];
                ++nr;
            }
        }
        return nr;
    }

    //- The ranges of candidateRanges() that can hold points within R of
    //  x, in the same order.  In 3D a row of cells is dropped where its
    //  (y, z) band is R or more from x, and a cell at either end of a row
    //  where it is R or more from x (its squared gap along x added to the
    //  band's): a third fewer candidates than the 5 x 5 x 5 cells, with
    //  compares of squared gaps only.  In 2D (5 short rows: the cuts cost
    //  about what they save) candidateRanges().
    inline int supportRanges(const vec& x, label b[], label e[]) const
    {
        if constexpr (D == 2)
        {
            return candidateRanges(x, b, e);
        }
        else
        {
            constexpr int w = 2*maxReach + 1;
            int c[D], c0[D], c1[D];
            // Squared gaps from x to the cells c - reach .. c + reach
            // along each axis (0 for its own), less a margin of 1e-9 of a
            // cell (a point's cell is rounded at its edges)
            double g2[D][w];
            for (int d = 0; d < D; ++d)
            {
                c[d] = cellCoord(x, d);
                c0[d] = std::max(c[d] - reach_, 0);
                c1[d] = std::min(c[d] + reach_, nc_[d] - 1);
                const double side = side_[d];
                const double left = x[d] - (lo_[d] + c[d]*side);
                const double right = side - left;
                g2[d][reach_] = 0;
                for (int k = 1; k <= reach_; ++k)
                {
                    const double gl =
                        std::max(left + (k - 1)*side - 1e-9*side, 0.0);
                    const double gr =
                        std::max(right + (k - 1)*side - 1e-9*side, 0.0);
                    g2[d][reach_ - k] = gl*gl;
                    g2[d][reach_ + k] = gr*gr;
                }
            }
            const double R2 = R_*R_;
            const int o = reach_;
            int nr = 0;
            for (int cz = c0[2]; cz <= c1[2]; ++cz)
            {
                for (int cy = c0[1]; cy <= c1[1]; ++cy)
                {
                    const double r2 =
                        g2[1][cy - c[1] + o] + g2[2][cz - c[2] + o];
                    if (r2 >= R2) continue;
                    // (the gaps grow away from x: the cells cut from each
                    // end are counted)
                    int x0 = c[0] - reach_, x1 = c[0] + reach_;
                    for (int k = 0; k < reach_; ++k)
                    {
                        x0 += int(r2 + g2[0][k] >= R2);
                        x1 -= int(r2 + g2[0][2*reach_ - k] >= R2);
                    }
                    x0 = std::max(x0, c0[0]);
                    x1 = std::min(x1, c1[0]);
                    const label row = (label(cz)*nc_[1] + cy)*nc_[0];
                    b[nr] = cellStart_[row + x0];
                    e[nr] = cellStart_[row + x1 + 1];
                    ++nr;
                }
            }
            return nr;
        }
    }

    //- Count the points with flag[j] == value in sorted order, for
    //  anyMarkedAround (after the last build or markSorted)
    void countMarked(const std::uint8_t* flag, const std::uint8_t value)
    {
        const label n = label(order_.size());
        markedBefore_.resize(n + 1);
        markedBefore_[0] = 0;
        // A scan in two passes over even shares: each thread counts its
        // share, then runs its sums on from the counts of the shares
        // before it (one pass on one thread)
        #pragma omp parallel
        {
            const int nt = omp_get_num_threads();
            const int t = omp_get_thread_num();
            const label k0 = label(std::int64_t(n)*t/nt);
            const label k1 = label(std::int64_t(n)*(t + 1)/nt);
            label before = 0;
            if (nt > 1)
            {
                #pragma omp single
                counts_.assign(nt + 1, 0);
                label own = 0;
                for (label k = k0; k < k1; ++k)
                {
                    own += (flag[order_[k]] == value ? 1 : 0);
                }
                counts_[t + 1] = own;
                #pragma omp barrier
                for (int u = 0; u < t; ++u) before += counts_[u + 1];
            }
            for (label k = k0; k < k1; ++k)
            {
                before += (flag[order_[k]] == value ? 1 : 0);
                markedBefore_[k + 1] = before;
            }
        }
    }

    //- Is a marked point among the sorted positions [b, e)?
    inline bool anyMarked(const label b, const label e) const
    {
        return markedBefore_[e] > markedBefore_[b];
    }

    //- Is a marked point in the cells around x?  One look-up per row of
    //  cells instead of a distance per candidate: a superset of the
    //  marked points within R
    inline bool anyMarkedAround(const vec& x) const
    {
        label b[maxRanges], e[maxRanges];
        const int nr = candidateRanges(x, b, e);
        for (int r = 0; r < nr; ++r)
        {
            if (anyMarked(b[r], e[r])) return true;
        }
        return false;
    }

    //- Call f(j) for every point j in the cells around x (candidates; the
    //  caller tests r^2 < R^2, x itself included)
    template<class Func>
    inline void forCandidates(const vec& x, Func&& f) const
    {
        label b[maxRanges], e[maxRanges];
        const int nr = candidateRanges(x, b, e);
        const label* __restrict__ ord = order_.data();
        for (int r = 0; r < nr; ++r)
        {
            for (label k = b[r]; k < e[r]; ++k) f(ord[k]);
        }
    }

    //- Call f(j, rij, r2) for every point j with |x - x_j| < R.  The rows
    //  of cells are collected first so that f has a single call site and is
    //  inlined into the caller's loop.
    template<class Func>
    inline void forNeighbours
    (
        const vec& x,
        const std::vector<vec>& pts,
        Func&& f
    ) const
    {
        const double R2 = R_*R_;
        label b[maxRanges], e[maxRanges];
        const int nr = candidateRanges(x, b, e);
        const label* __restrict__ ord = order_.data();
        const vec* __restrict__ p = pts.data();
        for (int r = 0; r < nr; ++r)
        {
            for (label k = b[r]; k < e[r]; ++k)
            {
                const label j = ord[k];
                const vec rij = x - p[j];
                const double r2 = magSqr(rij);
                if (r2 < R2) f(j, rij, r2);
            }
        }
    }


};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
