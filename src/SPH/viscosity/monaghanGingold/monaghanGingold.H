/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::monaghanGingold

Description
    Artificial viscosity of Monaghan & Gingold (J. Comput. Phys. 52 (1983)
    374-389) with its linear and quadratic parts, for approaching pairs:

        a_i += - sum_j m_j Pi_ij grad_i W_ij,
        Pi_ij = (-alpha c0 mu_ij + beta mu_ij^2)/rho_ij   for u_ij.x_ij < 0,
        mu_ij = h u_ij.x_ij/(|x_ij|^2 + 0.01 h^2),  rho_ij = (rho_i + rho_j)/2

    (else Pi_ij = 0).  The linear part is the 'artificial' model; the
    quadratic part, second order in the approach speed, damps the
    interpenetration of fast-approaching pairs (impacts, jets) while adding
    little at low speeds.  The speed of sound is c0 (weakly compressible:
    the local one differs from it by O(Ma^2)).  u_j is the wall velocity of
    wall neighbours.

Usage
    \verbatim
    viscosity { type monaghanGingold; alpha 0.02; beta 0.04; }
    \endverbatim
    \table
        Property | Description                        | Required | Default
        alpha    | linear coefficient [-], > 0        | yes      |
        beta     | quadratic coefficient [-], >= 0    | no       | 0
    \endtable

SourceFiles
    monaghanGingold.C
    monaghanGingoldTerm.H

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_monaghanGingold_H
#define SPH_viscosityModels_monaghanGingold_H

#include "viscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class monaghanGingold
:
    public viscosityModel
{
    // Private Data

        //- Linear coefficient alpha [-]
        scalar alpha_;

        //- Quadratic coefficient beta [-]
        scalar beta_;

public:

    //- Runtime type information
    TypeName("monaghanGingold");

    explicit monaghanGingold(const dictionary& dict);

    //- The pair term (monaghanGingoldTerm.H)
    template<int D>
    class term;

    scalar alpha() const { return alpha_; }
    scalar beta() const { return beta_; }

    //- eta^2/h^2 of mu_ij (Monaghan's 0.01)
    static constexpr double eta2OverH2 = 0.01;

    //- The base entries, 'alpha' and 'beta'
    virtual wordList entries() const;
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
