/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::bodyContact

Description
    Contact of the floating bodies with the walls and with each other: a
    penalty force, spring and dashpot (Cundall and Strack, Geotechnique 29,
    1979) with Coulomb friction, between a floating body's particles and the
    wall particles of every other body or fixed wall, as the solid-solid
    part of the SPH-DCDEM coupling of Canelas et al. (Comput. Phys. Commun.
    202, 2016).  The overlap is measured on the kernel-smoothed wall rather
    than particle by particle, so that a body slides along a wall of
    particles without riding over its bumps: for a particle i of body A,
    over the wall particles j not of A (each of volume dx^D),

        phi_i = sum_j dx^D W_ij,     G_i = grad phi_i = sum_j dx^D grad_i W_ij

    phi_i is the fraction of i's kernel inside the other walls; it is phi_0
    where i touches a flat wall (at the spacing dx from its first layer:
    the lattice sum of the kernel over a half-space), so the overlap is

        delta_i = (phi_i - phi_0)/|G_i|,     n_i = -G_i/|G_i|   (out of the wall)

    The normal force on i is F_n = max(0, k delta_i - eta v_n), with v_n the
    normal velocity of i relative to the wall (the Shepard average of the
    others' velocities), and the dashpot eta = 2 zeta sqrt(k M/N_c), for the
    body's mass M shared by its N_c particles in contact, sized by the
    restitution coefficient e: the damping ratio zeta of a dashpot that
    does not pull, whose contact ends where the force vanishes (Schwager
    and Poeschel, Granular Matter 9, 2007): e(zeta) = -e^(-zeta t)
    (cos w t - zeta/w sin w t) at w t = pi - atan2(2 zeta w, w^2 - zeta^2),
    w = sqrt(1 - zeta^2), inverted by bisection (e from 1 down to 0.15).
    Against another floating body B (the share s of phi_i from floating
    bodies) each side gives half of the spring and of the dashpot, k and
    eta scaled by 1 - s/2, the dashpot sized with the reduced mass
    1/(1/M + s/M_B): both sides together make one contact of stiffness k
    and restitution e.  The friction
    force -mu F_n v_t/sqrt(|v_t|^2 + v_s^2) opposes the tangential sliding
    velocity (regularised below the slip velocity v_s).  Both are split over
    the pairs, the normal force along grad_i W_ij, the friction with the
    weights W_ij/phi_i; each pair's force acts on both its particles, equal
    and opposite, at the pair's midpoint: two floating bodies in contact
    exchange momentum exactly.

    The default stiffness k = rho_0 c_0^2 dx^(D-2) is the fluid's own bulk
    modulus over one particle's face: the contact is as stiff as the water
    it displaces, its overlap under the body's weight a small fraction of
    dx, and it is resolved by the fluid's time step.  While N_c particles
    of a body touch, the step is limited to 0.5 sqrt(M/(k N_c)) in addition
    (a light thin plate lying flat on a wall would otherwise be unstable).

    Walls need a thickness of the kernel support (as the Adami wall does):
    on a thinner wall phi_0 is reached closer, the body sinks in by the
    missing part.

Usage
    In a floating body's dictionary (all entries optional):
    \verbatim
    contact
    {
        stiffness       4e5;    // [N/m per particle] (2D: N/m per m)
        restitution     0.5;    // normal restitution coefficient, (0, 1]
        friction        0.3;    // Coulomb coefficient
        slipVelocity    1e-3;   // [m/s] regularisation of the friction
    }
    \endverbatim
    \table
        Property     | Description                      | Required | Default
        stiffness    | spring per particle in contact   | no | rho0 c0^2 dx^(D-2)
        restitution  | normal restitution coefficient, [0.15, 1] | no | 0.5
        friction     | Coulomb friction coefficient     | no | 0
        slipVelocity | velocity below which friction is viscous | no | 1e-4 c0
    \endtable

SourceFiles
    bodyContact.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_bodyContact_H
#define SPH_bodyContact_H

#include "movingWalls.H"
#include "kernel.H"
#include "cellList.H"
#include "particleSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

template<int D>
class bodyContact
{
    // Private Data

        //- The coefficients of one floating body's contact
        struct coefficients
        {
            scalar stiffness;
            scalar zeta;
            scalar friction;
            scalar slip;
            scalar mass;
        };

        const kernel& kernel_;
        scalar h_;
        scalar dx_;

        //- The particle volume dx^D and the touching fraction phi_0
        scalar V_;
        scalar phi0_;

        //- Per floating body (in the order of movingWalls::floating())
        List<coefficients> coeffs_;

        //- Body index -> its place in floating(), or -1
        labelList slot_;

        //- Particles in contact at the last evaluation
        label nContacts_;

        //- The time step that resolves the contacts of the last evaluation
        scalar maxDeltaT_;


    // Private Member Functions

        //- phi at the spacing dx from a flat half-lattice of spacing dx
        scalar touchingFraction() const;


public:

    // Constructors

        //- The contact coefficients of each floating body (from its
        //  dictionary 'contact')
        bodyContact
        (
            const movingWalls& walls,
            const kernel& kern,
            const scalar h,
            const scalar dx,
            const scalar rho0,
            const scalar c0
        );


    // Member Functions

        //- Any floating body?
        bool active() const { return coeffs_.size() > 0; }

        //- The contact forces and moments (about centres) of the
        //  floating bodies, added to F and M (one per floating body), for
        //  the particles placed as for the evaluation (cells: its cell list,
        //  halos included)
        void add
        (
            const particleSet<D>& ps,
            const cellList<D>& cells,
            const List<point>& centres,
            List<vector>& F,
            List<vector>& M
        );

        //- The largest time step that resolves the contacts of the last
        //  evaluation: 0.5/omega, omega = sqrt(k N_c/M) (GREAT: none)
        scalar maxDeltaT() const { return maxDeltaT_; }

        //- Particles in contact at the last evaluation
        label nContacts() const { return nContacts_; }

        //- The entries of the dictionary 'contact'
        static wordList entries();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
