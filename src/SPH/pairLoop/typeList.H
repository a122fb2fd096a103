/*---------------------------------------------------------------------------*\
Description
    Compile-time lists of model types, and the dispatch from a run-time
    selected model (a base-class reference) to code instantiated for its
    concrete type:

        typedef typeList<noViscosity, artificialViscosity, laminar> list;
        visitType<list>(model, [&](const auto& concrete) { ... });

    visitType calls the visitor with the model cast to the first type of
    the list it is (dynamic_cast; exact type match, so a model derived from
    another is listed before its base), once per call, outside the pair
    loops.  A model whose type is not in the list is a FatalError naming
    the list's types: a model added to the run-time selection table but
    not to its type list stops the run instead of being left out (and the
    unit tests check every table entry against its list).

    visitIndex<N>(k, visitor) calls visitor(std::integral_constant<int, k>)
    for a run-time 0 <= k < N (option levels of the loops).

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_typeList_H
#define SPH_typeList_H

#include "error.H"
#include "wordList.H"
#include "FlatOutput.H"
#include <type_traits>
#include <typeinfo>
#include <utility>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<class... Types>
struct typeList
{
    static constexpr int size = sizeof...(Types);

    //- The run-time type names of the listed models
    static wordList names()
    {
        return wordList({Types::typeName...});
    }
};


namespace detail
{

template<class Base, class Visitor>
inline bool visitTypes(const Base&, Visitor&&, typeList<>)
{
    return false;
}

template<class Base, class Visitor, class First, class... Rest>
inline bool visitTypes
(
    const Base& model,
    Visitor&& visitor,
    typeList<First, Rest...>
)
{
    if (typeid(model) == typeid(First))
    {
        visitor(static_cast<const First&>(model));
        return true;
    }
    return visitTypes(model, std::forward<Visitor>(visitor), typeList<Rest...>());
}

template<int K, int N, class Visitor>
inline void visitIndexFrom(const int k, Visitor&& visitor)
{
    if constexpr (K < N)
    {
        if (k == K)
        {
            visitor(std::integral_constant<int, K>());
            return;
        }
        visitIndexFrom<K + 1, N>(k, std::forward<Visitor>(visitor));
    }
}

} // End namespace detail


//- Whether the dynamic type of model is in List
template<class List, class Base>
inline bool inTypeList(const Base& model)
{
    return detail::visitTypes(model, [](const auto&) {}, List());
}


//- visitor(model as its concrete type of List); FatalError if not listed
template<class List, class Base, class Visitor>
inline void visitType(const Base& model, Visitor&& visitor)
{
    if (!detail::visitTypes(model, std::forward<Visitor>(visitor), List()))
    {
        FatalErrorInFunction
            << "Model '" << model.type() << "' (" << Base::typeName
            << ") has no pair-loop instantiation: its class is not in the"
            << " type list " << flatOutput(List::names()) << nl
            << "    Add it to the type list of its model family (see"
            << " doc/architecture.md, 'Adding a model')"
            << exit(FatalError);
    }
}


//- visitor(std::integral_constant<int, k>) for 0 <= k < N
template<int N, class Visitor>
inline void visitIndex(const int k, Visitor&& visitor)
{
    detail::visitIndexFrom<0, N>(k, std::forward<Visitor>(visitor));
}

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
