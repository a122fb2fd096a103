/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::noViscosity

Description
    No viscous term (inviscid).

Usage
    viscosity { type none; }

SourceFiles
    noViscosity.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_noViscosity_H
#define SPH_viscosityModels_noViscosity_H

#include "viscosityModel.H"
#include "pairTerm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace viscosityModels
{

class noViscosity
:
    public viscosityModel
{


public:

    //- Runtime type information
    TypeName("none");

    explicit noViscosity(const dictionary& dict);

    //- Adds nothing to the rate loop
    template<int D>
    using term = emptyTerm<D>;

    virtual bool viscous() const { return false; }

};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif
