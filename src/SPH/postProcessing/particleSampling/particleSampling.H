/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::particleSampling

Description
    What the function objects (sphProbes, sphWaveGauges, sphForces,
    sphEnergy) read of the particle state, dimension-independent (2D cases
    use the x and y components of points and return z = 0); implemented by
    fluidSampling<D>.

SourceFiles
    (header only)

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_particleSampling_H
#define SPH_particleSampling_H

#include "boundBox.H"
#include "scalarField.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{

class particleSampling
{
public:

    virtual ~particleSampling() = default;

        //- Total mass of the fluid particles [kg]
        virtual scalar fluidMass() const = 0;

        //- Kernel interpolation of the fluid particles at points: the
        //  kernel sum gamma = sum_j W(x - x_j) V_j over fluid j (1 inside
        //  the fluid, about 1/2 on a free surface, 0 outside), and the
        //  Shepard-normalised p, rho, U = sum_j f_j W V_j / gamma (0 where
        //  gamma = 0)
        virtual void sampleFluid
        (
            const UList<point>& points,
            scalarField& gamma,
            scalarField& p,
            scalarField& rho,
            vectorField& U
        ) const = 0;

        //- Force of the fluid on the wall particles inside box: the sum over
        //  those walls w and their fluid neighbours f of the pair force of
        //  the momentum equation of f on w (minus the force of w on f),
        //  split into the pressure and the viscous parts, and the moments
        //  (x_w - CofR) ^ F_w of both; returns the number of wall particles
        //  in the box.  Uses the wall pressure and velocity of the last
        //  rate evaluation.
        virtual label wallForce
        (
            const boundBox& box,
            const point& CofR,
            vector& pressureForce,
            vector& viscousForce,
            vector& pressureMoment,
            vector& viscousMoment
        ) const = 0;

        //- Energies of the fluid particles [J, or J/m in 2D]: kinetic
        //  sum m |u|^2/2, gravitational sum -m g.x (absolute, full g), and
        //  internal sum m e(rho), e = integral from rho0 to rho of p/rho^2
        //  (exact for the linear and the Tait equation of state)
        virtual void fluidEnergies
        (
            scalar& kinetic,
            scalar& potential,
            scalar& internal
        ) const = 0;
};

} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
