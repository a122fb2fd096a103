/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::wallBoundaries::dynamicWall

Description
    Dynamic boundary particles (DBC) of Crespo, Gomez-Gesteira & Dalrymple
    (CMC 5 (2007) 173-184): wall particles evolve their density by the
    continuity equation with their neighbours and take the pressure of the
    equation of state; they do not move.  Cheap, but the wall sits about h away
    from the fluid and the near-wall pressure is noisier than with adami.

Usage
    walls { type dynamic; }

SourceFiles
    dynamicWall.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_wallBoundaries_dynamicWall_H
#define SPH_wallBoundaries_dynamicWall_H

#include "wallBoundary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace wallBoundaries
{

class dynamicWall
:
    public wallBoundary
{


public:

    //- Runtime type information
    TypeName("dynamic");

    explicit dynamicWall(const dictionary& dict);

    //- Wall particles take the continuity equation like fluid ones
    virtual bool evolvesDensity() const { return true; }

};

} // End namespace wallBoundaries
} // End namespace SPH
} // End namespace Foam

#endif
