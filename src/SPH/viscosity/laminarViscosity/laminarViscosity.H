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

Usage
    viscosity { type laminar; nu 1e-6; }
    \table
        Property | Description                     | Required | Default
        nu       | kinematic viscosity [m^2/s] > 0 | yes      |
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



public:

    //- Runtime type information
    TypeName("laminar");

    explicit laminarViscosity(const dictionary& dict);

    //- The pair term (laminarViscosityTerm.H)
    template<int D>
    class term;

    //- Kinematic viscosity [m^2/s]
    scalar nu() const { return nu_; }

    //- eta^2/h^2: eta only guards |x_ij| -> 0 (0.01 would lower the
    //  Laplacian by about 1.5 % at every resolution)
    static constexpr double eta2OverH2 = 1e-4;

    //- Explicit diffusion limit 0.125 h^2/nu
    virtual scalar maxDeltaT(const scalar h) const;

    //- The base entries and 'nu'
    virtual wordList entries() const;

};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif
