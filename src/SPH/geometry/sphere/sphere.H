/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::sphere

Description
    Sphere (a circle in 2D) of centre c and radius r: d = |x - c| - r.

Usage
    \verbatim
    { type sphere; centre (0.5 0.5 0.5); radius 0.1; }
    \endverbatim

    \table
        Property | Description               | Required | Default
        centre   | centre [m]                | yes |
        radius   | radius [m], positive      | yes |
    \endtable

SourceFiles
    sphere.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_sphere_H
#define SPH_shapes_sphere_H

#include "shape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class sphere
:
    public shape
{
    point centre_;
    scalar radius_;

public:

    TypeName("sphere");

    sphere
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    virtual scalar distance(const point& p, vector& n) const;

    virtual boundBox bounds() const;
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
