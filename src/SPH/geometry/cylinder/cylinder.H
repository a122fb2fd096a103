/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::cylinder

Description
    Cylinder of radius r.  In 2D a circle of centre c: d = |x - c| - r.
    In 3D a capped cylinder on the axis from point1 to point2 (length L,
    unit axis a): with t = (x - p1).a, rho the distance from the axis,
    dr = rho - r and da = |t - L/2| - L/2,

        d = |(max(dr, 0), max(da, 0))| + min(max(dr, da), 0)

    which is exact inside and outside (rim included).

Usage
    \verbatim
    { type cylinder; centre (0.5 0.3 0); radius 0.1; }                 // 2D
    { type cylinder; point1 (0 0 0); point2 (0 0 1); radius 0.1; }     // 3D
    \endverbatim

    \table
        Property | Description                        | Required | Default
        centre   | centre of the circle [m] (2D)      | 2D |
        point1   | start of the axis [m] (3D)         | 3D |
        point2   | end of the axis [m] (3D)           | 3D |
        radius   | radius [m], positive               | yes |
    \endtable

SourceFiles
    cylinder.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_cylinder_H
#define SPH_shapes_cylinder_H

#include "shape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class cylinder
:
    public shape
{
    point p1_, p2_;
    vector axis_;
    scalar length_;
    scalar radius_;

public:

    TypeName("cylinder");

    cylinder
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
