/*---------------------------------------------------------------------------*\
Description
    fusedLoop: one gathered pass over the neighbours of each selected
    particle, folding a compile-time list of pair terms (pairTerm.H).

        for each owned i (OpenMP, guided):
            select(i) false: skip(i), next
            accumulators of every term value-initialised, begin(i)
            scan(i) true: for each neighbour j != i within the support
                r, F(r), F V_j (and W(r) when a term needs it) once,
                then pair() of every term, in list order
            finish() of every term in list order into the rates,
            store(i, rates)

    The neighbour lambda is forced inline (the compiler gives up on a pair
    body this large, and a call per pair costs more than the sums).  The
    instantiation has no virtual calls and no branches on options: a term
    that is off is not in the list.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_fusedLoop_H
#define SPH_fusedLoop_H

#include "pairTerm.H"
#include "cellList.H"
#include <cmath>
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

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


//- The fused loop over the owned particles [0, n).
//  select(i): compute particle i; scan(i): visit its neighbours (else the
//  terms finish on empty sums); skip(i): for an unselected particle;
//  store(i, rates): the rates of a finished one; init(i): the rates'
//  start value (body forces).
template
<
    int D, class Kernel,
    class Select, class Scan, class Init, class Store, class Skip,
    class... Terms
>
void fusedLoop
(
    const cellList<D>& cells,
    const std::vector<Vec<D>>& x,
    const double* __restrict__ V,
    const label n,
    const Kernel& kern,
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
    const auto seq = std::index_sequence_for<Terms...>();

    #pragma omp parallel for schedule(guided, 64)
    for (label i = 0; i < n; ++i)
    {
        if (!select(i))
        {
            skip(i);
            continue;
        }
        sumsType sums;
        detail::beginAll<D>(i, sums, seq, terms...);

        if (scan(i))
        {
            cells.forNeighbours
            (
                x[i], x,
                [&](const label j, const Vec<D>& rij, const double r2)
                __attribute__((always_inline))
                {
                    if (j == i) return;
                    pairGeometry<D> g;
                    g.j = j;
                    g.rij = rij;
                    g.r2 = r2;
                    g.r = std::sqrt(r2);
                    g.F = kern.F(g.r);
                    g.Vj = V[j];
                    g.FV = g.F*g.Vj;
                    if constexpr (needsW) g.W = kern.W(g.r);
                    detail::pairAll<D>(sums, g, seq, terms...);
                }
            );
        }

        particleRates<D> out;
        init(i, out);
        detail::finishAll<D>(i, sums, out, seq, terms...);
        store(i, out);
    }
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
