/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::antuono

Description
    delta-SPH density diffusion of Antuono, Colagrossi, Marrone & Molteni
    (Comput. Phys. Commun. 181 (2010) 532-549):

        psi_ij = 2 (rho_j - rho_i) x_ji/|x_ji|^2 - (<grad rho>^L_i + <grad rho>^L_j)

    with the renormalised density gradient <grad rho>^L (an extra neighbour
    pass), which makes the term vanish for linear (hydrostatic) density fields.

Usage
    densityDiffusion { type antuono; delta 0.1; }

SourceFiles
    antuono.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_antuono_H
#define SPH_densityDiffusions_antuono_H

#include "densityDiffusionTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

class antuono
:
    public densityDiffusion
{


public:

    //- Runtime type information
    TypeName("antuono");

    explicit antuono(const dictionary& dict);

    //- The pair term (antuonoTerm.H)
    template<int D>
    class correction;
    template<int D>
    using term = densityDiffusionTerm<D, correction<D>>;

    //- The renormalised density gradient, a neighbour pass before the
    //  rate loop (antuonoTerm.H)
    static constexpr bool hasPrePass = true;
    template<int D>
    class prePassTerm;

};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif
