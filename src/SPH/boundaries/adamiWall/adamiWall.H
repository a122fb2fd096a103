/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::wallBoundaries::adamiWall

Description
    Generalised wall boundary condition of Adami, Hu & Adams (J. Comput. Phys.
    231 (2012) 7057-7075).  Each wall particle w takes, from its fluid
    neighbours f, the Shepard-extrapolated pressure including the body force,

        p_w = [ sum_f p_f W_wf + (g - a_w).sum_f rho_f x_wf W_wf ] / sum_f W_wf

    its density from the inverted equation of state, and for the viscous term
    the velocity 2 u_w - u~_w (no slip) or u~_w (free slip), with
    u~_w = sum_f u_f W_wf / sum_f W_wf.

    noTension yes clips the wall pressure at the background pressure,
    p_w = max(p_w, p_b): a wall pushes the fluid but does not pull it.  At a
    free-surface film along a wall (a jet running up a wall, splashes) the
    truncated support gives the fluid a density below rho0, hence a negative
    pressure, which the extrapolation hands to the wall: the wall then
    sucks the film in, particles cross the wall surface (the wall guard
    puts them back) and pair there.  Clipped, the film slides along the
    wall.  (The clipping of negative wall pressures in free-surface flows is
    the same argument as for the free surface itself: no tension between
    water and a solid; it changes nothing where the wall pressure is
    positive, i.e. under any hydrostatic or impact load.)  Measured on the
    damBreak2D tutorial to t = 0.27 s: largest Mach 0.086 against 0.21,
    wall-guard corrections 1,592 against 8,159, front unchanged to T = 2.5.

Usage
    \verbatim
    walls { type adami; slip noSlip; noTension no; }
    \endverbatim

    \table
        Property  | Description                                | Required | Default
        type      | adami                                      | yes |
        slip      | noSlip or freeSlip viscous condition        | no  | noSlip
        noTension | wall pressure clipped at the background pressure | no | no
    \endtable

SourceFiles
    adamiWall.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundaries_adamiWall_H
#define SPH_wallBoundaries_adamiWall_H

#include "wallBoundary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{

class adamiWall
:
    public wallBoundary
{


public:

    //- Runtime type information
    TypeName("adami");

    explicit adamiWall(const dictionary& dict);

    virtual wallKind kind() const { return wallKind::adami; }

    //- The base entries and 'slip'
    virtual wordList entries() const;

};

} // End namespace wallBoundaries
} // End namespace SPH
} // End namespace Foam

#endif
