/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::laminarViscosity

Description
    Laminar (Newtonian) viscosity in the form of Morris, Fox & Zhu
    (J. Comput. Phys. 136 (1997) 214-226):

        a_i += sum_j m_j (mu_i + mu_j)/(rho_i rho_j)
               (x_ij.grad_i W_ij)/(|x_ij|^2 + eta^2) (u_i - u_j),
        mu = rho nu, eta = 0.01 h.

    eta only keeps the term finite as |x_ij| -> 0.  Morris et al.'s
    eta^2 = 0.01 h^2 lowers the Laplacian by about 1.5 % at every resolution
    (h/dx fixed), which the Poiseuille test saw as an error that did not
    fall with dx (1.90/1.54/1.48 % at 20/40/80 particles across); with
    eta^2 = 1e-4 h^2 it falls: 1.18/0.41/0.16 %.

    With 'normalise yes' the sum is divided by the particle's own moment

        N_i = (1/D) sum_j -F_ij |x_ij|^2 V_j

    (1 for the continuum and the exact value of the Morris sum for a
    quadratic field on an isotropic neighbourhood), where N_i > 0.9 (full
    support: the interior and next to walls; near a free surface the sum
    is left as it is).  It removes the error of the sum's scale, which the
    particle volumes carry: with the continuity equation the mean density
    of a closed or periodic flow drifts (0.15 % in Taylor-Green at Re 100
    by t = 1, more at finer dx), and the viscous force falls with it by as
    much, an error that does not fall with dx.  The renormalised Laplacian
    of Fatehi & Manzari (Comput. Math. Appl. 61 (2011) 482-498) in its
    scalar form.  The pair forces are then not exactly antisymmetric:
    momentum is conserved to the order of N_i - N_j.

Usage
    viscosity { type laminar; nu 1e-6; normalise no; }
    \table
        Property  | Description                     | Required | Default
        nu        | kinematic viscosity [m^2/s] > 0 | yes      |
        normalise | divide the sum by N_i (above)   | no       | no
    \endtable

SourceFiles
    laminarViscosity.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_laminarViscosity_H
#define SPH_viscosityModels_laminarViscosity_H

#include "viscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class laminarViscosity
:
    public viscosityModel
{
    // Private Data

        //- Kinematic viscosity [m^2/s]
        scalar nu_;

        //- Divide the sum by the particle's moment N_i
        bool normalise_;



public:

    //- Runtime type information
    TypeName("laminar");

    explicit laminarViscosity(const dictionary& dict);

    //- The pair term (laminarViscosityTerm.H)
    template<int D>
    class term;

    //- Kinematic viscosity [m^2/s]
    scalar nu() const { return nu_; }

    //- Whether the sum is divided by N_i
    bool normalise() const { return normalise_; }

    //- N_i above which the normalisation applies (full support)
    static constexpr double normaliseAbove = 0.9;

    //- eta^2/h^2: eta only guards |x_ij| -> 0 (0.01 would lower the
    //  Laplacian by about 1.5 % at every resolution)
    static constexpr double eta2OverH2 = 1e-4;

    //- Explicit diffusion limit 0.125 h^2/nu
    virtual scalar maxDeltaT(const scalar h) const;

    //- The base entries, 'nu' and 'normalise'
    virtual wordList entries() const;

};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif
