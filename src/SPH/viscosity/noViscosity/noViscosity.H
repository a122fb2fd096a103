/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::viscosityModels::noViscosity

Description
    No viscous term (inviscid).

Usage
    viscosity { type none; }

SourceFiles
    noViscosity.C

\*---------------------------------------------------------------------------*/

#ifndef SPH_viscosityModels_noViscosity_H
#define SPH_viscosityModels_noViscosity_H

#include "viscosityModel.H"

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

    virtual viscosityKind kind() const { return viscosityKind::none; }

};

} // End namespace viscosityModels
} // End namespace SPH
} // End namespace Foam

#endif
