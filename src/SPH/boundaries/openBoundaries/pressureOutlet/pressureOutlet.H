/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::openBoundaries::pressureOutlet

Description
    Outflow with the pressure imposed: the buffer particles take

        p = p_out(x, t) = p(t) + profile(x),
        U = U_m (zeroGradient, the default)
            or U = U_m + grad U_m . (x - x_m) (linear)

    with U_m the fluid's velocity at the particle's mirror point across the
    plane (first-order consistent interpolation, Tafuni et al., Comput.
    Methods Appl. Mech. Eng. 342, 2018), and move with it.  A fluid
    particle that crosses the plane joins the buffer; a buffer particle
    that leaves its back is deleted.  The profile (an expression of x, y,
    z, Foam::SPH::positionExpression; none: 0) gives an outlet under
    gravity its hydrostatic pressure, e.g. "1000*9.81*(0.5 - y)" for water
    0.5 m deep.

    A fixed pressure reflects every pressure wave that reaches the outlet
    (with the opposite sign).  With 'nonReflecting yes' the outlet imposes
    the characteristics instead (Thompson, J. Comput. Phys. 68, 1987; in
    SPH Lastiwka et al., Int. J. Numer. Meth. Fluids 61, 2009, and Negi et
    al., Comput. Methods Appl. Mech. Eng. 367, 2020): with u_n the velocity
    along the outflow direction -normal and Z = rho0 c0, the outgoing
    invariant R+ = p + Z u_n is extrapolated from the fluid, linear from
    the mirror point (R+_m + grad R+_m . (x - x_m): the value the outgoing
    wave had at the plane a moment before),
    and the incoming one R- = p - Z u_n is the outlet's own, held in bins
    of dx across the plane and relaxed towards the pressure p_out
    (Poinsot and Lele, J. Comput. Phys. 101, 1992):

        dR-/dt = -K (p_plane - p_out),    K = c0/lInf,

        p = (R+ + R-)/2,    u_n = (R+ - R-)/(2 Z),

    with p_plane = (R+ + R-)/2 of R+ extrapolated to the plane (averaged
    over the bin's particles), the tangential velocity as above.  A wave
    of angular frequency omega returns with the fraction
    K/sqrt(K^2 + 4 omega^2) of its amplitude;
    the mean pressure at the outlet follows p_out with the time constant
    2/K.  The invariants are written with the particles
    (uniform/sphOpenBoundaries): a restart continues them.

Usage
    \verbatim
    outlet
    {
        type        pressureOutlet;
        origin      (2 0 0);
        normal      (-1 0 0);           // into the domain
        p           constant 0;         // [Pa], Function1 of time
        profile     "1000*9.81*(0.5 - y)";  // [Pa], added (optional)
        extrapolation zeroGradient;     // of U, or linear
        nonReflecting yes;              // characteristics (default no)
        lInf        20;                 // [m], relaxation length
    }
    \endverbatim
    \table
        Property      | Description                        | Required | Default
        p             | pressure, Function1 of time [Pa]    | no | 0
        profile       | pressure added, expression of x, y, z [Pa] | no | none
        extrapolation | of the velocity: zeroGradient or linear | no | zeroGradient
        nonReflecting | characteristics instead of a fixed pressure | no | no
        lInf          | relaxation length c0/K [m], about 10 domain lengths | with nonReflecting |
    \endtable
    and those of Foam::SPH::openBoundary.

SourceFiles
    pressureOutlet.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_openBoundaries_pressureOutlet_H
#define SPH_openBoundaries_pressureOutlet_H

#include "openBoundary.H"
#include "Function1.H"
#include "positionExpression.H"
#include <map>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace openBoundaries
{

class pressureOutlet
:
    public openBoundary
{
    // Private Data

        autoPtr<Function1<scalar>> p_;
        autoPtr<positionExpression> profile_;
        bool linear_;

        //- Characteristics instead of a fixed pressure
        bool nonReflecting_;

        //- Relaxation length of the incoming invariant [m]
        scalar lInf_;

        //- Unit vectors across the plane
        vector t1_, t2_;

        //- The incoming invariant R- of each bin across the plane [Pa]
        std::map<std::pair<label, label>, scalar> incoming_;


    // Private Member Functions

        //- The bin across the plane of x
        std::pair<label, label> bin(const point& x) const;


public:

    TypeName("pressureOutlet");


    // Constructors

        pressureOutlet
        (
            const word& name,
            const dictionary& dict,
            const label dim,
            const scalar dx,
            const scalar support
        );


    // Member Functions

        virtual bool inflow() const { return false; }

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

        virtual void writeState(dictionary& dict) const;

        virtual void readState(const dictionary& dict);

        virtual void checkTimes(const scalar tStart, const scalar tEnd) const;

        virtual wordList entries() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace openBoundaries
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
