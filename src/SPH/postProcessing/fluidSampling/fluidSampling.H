/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::fluidSampling

Description
    The post-processing of the particle state for the function objects
    (sphProbes, sphWaveGauges, sphForces, sphEnergy), dimension-independent
    in its results (2D: z = 0):

      - sampleFluid: the kernel sum gamma = sum_j W(x - x_j) V_j over fluid
        j at points, and the Shepard-normalised p, rho, U;
      - wallForce: the force of the fluid on the wall particles in a box,
        from the same pair terms as the momentum equation of the fluid
        (pressureGradientTerm::pairSum, the viscosity's pairAcceleration
        with the wall velocity of the last evaluation), and its moment;
      - fluidEnergies: kinetic, gravitational (full g) and internal energy
        (equationOfState::internalEnergy) of the fluid.

    In a parallel run every call is collective and gives every rank the
    whole answer: the sums over owned particles are summed over the ranks,
    and a point is sampled by the rank that owns it (its halos hold every
    neighbour), the others contributing zero.

SourceFiles
    fluidSampling.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_fluidSampling_H
#define SPH_fluidSampling_H

#include "particleSet.H"
#include "cellList.H"
#include "sphSettings.H"
#include "particleSampling.H"
#include "parallelDomain.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class fluidSampling
:
    public particleSampling
{
    typedef Vec<D> vec;

    // Private Data

        const sphSettings& settings_;
        const particleSet<D>& ps_;
        const scalar dx_;
        const scalar h_;
        const vec& g_;

        //- The subdomains of a parallel run (null in serial)
        const autoPtr<parallelDomain<D>>& domain_;

        //- Called before each sampling (the parallel run's halos made for
        //  the present positions)
        const std::function<void()> prepare_;


    // Private Member Functions

        //- Cell list of all entries (owned and halo) at their positions
        void buildSearch(cellList<D>& cl) const;

        //- The loop of wallForce and bodyForce over the wall particles w
        //  that select(w, x_w)
        template<class K, class Select>
        void wallForceLoop
        (
            const K& kern,
            const cellList<D>& cl,
            const Select& select,
            const point& CofR,
            vector& Fp,
            vector& Fv,
            vector& Mp,
            vector& Mv,
            label& nWall
        ) const;

public:

    //- g: gravity (full value); domain: the parallel run's subdomains
    fluidSampling
    (
        const sphSettings& settings,
        const particleSet<D>& ps,
        const Vec<D>& g,
        const autoPtr<parallelDomain<D>>& domain,
        const std::function<void()>& prepare = std::function<void()>()
    );


    // Member Functions (see sphSystem)

        virtual scalar fluidMass() const;

        virtual void sampleFluid
        (
            const UList<point>& points,
            scalarField& gamma,
            scalarField& p,
            scalarField& rho,
            vectorField& U
        ) const;

        virtual label wallForce
        (
            const boundBox& box,
            const point& CofR,
            vector& pressureForce,
            vector& viscousForce,
            vector& pressureMoment,
            vector& viscousMoment
        ) const;

        //- The force and moment (about CofR) of the fluid on the wall
        //  particles whose entry of the field 'body' is k (a floating
        //  body), pressure and viscous parts summed; returns their number
        //  Through cells, the cell list of the evaluation (the time step
        //  loop's, current), else one built here
        label bodyForce
        (
            const label k,
            const point& CofR,
            vector& force,
            vector& moment,
            const cellList<D>* cells = nullptr
        ) const;

        virtual void fluidEnergies
        (
            scalar& kinetic,
            scalar& potential,
            scalar& internal
        ) const;
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
