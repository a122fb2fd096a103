/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::openBoundary

Description
    An open boundary: a plane through 'origin' with the unit normal
    'normal' pointing into the domain, and behind it a buffer zone of
    'layers' particle layers (its thickness at least the kernel support, so
    that a fluid particle at the plane has a full support of fluid and
    buffer particles).  The buffer's particles are fluid particles whose
    values are imposed instead of integrated (Tafuni et al., Comput. Methods
    Appl. Mech. Eng. 342, 2018): each takes what its model gives from the
    fluid's state at its mirror point across the plane, interpolated with
    the first-order consistent kernel (Foam::SPH::openBoundaries).  The
    buffer may be limited across the flow to a box (min, max).
    The models: Foam::SPH::openBoundaries::velocityInlet (inflow: the
    velocity imposed, particles made at the back of the buffer as its
    particles enter the domain) and Foam::SPH::openBoundaries::pressureOutlet
    (outflow: the pressure imposed, fluid particles that cross the plane
    join the buffer and leave at its back).

Usage
    \verbatim
    openBoundaries
    {
        inlet
        {
            type        velocityInlet;
            origin      (0 0 0);
            normal      (1 0 0);        // into the domain
            layers      4;              // buffer thickness in dx (>= support)
            min         (-1 0 0);       // optional box across the flow
            max         (0 1 0);
            ...                         // the model's entries
        }
    }
    \endverbatim
    \table
        Property | Description                                 | Required | Default
        type     | velocityInlet or pressureOutlet             | yes |
        origin   | a point of the boundary plane [m]           | yes |
        normal   | normal of the plane, into the domain        | yes |
        layers   | buffer thickness in particle spacings       | no  | support/dx rounded up
        min, max | box limiting the buffer                     | no  | none
    \endtable

SourceFiles
    openBoundary.C
    openBoundaryNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_openBoundary_H
#define SPH_openBoundary_H

#include "dictionary.H"
#include "point.H"
#include "tensor.H"
#include "vectorField.H"
#include "scalarField.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class openBoundary
{
public:

    //- The fluid's state at a buffer particle's mirror point: the values
    //  and gradients of the first-order consistent interpolation (zero
    //  gradients where it fell back to Shepard's)
    struct mirrorState
    {
        point x;
        scalar p;
        vector gradP;
        vector U;
        tensor gradU;
        bool found;
    };


protected:

    // Protected Data

        const word name_;
        const dictionary& dict_;
        const label dim_;
        point origin_;
        vector normal_;
        scalar thickness_;
        label layers_;
        bool limited_;
        point lo_, hi_;


public:

    //- Runtime type information
    TypeName("openBoundary");

    declareRunTimeSelectionTable
    (
        autoPtr,
        openBoundary,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar dx,
            const scalar support
        ),
        (name, dict, dim, dx, support)
    );


    // Constructors

        openBoundary
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar dx,
            const scalar support
        );

        //- Select from the 'type' entry; an unknown name or an entry the
        //  model does not know is a FatalIOError
        static autoPtr<openBoundary> New
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar dx,
            const scalar support
        );


    virtual ~openBoundary() = default;


    // Member Functions

        const word& name() const { return name_; }
        const dictionary& dict() const { return dict_; }
        const point& origin() const { return origin_; }
        const vector& normal() const { return normal_; }
        scalar thickness() const { return thickness_; }

        //- Signed distance from the plane, positive inside the domain
        scalar distance(const point& x) const
        {
            return (x - origin_) & normal_;
        }

        //- Within the box across the flow (if limited)
        bool across(const point& x) const;

        //- In the buffer: behind the plane by less than its thickness
        bool inBuffer(const point& x) const
        {
            const scalar s = distance(x);
            return s < 0 && s >= -thickness_ && across(x);
        }

        //- The mirror of x across the plane
        point mirror(const point& x) const
        {
            return x - 2*distance(x)*normal_;
        }

        //- Does the boundary let fluid in (particles made at the back)?
        virtual bool inflow() const = 0;

        //- The velocities and pressures of the buffer particles at x at
        //  time t from the fluid's states at their mirror points; dt: the
        //  step that ended at t (0 at the start: a model with a state of
        //  its own does not advance it); rho0, c0: the fluid's density and
        //  speed of sound
        virtual void impose
        (
            const UList<point>& x,
            const scalar t,
            const scalar dt,
            const scalar rho0,
            const scalar c0,
            const UList<mirrorState>& m,
            vectorField& U,
            scalarField& p
        ) = 0;

        //- A model's own state, written with the particles (in
        //  uniform/sphOpenBoundaries) and read back on a restart
        virtual void writeState(dictionary& dict) const
        {}

        virtual void readState(const dictionary& dict)
        {}

        //- FatalIOError if the model's values are not defined over
        //  [tStart, tEnd] (a table shorter than the run)
        virtual void checkTimes(const scalar tStart, const scalar tEnd) const
        {}

        //- The entries its dictionary may hold
        virtual wordList entries() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
