/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::bodyMotion

Description
    Abstract base of the rigid motions of a body of wall particles.  The
    motion at time t is a rotation R(t) about a reference point c followed
    by a displacement d(t) of that point:
        x(t) = c + d(t) + R(t) (X - c)
    where X is the particle's position in the reference configuration
    (d = 0, R = I).  The particles of the start time t0 are taken as placed
    by the motion at t0: X = c + R(t0)^T (x(t0) - c - d(t0)).  The velocity
    and acceleration of a particle follow from those of the body,
        u = d' + omega x r,   a = d'' + alpha x r + omega x (omega x r),
        r = x - c - d,
    which the Adami wall condition uses (the wall velocity in the no-slip
    condition, the wall acceleration in the extrapolated pressure).

    A model gives the state (d, d', d'', R, omega, alpha) at any time;
    prescribed motions (Foam::SPH::bodyMotions::prescribed) from OpenFOAM
    Function1s of time.

Usage
    One sub-dictionary per body in \c movingWalls of constant/sphProperties
    (see Foam::SPH::movingWalls):
    \table
        Property | Description                              | Required | Default
        type     | prescribed or floating                   | yes |
        shape    | the wall particles of the body (a shape, selected at the first start) | yes |
    \endtable

SourceFiles
    bodyMotion.C
    bodyMotionNew.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_bodyMotion_H
#define SPH_bodyMotion_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "tensor.H"
#include "point.H"
#include "Time.H"
#include "List.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class bodyMotion
{
public:

    //- The body's kinematic state at one time
    struct rigidState
    {
        //- Reference point c (fixed)
        point origin;
        //- Displacement of c, its velocity and acceleration
        vector d, v, a;
        //- Rotation from the reference configuration
        tensor R;
        //- Angular velocity and acceleration
        vector omega, alpha;

        point position(const point& X) const
        {
            return origin + d + (R & (X - origin));
        }
        point reference(const point& x) const
        {
            return origin + (R.T() & (x - origin - d));
        }
        vector velocity(const point& x) const
        {
            return v + (omega ^ (x - origin - d));
        }
        vector acceleration(const point& x) const
        {
            const vector r(x - origin - d);
            return a + (alpha ^ r) + (omega ^ (omega ^ r));
        }
    };


protected:

    //- The body's name (its keyword in movingWalls)
    const word name_;

    //- The body's dictionary (kept for error messages)
    const dictionary& dict_;

    //- Dimension of the run
    const label dim_;


public:

    //- Runtime type information
    TypeName("bodyMotion");

    declareRunTimeSelectionTable
    (
        autoPtr,
        bodyMotion,
        dictionary,
        (const word& name, const dictionary& dict, const label dim),
        (name, dict, dim)
    );


    // Constructors

        bodyMotion(const word& name, const dictionary& dict, const label dim);

        //- Select from the 'type' entry of dict; an unknown name, or an
        //  entry the model does not know, is a FatalIOError
        static autoPtr<bodyMotion> New
        (
            const word& name,
            const dictionary& dict,
            const label dim
        );


    virtual ~bodyMotion() = default;


    // Member Functions

        const word& name() const { return name_; }
        const dictionary& dict() const { return dict_; }

        //- The state at time t; derivatives the model does not know in
        //  closed form are differenced over step e, one-sided where t - e
        //  would fall before tMin (the run's start)
        virtual rigidState state
        (
            const scalar t,
            const scalar e,
            const scalar tMin
        ) const = 0;

        //- FatalIOError if the motion is not defined over [tStart, tEnd]
        //  (a table that stops before the run's end)
        virtual void checkTimes(const scalar tStart, const scalar tEnd) const
        {}

        // Bodies moved by the fluid (Foam::SPH::bodyMotions::floating)

            //- Is the body moved by the fluid (advance() each step)?
            virtual bool floats() const { return false; }

            //- At the start: the body's particles (positions at the start
            //  time, the volume of one, the spacing) and the case (the
            //  state of a restart in <time>/uniform/sphBodies)
            virtual void start
            (
                const Time& runTime,
                const List<point>& points,
                const scalar particleVolume,
                const scalar dx
            )
            {}

            //- Does the body need the forces of the start (correct with
            //  dt 0)?  Not after a restart, whose state holds the
            //  accelerations the uninterrupted run had
            virtual bool needsStartForces() const { return false; }

            //- Mass [kg] (2D: per unit depth); 0 for a prescribed motion
            virtual scalar mass() const { return 0; }

            //- The point the fluid's moment is taken about
            virtual point centreOfRotation() const { return Zero; }

            //- The body's place at the end of the step dt, for the
            //  evaluation there (state() gives it until correct())
            virtual void predict(const scalar dt) {}

            //- The step dt with the force and the moment (about
            //  centreOfRotation()) of the evaluation at its end: dt 0 sets
            //  the accelerations of the start
            virtual void correct
            (
                const vector& force,
                const vector& moment,
                const scalar dt
            )
            {}

            //- The body's constants and state, for a restart
            virtual void writeState(dictionary& dict) const {}

        //- The entries its dictionary may hold
        virtual wordList entries() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
