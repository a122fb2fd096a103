/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::particleSet

Description
    Structure-of-arrays storage of the particles of one run, dimension D a
    compile-time constant.  One contiguous array per field:

        x      position [m]                 U       velocity [m/s]
        rho    density [kg/m^3]             p       pressure [Pa]
        m      mass [kg] (constant)         type    fluid / wall
        id     global id (origId)           Uw      velocity seen by the
                                                    viscous term (walls)

    plus named extra scalar and vector fields registered at run time (rates,
    diagnostics).  Volumes are V = m/rho.  Entries [0, nOwned) are owned
    particles; entries [nOwned, size) are halo copies appended after them, so
    that one pair loop serves owned and halo neighbours: first the local ones
    (periodic images), each with the index of its source in haloSource, then,
    in a parallel run, those received from other ranks (refreshed through
    'remote', see parallelDomain).

    permute() reorders every field together (space-filling order for cache
    locality); halos are dropped by it and rebuilt afterwards.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleSet_H
#define SPH_particleSet_H

#include "sphVector.H"
#include "label.H"
#include "word.H"
#include "wordList.H"
#include "error.H"
#include "threadRanges.H"
#include <cstdlib>
#include <vector>
#include <cstring>
#include <algorithm>
#include <map>
#include <cstdint>
#include <type_traits>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

//- Particle kinds
enum particleType : std::uint8_t
{
    fluidParticle = 0,
    wallParticle = 1
};


namespace detail
{

//- A reordering of the first order.size() entries of the fields: new
//  entry k is old entry order[k].  Where it has few runs of consecutive
//  entries (the particles were in cell order before: only those that
//  changed cells break a run), a field is reordered in place by block
//  copies of the runs that move, through a spare buffer: the runs that
//  stay where they are (most of them, in a reorder every step) are not
//  touched.  Otherwise entry by entry, written once into the spare, which
//  then takes the field's place (the field's old buffer is the spare of
//  the next field of its type).  A reorder allocates nothing once the
//  sizes are steady.
class fieldPermutation
{
    const std::vector<label>& order_;
    //- The first new entry of each run, then n (empty: entry by entry)
    std::vector<label> runStart_;

public:

    explicit fieldPermutation(const std::vector<label>& order)
    :
        order_(order)
    {
        const label n = label(order.size());
        // (more runs than n/16: the copies would be short, and the list
        // is kept small)
        const label most = n/16;
        if (n == 0) return;
        runStart_.reserve(most + 2);
        runStart_.push_back(0);
        for (label k = 1; k < n; ++k)
        {
            if (order[k] != order[k - 1] + 1)
            {
                if (label(runStart_.size()) > most)
                {
                    runStart_.clear();
                    return;
                }
                runStart_.push_back(k);
            }
        }
        runStart_.push_back(n);
    }

    const std::vector<label>& order() const { return order_; }

    //- Runs of consecutive entries (0: reordered entry by entry)
    label nRuns() const
    {
        return runStart_.empty() ? 0 : label(runStart_.size()) - 1;
    }

    template<class T>
    void apply(std::vector<T>& f) const
    {
        static_assert
        (
            std::is_trivially_copyable<T>::value,
            "fields are plain values"
        );
        static std::vector<T> spare;
        const label n = label(order_.size());
        // (the capacity kept: a field that grows for its halos after the
        // reorder does not reallocate)
        if (spare.capacity() < f.capacity())
        {
            spare.clear();
            spare.reserve(f.capacity());
        }
        spare.resize(f.size());
        T* __restrict__ g = spare.data();
        const label* __restrict__ o = order_.data();
        const label nr = nRuns();
        if (nr)
        {
            // Only the runs that move (o[rs[r]] != rs[r]) are copied,
            // into the spare and back (reordered every step, a field is
            // mostly runs that stay where they are).  Each thread the
            // runs' parts within its share of the new entries (the runs'
            // lengths vary: a split of the runs would not balance); the
            // copies back after every thread has read its sources
            const label* __restrict__ rs = runStart_.data();
            T* fd = f.data();
            #pragma omp parallel
            {
                const label nt = omp_get_num_threads();
                const label t = omp_get_thread_num();
                const label k0 = n*t/nt, k1 = n*(t + 1)/nt;
                const label r0 =
                    label(std::upper_bound(rs, rs + nr + 1, k0) - rs) - 1;
                for (label r = r0; r < nr && rs[r] < k1; ++r)
                {
                    const label b = std::max(rs[r], k0);
                    const label e = std::min(rs[r + 1], k1);
                    if (e > b && o[rs[r]] != rs[r])
                    {
                        std::memcpy
                        (
                            g + b, fd + o[rs[r]] + (b - rs[r]),
                            (e - b)*sizeof(T)
                        );
                    }
                }
                #pragma omp barrier
                for (label r = r0; r < nr && rs[r] < k1; ++r)
                {
                    const label b = std::max(rs[r], k0);
                    const label e = std::min(rs[r + 1], k1);
                    if (e > b && o[rs[r]] != rs[r])
                    {
                        std::memcpy(fd + b, g + b, (e - b)*sizeof(T));
                    }
                }
            }
            return;
        }

        const T* __restrict__ d = f.data();
        #pragma omp parallel for schedule(static)
        for (label k = 0; k < n; ++k) g[k] = d[o[k]];
        // (entries past the reordered ones, if any, stay as they were)
        std::copy(f.begin() + n, f.end(), spare.begin() + n);
        f.swap(spare);
    }
};


//- Reorder the first order.size() entries of f (fieldPermutation)
template<class T>
void permuteField(std::vector<T>& f, const fieldPermutation& perm)
{
    perm.apply(f);
}

template<class T>
void permuteField(std::vector<T>& f, const std::vector<label>& order)
{
    fieldPermutation(order).apply(f);
}

} // End namespace detail


template<int D> class particleSet;

//- The halo entries of a particle set that come from other ranks: their
//  refresh is collective (every rank calls it, with or without halos)
template<int D>
class remoteHalos
{
public:

    virtual ~remoteHalos() = default;

    //- Refresh the entries [nOwned + haloSource.size(), size) from their
    //  owners on the other ranks
    virtual void refresh(particleSet<D>& ps) = 0;

    //- Flags of every entry (owned and halo, size() long): those of the
    //  entries from other ranks are sent back and or-ed into their owners'
    virtual void reverseOr(std::vector<std::uint8_t>& flags) = 0;
};


template<int D>
class particleSet
{
public:

    typedef Vec<D> vec;

    std::vector<vec> x, U, Uw;
    std::vector<double> rho, p, m;
    std::vector<std::uint8_t> type;
    std::vector<label> id;

    //- Extra fields, permuted and haloed with the rest
    std::map<word, std::vector<double>> scalars;
    std::map<word, std::vector<vec>> vectors;

    //- Number of owned particles; halos follow
    label nOwned = 0;

    //- Source (owned index) of each halo entry, size() - nOwned long
    std::vector<label> haloSource;

    //- Shift added to the source position of each halo entry
    std::vector<vec> haloShift;

    //- The halos from other ranks (null in a serial run)
    remoteHalos<D>* remote = nullptr;

    //- Each OpenMP thread's range of the owned particles, shared by the
    //  loops of a step (made at each reorder; an even split for a
    //  changed count until then)
    threadRanges ranges;


    // Member Functions

        label size() const { return label(x.size()); }

        //- Register the extra scalar field 'name' (sized and zero on first
        //  registration; the same field after) and return it
        std::vector<double>& addScalar(const word& name)
        {
            std::vector<double>& f = scalars[name];
            f.resize(x.size(), 0.0);
            return f;
        }

        //- Register the extra vector field 'name' (see addScalar)
        std::vector<vec>& addVector(const word& name)
        {
            std::vector<vec>& f = vectors[name];
            f.resize(x.size(), vec::zero());
            return f;
        }

        //- The registered extra scalar field 'name': FatalError if it is
        //  not registered (a misspelled name must not be an array of zeros)
        std::vector<double>& scalarField(const word& name)
        {
            auto it = scalars.find(name);
            if (it == scalars.end()) unknownField(name, "scalar");
            return it->second;
        }
        const std::vector<double>& scalarField(const word& name) const
        {
            return const_cast<particleSet&>(*this).scalarField(name);
        }

        //- The registered extra vector field 'name' (see scalarField)
        std::vector<vec>& vectorField(const word& name)
        {
            auto it = vectors.find(name);
            if (it == vectors.end()) unknownField(name, "vector");
            return it->second;
        }
        const std::vector<vec>& vectorField(const word& name) const
        {
            return const_cast<particleSet&>(*this).vectorField(name);
        }

        //- Whether the extra field 'name' is registered
        bool hasScalar(const word& name) const { return scalars.count(name); }
        bool hasVector(const word& name) const { return vectors.count(name); }

        //- Resize every field (new entries zero)
        void resize(const label n)
        {
            x.resize(n, vec::zero());
            U.resize(n, vec::zero());
            Uw.resize(n, vec::zero());
            rho.resize(n, 0.0);
            p.resize(n, 0.0);
            m.resize(n, 0.0);
            type.resize(n, fluidParticle);
            id.resize(n, -1);
            for (auto& f : scalars) f.second.resize(n, 0.0);
            for (auto& f : vectors) f.second.resize(n, vec::zero());
        }

        //- Drop halos
        void clearHalos()
        {
            resize(nOwned);
            haloSource.clear();
            haloShift.clear();
        }

        //- Append a halo copy of owned particle i shifted by s
        void addHalo(const label i, const vec& s)
        {
            const label k = size();
            resize(k + 1);
            copyEntry(k, i);
            x[k] = x[i] + s;
            haloSource.push_back(i);
            haloShift.push_back(s);
        }

        //- Copy every field of entry i into entry k
        void copyEntry(const label k, const label i)
        {
            x[k] = x[i]; U[k] = U[i]; Uw[k] = Uw[i];
            rho[k] = rho[i]; p[k] = p[i]; m[k] = m[i];
            type[k] = type[i]; id[k] = id[i];
            for (auto& f : scalars) f.second[k] = f.second[i];
            for (auto& f : vectors) f.second[k] = f.second[i];
        }

        //- Append a halo copy of entry e (owned or halo) shifted by s
        void addHaloOf(const label e, const vec& s)
        {
            if (e < nOwned)
            {
                addHalo(e, s);
            }
            else
            {
                const label src = haloSource[e - nOwned];
                const vec total = haloShift[e - nOwned] + s;
                addHalo(src, total);
            }
        }

        //- Number of local halo entries (the remote ones follow them)
        label nLocalHalos() const { return label(haloSource.size()); }

        //- Whether there are halos to refresh (a parallel run always
        //  refreshes: its exchange is collective)
        bool haloed() const { return size() > nOwned || remote; }

        //- Refresh the halo entries from their sources (positions shifted),
        //  then those from other ranks
        void updateHalos()
        {
            const label nh = label(haloSource.size());
            #pragma omp parallel for schedule(static)
            for (label k = 0; k < nh; ++k)
            {
                const label i = haloSource[k];
                copyEntry(nOwned + k, i);
                x[nOwned + k] = x[i] + haloShift[k];
            }
            if (remote) remote->refresh(*this);
        }

        //- Reorder the owned particles: new entry k is old entry order[k].
        //  Halos are dropped (rebuild them after).
        void permute(const std::vector<label>& order)
        {
            permute(detail::fieldPermutation(order));
        }

        void permute(const detail::fieldPermutation& order)
        {
            clearHalos();
            const label n = label(order.order().size());
            detail::permuteField(x, order); detail::permuteField(U, order);
            detail::permuteField(Uw, order); detail::permuteField(rho, order);
            detail::permuteField(p, order); detail::permuteField(m, order);
            detail::permuteField(type, order); detail::permuteField(id, order);
            for (auto& f : scalars) detail::permuteField(f.second, order);
            for (auto& f : vectors) detail::permuteField(f.second, order);
            resize(n);
            nOwned = n;
        }

        //- Keep only the owned entries with keep[i] true; returns the count
        //  removed
        label compact(const std::vector<bool>& keep)
        {
            clearHalos();
            std::vector<label> order;
            order.reserve(nOwned);
            for (label i = 0; i < nOwned; ++i)
            {
                if (keep[i]) order.push_back(i);
            }
            const label removed = nOwned - label(order.size());
            if (removed) permute(order);
            return removed;
        }

        //- Number of owned fluid particles
        label nFluid() const
        {
            label n = 0;
            // (asked at every step and evaluation: not a serial pass)
            #pragma omp parallel for schedule(static) reduction(+: n)
            for (label i = 0; i < nOwned; ++i) n += (type[i] == fluidParticle);
            return n;
        }


private:

        [[noreturn]] void unknownField(const word& name, const char* kind) const
        {
            wordList known;
            for (const auto& f : scalars) known.append(f.first);
            for (const auto& f : vectors) known.append(f.first);
            FatalErrorInFunction
                << "No particle " << kind << " field '" << name
                << "' is registered (registered extra fields: " << known
                << ")" << abort(FatalError);
            std::abort();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif
