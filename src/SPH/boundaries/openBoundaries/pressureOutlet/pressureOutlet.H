/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::openBoundaries::pressureOutlet

Description
    Outflow with the pressure imposed: the buffer particles take

        p = p_out(t),    U = U_m (zeroGradient, the default)
                         or U = U_m + grad U_m . (x - x_m) (linear)

    with U_m the fluid's velocity at the particle's mirror point across the
    plane (first-order consistent interpolation, Tafuni et al., Comput.
    Methods Appl. Mech. Eng. 342, 2018), and move with it.  A fluid
    particle that crosses the plane joins the buffer; a buffer particle
    that leaves its back is deleted.

Usage
    \verbatim
    outlet
    {
        type        pressureOutlet;
        origin      (2 0 0);
        normal      (-1 0 0);           // into the domain
        p           constant 0;         // [Pa], Function1 of time
        extrapolation zeroGradient;     // of U, or linear
    }
    \endverbatim
    \table
        Property      | Description                        | Required | Default
        p             | pressure, Function1 of time [Pa]    | no | 0
        extrapolation | of the velocity: zeroGradient or linear | no | zeroGradient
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
        bool linear_;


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
            const UList<mirrorState>& m,
            vectorField& U,
            scalarField& p
        ) const;

        virtual void checkTimes(const scalar tStart, const scalar tEnd) const;

        virtual wordList entries() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace openBoundaries
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
