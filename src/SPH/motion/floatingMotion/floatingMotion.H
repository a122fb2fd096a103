/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::bodyMotions::floating

Description
    A rigid body of wall particles moved by the fluid: the force and moment
    of the fluid on its particles (the pair terms of the fluid's momentum
    equation with the wall condition's pressure and velocity, as
    sphForces; action equals reaction pair by pair) plus its weight are
    integrated by OpenFOAM's sixDoFRigidBodyMotion (libsixDoFRigidBodyMotion:
    its solvers, restraints such as springs and dampers, and constraints
    such as an axis or a plane, from the body's dictionary).  The body
    steps as the fluid does, kick-drift-kick (kickDriftKick only): before
    the fluid's evaluation at the end of the step, a copy of the motion is
    advanced to place the body there (the symplectic solver's drift uses
    the velocity and acceleration of the start only); after it, the motion
    itself is advanced with the force and moment of that evaluation,
    which completes its velocities (the second half kick).  With the
    symplectic solver and the time step of the step as its deltaT0 the
    body's momentum changes by exactly the impulse the fluid loses.

    Mass, centre of mass and moment of inertia are computed from the
    body's particles unless given: each particle carries the mass
    rho_b dx^D (density) or mass/N (mass) and the inertia of its square or
    cube of side dx; the principal moments and axes of that inertia tensor
    (Eigen's self-adjoint eigensolver) give momentOfInertia and the initial
    orientation, whose columns are the principal axes (a body that is not
    aligned with the global axes; momentOfInertia and orientation may be
    given instead, both of them).  In 2D the values are per unit depth and the motion stays
    in the plane (the force has no z component, the moment only one).
    Contact with the walls and the other floating bodies keeps it out of
    them (Foam::SPH::bodyContact, entry contact).
    The body's constants and its state (centre of rotation, orientation,
    velocity, acceleration, angular momentum, torque) are written with the
    particles to <time>/uniform/sphBodies and read back on a restart.

Usage
    \verbatim
    movingWalls
    {
        box
        {
            type        floating;
            shape       { type box; min (0.4 0.3 0); max (0.6 0.5 0); }
            density     500;                // or mass [kg] (2D: kg/m)
            solver      { type symplectic; }
            // restraints { ... }  constraints { ... } as sixDoFRigidBodyMotion
        }
    }
    \endverbatim
    \table
        Property        | Description                          | Required | Default
        type            | floating                             | yes |
        shape           | the body's wall particles            | yes |
        density         | body density [kg/m^3]                | density or mass |
        mass            | body mass [kg] (2D: per unit depth)  | density or mass |
        centreOfMass    | [m]                                  | no | from the particles
        momentOfInertia | diagonal, body axes [kg m^2]         | no | from the particles
        orientation     | principal axes (columns), with momentOfInertia | no | from the particles
        solver          | sixDoF solver (symplectic, Newmark, CrankNicolson) | no | symplectic
        velocity, angularMomentum | initial state (angular momentum in the body's principal axes) | no | 0
        contact         | contact with walls and bodies (Foam::SPH::bodyContact) | no | defaults
        restraints, constraints, accelerationRelaxation, accelerationDamping, report | as sixDoFRigidBodyMotion | no |
    \endtable

SourceFiles
    floatingMotion.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_bodyMotions_floating_H
#define SPH_bodyMotions_floating_H

#include "bodyMotion.H"
#include "sixDoFRigidBodyMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace bodyMotions
{

class floating
:
    public bodyMotion
{
    // Private Data

        //- The dictionary given to sixDoFRigidBodyMotion (the body's, with
        //  the mass properties filled in)
        dictionary coeffs_;

        autoPtr<sixDoFRigidBodyMotion> motion_;

        //- Initial orientation
        tensor Q0_;

        //- Angular acceleration over the last step
        vector alpha_;

        //- The motion advanced to the end of the step (between predict
        //  and correct), and the step
        autoPtr<sixDoFRigidBodyMotion> predicted_;
        scalar dt_;

        //- Started from a state sphFoam wrote
        bool restarted_;

        //- The motion the state is taken from
        const sixDoFRigidBodyMotion& current() const
        {
            return predicted_ ? predicted_() : motion_();
        }


public:

    //- Runtime type information
    TypeName("floating");

    floating(const word& name, const dictionary& dict, const label dim);


    // Member Functions

        virtual bool floats() const { return true; }

        virtual bool needsStartForces() const { return !restarted_; }

        virtual void start
        (
            const Time& runTime,
            const List<point>& points,
            const scalar particleVolume,
            const scalar dx
        );

        virtual rigidState state
        (
            const scalar t,
            const scalar e,
            const scalar tMin
        ) const;

        virtual scalar mass() const;

        virtual point centreOfRotation() const;

        virtual void predict(const scalar dt);

        virtual void correct
        (
            const vector& force,
            const vector& moment,
            const scalar dt
        );

        virtual void writeState(dictionary& dict) const;

        virtual wordList entries() const;
};


} // End namespace bodyMotions
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
