/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::fourtakas

Description
    Density diffusion of Fourtakas, Dominguez, Vacondio & Rogers (Comput.
    Fluids 190 (2019) 346-361), the delta-SPH term with the hydrostatic part
    of the density difference taken out:

        D_i = delta h c0 sum_j psi_ij . grad_i W_ij V_j

        psi_ij = 2 [(rho_j - rho_i) - rho^H_ji] x_ji/|x_ji|^2

        rho^H_ji = rho0 g.(x_j - x_i)/c0^2

    (the paper's rho0 [(1 + rho0 g z_ji/C_B)^(1/gamma) - 1] to first order,
    the difference being O((2h rho0 g/C_B)^2) inside the support).  Like
    Antuono et al. (2010) it vanishes for the hydrostatic state, so a tank
    at rest does not drift, but it needs no renormalised density gradient
    and so no extra neighbour pass: the cheap choice for gravity-driven
    flows.  Applied between fluid particles only.

Usage
    densityDiffusion { type fourtakas; delta 0.1; }

    Property     | Description                         | Required | Default
    type         | fourtakas                           | yes      |
    delta        | diffusion coefficient               | no       | 0.1

SourceFiles
    fourtakas.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_fourtakas_H
#define SPH_densityDiffusions_fourtakas_H

#include "densityDiffusionTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

class fourtakas
:
    public densityDiffusion
{

public:

    //- Runtime type information
    TypeName("fourtakas");

    explicit fourtakas(const dictionary& dict);

    //- The pair term (fourtakasTerm.H)
    template<int D>
    class correction;
    template<int D>
    using term = densityDiffusionTerm<D, correction<D>>;

};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif
