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

    velocityExtrapolation mirror (Marrone et al., Comput. Methods Appl.
    Mech. Engrg. 200 (2011) 1526-1542, ghost nodes; English et al., Comp.
    Part. Mech. 9 (2022) 1-15, for wall particles) replaces u~_w by the fluid
    velocity at the wall particle's mirror point x_m = x_w + 2 d_w n_w, from
    a first-order-consistent interpolation over the fluid around x_m:
        u(x_m) = u^_m - G_m c_m,
        u^_m = sum_f u_f W_mf / sum_f W_mf,  c_m = sum_f x_fm W_mf/sum_f W_mf,
        G_m = [sum_f (u_f - u^_m)(x) grad_m W_mf V_f]
              [sum_f (x_fm - c_m)(x) grad_m W_mf V_f]^-1
    (x_fm = x_f - x_m), exact for a linear field, so that the ghost velocity
    2 u_w - u(x_m) is the linear continuation of the fluid's profile
    through the wall velocity on the wall surface: the no-slip condition
    becomes second-order (Shepard's u~_w is the fluid velocity at the fluid
    centroid of the wall particle's support, not at its mirror point; the
    difference is O(dx) in the ghost velocity, a wall displaced by O(dx)).
    The normal n_w points from x_w to the fluid centroid of its support
    (so it needs no set-up geometry, and moves with the wall); the distance
    d_w to the wall surface is half a spacing beyond the wall particle
    farthest along n_w within half a spacing of the line x_w + s n_w.
    Where the moment matrix is singular (a thin film at x_m) u^_m is used.
    It costs a pass over the wall particles next to the fluid.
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
    walls { type adami; slip noSlip; noTension no; velocityExtrapolation shepard; }
    \endverbatim

    \table
        Property  | Description                                | Required | Default
        type      | adami                                      | yes |
        slip      | noSlip or freeSlip viscous condition        | no  | noSlip
        velocityExtrapolation | shepard or mirror              | no  | shepard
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
#include "evaluationState.H"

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

        //- The wall velocity from the fluid at the mirror point
        bool mirror_;

        //- Unit normals of the wall particles toward the fluid centroid of
        //  their support (D per owned particle, zero where no fluid), set
        //  by the pre-pass where mirror_
        mutable std::vector<double> normal_;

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
    bool mirror() const { return mirror_; }
    std::vector<double>& normals() const { return normal_; }

    //- The extrapolation of the wall values, a neighbour pass before the
    //  rate loop (adamiWallTerm.H)
    static constexpr bool hasPrePass = true;
    template<int D>
    class prePassTerm;

    //- velocityExtrapolation mirror, after the pre-pass: the wall
    //  velocities from the fluid at the mirror points (adamiWallTerm.H)
    template<int D, class Kernel>
    void mirrorVelocity
    (
        const Kernel& kern,
        const evaluationState<D>& s,
        const cellList<D>& cells
    ) const;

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
