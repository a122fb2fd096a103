/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::stepBackup

Description
    The state of the owned particles before the current step, kept so that a
    step that blows up can still write the last good state.  Only what a
    step changes and the state writer writes is kept:

        x, U, rho, p               always
        dUdt, dRhodt               when the time scheme writes its rates
                                   (kickDriftKick: an exact restart)

    Mass, type and id do not change during a step; they are taken from the
    particle set when the state is rebuilt (state()).  A reorder of the
    particles during the step (the evaluation's cell order) moves no field
    of the backup: it is composed into the backup's index of each entry of
    the particle set (permute(); 4 bytes per particle against the 40 to 72
    of the fields), which state() follows.

    Against a copy of the whole particle set (every field and extra) this
    halves the bytes copied per step and the memory held: in 2D with
    kickDriftKick 76 bytes per particle (and the index's 4) instead of 133.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_stepBackup_H
#define SPH_stepBackup_H

#include "particleSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class stepBackup
{
public:

    typedef Vec<D> vec;

private:

    std::vector<vec> x_, U_, dUdt_;
    std::vector<double> rho_, p_, dRhodt_;

    //- Entry i of the particle set is entry at_[i] of the backup (empty:
    //  entry i; reorders since take() compose into it)
    std::vector<label> at_;

    //- Owned particles in the backup; the rates are kept
    label n_ = 0;
    bool rates_ = false;

    //- Time and time index of the state kept
    scalar time_ = 0;
    label timeIndex_ = -1;


    template<class T>
    static void copyOwned
    (
        std::vector<T>& to,
        const std::vector<T>& from,
        const label n,
        const threadRanges& ranges
    )
    {
        to.resize(n);
        T* __restrict__ d = to.data();
        const T* __restrict__ s = from.data();
        // (each thread the particles it integrates)
        #pragma omp parallel
        {
            label b, e;
            ranges.range(n, b, e);
            for (label k = b; k < e; ++k) d[k] = s[k];
        }
    }


public:

    // Member Functions

        //- Keep the owned state of ps (time t, index timeIndex); the rates
        //  dUdt and dRhodt too when withRates
        void take
        (
            const particleSet<D>& ps,
            const scalar t,
            const label timeIndex,
            const bool withRates
        )
        {
            n_ = ps.nOwned;
            rates_ = withRates;
            time_ = t;
            timeIndex_ = timeIndex;
            at_.clear();
            copyOwned(x_, ps.x, n_, ps.ranges);
            copyOwned(U_, ps.U, n_, ps.ranges);
            copyOwned(rho_, ps.rho, n_, ps.ranges);
            copyOwned(p_, ps.p, n_, ps.ranges);
            if (rates_)
            {
                copyOwned(dUdt_, ps.vectorField("dUdt"), n_, ps.ranges);
                copyOwned(dRhodt_, ps.scalarField("dRhodt"), n_, ps.ranges);
            }
        }

        //- The owned particles were reordered (new entry k is old entry
        //  order[k], particleSet::permute): follow them
        void permute(const std::vector<label>& order)
        {
            permute(detail::fieldPermutation(order));
        }

        void permute(const detail::fieldPermutation& order)
        {
            if (label(order.order().size()) != n_) return;
            if (at_.empty())
            {
                at_ = order.order();
            }
            else
            {
                detail::permuteField(at_, order);
            }
        }

        scalar time() const { return time_; }
        label timeIndex() const { return timeIndex_; }

        //- The particle set of the state kept: this backup's fields, mass,
        //  type and id of ps (unchanged by a step), no halos
        particleSet<D> state(const particleSet<D>& ps) const
        {
            if (ps.nOwned != n_)
            {
                FatalErrorInFunction
                    << "The backup holds " << n_ << " particles, the set "
                    << ps.nOwned << abort(FatalError);
            }
            particleSet<D> s;
            s.resize(n_);
            s.nOwned = n_;
            const bool moved = !at_.empty();
            // (sized n_ with s; registered only with the rates)
            std::vector<vec>* dUdt = rates_ ? &s.addVector("dUdt") : nullptr;
            std::vector<double>* dRhodt =
                rates_ ? &s.addScalar("dRhodt") : nullptr;
            for (label i = 0; i < n_; ++i)
            {
                const label k = moved ? at_[i] : i;
                s.x[i] = x_[k];
                s.U[i] = U_[k];
                s.Uw[i] = U_[k];
                s.rho[i] = rho_[k];
                s.p[i] = p_[k];
                s.m[i] = ps.m[i];
                s.type[i] = ps.type[i];
                s.id[i] = ps.id[i];
                if (rates_)
                {
                    (*dUdt)[i] = dUdt_[k];
                    (*dRhodt)[i] = dRhodt_[k];
                }
            }
            // The particles' bodies and open boundaries (they change only
            // at the end of a step, after the state is checked)
            for (const char* name : {"body", "openBoundary"})
            {
                if (!ps.hasScalar(name)) continue;
                const std::vector<double>& f = ps.scalarField(name);
                s.addScalar(name) = std::vector<double>(f.begin(), f.begin() + n_);
            }
            return s;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
