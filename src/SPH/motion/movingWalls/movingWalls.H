/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::movingWalls

Description
    The wall regions that move, each a rigid body of wall particles with its
    motion (Foam::SPH::bodyMotion).  At the start every wall particle gets
    the index of its body (-1 for a fixed wall or a fluid particle): from
    the field 'body' of the start time where sphFoam wrote one (a restart),
    otherwise by the body's 'shape' around the particles of the start time.
    The field is written with the particles.  Each body's particles keep
    their reference positions X (bodyMotion.H); before every evaluation of
    the rates, at the stage time t of the time scheme, they are placed at
    x(t), given the body's velocity u(t) (the wall velocity of the no-slip
    condition and of the continuity equation) and its acceleration a(t)
    (field aWall: the Adami wall pressure extrapolates with g - a_w) and
    rotation rate (field omegaWall: the no-slip ghost velocity of a turning
    wall, wallSpin.H).
    Before the run the motion is checked over [start, endTime]: every
    table covers it, and no wall particle leaves the domain (it would be
    removed as a lost particle) at 1000 sampled times.
    A wall particle inside two bodies' shapes, a body with no wall particle,
    a body field with an index beyond the bodies: FatalIOError.

Usage
    Dictionary \c movingWalls of constant/sphProperties, one sub-dictionary
    per body (see Foam::SPH::bodyMotions::prescribed):
    \verbatim
    movingWalls
    {
        piston
        {
            type        prescribed;
            shape       { type box; min (-0.04 -0.04 0); max (0 0.8 0); }
            translation table ((0 (0 0 0)) (1 (0.1 0 0)) (20 (0.1 0 0)));
        }
    }
    \endverbatim

SourceFiles
    movingWalls.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_movingWalls_H
#define SPH_movingWalls_H

#include "bodyMotion.H"
#include "shape.H"
#include "particleSet.H"
#include "periodicHalos.H"
#include "PtrList.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class movingWalls
{
    // Private Data

        //- constant/sphProperties (named in errors)
        const dictionary& sphDict_;

        wordList names_;
        PtrList<bodyMotion> motions_;
        PtrList<shape> shapes_;

        //- The run's start time (one-sided differences before it)
        scalar tStart_;

        //- Indices of the floating bodies
        labelList floating_;


public:

    //- Names of the particle fields
    static const word bodyField;
    static const word referenceField;
    static const word accelerationField;

    // Constructors

        //- Read the movingWalls dictionary of sphDict (none: inactive)
        movingWalls
        (
            const dictionary& sphDict,
            const label dim,
            const fileName& caseDir
        );


    // Member Functions

        //- Any moving wall?
        bool active() const { return motions_.size() > 0; }

        const wordList& names() const { return names_; }

        //- At the start (time t0, particles read): the bodies of the wall
        //  particles, their reference positions, the checks of the
        //  prescribed motions over [t0, tEnd] in the domain box, the mass
        //  properties (or restart state) of the floating bodies
        template<int D>
        void initialise
        (
            const Time& runTime,
            const word& cloudName,
            particleSet<D>& ps,
            const periodicBox<D>& box,
            const scalar t0,
            const scalar tEnd,
            const scalar dx
        );

        //- The indices of the floating bodies
        const labelList& floating() const { return floating_; }

        //- Body k's motion
        bodyMotion& motion(const label k) { return motions_[k]; }
        const bodyMotion& motion(const label k) const { return motions_[k]; }

        //- The floating bodies' constants and states (a sub-dictionary per
        //  body), written with the particles to uniform/sphBodies
        dictionary floatingState() const;

        //- Place the bodies' particles at time t, with their velocity and
        //  acceleration (differences over e); before an evaluation
        //  (forEvaluation) their viscous velocity Uw too, which the wall
        //  model may then replace (Adami: the no-slip ghost velocity).
        //  After the step (not forEvaluation) Uw keeps the value of the
        //  last evaluation, which the function objects use.
        template<int D>
        void move
        (
            particleSet<D>& ps,
            const scalar t,
            const scalar e,
            const bool forEvaluation = true
        ) const;

        //- Largest speed of a moving wall particle (for the time step)
        template<int D>
        scalar maxSpeed(const particleSet<D>& ps) const;

        //- Number of owned particles of each body
        template<int D>
        labelList counts(const particleSet<D>& ps) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
