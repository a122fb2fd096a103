/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::artificialViscosity

Description
    Artificial viscosity of Monaghan (J.J. Monaghan, Annu. Rev. Astron.
    Astrophys. 30 (1992) 543-574), acting on approaching pairs only:

        a_i += - sum_j m_j Pi_ij grad_i W_ij,
        Pi_ij = - alpha h c0 (u_ij.x_ij)/(|x_ij|^2 + 0.01 h^2) / rho_ij
                for u_ij.x_ij < 0, else 0,   rho_ij = (rho_i + rho_j)/2

    An equivalent kinematic viscosity is nu = alpha h c0 / (2 (D + 2)).

Usage
    viscosity { type artificial; alpha 0.02; }
    \table
        Property | Description                  | Required | Default
        alpha    | coefficient [-], > 0         | yes      |
    \endtable

SourceFiles
    artificialViscosity.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_artificialViscosity_H
#define SPH_viscosityModels_artificialViscosity_H

#include "viscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class artificialViscosity
:
    public viscosityModel
{
    // Private Data

        //- Coefficient alpha [-]
        scalar alpha_;



public:

    //- Runtime type information
    TypeName("artificial");

    explicit artificialViscosity(const dictionary& dict);

    //- The pair term (artificialViscosityTerm.H)
    template<int D>
    class term;

    //- Coefficient alpha [-]
    scalar alpha() const { return alpha_; }

    //- eta^2/h^2 of the 1/(|x_ij|^2 + eta^2) factor (Monaghan's 0.01)
    static constexpr double eta2OverH2 = 0.01;

    //- The base entries and 'alpha'
    virtual wordList entries() const;

};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif
