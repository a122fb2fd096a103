/*---------------------------------------------------------------------------*\
Description
    The pair-term concept of the fused neighbour loop (fusedLoop.H).

    A pair term is one formula of the scheme (a continuity term, a pressure
    gradient, a viscosity, a density diffusion, a shifting sum, the
    renormalisation matrix, the Adami wall extrapolation, ...).  Its class
    lives in the folder of its model, next to the model's parameters; the
    fused loop folds a compile-time list of terms into one gathered pass
    over the neighbours, so that a term that is not in the list costs
    nothing and the terms that are in it share the neighbour search, the
    distance and the kernel values.  A term is a small value type built
    once per evaluation from its model and the particle state:

    \verbatim
    struct exampleTerm
    {
        //- The loop evaluates W_ij (besides F_ij) for the list when any
        //  of its terms sets this
        static constexpr bool needsW = false;

        //- Per-particle sums, value-initialised for every particle i
        struct accumulator { vec sum; };

        //- i-values into the accumulator (optional work before the pass)
        inline void begin(const label i, accumulator& acc) const;

        //- One neighbour j of i (j != i): g holds j, x_ij, r^2, r, F, F V_j
        //  (and W when needed)
        inline void pair(accumulator& acc, const pairGeometry<D>& g) const;

        //- After the pass: turn the sums into the term's results (rates
        //  into out, other results into the term's own fields); 'sums'
        //  gives the accumulators of the terms before it in the list
        //  (sums.template find<otherTerm>(), nullptr when absent)
        template<class Sums>
        inline void finish
        (
            const label i,
            accumulator& acc,
            const Sums& sums,
            particleRates<D>& out
        ) const;
    };
    \endverbatim

    A term may also have a lane form (hasLanes, laneAccumulator,
    pairLanes, reduceLanes: pairLanes.H), the same formula on a block of
    pairs; the loop vectorises the lists whose terms all have it.

    A term alone in its list that reads only some neighbours (the wall
    pre-pass: the fluid ones) may say which (visits(j), with
    filtersNeighbours set); the loop then keeps those first, with no
    branch per neighbour, and calls pair() on them only.  If they are the
    points marked in the cell list (cellList::countMarked, called by the
    caller before the loop), visitsMarkedOnly lets the gather leave out
    the rows of cells with none.

    Terms are finished in list order, so a term that reads another's sums
    (the kernel correction reads the renormalisation matrix) comes after it.
    grad_i W_ij = F_ij x_ij, x_ij = x_i - x_j, V_j = m_j/rho_j.

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_pairTerm_H
#define SPH_pairTerm_H

#include "sphVector.H"
#include "label.H"
#include "pairLanes.H"
#include <tuple>
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- The geometry and kernel values of one pair (i, j), shared by the terms
template<int D>
struct pairGeometry
{
    //- Neighbour index (owned or halo entry)
    label j;
    //- x_i - x_j
    Vec<D> rij;
    //- |x_ij|^2 and |x_ij|
    double r2;
    double r;
    //- (1/r) dW/dr: grad_i W_ij = F x_ij
    double F;
    //- F V_j
    double FV;
    //- V_j
    double Vj;
    //- W_ij (only when a term of the list needs it)
    double W;
};


//- Rates of particle i that the terms add to, in list order
template<int D>
struct particleRates
{
    Vec<D> dUdt;
    double dRhodt;
};


//- The accumulators of one particle, looked up by term type
template<class... Terms>
class termSums
{
    std::tuple<typename Terms::accumulator...> acc_;

    template<class T, std::size_t I, class First, class... Rest>
    static constexpr std::size_t indexOf()
    {
        if constexpr (std::is_same<T, First>::value) return I;
        else if constexpr (sizeof...(Rest) > 0)
            return indexOf<T, I + 1, Rest...>();
        else return sizeof...(Terms);
    }

public:

    termSums() : acc_() {}

    //- Whether term T is in the list
    template<class T>
    static constexpr bool has()
    {
        if constexpr (sizeof...(Terms) == 0) return false;
        else return indexOf<T, 0, Terms...>() < sizeof...(Terms);
    }

    template<std::size_t I>
    auto& at() { return std::get<I>(acc_); }

    template<std::size_t I>
    const auto& at() const { return std::get<I>(acc_); }

    //- The accumulator of term T, nullptr (of type const void*) when T is
    //  not in the list: use under 'if constexpr (Sums::template has<T>())'
    template<class T>
    const auto* find() const
    {
        if constexpr (has<T>())
        {
            return &std::get<indexOf<T, 0, Terms...>()>(acc_);
        }
        else
        {
            return static_cast<const void*>(nullptr);
        }
    }
};


//- A term with nothing to add (the 'none' models)
//- Whether term T says which neighbours it visits (visits(j))
template<class T, class = void>
struct filtersNeighbours : std::false_type {};

template<class T>
struct filtersNeighbours<T, std::enable_if_t<T::filtersNeighbours>>
:
    std::true_type
{};


//- Whether term T visits only the cell list's marked points
template<class T, class = void>
struct visitsMarkedOnly : std::false_type {};

template<class T>
struct visitsMarkedOnly<T, std::enable_if_t<T::visitsMarkedOnly>>
:
    std::true_type
{};


template<int D>
struct emptyTerm
{
    static constexpr bool needsW = false;
    template<class... Args>
    explicit emptyTerm(const Args&...) {}
    static constexpr bool hasLanes = true;
    struct accumulator {};
    template<class P> struct laneAccumulator {};
    inline void begin(const label, accumulator&) const {}
    inline void pair(accumulator&, const pairGeometry<D>&) const {}
    template<class G>
    SPH_LANE_INLINE void pairLanes
    (
        laneAccumulator<typename G::pack>&, const accumulator&, const G&
    ) const
    {}
    template<class P>
    SPH_LANE_INLINE void reduceLanes
    (
        accumulator&, const laneAccumulator<P>&
    ) const
    {}
    template<class Sums>
    inline void finish
    (
        const label, accumulator&, const Sums&, particleRates<D>&
    ) const
    {}
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
