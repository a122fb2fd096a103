/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::bodyMotions::prescribed

Description
    A rigid motion given as OpenFOAM Function1s of time (constant, table,
    tableFile, csvFile, sine, square, polynomial, ...):
        d(t)      translation: the displacement of the body [m]
        theta(t)  rotation about 'axis' through 'origin' [rad], given as
                  the angle itself ('angle') or as the angular velocity
                  ('omega' [rad/s], theta = int_0^t omega dt)
    so that x(t) = origin + d(t) + R(theta(t)) (X - origin) (see
    Foam::SPH::bodyMotion).  A piston is a translation, a flap a rotation
    about its hinge, a rolling tank a rotation about a point, a stirrer a
    constant omega.  Velocities and accelerations are the central
    differences of d and theta over the step (second order; one-sided at
    the run's start), exact for the polynomial motions of a table's
    segments away from their knots; omega's derivative likewise.
    In 2D the axis must be z and the translation in the x-y plane.
    A table (table, tableFile, csvFile) must cover the run, from its start
    to endTime, unless outOfBounds is repeat: past its end the motion
    would stop (clamp) or be an error at run time.

Usage
    \verbatim
    piston
    {
        type        prescribed;
        shape       { type box; min (-0.02 0 0); max (0 0.6 0); }
        translation sine;
        translationCoeffs
        {
            frequency   0.8;                // [Hz]
            amplitude   1;
            scale       (0.05 0 0);         // stroke/2 [m]
            level       (0 0 0);
        }
    }
    flap
    {
        type        prescribed;
        shape       { type box; min (-0.02 0 0); max (0 0.6 0); }
        rotation
        {
            origin  (0 0 0);                // hinge
            axis    (0 0 1);
            angle   table ((0 0) (1 0.1) (2 0));   // [rad]
        }
    }
    \endverbatim
    \table
        Property    | Description                            | Required | Default
        type        | prescribed                             | yes |
        shape       | the body's wall particles (see Foam::SPH::shape) | yes |
        translation | displacement d(t) [m], Function1 of vector | no | (0 0 0)
        rotation    | dictionary: origin, axis, angle or omega | no | none
        origin      | point on the axis (rotation) [m]       | yes (rotation) |
        axis        | direction of the axis (normalised)     | yes (rotation) |
        angle       | theta(t) [rad], Function1 of scalar    | angle or omega |
        omega       | dtheta/dt [rad/s], Function1 of scalar | angle or omega |
    \endtable
    Without translation and rotation the body does not move (an error: a
    fixed wall needs no motion).

SourceFiles
    prescribedMotion.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_bodyMotions_prescribed_H
#define SPH_bodyMotions_prescribed_H

#include "bodyMotion.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace bodyMotions
{

class prescribed
:
    public bodyMotion
{
    // Private Data

        //- Displacement d(t) (null: none)
        autoPtr<Function1<vector>> translation_;

        //- Rotation origin and unit axis
        point origin_;
        vector axis_;

        //- theta(t) or dtheta/dt (at most one set; none: no rotation)
        autoPtr<Function1<scalar>> angle_;
        autoPtr<Function1<scalar>> omega_;


    // Private Member Functions

        //- "the moving wall '<name>'", for the errors
        string owner() const
        {
            return "the moving wall '" + name_ + "'";
        }


public:

    //- Runtime type information
    TypeName("prescribed");

    prescribed(const word& name, const dictionary& dict, const label dim);


    // Member Functions

        virtual rigidState state
        (
            const scalar t,
            const scalar e,
            const scalar tMin
        ) const;

        virtual void checkTimes(const scalar tStart, const scalar tEnd) const;

        virtual wordList entries() const;
};


} // End namespace bodyMotions
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
