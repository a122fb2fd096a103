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

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundaries_adamiWall_H
#define SPH_wallBoundaries_adamiWall_H

#include "wallBoundary.H"
#include "particleSet.H"
#include "cellList.H"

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
    // Private Data

        //- No-slip (true) or free-slip (false) wall velocity
        bool noSlip_;

        //- Wall pressure clipped at the background pressure
        bool noTension_;

        //- Fluid particles within the support of a wall particle, set by
        //  the pre-pass, read by the guard after the step
        mutable std::vector<std::uint8_t> nearWall_;

        //- Guard corrections so far
        mutable label guardCount_;



public:

    //- Runtime type information
    TypeName("adami");

    explicit adamiWall(const dictionary& dict);

    bool noSlip() const { return noSlip_; }
    bool noTension() const { return noTension_; }

    //- The extrapolation of the wall values, a neighbour pass before the
    //  rate loop (adamiWallTerm.H)
    static constexpr bool hasPrePass = true;
    template<int D>
    class prePassTerm;

    static constexpr bool hasGuard = true;

    //- The flags of the fluid particles near a wall (the pre-pass sets
    //  them; sized nOwned), for the guard
    std::vector<std::uint8_t>& nearWall() const { return nearWall_; }

    //- Wall guard after the step (adamiWallTerm.H): a fluid particle that
    //  has passed the wall surface (half a spacing beyond the centre of
    //  the nearest wall particle, along the normal -sum_w grad W V_w) is
    //  put back on it and its velocity into the wall removed.  The
    //  extrapolated wall pressure cannot hold a lone particle or a thin
    //  film against gravity or a fast impact; in a resolved flow it never
    //  acts.
    template<int D, class Kernel>
    void guard
    (
        const Kernel& kern,
        particleSet<D>& ps,
        const cellList<D>& cells,
        const double dx
    ) const;

    virtual label guardCorrections() const { return guardCount_; }

    //- The base entries and 'slip'
    virtual wordList entries() const;

};

} // End namespace wallBoundaries
} // End namespace SPH
} // End namespace Foam

#endif
