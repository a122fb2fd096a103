/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::monaghanClearyViscosity

Description
    Laminar (Newtonian) viscosity in the form of Monaghan & Cleary
    (Monaghan, Rep. Prog. Phys. 68 (2005) 1703, eq. 5.x; Monaghan & Gingold
    1983 with a physical viscosity), for every pair:

        a_i += K nu sum_j (2 m_j/(rho_i + rho_j))
               (u_ij.x_ij)/(|x_ij|^2 + eta^2) grad_i W_ij,
        K = 2 (D + 2),  eta^2 = 1e-4 h^2

    (u_j: the wall model's velocity Uw_j of a wall neighbour).  In the bulk
    of an incompressible flow it is the Laplacian nu lap u, as Morris's form
    (laminar); it differs where the kernel support is cut by a free surface.
    There the sum is the divergence of the whole viscous stress 2 mu D (not
    only of mu grad u), so a flow with no vorticity, whose Laplacian
    vanishes, still loses its energy at the rate 2 mu D:D: the viscous
    damping of gravity waves (Colagrossi, Souto-Iglesias, Antuono &
    Marrone, Phys. Rev. E 87 (2013) 023302).  With Morris's form a standing
    wave damps at about half of linear theory's rate.  The pair force is
    along x_ij, so angular momentum is conserved too.

Usage
    viscosity { type monaghanCleary; nu 1e-6; }
    \table
        Property | Description                     | Required | Default
        nu       | kinematic viscosity [m^2/s] > 0 | yes      |
    \endtable

SourceFiles
    monaghanClearyViscosity.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_monaghanClearyViscosity_H
#define SPH_viscosityModels_monaghanClearyViscosity_H

#include "laminarViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class monaghanClearyViscosity
:
    public laminarViscosity
{
public:

    //- Runtime type information
    TypeName("monaghanCleary");

    explicit monaghanClearyViscosity(const dictionary& dict);

    //- The pair term (monaghanClearyViscosityTerm.H)
    template<int D>
    class term;

    //- The base entries and 'nu' (not laminar's 'normalise')
    virtual wordList entries() const;
};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
