/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::molteniColagrossi

Description
    Density diffusion of Molteni & Colagrossi (Comput. Phys. Commun. 180
    (2009) 861-872):

        psi_ij = 2 (rho_j - rho_i) x_ji/|x_ji|^2

    Simple, but not consistent for a hydrostatic density field: under gravity
    it drives a spurious flux near the free surface (use antuono there).

Usage
    densityDiffusion { type molteniColagrossi; delta 0.1; }

SourceFiles
    molteniColagrossi.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_molteniColagrossi_H
#define SPH_densityDiffusions_molteniColagrossi_H

#include "densityDiffusionTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

class molteniColagrossi
:
    public densityDiffusion
{


public:

    //- Runtime type information
    TypeName("molteniColagrossi");

    explicit molteniColagrossi(const dictionary& dict);

    //- The pair term: no correction of psi (molteniColagrossiTerm.H)
    template<int D>
    using term = densityDiffusionTerm<D, noDiffusionCorrection<D>>;

};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif
