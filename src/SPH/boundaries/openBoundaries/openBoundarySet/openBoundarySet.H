/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::openBoundarySet

Description
    The open boundaries of a case (dictionary openBoundaries of
    constant/sphProperties; each a Foam::SPH::openBoundary: velocityInlet,
    pressureOutlet) and their buffer particles: fluid particles whose field
    'openBoundary' holds the index of their boundary (-1: the domain's
    fluid), written with the particles and read back on a restart.  At the
    first start the fluid particles inside a buffer join it.  Each step:
      - their rates are zero after every evaluation: the kicks leave their
        velocity and density, the drift moves them with their velocity;
      - impose (after the time scheme's step): each buffer particle takes
        its boundary's velocity and pressure (density from the equation of
        state), from the fluid's state at its mirror point x_m across the
        plane, interpolated with the first-order consistent kernel
        (Liu and Liu, Appl. Numer. Math. 56, 2006; as in Tafuni et al.,
        Comput. Methods Appl. Mech. Eng. 342, 2018):

            [ sum V W        sum V W r^T      ] [ f      ]   [ sum V f_j W      ]
            [ sum V grad W   sum V grad W r^T ] [ grad f ] = [ sum V f_j grad W ]

        over the domain's fluid particles j near x_m (r = x_j - x_m,
        grad W = grad_m W(x_m - x_j)); Shepard's f = sum V f_j W/sum V W
        where that matrix is near singular (fewer than 2 D neighbours) or
        where the fit's values leave the range of the neighbours' values
        (the mirror point of a corner between a wall and the plane, with
        fluid on a fraction of its support);
      - exchange (at the end of the step): a buffer particle that crossed
        its plane into the domain becomes fluid, and at an inflow boundary
        a new buffer particle is made a buffer thickness behind it (the
        next id: one more than the largest id of the particles, so that a
        restart numbers them as the uninterrupted run); a fluid particle
        that crossed into an outflow's buffer joins it, into an inflow's
        buffer (a backflow along a wall) is deleted: the inflow's buffer is
        a fixed pattern of particles, each made again behind it as it
        leaves, and one more would be made twice; a buffer particle behind
        its buffer is deleted.  The mass through each boundary (into the domain
        positive) is counted at the crossings.
    Checked at the start: every plane and the back of every buffer inside
    the domain, the buffer at least the kernel support thick
    (openBoundary), fluid particles in or next to every buffer, no fluid
    particle in two buffers, tables that cover the run.

Usage
    \verbatim
    openBoundaries
    {
        inlet  { type velocityInlet; origin (0 0 0); normal (1 0 0); U constant (1 0 0); }
        outlet { type pressureOutlet; origin (2 0 0); normal (-1 0 0); p constant 0; }
    }
    \endverbatim

SourceFiles
    openBoundarySet.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_openBoundarySet_H
#define SPH_openBoundarySet_H

#include "openBoundary.H"
#include "PtrList.H"
#include "Time.H"
#include "particleSet.H"
#include "periodicHalos.H"
#include "cellList.H"
#include "kernel.H"
#include "equationOfState.H"
#include <array>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class openBoundarySet
{
    // Private Data

        const dictionary& sphDict_;
        wordList names_;
        PtrList<openBoundary> bounds_;

        //- Mass into the domain through each boundary since the start of
        //  this run [kg] (2D: kg/m)
        List<scalar> massIn_;

        //- Particles made and deleted since the start of this run
        label created_;
        label deleted_;


public:

    //- The name of the particle field of the boundary indices
    static const word field;


    // Constructors

        //- Read the openBoundaries dictionary of sphDict (none: inactive)
        openBoundarySet
        (
            const dictionary& sphDict,
            const label dim,
            const scalar dx,
            const scalar support
        );


    // Member Functions

        bool active() const { return bounds_.size() > 0; }
        const wordList& names() const { return names_; }
        const openBoundary& boundary(const label k) const { return bounds_[k]; }
        const List<scalar>& massIn() const { return massIn_; }
        label created() const { return created_; }
        label deleted() const { return deleted_; }

        //- At the start (time t0, particles read): the buffers' particles
        //  (from the field of a restart, else by position) and the checks;
        //  whether the field was read (a restart: the buffers hold their
        //  values already)
        template<int D>
        bool initialise
        (
            const Time& runTime,
            const word& cloudName,
            particleSet<D>& ps,
            const periodicBox<D>& box,
            const scalar t0,
            const scalar tEnd
        );

        //- Zero the buffer particles' rates (after an evaluation)
        template<int D>
        void zeroRates(particleSet<D>& ps) const;

        //- The buffer particles' velocity and pressure at time t from the
        //  fluid at their mirror points (cells: the last evaluation's); dt
        //  the step that ended at t (0 at the start)
        template<int D>
        void impose
        (
            particleSet<D>& ps,
            const cellList<D>& cells,
            const kernel& kern,
            const scalar h,
            const equationOfState& eos,
            const scalar t,
            const scalar dt
        );

        //- The models' own states, one sub-dictionary per boundary that
        //  has one (written as uniform/sphOpenBoundaries; read back by
        //  initialise on a restart)
        dictionary state() const;

        //- The buffer particles' indices and states (x, U, rho), held
        //  across a shift of the particles (release puts them back: a
        //  buffer particle moves with its imposed velocity only)
        template<int D>
        std::vector<std::pair<label, std::array<double, 2*D + 1>>> hold
        (
            const particleSet<D>& ps
        ) const;

        template<int D>
        void release
        (
            particleSet<D>& ps,
            const std::vector<std::pair<label, std::array<double, 2*D + 1>>>& held
        ) const;

        //- Particles across the planes change sides, made and deleted
        //  (halos are dropped: call before the next neighbour update)
        template<int D>
        void exchange(particleSet<D>& ps);

        //- Buffer particles of each boundary, and the domain's fluid mass
        template<int D>
        labelList counts(const particleSet<D>& ps, scalar& domainMass) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
