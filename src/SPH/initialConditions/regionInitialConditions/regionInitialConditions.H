/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::regionInitialConditions

Description
    The initial velocity and pressure of a region of the set-up utilities
    (sphSetParticles, sphPacking): the optional sub-dictionaries 'velocity'
    and 'pressure' of the region's dictionary, checked when read (before
    any particle is made) and evaluated at the region's particles.

    velocity (fluid and wall regions; on a wall region it is the wall
    velocity of the no-slip condition, the wall particles do not move):
      - uniform:     U (vector [m/s]);
      - rotation:    solid-body rotation omega [1/s] about centre (the z
                     axis), plus U (default 0):
                     u = U + omega (-(y - y_c), x - x_c, 0);
      - taylorGreen: u = U (-cos(kx) sin(ky), sin(kx) cos(ky), 0),
                     k = 2 pi/L (U [m/s], L [m]), with its pressure
                     -rho0 U^2/4 (cos(2kx) + cos(2ky)) on a fluid region;
      - expression:  U, a vector expression of x, y, z
                     ("vector(-100*y, 100*x, 0)", see
                     Foam::SPH::positionExpression).

    pressure (fluid regions only), added to the background pressure of the
    equation of state and the hydrostatic pressure:
      - rotatingSquarePatch: the incompressible pressure of a square patch
                     of side L [m] in rigid rotation omega [1/s] about
                     centre (default (0 0 0)), p = 0 on its edges
                     (Colagrossi 2005; a double Fourier series of 'terms'
                     odd terms in each direction, default 100);
      - expression:  p, a scalar expression of x, y, z [Pa]
                     ("5000*(1 - x*x - y*y)").

    density(): rho_i = equationOfState::density(p_i), refused when the
    inverse is not a positive finite density that gives p_i back (a linear
    equation of state below p_b - rho0 c0^2, a Tait one below
    p_b - rho0 c0^2/gamma).

Usage
    \verbatim
    velocity { type uniform; U (1 0 0); }
    velocity { type rotation; omega 1; centre (0.5 0.5 0); U (0 0 0); }
    velocity { type taylorGreen; U 1; L 1; }
    velocity { type expression; U "vector(-100*x, 100*y, 0)"; }
    pressure { type rotatingSquarePatch; L 1; omega 1; centre (0 0 0); terms 100; }
    pressure { type expression; p "5000*(1 - x*x - y*y)"; }
    \endverbatim

    \table
        Property | Description                                 | Required | Default
        type     | velocity: uniform rotation taylorGreen expression; pressure: rotatingSquarePatch expression | yes |
        U        | uniform, rotation: vector [m/s]; taylorGreen: scalar [m/s]; expression: quoted vector expression | yes (rotation: no) | (0 0 0)
        omega    | angular velocity [1/s]                      | rotation, rotatingSquarePatch |
        centre   | centre of the rotation [m]                  | rotation: yes; rotatingSquarePatch: no | (0 0 0)
        L        | period (taylorGreen) or side (patch) [m]    | taylorGreen, rotatingSquarePatch |
        terms    | Fourier terms per direction                 | no  | 100
        p        | quoted scalar expression [Pa]               | expression |
    \endtable

    Errors (FatalIOError naming the entry and the file): an unknown type
    (the valid ones listed), an entry not listed for the type, a missing
    or non-positive L, a pressure on a wall region (its pressure comes
    from the fluid), the expression errors of positionExpression (syntax
    with the column, unknown variable or function, scalar against vector,
    a value that is not finite at a particle) and a density that is not
    positive (the particle and its pressure named).

SourceFiles
    regionInitialConditions.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_regionInitialConditions_H
#define SPH_regionInitialConditions_H

#include "positionExpression.H"
#include "equationOfState.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class regionInitialConditions
{
public:

    enum class velocityModel { none, uniform, rotation, taylorGreen, expression };
    enum class pressureModel { none, rotatingSquarePatch, expression };


private:

    // Private Data

        //- The region's name and dictionary
        const word name_;
        const dictionary& dict_;
        const bool fluid_;

        velocityModel velocity_;
        pressureModel pressure_;

        //- The 'velocity' and 'pressure' dictionaries (nullptr: none)
        const dictionary* velocityDict_;
        const dictionary* pressureDict_;

        //- Parameters of the velocity
        vector U_;
        scalar omega_;
        point centre_;
        scalar Utg_;
        scalar L_;

        //- Parameters of the rotating square patch
        scalar patchL_;
        scalar patchOmega_;
        point patchCentre_;
        label patchTerms_;

        //- The expressions (type expression)
        autoPtr<positionExpression> Uexpr_;
        autoPtr<positionExpression> pExpr_;


    // Private Member Functions

        void readVelocity(const dictionary& vd);
        void readPressure(const dictionary& pd);

        //- The pressure of the rotating square patch at x
        scalar patchPressure(const point& x, const scalar rho0) const;


public:

    // Constructors

        //- From a region's dictionary (its entries 'velocity' and
        //  'pressure'), its name and whether it is a fluid region
        regionInitialConditions
        (
            const dictionary& regionDict,
            const word& regionName,
            const bool fluid
        );

        regionInitialConditions(const regionInitialConditions&) = delete;
        void operator=(const regionInitialConditions&) = delete;


    // Member Functions

        const word& name() const { return name_; }

        bool fluid() const { return fluid_; }

        //- The initial velocities at the points x (zero without a
        //  'velocity'); FatalIOError for a value that is not finite
        tmp<vectorField> velocity(const UList<point>& x) const;

        //- Add to p (the pressures at the points x) the region's own
        //  pressure: that of a Taylor-Green velocity, then that of the
        //  'pressure' dictionary (fluid regions; rho0 for the analytic
        //  ones); FatalIOError for a value that is not finite
        void addPressure
        (
            const UList<point>& x,
            const scalar rho0,
            UList<scalar>& p
        ) const;

        //- The densities of the pressures p at the points x through the
        //  inverse equation of state; FatalIOError (naming the particle,
        //  its pressure and the region's pressure entry or the region)
        //  for one that is not positive and finite or does not give p back
        tmp<scalarField> density
        (
            const equationOfState& eos,
            const UList<point>& x,
            const UList<scalar>& p
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
