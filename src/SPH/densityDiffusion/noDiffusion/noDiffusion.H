/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::densityDiffusions::noDiffusion

Description
    No density diffusion (the standard scheme of the notes).

Usage
    densityDiffusion { type none; }

SourceFiles
    noDiffusion.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_densityDiffusions_noDiffusion_H
#define SPH_densityDiffusions_noDiffusion_H

#include "densityDiffusion.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace densityDiffusions
{

class noDiffusion
:
    public densityDiffusion
{


public:

    //- Runtime type information
    TypeName("none");

    explicit noDiffusion(const dictionary& dict);

    //- Adds nothing to the rate loop
    template<int D>
    using term = emptyTerm<D>;

};

} // End namespace densityDiffusions
} // End namespace SPH
} // End namespace Foam

#endif
