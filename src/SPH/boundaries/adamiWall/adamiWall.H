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

Usage
    walls { type adami; slip noSlip; }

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
