/*---------------------------------------------------------------------------*\
Class
    Foam::SPH::shapes::box

Description
    Axis-aligned box [min, max].  With q = |x - c| - s/2 per component (c
    the centre, s the size; in 2D over x and y only: no z extent):

        corners sharp:  d = max_k q_k                    (default)
        corners round:  d = |max(q, 0)| + min(max_k q_k, 0)

    Both are exact inside and in sign.  Outside, 'round' is the Euclidean
    distance (offsets of the box have rounded edges and corners) and
    'sharp' the largest distance to a face plane, a lower bound of it
    (offsets are boxes again).  Wall layers are offsets of the wall's
    surface, so with 'sharp' the layers of a box-shaped tank are boxes: on
    a lattice aligned with the box they are lattice rows, exactly as a
    lattice fill puts them, where rounded layers would leave gaps at the
    corners of the fluid.

Usage
    \verbatim
    { type box; min (0 0 0); max (1 0.6 0.4); corners sharp; }
    \endverbatim

    \table
        Property | Description                         | Required | Default
        min      | lower corner [m]                    | yes |
        max      | upper corner [m]                    | yes |
        corners  | sharp or round (distance outside)   | no  | sharp
    \endtable
    'max' must exceed 'min' in every direction of the run (FatalIOError).

SourceFiles
    box.C

License
    This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).

\*---------------------------------------------------------------------------*/

#ifndef SPH_shapes_box_H
#define SPH_shapes_box_H

#include "shape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace SPH
{
namespace shapes
{

class box
:
    public shape
{
    point min_, max_;
    bool round_;

public:

    TypeName("box");

    box
    (
        const word& name,
        const dictionary& dict,
        const label dim,
        const fileName& caseDir
    );

    virtual scalar distance(const point& p, vector& n) const;

    virtual boundBox bounds() const { return boundBox(min_, max_); }
};


} // End namespace shapes
} // End namespace SPH
} // End namespace Foam

#endif

// ************************************************************************* //
