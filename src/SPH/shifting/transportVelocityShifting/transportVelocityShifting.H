/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shiftingModels::transportVelocityShifting

Description
    The transport-velocity formulation of Adami, Hu & Adams (J. Comput.
    Phys. 241 (2013) 292-307, "A transport-velocity formulation for
    smoothed particle hydrodynamics"), as a shift: the particles are
    advected with the transport velocity

        u~_i = u_i + dt/2 a_b,i,
        a_b,i = -(p_b/m_i) sum_j (V_i^2 + V_j^2) grad_i W_ij

    (fluid and wall neighbours), which in the kick-drift-kick step moves a
    particle by

        dr_i = dt u~_i - dt u_i = -(dt^2/2) (p_b/m_i) sum_j (V_i^2 + V_j^2)
               grad_i W_ij

    beyond its drift.  The background pressure p_b (Adami's p_0 = rho0
    c0^2 by default) acts on the particle distribution only, not on the
    momentum: it keeps the distribution regular where the flow stretches
    it, and so the equation of state needs no background pressure of its
    own (set backgroundPressure 0 in fluid/equationOfState: a background
    pressure in the momentum equation makes a particle lattice resist
    shear, an added dissipation in a sheared flow such as the lid-driven
    cavity).  Adami's extra stress div(rho u (u~ - u))/rho, the momentum
    the shift carries, is the consistent shift's velocity correction to
    first order in dt (shiftCorrectionTerm; 'consistent' is on by default).
    This is a model for internal flows (no free surface: near one, Gamma
    < gammaInterior, only the tangential part applies, as for the other
    shifts); |dr_i| <= maxShift dx.

Usage
    shifting { type transportVelocity; }

    Property      | Description                               | Required | Default
    type          | transportVelocity                         | yes      |
    backgroundPressure | p_b [Pa]                             | no       | rho0 c0^2
    consistent    | correct u and rho for the shift           | no       | yes
    maxShift      | largest shift per step over dx            | no       | 0.1
    gammaInterior | Gamma above which the full shift applies  | no       | 0.95
    gammaSurface  | Gamma below which nothing is shifted      | no       | 0.75

SourceFiles
    transportVelocityShifting.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shiftingModels_transportVelocityShifting_H
#define SPH_shiftingModels_transportVelocityShifting_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shiftingModels
{

class transportVelocityShifting
:
    public particleShifting
{
    // Private Data

        //- p_b [Pa]; negative: rho0 c0^2 of the equation of state
        scalar pb_;

        template<int D>
        void shiftD(particleSet<D>& ps, const shiftingStep& step) const;

public:

    //- Runtime type information
    TypeName("transportVelocity");

    explicit transportVelocityShifting(const dictionary& dict);

    //- The sum of the background-pressure acceleration
    //  (transportVelocityShiftingTerm.H)
    template<int D>
    class term;

    virtual bool needsKernelSums() const { return true; }

    //- p_b for the reference density and speed of sound
    scalar backgroundPressure(const scalar rho0, const scalar c0) const
    {
        return pb_ < 0 ? rho0*c0*c0 : pb_;
    }

    //- dr_i = -(dt^2/2) p_b/m_i sum_j (V_i^2 + V_j^2) grad_i W_ij
    virtual void shift(particleSet<2>& ps, const shiftingStep& step) const;
    virtual void shift(particleSet<3>& ps, const shiftingStep& step) const;

    virtual wordList entries() const;
};

} // End namespace shiftingModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
