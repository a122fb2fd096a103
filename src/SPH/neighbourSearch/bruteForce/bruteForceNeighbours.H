/*---------------------------------------------------------------------------*\
Description
    Brute-force O(N^2) reference neighbour search with the minimum-image
    convention in periodic directions.  Used by the tests to check the cell
    list; never by the solver.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_bruteForceNeighbours_H
#define SPH_bruteForceNeighbours_H

#include "periodicHalos.H"
#include <vector>

namespace Foam
{
namespace SPH
{

//- Sorted neighbour indices (r < R, i itself excluded) of every point
template<int D>
std::vector<std::vector<label>> bruteForceNeighbours
(
    const std::vector<Vec<D>>& x,
    const label n,
    const double R,
    const periodicBox<D>* box = nullptr
)
{
    std::vector<std::vector<label>> nb(n);
    const double R2 = R*R;
    #pragma omp parallel for schedule(dynamic, 64)
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            if (j == i) continue;
            Vec<D> r = x[i] - x[j];
            if (box)
            {
                for (int d = 0; d < D; ++d)
                {
                    if (!box->periodic[d]) continue;
                    const double L = box->length(d);
                    while (r[d] > 0.5*L) r[d] -= L;
                    while (r[d] < -0.5*L) r[d] += L;
                }
            }
            if (magSqr(r) < R2) nb[i].push_back(j);
        }
    }
    return nb;
}

} // End namespace SPH
} // End namespace Foam

#endif
