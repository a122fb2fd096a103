/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::openBoundaries::velocityInlet

Description
    Inflow with the velocity imposed: the buffer particles move with

        U(x, t) = scale(t) profile(x)     or     U(x, t) = U(t)

    (profile: an expression of x, y, z, Foam::SPH::positionExpression;
    U and scale: OpenFOAM Function1s of time, constant, table, sine, ...),
    and take the fluid's pressure, extrapolated from their mirror points
    across the plane: p = p_m + grad p_m . (x - x_m) (linear, the default:
    the hydrostatic pressure of a vertical inlet) or p = p_m
    (zeroGradient).  A buffer particle that crosses the plane becomes
    fluid and a new one is made a buffer thickness behind it (Tafuni et
    al., Comput. Methods Appl. Mech. Eng. 342, 2018).

Usage
    \verbatim
    inlet
    {
        type        velocityInlet;
        origin      (0 0 0);
        normal      (1 0 0);
        U           constant (1 0 0);           // or:
        // profile  "vector(6*y*(0.1 - y)/0.01, 0, 0)";
        // scale    table ((0 0) (1 1));        // ramp of the profile
        extrapolation linear;                   // of p, or zeroGradient
    }
    \endverbatim
    \table
        Property      | Description                         | Required | Default
        U             | velocity, Function1 of time [m/s]   | U or profile |
        profile       | velocity, expression of x, y, z     | U or profile |
        scale         | factor of the profile, Function1 of time | no | 1
        extrapolation | of the pressure: linear or zeroGradient | no | linear
    \endtable
    and those of Foam::SPH::openBoundary.

SourceFiles
    velocityInlet.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_openBoundaries_velocityInlet_H
#define SPH_openBoundaries_velocityInlet_H

#include "openBoundary.H"
#include "Function1.H"
#include "positionExpression.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace openBoundaries
{

class velocityInlet
:
    public openBoundary
{
    // Private Data

        autoPtr<Function1<vector>> U_;
        autoPtr<positionExpression> profile_;
        autoPtr<Function1<scalar>> scale_;
        bool linear_;


public:

    TypeName("velocityInlet");


    // Constructors

        velocityInlet
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar dx,
            const scalar support
        );


    // Member Functions

        virtual bool inflow() const { return true; }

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
        );

        //- Tables cover the run; in 2D no velocity out of the plane (the
        //  uniform velocity sampled over the run)
        virtual void checkTimes(const scalar tStart, const scalar tEnd) const;

        virtual wordList entries() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace openBoundaries
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
